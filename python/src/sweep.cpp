// sweep: the CLI's trade-study engine (run_sweep: cartesian grid, every point validated first, all cores,
// index-ordered rows) on a mission's document; the cells are exactly those `dtes sweep` writes to its CSV.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <functional>

#include "bindings.hpp"
#include "interrupt.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"

namespace py = pybind11;

namespace dtes::python {

namespace {
// The grid, analyses, columns, threads and run-time limit of a sweep, as `dtes sweep --vary ... --analyses ...
// --columns ... --threads ... --max-hours` gives them (columns: those kept, and all the points compute; none: every
// one). `varies` are the --vary strings themselves ("PTR=FROM:TO:N", "PTR=[a,b]": python/dtes/__init__.py writes a
// list so), parsed by the CLI's parser and kept as the sweep's vary specs: a dispersion's summary names its axes
// and each group's grid point from them, as the CLI's FILE.summary.json does.
cli::SweepSpec grid_spec(const std::vector<std::string>& varies, const std::vector<std::string>& analyses,
                         const std::vector<std::string>& columns, unsigned threads, double max_hours) {
  cli::SweepSpec spec;
  for (const auto& v : varies) spec.axes.push_back(cli::parse_axis(v));
  spec.vary_specs = varies;
  for (const auto& n : analyses) {
    const auto a = cli::analysis_from_name(n);
    if (!a) throw InputError("sweep: unknown analysis \"" + n + "\" (expected " + cli::analysis_names() + ")");
    spec.analyses.push_back(*a);
  }
  spec.columns = columns;
  spec.context.threads = threads;
  // As --max-hours (checked in [0, 1e6] by the Python layer): 0 is no limit.
  if (!(std::isfinite(max_hours) && max_hours >= 0 && max_hours <= 1e6))
    throw InputError(fmt::format("max_hours {}: expected a number of hours in [0, 1000000]", max_hours));
  spec.run_limit_s = max_hours * 3600;
  return spec;
}

// run_sweep with the CLI's "sweep" progress bar (on sys.stderr: progress_stream.cpp), once per finished point.
cli::SweepTable run_with_progress(const PyMission& pm, const cli::SweepSpec& spec) {
  cli::SweepProgressBar bar;
  return cli::run_sweep(pm.mission.document, pm.mission.source, pm.mission.common.mission_dir, spec, std::ref(bar));
}
}  // namespace

void bind_sweep(py::module_& m) {
  m.def(
      "_sweep",
      [](const PyMission& pm, const std::vector<std::string>& varies, const std::vector<std::string>& analyses,
         const std::vector<std::string>& columns, unsigned threads, double max_hours) {
        cli::SweepSpec spec = grid_spec(varies, analyses, columns, threads, max_hours);
        const cli::SweepTable t = run_interruptible([&] { return run_with_progress(pm, spec); });
        return std::make_pair(t.columns, t.rows);
      },
      py::arg("mission"), py::arg("vary"), py::arg("analyses"), py::arg("columns"), py::arg("threads") = 0,
      py::arg("max_hours") = 24.0);
  // A dispersion: the same engine with --sample inputs; returns the rows and summary.json's text.
  m.def(
      "_dispersion",
      [](const PyMission& pm, const std::vector<std::string>& varies, const std::vector<std::string>& samples_of,
         std::size_t samples, std::uint64_t seed, const std::string& design, const std::string& success_json,
         const std::vector<std::string>& analyses, const std::vector<std::string>& columns, unsigned threads,
         double max_hours) {
        cli::SweepSpec spec = grid_spec(varies, analyses, columns, threads, max_hours);
        for (const auto& d : samples_of) spec.dispersion.inputs.push_back(cli::parse_dispersed_input(d));
        if (samples < cli::kMinSamples || samples > cli::kMaxSamples)
          throw InputError(fmt::format("dispersion: samples must be in [{}, {}] ({})", cli::kMinSamples,
                                       cli::kMaxSamples, cli::kMinSamplesWhy));
        spec.dispersion.samples = samples;
        if (seed > kMaxSeed)
          throw InputError(fmt::format("dispersion: seed {} is above {} (2^53 - 1)", seed, kMaxSeed));
        spec.dispersion.seed = seed;
        spec.dispersion.design = cli::parse_design(design);
        if (!success_json.empty()) spec.success = cli::parse_success(parse_json_text(success_json, "success"), "success");
        const auto [t, summary] = run_interruptible([&] {
          cli::SweepTable table = run_with_progress(pm, spec);
          std::string text = cli::dispersion_summary(table).dump();
          return std::make_pair(std::move(table), std::move(text));
        });
        return std::make_tuple(t.columns, t.rows, summary);
      },
      py::arg("mission"), py::arg("vary"), py::arg("sample"), py::arg("samples"), py::arg("seed"), py::arg("design"),
      py::arg("success"), py::arg("analyses"), py::arg("columns"), py::arg("threads") = 0, py::arg("max_hours") = 24.0);
}

}  // namespace dtes::python
