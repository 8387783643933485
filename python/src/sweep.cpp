// sweep: the CLI's trade-study engine (run_sweep: cartesian grid, every point validated first, all cores,
// index-ordered rows) on a mission's document; the cells are exactly those `dtes sweep` writes to its CSV.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"

namespace py = pybind11;

namespace dtes::python {

namespace {
using Axes = std::vector<std::pair<std::string, std::vector<double>>>;

// The grid, analyses, columns and threads of a sweep, as `dtes sweep --vary ... --analyses ... --columns ...
// --threads` gives them (columns: those kept, and all the points compute; none: every one).
cli::SweepSpec grid_spec(const Axes& axes, const std::vector<std::string>& analyses,
                         const std::vector<std::string>& columns, unsigned threads) {
  cli::SweepSpec spec;
  // As `dtes sweep --vary` refuses them: an axis without values, a value that is not a finite number.
  for (const auto& [pointer, values] : axes) {
    if (values.empty()) throw InputError(fmt::format("vary {}: no values", pointer));
    for (double v : values)
      if (!std::isfinite(v)) throw InputError(fmt::format("vary {}: {} is not a finite number", pointer, v));
    spec.axes.push_back({pointer, values});
  }
  for (const auto& n : analyses) {
    const auto a = cli::analysis_from_name(n);
    if (!a) throw InputError("sweep: unknown analysis \"" + n + "\" (expected " + cli::analysis_names() + ")");
    spec.analyses.push_back(*a);
  }
  spec.columns = columns;
  spec.context.threads = threads;
  return spec;
}
}  // namespace

void bind_sweep(py::module_& m) {
  // The CLI's --vary parser: "PTR=FROM:TO:N" (linear), "PTR=log:FROM:TO:N", "PTR=[a,b,c]" -> (pointer, values).
  m.def("_parse_axis", [](const std::string& spec) {
    const cli::Axis a = cli::parse_axis(spec);
    return std::make_pair(a.pointer, a.values);
  });
  m.def(
      "_sweep",
      [](const PyMission& pm, const Axes& axes, const std::vector<std::string>& analyses,
         const std::vector<std::string>& columns, unsigned threads) {
        cli::SweepSpec spec = grid_spec(axes, analyses, columns, threads);
        cli::SweepTable t;
        {
          py::gil_scoped_release nogil;
          t = cli::run_sweep(pm.mission.document, pm.mission.source, pm.mission.common.mission_dir, spec);
        }
        return std::make_pair(t.columns, t.rows);
      },
      py::arg("mission"), py::arg("axes"), py::arg("analyses"), py::arg("columns"), py::arg("threads") = 0);
  // A dispersion: the same engine with --sample inputs; returns the rows and summary.json's text.
  m.def(
      "_dispersion",
      [](const PyMission& pm, const Axes& axes,
         const std::vector<std::string>& samples_of, std::size_t samples, std::uint64_t seed,
         const std::string& design, const std::string& success_json, const std::vector<std::string>& analyses,
         const std::vector<std::string>& columns, unsigned threads) {
        cli::SweepSpec spec = grid_spec(axes, analyses, columns, threads);
        for (const auto& d : samples_of) spec.dispersion.inputs.push_back(cli::parse_dispersed_input(d));
        if (samples < 1 || samples > cli::kMaxSamples) throw InputError("dispersion: samples must be in [1, 10000000]");
        spec.dispersion.samples = samples;
        if (seed > cli::kMaxSeed)
          throw InputError(fmt::format("dispersion: seed {} is above {} (2^53 - 1, as dtes sweep --seed)", seed,
                                       cli::kMaxSeed));
        spec.dispersion.seed = seed;
        spec.dispersion.design = cli::parse_design(design);
        if (!success_json.empty()) spec.success = cli::parse_success(parse_json_text(success_json, "success"), "success");
        cli::SweepTable t;
        std::string summary;
        {
          py::gil_scoped_release nogil;
          t = cli::run_sweep(pm.mission.document, pm.mission.source, pm.mission.common.mission_dir, spec);
          summary = cli::dispersion_summary(t).dump();
        }
        return std::make_tuple(t.columns, t.rows, summary);
      },
      py::arg("mission"), py::arg("axes"), py::arg("sample"), py::arg("samples"), py::arg("seed"), py::arg("design"),
      py::arg("success"), py::arg("analyses"), py::arg("columns"), py::arg("threads") = 0);
}

}  // namespace dtes::python
