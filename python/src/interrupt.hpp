#pragma once
// Ctrl-C during a long call (a sweep, a dispersion, a Monte Carlo): the GIL is released while the C++ runs, so
// Python's own SIGINT handler only sets a flag that nothing looks at until the call returns. run_interruptible
// installs, for the call, a SIGINT handler that requests a cancel (dtes/cancel.hpp: the parallel loops stop within
// one piece of work and unwind, temporaries removed), then puts the previous handler back and hands the signal to
// Python, whose handler raises KeyboardInterrupt (or does what the script set it to do). Only the main thread
// installs it (Python delivers signals there); a call from another thread runs to its end, as before.
#include <pybind11/pybind11.h>

#include <signal.h>

#include <utility>

namespace dtes::python {

class InterruptScope {
 public:
  InterruptScope();   // the GIL held
  ~InterruptScope();  // puts the previous SIGINT handler back
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
  // With the GIL held, after the call: when Ctrl-C came during it, gives Python the signal and throws what its
  // handler raised (KeyboardInterrupt by default; a handler that raises nothing: KeyboardInterrupt all the same,
  // since the call was cancelled and has no result).
  void raise_if_interrupted();

 private:
  bool installed_ = false;
  struct sigaction previous_ {};
};

// work() with the GIL released, interruptible by Ctrl-C; its result, or the interrupt as a Python exception.
template <class F>
auto run_interruptible(F&& work) {
  InterruptScope scope;
  auto result = [&] {
    try {
      pybind11::gil_scoped_release nogil;
      return work();
    } catch (...) {
      scope.raise_if_interrupted();  // a cancelled run's exception stands for the interrupt
      throw;
    }
  }();
  scope.raise_if_interrupted();  // Ctrl-C just as the work ended: Python sees it, as it would have
  return result;
}

}  // namespace dtes::python
