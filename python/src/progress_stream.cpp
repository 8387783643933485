// The progress of long calls (dtes::Progress: sweeps, Monte Carlo, bead runs) written to Python's sys.stderr
// rather than to file descriptor 2: in a notebook fd 2 is the kernel's log, not the cell, and a script that
// redirects sys.stderr expects the lines there. Each report is one write (Progress flushes once a report), made
// with the GIL taken by the reporting thread (the caller released it for the run). dtes.set_quiet(True) silences
// it, as the CLI's --quiet does.
#include <pybind11/pybind11.h>

#include <mutex>
#include <ostream>
#include <streambuf>
#include <string>

#include "bindings.hpp"
#include "dtes/progress.hpp"

namespace py = pybind11;

namespace dtes::python {

namespace {
class PythonStderrBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) {
      std::lock_guard lock(mutex_);
      pending_.push_back(traits_type::to_char_type(c));
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::lock_guard lock(mutex_);
    pending_.append(s, static_cast<std::size_t>(n));
    return n;
  }
  int sync() override {
    std::string text;
    {
      std::lock_guard lock(mutex_);
      text.swap(pending_);
    }
    if (text.empty() || !Py_IsInitialized()) return 0;
    py::gil_scoped_acquire gil;
    try {
      const py::object err = py::module_::import("sys").attr("stderr");
      if (!err.is_none()) {
        err.attr("write")(message_text(text));
        err.attr("flush")();
      }
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable("dtes progress on sys.stderr");  // a closed stderr loses the progress, not the run
    }
    return 0;
  }

 private:
  std::mutex mutex_;
  std::string pending_;
};

bool stderr_is_terminal() {
  try {
    const py::object err = py::module_::import("sys").attr("stderr");
    return !err.is_none() && err.attr("isatty")().cast<bool>();
  } catch (py::error_already_set&) {
    return false;
  }
}
}  // namespace

void bind_progress(py::module_& m) {
  // Made once and never destroyed: a report may come from a worker thread while the interpreter shuts down.
  static auto* stream = new std::ostream(new PythonStderrBuffer);
  Progress::set_output(stream, stderr_is_terminal());
  m.def("_set_quiet", [](bool quiet) { Progress::set_quiet(quiet); }, py::arg("quiet"));
  // Tests: the batch-log lines every `seconds` (10 s by default), whatever sys.stderr is.
  m.def("_set_progress_log_interval", [](double seconds) { Progress::set_output(stream, false, seconds); },
        py::arg("seconds"));
  m.def("_quiet", [] { return Progress::quiet(); });
}

}  // namespace dtes::python
