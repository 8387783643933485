#include "dtes/cli/app.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "app_options.hpp"
#include "app_text.hpp"
#include "dtes/cli/density.hpp"
#include "dtes/cli/init.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/optimize.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "sweep_grid.hpp"
#include "dtes/io.hpp"
#include "dtes/io_error.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/materials.hpp"
#include "dtes/integers.hpp"
#include "dtes/progress.hpp"
#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"
#include "own_parser.hpp"

#ifndef DTES_VERSION
#define DTES_VERSION "0.0.0"
#endif

namespace dtes::cli {
namespace {

using text::kVarySyntax;
using text::materials_help;

using namespace app;  // Options, Command, make_command (app_options.hpp)

unsigned parse_threads(const std::string& v) {
  if (const auto n = dtes::parse_threads(v)) return *n;
  throw UsageError(fmt::format("--threads {}: expected an integer in [1, {}]", v, kMaxThreads));
}

}  // namespace

namespace app {

std::vector<Analysis> analysis_list(const std::string& csv, const std::string& option) {
  std::vector<Analysis> out;
  // "" is one empty (unknown) name, as "a,,b" has one.
  for (const std::string& name : csv.empty() ? std::vector<std::string>{""} : detail::split_fields(csv, ',')) {
    const auto a = analysis_from_name(name);
    if (!a) throw UsageError(fmt::format("{}: unknown analysis \"{}\" (expected {})", option, name, analysis_names()));
    // Named twice is a slip (each analysis runs once): said, as a --vary axis or a list value given twice is.
    if (std::find(out.begin(), out.end(), *a) != out.end())
      throw UsageError(fmt::format("{}: analysis \"{}\" is named twice in \"{}\" (each analysis once)", option, name,
                                   csv));
    out.push_back(*a);
  }
  return out;
}

std::string stem_of(const std::string& file) { return std::filesystem::path(file).stem().string(); }

// What a report directory may hold for it to be replaced as a whole (so `--out ~` never wipes a home directory).
const std::vector<std::string> kReportExtensions = {".md", ".txt", ".html", ".json", ".svg", ".csv"};

}  // namespace app

namespace {

const std::string& mission_file(const Options& o) { return o.mission; }

// What the run read: [{"file", "bytes", "fnv1a64"}] in the order read (the mission, its tables, space weather).
nlohmann::json inputs_read_json() {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& in : io::inputs_read())
    a.push_back({{"file", in.file}, {"bytes", in.bytes}, {"fnv1a64", in.fnv1a64}});
  return a;
}

// An output that is the file standard output goes to (--csv /dev/stdout > run.txt) would replace the printed result
// or be written over by it: refused. Pipes and terminals are left alone (there the two only interleave).
void check_not_standard_output(const std::vector<io::NamedPath>& outputs) {
  struct stat so {};
  if (::fstat(STDOUT_FILENO, &so) != 0 || !S_ISREG(so.st_mode)) return;
  for (const auto& n : outputs) {
    struct stat st {};
    if (::stat(n.path.c_str(), &st) == 0 && st.st_dev == so.st_dev && st.st_ino == so.st_ino)
      throw InputError(fmt::format("{} ({}): is the file standard output goes to, where the command prints its result; "
                                   "name another file",
                                   n.path.string(), n.role));
  }
}

// run_analyses, an error about the mission blamed as load_mission blames one: a section a --set removed (--only
// lifetime --set /lifetime=null) is missing by that --set, not by the mission file, which has it.
Results run_blamed(const Mission& m, const Options& o, const std::vector<Analysis>& which) {
  try {
    return run_analyses(m, which, o.context);
  } catch (const InputError& e) {
    throw blame_overrides(e, mission_file(o), o.sets);
  }
}

// Prints one analysis: the JSON member, or the text of its report sections.
int single_analysis(const Options& o, const AnalysisDescriptor& d, std::ostream& out, std::ostream& err) {
  const Mission m = load_mission(mission_file(o), o.sets);
  std::vector<io::NamedPath> outputs;
  for (const auto& output : d.outputs)
    if (auto given = o.outputs.find(output.flag); given != o.outputs.end())
      outputs.push_back({output.flag, given->second, output.value_name == "DIR"});
  io::check_outputs_distinct(outputs, {{"the mission", mission_file(o)}});
  check_not_standard_output(outputs);
  const Results r = run_blamed(m, o, {d.id});
  // Outputs are written only after every computation succeeded; each says on stderr what it wrote (stdout is the
  // result).
  for (const auto& output : d.outputs)
    if (auto given = o.outputs.find(output.flag); given != o.outputs.end()) {
      const std::string what = output.write(given->second, m, r);
      if (!o.quiet) err << "dtes: wrote " << what << "\n";
    }
  if (o.json) {
    nlohmann::json j = results_json(m, r);
    j["inputs_read"] = inputs_read_json();  // every file the run read, by content (a mission can name any file)
    out << j.dump(2) << "\n";
  } else {
    report::Document doc = mission_report(m, r, false);
    doc.title = fmt::format("{} — {}", m.common.name, d.name);
    out << report::to_text(doc, false);  // a command writes no figure files
  }
  return 0;
}

int command_report(const Options& o, std::ostream& out) {
  const std::string& file = mission_file(o);
  const Mission m = load_mission(file, o.sets);
  std::vector<Analysis> which =
      o.only ? analysis_list(*o.only, "--only") : available_analyses(m);
  const std::filesystem::path dir = o.out ? std::filesystem::path(*o.out) : std::filesystem::path("reports") / stem_of(file);
  io::check_outputs_distinct({{"the report directory", dir, true}}, {{"the mission", file}});
  io::check_report_directory(dir, kReportExtensions);  // one it may not replace is refused before the run
  const Results r = run_blamed(m, o, which);
  // The report is built aside and swapped in whole: a reader never sees a mix, and `--only` into an existing report
  // leaves none of the old report's figures behind.
  io::StagedDirectory stage(dir, kReportExtensions);
  report::write_report(mission_report(m, r), stage.path(), stem_of(file));
  stage.commit();
  if (!o.quiet)
    out << fmt::format("wrote {}.md, .txt, .html, .json and figures/\n", (dir / stem_of(file)).lexically_normal().string());
  return 0;
}

int command_init(const Options& o, std::ostream& out, std::ostream& err) {
  // Without --out the mission goes to standard output: there is no file for --force to replace (it was ignored).
  if (o.force && !o.out)
    throw UsageError("--force replaces an existing --out FILE; without --out the mission goes to standard output "
                     "(give --out FILE, or leave --force out)");
  return write_starter(*o.kind, o.out, o.force, o.quiet, out, err);
}

}  // namespace

namespace {
// A message as it may go to a terminal: control characters of names it echoes (a file called "a\x1b[2J.json", a
// key with a NUL) written as \xNN, so an error message cannot clear the screen or hide its own text.
std::string printable(const std::string& message) {
  std::string out;
  for (unsigned char c : message) {
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) out += fmt::format("\\x{:02x}", c);
    else out += static_cast<char>(c);
  }
  return out;
}

// `dtes validate`: every error found, or the mission's analyses.
int command_validate(const Options& o, std::ostream& out, std::ostream& err) {
  // Every error found, not only the first (each part of the mission checked on its own), then exit 2.
  const MissionCheck check = check_mission(mission_file(o), o.sets);
  if (!check.errors.empty()) {
    for (const auto& e : check.errors) err << "dtes: error: " << printable(e.what()) << "\n";
    if (!check.unchecked_sections.empty()) {
      std::string list;
      for (const auto& sec : check.unchecked_sections) list += (list.empty() ? "" : ", ") + sec;
      err << fmt::format("dtes: not checked until the errors above are fixed (they read the parts in error): {}\n",
                         list);
    }
    err << fmt::format("dtes: {} error{} (exit 2)\n", check.errors.size(),
                       check.errors.size() == 1 ? "" : "s");
    return 2;
  }
  const Mission& m = *check.mission;
  std::string sections;
  for (Analysis a : available_analyses(m)) sections += std::string(sections.empty() ? "" : ", ") + name_of(a);
  if (!o.quiet) out << fmt::format("{}: valid ({}; analyses: {})\n", mission_file(o), kMissionSchema, sections);
  return 0;
}

int run_or_check(const std::vector<std::string>& args, std::ostream& out, std::ostream& err, bool parse_only) {
  std::string command;
  use_described_keys_for_suggestions();  // every file's unknown keys: "did you mean" from the described schema
  if (!parse_only) io::forget_inputs_read();  // this run's inputs only (tests run many in one process)
  try {
    // The command comes first; everything after it is that command's, parsed by its own CLI11 parser.
    if (args.empty()) throw UsageError("no command given");
    const std::string& first = args[0];
    // `dtes --help deploy` and `dtes --version extra` printed the usage or the version and dropped the rest.
    if ((first == "--help" || first == "-h" || first == "--version") && args.size() > 1)
      throw UsageError(fmt::format("{} takes nothing after it, got \"{}\" (a command's options: dtes help COMMAND)",
                                   first, args[1]));
    if (first == "--help" || first == "-h" || first == "help") {
      if (first == "help" && args.size() == 2 && args[1] == "materials") {
        out << materials_help();
      } else if (first == "help" && args.size() >= 3 && args[1] == "schema") {
        out << schema_help_command({args.begin() + 2, args.end()});
      } else if (first == "help" && args.size() == 2 && is_command(args[1])) {
        Options o;
        out << make_command(args[1], o).app->help();
      } else if (first == "help" && args.size() > 1) {  // a topic it does not have is a usage error, not the usage
        throw UsageError(fmt::format("help {}: expected help, help COMMAND, help schema PTR or help materials",
                                     fmt::join(args.begin() + 1, args.end(), " ")));
      } else {
        out << text::usage();
      }
      return 0;
    }
    if (first == "--version") { out << "dtes " << DTES_VERSION << " (mission schema " << kMissionSchema << ")\n"; return 0; }
    if (!first.empty() && first[0] == '-')
      throw UsageError(fmt::format("{}: expected a command first (dtes <command> MISSION.json [options])", first));
    if (first == "density") return parse_only ? 0 : run_density(args, out, err);  // its own parser (density.hpp)
    if (first == "optimize") return parse_only ? 0 : run_optimize(args, out, err);  // its own parser (optimize.hpp)
    if (!is_command(first)) throw UsageError(fmt::format("unknown command \"{}\"", first));
    command = first;

    Options o;
    o.command = command;
    Command c = make_command(command, o);
    try {
      std::vector<std::string> rest(args.rbegin(), args.rend() - 1);  // CLI11 takes the arguments reversed
      c.app->parse(rest);
      if (auto refused = detail::refuse_extras(*c.app, command, err)) return *refused;
    } catch (const CLI::CallForHelp&) {
      out << c.app->help();
      return 0;
    } catch (const CLI::ParseError& e) {
      err << fmt::format("dtes {}: {}\n(run dtes {} --help for its options)\n", command, detail::parse_error_text(e), command);
      return 2;
    }
    for (auto it = o.outputs.begin(); it != o.outputs.end();) {
      // Only the output options given on the command line count.
      const auto given = std::find_if(c.outputs.begin(), c.outputs.end(), [&](const auto& p) { return p.first == it->first; });
      it = (given != c.outputs.end() && given->second->count() > 0) ? std::next(it) : o.outputs.erase(it);
    }
    o.context.threads = o.threads ? parse_threads(*o.threads) : 0;  // 0: the library's default_threads()
    o.context.quiet = o.quiet;
    if (parse_only) return 0;
    Progress::set_quiet(o.context.quiet);  // the progress display is the process's stderr: one switch
    if (command == "validate") return command_validate(o, out, err);
    if (command == "report") return command_report(o, out);
    if (command == "sweep") return command_sweep(o, out, err);
    if (command == "merge") return merge_files(o.merge_shards, o.merge_out, o.quiet, out);
    if (command == "init") return command_init(o, out, err);
    for (const auto& d : analysis_registry())
      if (d.command == command) return single_analysis(o, d, out, err);
    throw std::logic_error("command without a handler: " + command);
  } catch (const UsageError& e) {
    err << "dtes: " << printable(e.what()) << "\n(run dtes " << (command.empty() ? "" : command + " ") << "--help for usage)\n";
    return 2;
  } catch (const InputError& e) {
    err << "dtes: error: " << printable(e.what()) << "\n";
    return 2;
  } catch (const IoError& e) {
    // The system failed a sound request (disk full, device error): neither the user's input nor a bug.
    err << "dtes: I/O error: " << printable(e.what()) << "\n";
    return 3;
  } catch (const std::exception& e) {
    err << "dtes: internal error: " << printable(e.what()) << "\n";
    return 1;
  }
}
}  // namespace

int run_app(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return run_or_check(args, out, err, false);
}

int check_command_line(const std::vector<std::string>& args, std::ostream& err) {
  std::ostringstream ignored;
  return run_or_check(args, ignored, err, true);
}

}  // namespace dtes::cli
