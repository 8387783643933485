#pragma once
// Private to the CLI's app.cpp, app_sweep.cpp and app_commands.cpp: the options every command fills in, and each command's own
// CLI11 parser (make_command: only the options that command takes).
#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dtes/cli/mission.hpp"
#include "dtes/error.hpp"
#include "dtes/run_context.hpp"

namespace dtes::cli::app {

struct UsageError : InputError {
  using InputError::InputError;
};

struct Options {
  std::string command;
  std::string mission;                   // MISSION.json (or TRADE.json for sweep)
  std::string merge_out;                  // merge: OUT.csv
  std::vector<std::string> merge_shards;  // merge: the shards' CSVs
  std::vector<std::string> sets, varies, samples_of;  // samples_of: the --sample specs
  std::optional<std::string> samples, seed, design, summary;
  double max_hours = 24;                  // sweep: the run-time limit (dtes::refuse_beyond_run_time)
  bool json = false, quiet = false;
  std::optional<std::string> kind;        // init: the starter's kind of design
  bool force = false;                     // init: replace existing files
  std::optional<std::string> out, only, analyses, shard, report_dir, threads, columns;
  std::map<std::string, std::string> outputs;  // a single-analysis command's output options given (flag -> value)
  RunContext context;                     // from --threads and --quiet, passed to every analysis
};

// A command's own parser: only the options that command takes; anything else is a usage error naming it.
struct Command {
  std::unique_ptr<CLI::App> app;
  std::vector<std::pair<std::string, CLI::Option*>> outputs;  // output options of a single-analysis command
};

Command make_command(const std::string& name, Options& o);
bool is_command(const std::string& name);

// Shared by the commands (app.cpp): the analyses of an --only / --analyses list; a file's name without directory and
// extension; what a report directory may hold for it to be replaced as a whole (so `--out ~` never wipes a home
// directory).
// `option` ("--only", "--analyses") names the list in its errors.
std::vector<Analysis> analysis_list(const std::string& csv, const std::string& option);
std::string stem_of(const std::string& file);
extern const std::vector<std::string> kReportExtensions;

// `dtes sweep` (app_sweep.cpp).
int command_sweep(const Options& o, std::ostream& out, std::ostream& err);

}  // namespace dtes::cli::app
