#include "interrupt.hpp"

#include "dtes/cancel.hpp"

namespace py = pybind11;

namespace dtes::python {

namespace {
void on_sigint(int) { request_cancel(); }  // async-signal-safe; Python hears of it in raise_if_interrupted

bool is_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}
}  // namespace

InterruptScope::InterruptScope() {
  clear_cancel();
  if (!is_main_thread() || ::sigaction(SIGINT, nullptr, &previous_) != 0) return;
  // SIGINT ignored or left at its default (Python's signal.SIG_IGN / SIG_DFL): the script chose that; keep it.
  if (!(previous_.sa_flags & SA_SIGINFO) && (previous_.sa_handler == SIG_IGN || previous_.sa_handler == SIG_DFL))
    return;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  installed_ = ::sigaction(SIGINT, &sa, nullptr) == 0;
}

InterruptScope::~InterruptScope() {
  if (installed_) ::sigaction(SIGINT, &previous_, nullptr);
}

void InterruptScope::raise_if_interrupted() {
  if (!cancel_requested()) return;
  clear_cancel();
  if (installed_) {
    ::sigaction(SIGINT, &previous_, nullptr);
    installed_ = false;
  }
  PyErr_SetInterruptEx(SIGINT);  // as if the signal had reached Python's handler
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace dtes::python
