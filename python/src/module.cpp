// The _dtes extension module: the error translation and the module definition. The Python-facing API
// (dtes.Mission, dtes.sweep) is python/dtes/__init__.py, a thin layer over what is bound here.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"

#ifndef DTES_VERSION
#define DTES_VERSION "0.0.0"
#endif

namespace py = pybind11;

namespace dtes::python {

namespace {
py::str decoded(const std::string& s, const char* errors) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), errors);
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}
}  // namespace

py::str file_name_text(const std::string& name) { return decoded(name, "surrogateescape"); }
py::str message_text(const std::string& text) { return decoded(text, "replace"); }

void bind_errors(py::module_& m) {
  // A subclass of ValueError, so `except ValueError` also catches bad input. Created once and kept for the life
  // of the interpreter (a module-level exception type is never freed).
  static py::handle input_error = PyErr_NewException("dtes.InputError", PyExc_ValueError, nullptr);
  m.attr("InputError") = input_error;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      // The structured parts as attributes: .path is the JSON pointer ("/tether/diameter_m"), or "LINE[:COLUMN]"
      // of a text file, "" for the input as a whole; .source the file (or the dict's name); .message the rest.
      py::object err = py::reinterpret_borrow<py::object>(input_error)(message_text(e.what()));
      err.attr("path") = message_text(e.location());
      err.attr("source") = file_name_text(e.source());
      err.attr("message") = message_text(e.message());
      PyErr_SetObject(input_error.ptr(), err.ptr());
    }
  });
}

}  // namespace dtes::python

PYBIND11_MODULE(_dtes, m) {
  m.doc() = "DTES mission analysis (the C++ core; use the dtes package, python/dtes/__init__.py)";
  m.attr("__version__") = DTES_VERSION;  // CMake's project(VERSION), the one `dtes --version` prints
  // Errors name the arguments a Python user passed (set["/tether/diameter_m"] = -1, columns[0], max_hours), not
  // the dtes program's options (--set, --columns, --max-hours) they never typed: input_wording.hpp.
  dtes::wording::set_caller(dtes::wording::Caller::python);
  dtes::python::bind_errors(m);
  dtes::python::bind_mission(m);
  dtes::python::bind_sweep(m);
  dtes::python::bind_optimize(m);
  dtes::python::bind_progress(m);
}
