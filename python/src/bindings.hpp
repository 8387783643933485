#pragma once
// The pieces of the _dtes extension (python/src/*.cpp), declared once. Each binds one part of the CLI library
// (modules/cli) so Python runs exactly the code the `dtes` executable runs.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>


#include "dtes/cli/mission.hpp"

namespace dtes::python {

// A parsed, validated mission; it never changes after parsing (overrides make a new one). Analyses are not cached:
// the baseline deployment takes milliseconds (BENCHMARKS.md), and every call runs what the CLI runs.
struct PyMission {
  cli::Mission mission;
  // The `set` it was made with, as --set strings: an error the run finds (a section a set removed) is blamed on the
  // set that caused it, as the CLI blames --set (cli::blame_overrides).
  std::vector<std::string> overrides;
};

// A Python value as JSON, every refusal an InputError naming `source` and the JSON path (mission.cpp).
nlohmann::json to_checked_json(const pybind11::handle& value, const std::string& source);

// C++ text as a Python str that never fails to decode: the bytes of a file name or of a message quoting a file may
// be any bytes, and strict UTF-8 would raise UnicodeDecodeError in place of the InputError (or the property) asked
// for. A file name decodes as os.fsdecode does (surrogateescape: os.fsencode gives the same bytes back), any other
// text with U+FFFD for each bad byte.
pybind11::str file_name_text(const std::string& name);
pybind11::str message_text(const std::string& text);

void bind_errors(pybind11::module_& m);   // dtes.InputError(ValueError) with .path, .source, .message
void bind_mission(pybind11::module_& m);  // _Mission: load, from_json, run, deployment_series
void bind_sweep(pybind11::module_& m);    // sweep(mission, axes, analyses, threads) -> (columns, rows)
void bind_optimize(pybind11::module_& m); // _optimize(document, file, threads, out) -> (summary, columns, rows)
void bind_progress(pybind11::module_& m); // progress on sys.stderr; _set_quiet(bool), _quiet()

}  // namespace dtes::python
