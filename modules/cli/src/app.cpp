#include "dtes/cli/app.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "app_options.hpp"
#include "app_text.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/density.hpp"
#include "dtes/cli/init.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/optimize.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/schema_help.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "sweep_grid.hpp"
#include "sweep_stream.hpp"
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

std::vector<Analysis> analysis_list(const std::string& csv) {
  std::vector<Analysis> out;
  // "" is one empty (unknown) name, as "a,,b" has one.
  for (const std::string& name : csv.empty() ? std::vector<std::string>{""} : detail::split_fields(csv, ',')) {
    const auto a = analysis_from_name(name);
    if (!a) throw UsageError(fmt::format("unknown analysis \"{}\" (expected {})", name, analysis_names()));
    out.push_back(*a);
  }
  return out;
}

std::string stem_of(const std::string& file) { return std::filesystem::path(file).stem().string(); }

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

// Prints one analysis: the JSON member, or the text of its report sections.
int single_analysis(const Options& o, const AnalysisDescriptor& d, std::ostream& out, std::ostream& err) {
  const Mission m = load_mission(mission_file(o), o.sets);
  std::vector<io::NamedPath> outputs;
  for (const auto& output : d.outputs)
    if (auto given = o.outputs.find(output.flag); given != o.outputs.end())
      outputs.push_back({output.flag, given->second, output.value_name == "DIR"});
  io::check_outputs_distinct(outputs, {{"the mission", mission_file(o)}});
  check_not_standard_output(outputs);
  const Results r = run_analyses(m, {d.id}, o.context);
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

// What a report directory may hold for it to be replaced as a whole (so `--out ~` never wipes a home directory).
const std::vector<std::string> kReportExtensions = {".md", ".txt", ".html", ".json", ".svg", ".csv"};

int command_report(const Options& o, std::ostream& out) {
  const std::string& file = mission_file(o);
  const Mission m = load_mission(file, o.sets);
  std::vector<Analysis> which = o.only ? analysis_list(*o.only) : available_analyses(m);
  const std::filesystem::path dir = o.out ? std::filesystem::path(*o.out) : std::filesystem::path("reports") / stem_of(file);
  io::check_outputs_distinct({{"the report directory", dir, true}}, {{"the mission", file}});
  const Results r = run_analyses(m, which, o.context);
  // The report is built aside and swapped in whole: a reader never sees a mix, and `--only` into an existing report
  // leaves none of the old report's figures behind.
  io::StagedDirectory stage(dir, kReportExtensions);
  report::write_report(mission_report(m, r), stage.path(), stem_of(file));
  stage.commit();
  if (!o.quiet)
    out << fmt::format("wrote {}.md, .txt, .html, .json and figures/\n", (dir / stem_of(file)).lexically_normal().string());
  return 0;
}

// A sweep as the command line and a trade-study file describe it, parsed and checked before any point runs.
struct PreparedSweep {
  std::string file, trade_file, dir;  // the mission, the trade-study file (empty: none), the mission's directory
  nlohmann::json doc;                 // the mission after every --set
  std::vector<std::string> varies;
  SweepSpec spec;
};

// --samples, --seed, --design (the command line's, else the trade-study file's) into the dispersion's design; a
// seed, design or --summary without samples is a usage error.
void set_sample_design(SampleDesign& ds, const std::optional<std::string>& samples,
                       const std::optional<std::string>& seed, const std::optional<std::string>& design, bool summary) {
  auto count = [](const std::string& flag, const std::string& v, std::uint64_t hi) {
    std::uint64_t n = 0;
    if (!io::parse_count(v, hi, n)) throw UsageError(fmt::format("{} {}: expected an integer in [0, {}]", flag, v, hi));
    return n;
  };
  if (samples) {
    ds.samples = count("--samples", *samples, kMaxSamples);
    if (ds.samples == 0) throw UsageError("--samples 0: expected at least 1");
  }
  if (seed) ds.seed = count("--seed", *seed, kMaxSeed);
  if (design) ds.design = parse_design(*design);
  if (!ds.active() && (seed || design || summary))
    throw UsageError("--seed, --design and --summary belong to a dispersion: give --sample PTR=DIST --samples N");
}

PreparedSweep prepare_sweep(const Options& o) {
  PreparedSweep ps;
  std::string& file = ps.file;
  std::vector<std::string>& varies = ps.varies;
  std::vector<std::string> sets;
  std::optional<std::string> analyses = o.analyses;
  std::vector<std::string> columns;
  if (o.columns) columns = detail::split_fields(*o.columns, ',');
  nlohmann::json& doc = ps.doc;
  doc = read_json_file(file = mission_file(o));
  // A trade-study file (schema dtes-sweep/1) names its mission and axes; command-line --vary/--set add to them.
  std::string& trade_file = ps.trade_file;  // the trade-study file, when the axes and overrides come (partly) from one
  std::size_t trade_varies = 0, trade_sets = 0, trade_samples = 0;
  std::vector<std::string> samples_of;
  std::optional<std::string> samples = o.samples, seed = o.seed, design = o.design;
  SuccessCriteria success;
  bool trade_success = false;  // the success criterion belongs to a dispersion (the success fraction)
  if (auto trade = read_trade_study(doc, file)) {
    samples_of = trade->sample;
    trade_samples = trade->sample.size();
    if (!samples && trade->samples) samples = std::to_string(*trade->samples);
    if (!seed && trade->seed) seed = std::to_string(*trade->seed);
    if (!design && trade->design) design = trade->design;
    if (trade->success) {
      success = *trade->success;
      trade_success = true;
    }
    if (!o.columns) columns = trade->columns;
    trade_file = file;
    trade_varies = trade->vary.size();
    trade_sets = trade->set.size();
    file = trade->mission_file;
    varies = trade->vary;
    sets = trade->set;
    if (!analyses && !trade->analyses.empty()) {
      std::string list;
      for (const auto& a : trade->analyses) list += (list.empty() ? "" : ",") + a;
      analyses = list;
    }
    doc = read_mission_document(file);
  }
  varies.insert(varies.end(), o.varies.begin(), o.varies.end());
  sets.insert(sets.end(), o.sets.begin(), o.sets.end());
  samples_of.insert(samples_of.end(), o.samples_of.begin(), o.samples_of.end());
  if (varies.empty() && samples_of.empty())
    throw UsageError("dtes sweep: give at least one --vary PTR=FROM:TO:N (or --sample PTR=DIST --samples N)");
  SweepSpec& spec = ps.spec;
  for (std::size_t i = 0; i < samples_of.size(); ++i) try {
      spec.dispersion.inputs.push_back(parse_dispersed_input(samples_of[i]));
    } catch (const InputError& e) {
      if (i < trade_samples) throw InputError(trade_file, fmt::format("/sample/{}", i), e.what());
      throw;
    }
  set_sample_design(spec.dispersion, samples, seed, design, o.summary.has_value());
  if (trade_success && !spec.dispersion.active())
    throw InputError(trade_file, "/success", "a success criterion belongs to a dispersion (its success fraction): give "
                                             "/sample and /samples (or --sample, --samples), or leave it out of a grid");
  spec.success = success;
  // An entry of the trade-study file that is wrong is blamed on that file and its JSON path, not on --vary/--set.
  auto in_trade_file = [&](const InputError& e, const char* key, std::size_t i) {
    return InputError(trade_file, fmt::format("/{}/{}", key, i), e.what());
  };
  for (std::size_t i = 0; i < varies.size(); ++i) try {
      spec.axes.push_back(parse_axis(varies[i]));
    } catch (const InputError& e) {
      if (i < trade_varies) throw in_trade_file(e, "vary", i);
      throw;
    }
  if (analyses) spec.analyses = analysis_list(*analyses);
  spec.columns = columns;
  if (o.shard) parse_shard(*o.shard, spec);
  spec.context = o.context;
  spec.run_limit_s = o.max_hours * 3600;
  for (std::size_t i = 0; i < sets.size(); ++i) try {
      apply_override(doc, sets[i]);
    } catch (const InputError& e) {
      if (i < trade_sets) throw in_trade_file(e, "set", i);
      throw;
    }
  // A field both set and swept (or dispersed) has two values: the axis would silently win at every point.
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string ptr = sets[i].substr(0, sets[i].find('='));
    std::vector<std::string> written;
    for (const auto& ax : spec.axes) written.push_back(ax.pointer);
    for (const auto& in : spec.dispersion.inputs) written.push_back(in.pointer);
    if (std::find(written.begin(), written.end(), ptr) == written.end()) continue;
    const InputError e(fmt::format("--set {}: the field is also swept or dispersed (--vary / --sample {}), which "
                                   "would replace the set value at every point: give it one way",
                                   ptr, ptr));
    if (i < trade_sets) throw in_trade_file(e, "set", i);
    throw e;
  }
  const std::string dir = ps.dir = std::filesystem::path(file).parent_path().string();
  // A bad --set value is blamed on that --set before the grid runs (as the run commands do), unless an axis writes
  // the same field (then the points decide).
  try {
    (void)parse_mission(doc, file, dir);
  } catch (const InputError& e) {
    const auto i = blamed_override(e, file, sets);
    bool swept = false;
    for (const auto& a : spec.axes) swept = swept || e.location().rfind(a.pointer, 0) == 0;
    // A --set of the trade-study file is blamed on that file's /set/i, a command-line one on the --set.
    if (i && !swept) throw *i < trade_sets ? in_trade_file(e, "set", *i) : blame_overrides(e, file, sets);
  }
  spec.vary_specs = varies;
  return ps;
}

int command_sweep(const Options& o, std::ostream& out, std::ostream& err) {
  PreparedSweep ps = prepare_sweep(o);
  const std::string &file = ps.file, &trade_file = ps.trade_file, &dir = ps.dir;
  const nlohmann::json& doc = ps.doc;
  SweepSpec& spec = ps.spec;
  // A bar with elapsed time and ETA on a terminal, a line every ~10 s in a batch log (dtes/progress.hpp); the
  // sweep calls this under its lock, once per finished point.
  std::optional<Progress> bar;
  auto progress = [&](std::size_t done, std::size_t total) {
    if (!bar) bar.emplace("sweep", total);
    bar->advance(done - bar->done());
  };
  // A dispersion's summary: beside the CSV (FILE.summary.json), only for a whole sweep (a shard's is written by
  // the merge, from the joined table).
  std::optional<std::filesystem::path> summary_path;
  if (spec.dispersion.active()) {
    if (o.summary) summary_path = *o.summary;
    else if (o.out && spec.shard_count == 1) summary_path = summary_path_for(*o.out);
  }
  std::vector<io::NamedPath> outputs;
  if (o.out) outputs.push_back({"--out", *o.out});
  if (summary_path) outputs.push_back({o.summary ? "--summary" : "the summary beside --out", *summary_path});
  if (o.report_dir) outputs.push_back({"--report", *o.report_dir, true});
  std::vector<io::NamedPath> named_inputs{{"the mission", file}};
  if (!trade_file.empty()) named_inputs.push_back({"the trade-study file", trade_file});
  io::check_outputs_distinct(outputs, named_inputs);
  // Each row goes to a spool as it is run and the CSV is written from it at the end: memory does not grow with the
  // sweep (issue #28 item 8; sweep_stream.hpp). The text is to_csv's, byte for byte.
  detail::SweepSpool spool(detail::input_columns(spec.axes, spec.dispersion.inputs));
  SweepTable t = run_sweep_rows(doc, file, dir, spec, [&](std::size_t, SweepRow&& row) { spool.add(row); }, progress);
  // The fingerprint covers, by content, every other file the run read (flux tables, space weather), so shards
  // computed from an edited table do not merge; the mission and trade files count through `doc` and the axes.
  for (const auto& in : io::inputs_read())
    if (in.file != file && in.file != trade_file) spec.input_hashes.push_back(in.fnv1a64);
  spec.fingerprint = t.fingerprint = sweep_fingerprint(doc, spec, DTES_VERSION);
  t.columns = spool.columns();
  std::optional<nlohmann::json> summary;
  if (spec.dispersion.active()) {  // one pass over the spool, a grid point's rows at a time
    DispersionSummaryBuilder builder(t);
    Progress summing("sweep: the dispersion's statistics", spool.rows());  // a line every ~10 s, as the points
    spool.for_each_row([&](const std::vector<std::string>& row) {
      builder.add(row);
      summing.advance();
    });
    summary = builder.finish();
  }
  // The CSV and the report are one output: both are prepared aside and put in place only when both could be
  // written, so `--report R --out BAD` leaves R as it was.
  std::optional<io::StagedDirectory> stage;
  if (o.report_dir) {
    const Mission m = parse_mission(doc, file, dir);
    // A grid's report reads its table; a dispersion's only its summary.
    const SweepTable table = summary ? t : spool.table(t);
    const report::Document d = study_report(spec, table, doc, m.common.name, summary ? &*summary : nullptr);
    // Beside the report's own files, the CSV and the summary this sweep writes into it (--out R/grid.csv).
    std::vector<std::string> own = {"figures", "manifest"};
    for (const std::optional<std::string>& f : {o.out, o.summary}) {
      if (!f) continue;
      const std::string name = std::filesystem::path(*f).filename().string();
      own.push_back(name.substr(0, name.find('.')));
    }
    stage.emplace(*o.report_dir, kReportExtensions, own);
    report::write_report(d, stage->path(), stem_of(mission_file(o)));
  }
  auto csv_text = [&](const io::PendingFile::ChunkWriter& write) { spool.write_csv(t, write); };
  std::optional<io::PendingFile> csv_file;
  if (o.out) csv_file.emplace(stage ? stage->staged(*o.out) : std::filesystem::path(*o.out), csv_text);
  std::optional<io::PendingFile> summary_file;
  if (summary_path)
    summary_file.emplace(stage ? stage->staged(*summary_path) : *summary_path, summary->dump(1) + "\n");
  if (csv_file) csv_file->commit();  // inside the staging directory (--out R/x.csv --report R), or beside it
  if (summary_file) summary_file->commit();
  if (stage) stage->commit();
  if (!o.out) spool.write_csv(t, [&](std::string_view chunk) { out << chunk; });
  // What was written, on stderr (stdout may be the CSV itself).
  if (!o.quiet) {
    const std::size_t points = spool.rows();
    if (o.out) err << fmt::format("dtes: wrote {} ({} point{} × {} columns)\n", io::describe_output(*o.out), points,
                                  points == 1 ? "" : "s", spool.columns().size());
    if (summary_path)
      err << fmt::format("dtes: wrote {} (the dispersion's summary)\n", io::describe_output(*summary_path));
    else if (spec.dispersion.active() && spec.shard_count == 1)
      err << "dtes: no summary written (the CSV went to standard output): a dispersion's summary goes beside "
             "--out FILE.csv, or to --summary FILE\n";
    if (o.report_dir) err << fmt::format("dtes: wrote the report into {}\n", *o.report_dir);
  }
  return 0;
}

int command_init(const Options& o, std::ostream& out, std::ostream& err) {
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
      // Arguments the command does not take, named in the order given (CLI11's own message lists them reversed).
      if (const auto extra = c.app->remaining(); !extra.empty()) {
        std::string list;
        for (const auto& a : extra) list += (list.empty() ? "" : " ") + a;
        err << fmt::format("dtes {}: not an argument this command takes: {}\n(run dtes {} --help for its options)\n",
                           command, list, command);
        return 2;
      }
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
