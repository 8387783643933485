// optimize: `dtes optimize`'s engine (run_optimization: the problem checked, each design run as a sweep point, the
// solver's outcome) on an optimization document; optionally the same output directory the command writes.
#include <pybind11/stl.h>
#include <pybind11_json/pybind11_json.hpp>

#include "bindings.hpp"
#include "interrupt.hpp"
#include "dtes/cli/optimize.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"

namespace py = pybind11;

namespace dtes::python {

void bind_optimize(py::module_& m) {
  // (summary, columns, rows): the optimization.json dict and the evaluations table (the CSV's cells).
  // `problem` None: `file` is read by the CLI's reader (read_json_file: duplicate keys, NaN and nesting refused,
  // syntax errors at FILE:LINE:COLUMN), so a file is refused exactly as `dtes optimize FILE` refuses it. A dict goes
  // through the checked conversion a mission dict does (pybind11_json's own converter recurses without a limit, so
  // a self-referential dict would overflow the stack, and it writes NaN as null and bytes as base64).
  m.def(
      "_optimize",
      [](const py::object& problem, const std::string& file, const std::string& stem, unsigned threads,
         const std::string& out_dir, double max_hours) {
        if (!out_dir.empty()) {  // before any design runs, as the command
          cli::check_report_stem(stem, file);
          cli::check_output_directory(out_dir);
        }
        // This call's inputs (the process's list holds every earlier call's and is never cleared here).
        const io::InputsReadDuring inputs;
        const nlohmann::json doc = problem.is_none() ? read_json_file(file) : to_checked_json(problem, file);
        RunContext ctx;
        ctx.threads = threads;
        ctx.quiet = true;
        ctx.run_limit_s = max_hours * 3600;  // checked in [0, 1e6] by the Python layer, as --max-hours
        // The directory is replaced whole: one holding an input (a mission that is an earlier run's best.json)
        // would lose it, so it is refused once the inputs are read, before any design runs (as the command does).
        const auto output_holds_no_input = [&] {
          if (!out_dir.empty()) io::check_outputs_distinct({{"out", out_dir, true}}, {}, inputs.reads());
        };
        const auto [summary, table] = run_interruptible([&] {
          const cli::Optimization o = cli::run_optimization(doc, file, ctx, {}, output_holds_no_input);
          if (!out_dir.empty()) cli::write_optimization(o, out_dir, stem);
          return std::make_pair(optimize::to_json(o.problem, o.outcome), o.table);
        });
        return std::make_tuple(summary, table.columns, table.rows);
      },
      py::arg("problem"), py::arg("file"), py::arg("stem"), py::arg("threads") = 0, py::arg("out") = "",
      py::arg("max_hours") = 24.0);
}

}  // namespace dtes::python
