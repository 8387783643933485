#pragma once
// dtes optimize (issue #26): an optimization file (dtes-optimize/1, dtes/optimize/problem.hpp) solved by the optimize
// module, each design run exactly as a sweep runs a point (run_point in dtes/cli/sweep.hpp), and written out: the
// best design (or the Pareto set) as runnable mission files with their results, every evaluation as a CSV with the
// sweep's columns, the summary JSON and a report.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dtes/cli/sweep.hpp"
#include "dtes/optimize/optimize.hpp"
#include "dtes/run_context.hpp"

namespace dtes::cli {

struct Optimization {
  optimize::Problem problem;
  nlohmann::json mission;        // the mission document after the file's "set"
  std::string mission_dir;
  std::string mission_name;
  optimize::Outcome outcome;
  SweepTable table;              // every evaluation: point, the variables, the sweep's result columns, optimize.*
};

// `doc` is the optimization file's content, `file` its name (relative paths and messages). InputError naming the
// file and JSON path for a bad problem, a variable bound that makes the mission invalid, or a result name the
// analyses do not give. `before_designs` runs once every input is read (the file, the mission, its tables) and
// before the first design: the command's check that its output directory holds none of them.
Optimization run_optimization(const nlohmann::json& doc, const std::string& file, const RunContext& ctx,
                              const optimize::ProgressFn& progress = {},
                              const std::function<void()>& before_designs = {});
// The mission document of one evaluated design (relative file references rewritten for `out_dir`).
nlohmann::json design_mission(const Optimization& o, std::size_t evaluation, const std::filesystem::path& out_dir);
std::string to_csv(const Optimization& o);
// DIR/evaluations.csv, DIR/optimization.json, DIR/best.json (+ .results.json), DIR/pareto/design_K.json (two
// objectives), DIR/STEM.md/.txt/.html/.json and figures/: all put in place together.
void write_optimization(const Optimization& o, const std::filesystem::path& dir, const std::string& stem);
// InputError when `dir` is a directory write_optimization would refuse to replace (it exists and holds anything but
// an earlier optimization's files: a report's, best.json, evaluations.csv, pareto/ …; or it is not a directory):
// called before any design runs, as write_optimization would refuse it only at the end.
void check_output_directory(const std::filesystem::path& dir);
// InputError when the report's STEM.json would be one of write_optimization's own files (best.json,
// best.results.json, optimization.json): called before any design runs (and by write_optimization itself).
void check_report_stem(const std::string& stem, const std::string& file);

// args as after "dtes": args[0] == "optimize"; parses its own options (like run_density).
int run_optimize(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dtes::cli
