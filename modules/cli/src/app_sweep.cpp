// `dtes sweep` (app.cpp's command table): the sweep as the command line and a trade-study file describe it, checked
// before any point runs, then run into a CSV, a dispersion's summary and a study report, written together.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "app_options.hpp"
#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/progress.hpp"
#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"
#include "sweep_grid.hpp"
#include "sweep_stream.hpp"

#ifndef DTES_VERSION
#define DTES_VERSION "0.0.0"
#endif

namespace dtes::cli::app {

namespace {

// A sweep as the command line and a trade-study file describe it, parsed and checked before any point runs.
struct PreparedSweep {
  std::string file, trade_file, dir;  // the mission, the trade-study file (empty: none), the mission's directory
  nlohmann::json doc;                 // the mission after every --set
  std::vector<std::string> varies;
  SweepSpec spec;
};

// --samples, --seed, --design (the command line's, else the trade-study file's) into the dispersion's design
// (check_design_has_samples refuses a seed or design without samples).
void set_sample_design(SampleDesign& ds, const std::optional<std::string>& samples,
                       const std::optional<std::string>& seed, const std::optional<std::string>& design) {
  auto count = [](const std::string& flag, const std::string& v, std::uint64_t hi) {
    std::uint64_t n = 0;
    if (!io::parse_count(v, hi, n)) throw UsageError(fmt::format("{} {}: expected an integer in [0, {}]", flag, v, hi));
    return n;
  };
  if (samples) {  // the trade-study file's /samples was checked where it was read
    ds.samples = count("--samples", *samples, kMaxSamples);
    if (ds.samples < kMinSamples) throw UsageError(fmt::format("--samples {}: {}", ds.samples, kMinSamplesWhy));
  }
  if (seed) ds.seed = count("--seed", *seed, kMaxSeed);
  if (design) ds.design = parse_design(*design);
}

// What a sweep is made of, before parsing: the trade-study file's entries (when there is one) and then the command
// line's. The counts say which leading entries came from the file, so an error there is blamed on its JSON path.
struct SweepSources {
  std::string file, trade_file;  // the mission, the trade-study file (empty: none)
  nlohmann::json doc;            // the mission as read
  std::vector<std::string> varies, sets, samples_of, columns;
  std::optional<std::string> analyses, samples, seed, design;
  std::optional<SuccessCriteria> success;  // the trade-study file's (a dispersion's success fraction)
  std::size_t trade_varies = 0, trade_sets = 0, trade_samples = 0;
  bool columns_from_trade = false, samples_from_trade = false;  // the file's (no --columns, no --samples)
  bool seed_from_trade = false, design_from_trade = false;       // the file's (no --seed, no --design)
  std::vector<std::string> trade_analyses;  // the file's /analyses (checked even when --analyses replaces them)
  std::vector<std::string> trade_columns;   // the file's /columns (checked by name even when --columns replaces them)

  // An entry of the trade-study file that is wrong is blamed on that file and its JSON path, not on --vary/--set.
  InputError in_trade_file(const InputError& e, const char* key, std::size_t i) const {
    return InputError(trade_file, fmt::format("/{}/{}", key, i), e.what());
  }
};

// The file given to dtes sweep is a trade study or a mission, by its /schema: another schema, or none, is said at
// /schema (read as a mission it went on to "give at least one --vary", or to a point's missing section).
void check_sweep_input_schema(const nlohmann::json& doc, const std::string& file) {
  if (!doc.is_object())
    throw InputError(file, "/", fmt::format("expected an object (a mission or a trade-study file), got a JSON {}",
                                            doc.type_name()));
  const auto schema = doc.find("schema");
  if (schema != doc.end() && *schema == kMissionSchema) return;
  const std::string got = schema == doc.end() ? "none" : schema->dump();
  throw InputError(file, "/schema", fmt::format("expected \"{}\" (a mission) or \"{}\" (a trade-study file), got {}",
                                                kMissionSchema, kSweepSchema, got));
}

// A trade-study file (schema dtes-sweep/1) names its mission and axes; command-line --vary/--set add to them, and
// the command line's --samples, --seed, --design, --columns and --analyses win over the file's.
SweepSources gather_sweep_sources(const Options& o) {
  SweepSources s;
  s.analyses = o.analyses;
  s.samples = o.samples;
  s.seed = o.seed;
  s.design = o.design;
  if (o.columns) {  // "" would keep every column: the option given empty is a mistake, not "all"
    if (o.columns->empty()) throw UsageError("--columns: empty (give result column names, comma-separated)");
    s.columns = detail::split_fields(*o.columns, ',');
  }
  s.doc = read_json_file(s.file = o.mission);
  if (auto trade = read_trade_study(s.doc, s.file)) {
    s.samples_of = trade->sample;
    s.trade_samples = trade->sample.size();
    if (!s.samples && trade->samples) {
      s.samples = std::to_string(*trade->samples);
      s.samples_from_trade = true;
    }
    if (!s.seed && trade->seed) {
      s.seed = std::to_string(*trade->seed);
      s.seed_from_trade = true;
    }
    if (!s.design && trade->design) {
      s.design = trade->design;
      s.design_from_trade = true;
    }
    s.success = trade->success;
    if (!o.columns) {
      s.columns = trade->columns;
      s.columns_from_trade = !s.columns.empty();
    }
    s.trade_file = s.file;
    s.trade_varies = trade->vary.size();
    s.trade_sets = trade->set.size();
    s.file = trade->mission_file;
    s.varies = trade->vary;
    s.sets = trade->set;
    s.trade_analyses = trade->analyses;
    s.trade_columns = trade->columns;
    if (!s.analyses && !trade->analyses.empty()) {
      std::string list;
      for (const auto& a : trade->analyses) list += (list.empty() ? "" : ",") + a;
      s.analyses = list;
    }
    s.doc = read_mission_document(s.file);
  } else {
    check_sweep_input_schema(s.doc, s.file);
  }
  s.varies.insert(s.varies.end(), o.varies.begin(), o.varies.end());
  s.sets.insert(s.sets.end(), o.sets.begin(), o.sets.end());
  s.samples_of.insert(s.samples_of.end(), o.samples_of.begin(), o.samples_of.end());
  if (s.varies.empty() && s.samples_of.empty())
    throw UsageError("dtes sweep: give at least one --vary PTR=FROM:TO:N (or --sample PTR=DIST --samples N)");
  return s;
}

// A field both set and swept (or dispersed) has two values: the axis would silently win at every point.
void check_sets_not_swept(const SweepSources& s, const SweepSpec& spec) {
  std::vector<std::string> written;
  for (const auto& ax : spec.axes) written.push_back(ax.pointer);
  for (const auto& in : spec.dispersion.inputs) written.push_back(in.pointer);
  for (std::size_t i = 0; i < s.sets.size(); ++i) {
    const std::string ptr = s.sets[i].substr(0, s.sets[i].find('='));
    if (std::find(written.begin(), written.end(), ptr) == written.end()) continue;
    const InputError e(fmt::format("--set {}: the field is also swept or dispersed (--vary / --sample {}), which "
                                   "would replace the set value at every point: give it one way",
                                   ptr, ptr));
    if (i < s.trade_sets) throw s.in_trade_file(e, "set", i);
    throw e;
  }
}

// Samples without inputs, or inputs without a count: blamed on the trade-study file's key when it gave the half
// that is there (the option names otherwise, as checked_grid_size says them).
void check_sample_count_given_with_inputs(const SweepSources& s, const SampleDesign& ds) {
  if (ds.active() && ds.inputs.empty() && s.samples_from_trade)
    throw InputError(s.trade_file, "/samples", "a number of samples needs the inputs to draw: give /sample "
                                               "[\"/pointer=DIST\", …] (or --sample PTR=DIST)");
  if (!ds.active() && !ds.inputs.empty() && s.trade_samples == ds.inputs.size())
    throw InputError(s.trade_file, "/sample", "dispersed inputs need the number of samples: give /samples N "
                                              "(or --samples N)");
}

// A seed, design or --summary without samples: there is no dispersion for it to shape. The trade-study file's
// /seed or /design is blamed on that key (the options' message named --seed for a file that gave none).
void check_design_has_samples(const SweepSources& s, const SampleDesign& ds, bool summary) {
  if (ds.active()) return;
  for (const auto& [given, key] : {std::pair{s.seed_from_trade, "/seed"}, std::pair{s.design_from_trade, "/design"}})
    if (given)
      throw InputError(s.trade_file, key, "belongs to a dispersion (it shapes the draws): give /sample and /samples "
                                          "(or --sample, --samples), or leave it out of a grid");
  if (s.seed || s.design || summary)
    throw UsageError("--seed, --design and --summary belong to a dispersion: give --sample PTR=DIST --samples N");
}

// A field swept twice, or dispersed twice: blamed on the trade-study file's later entry when the file has both, on
// the option (naming the file's entry) when the option repeats what the file gives; two options are
// checked_grid_size's.
void check_given_once(const SweepSources& s, const SweepSpec& spec) {
  auto check = [&](const char* key, const char* option, std::size_t from_file, auto pointers) {
    for (std::size_t b = 0; b < pointers.size(); ++b)
      for (std::size_t a = 0; a < b && a < from_file; ++a) {
        if (pointers[a] != pointers[b]) continue;
        if (b < from_file)
          throw InputError(s.trade_file, fmt::format("/{}/{}", key, b),
                           fmt::format("{} is also /{}/{} (each field once)", pointers[b], key, a));
        throw InputError(fmt::format("{} {}: the trade-study file {} already gives it (/{}/{}): give each field once",
                                     option, pointers[b], s.trade_file, key, a));
      }
  };
  std::vector<std::string> axes, inputs;
  for (const auto& a : spec.axes) axes.push_back(a.pointer);
  for (const auto& i : spec.dispersion.inputs) inputs.push_back(i.pointer);
  check("vary", "--vary", s.trade_varies, axes);
  check("sample", "--sample", s.trade_samples, inputs);
}

// The trade-study file's analyses and columns, blamed on its /analyses/i and /columns/i, even when --analyses or
// --columns replaces them: a wrong file is still a wrong file (and the next run without the option would fail).
// Columns by name alone (column_name_problem): whether a replaced column exists would need its analyses run.
void check_trade_names(const SweepSources& s) {
  for (std::size_t i = 0; i < s.trade_analyses.size(); ++i) {
    const std::string& name = s.trade_analyses[i];
    if (!analysis_from_name(name))
      throw InputError(s.trade_file, fmt::format("/analyses/{}", i),
                       fmt::format("\"{}\": unknown analysis (expected {})", name, analysis_names()));
    for (std::size_t k = 0; k < i; ++k)
      if (s.trade_analyses[k] == name)
        throw InputError(s.trade_file, fmt::format("/analyses/{}", i),
                         fmt::format("\"{}\" is also /analyses/{} (each analysis once)", name, k));
  }
  for (std::size_t i = 0; i < s.trade_columns.size(); ++i)
    if (const std::string why = column_name_problem(s.trade_columns[i]); !why.empty())
      throw InputError(s.trade_file, fmt::format("/columns/{}", i), fmt::format("\"{}\": {}", s.trade_columns[i], why));
}

// What a --report directory may hold besides a report's own files: the CSV and the summary this sweep writes into
// it (--out R/grid.csv).
std::vector<std::string> report_own_names(const Options& o) {
  std::vector<std::string> own = {"figures", "manifest"};
  for (const std::optional<std::string>& f : {o.out, o.summary})
    if (f) own.push_back(std::filesystem::path(*f).filename().string());
  return own;
}

PreparedSweep prepare_sweep(const Options& o) {
  SweepSources s = gather_sweep_sources(o);
  PreparedSweep ps;
  SweepSpec& spec = ps.spec;
  for (std::size_t i = 0; i < s.samples_of.size(); ++i) try {
      spec.dispersion.inputs.push_back(parse_dispersed_input(s.samples_of[i]));
    } catch (const InputError& e) {
      if (i < s.trade_samples) throw s.in_trade_file(e, "sample", i);
      throw;
    }
  set_sample_design(spec.dispersion, s.samples, s.seed, s.design);
  if (s.success && !spec.dispersion.active())
    throw InputError(s.trade_file, "/success", "a success criterion belongs to a dispersion (its success fraction): "
                                               "give /sample and /samples (or --sample, --samples), or leave it out "
                                               "of a grid");
  if (s.success) spec.success = *s.success;
  for (std::size_t i = 0; i < s.varies.size(); ++i) try {
      spec.axes.push_back(parse_axis(s.varies[i]));
    } catch (const InputError& e) {
      if (i < s.trade_varies) throw s.in_trade_file(e, "vary", i);
      throw;
    }
  check_sample_count_given_with_inputs(s, spec.dispersion);
  check_design_has_samples(s, spec.dispersion, o.summary.has_value());
  check_given_once(s, spec);
  check_trade_names(s);
  if (s.analyses) spec.analyses = analysis_list(*s.analyses, "--analyses");
  spec.columns = s.columns;
  if (s.columns_from_trade) spec.columns_file = s.trade_file;
  if (o.shard) parse_shard(*o.shard, spec);
  spec.context = o.context;
  spec.run_limit_s = o.max_hours * 3600;
  for (std::size_t i = 0; i < s.sets.size(); ++i) try {
      apply_override(s.doc, s.sets[i]);
    } catch (const InputError& e) {
      if (i < s.trade_sets) throw s.in_trade_file(e, "set", i);
      throw;
    }
  check_sets_not_swept(s, spec);
  const std::string dir = std::filesystem::path(s.file).parent_path().string();
  // A bad --set value is blamed on that --set before the grid runs (as the run commands do), unless an axis writes
  // the same field (then the points decide).
  try {
    (void)parse_mission(s.doc, s.file, dir);
  } catch (const InputError& e) {
    const auto i = blamed_override(e, s.file, s.sets);
    bool swept = false;
    for (const auto& a : spec.axes) swept = swept || e.location().rfind(a.pointer, 0) == 0;
    // A --set of the trade-study file is blamed on that file's /set/i, a command-line one on the --set.
    if (i && !swept) throw *i < s.trade_sets ? s.in_trade_file(e, "set", *i) : blame_overrides(e, s.file, s.sets);
  }
  spec.vary_specs = s.varies;
  ps.file = std::move(s.file);
  ps.trade_file = std::move(s.trade_file);
  ps.dir = dir;
  ps.doc = std::move(s.doc);
  ps.varies = std::move(s.varies);
  return ps;
}

}  // namespace

int command_sweep(const Options& o, std::ostream& out, std::ostream& err) {
  PreparedSweep ps = prepare_sweep(o);
  const std::string &file = ps.file, &trade_file = ps.trade_file, &dir = ps.dir;
  const nlohmann::json& doc = ps.doc;
  SweepSpec& spec = ps.spec;
  // A shard of a dispersion holds every N-th sample of each grid point: its statistics would be of part of the
  // samples under the study's sample count ("4 samples per grid point" over 2). The merge writes the summary.
  if (spec.dispersion.active() && spec.shard_count > 1 && (o.summary || o.report_dir))
    throw UsageError(fmt::format("{} with --shard {}/{}: a shard of a dispersion holds part of each grid point's "
                                 "samples, so its statistics would not be the study's; join the shards' CSVs with "
                                 "dtes merge OUT.csv SHARD.csv …, which writes OUT.summary.json from all of them",
                                 o.summary ? "--summary" : "--report", spec.shard_index, spec.shard_count));
  SweepProgressBar bar;  // once per finished point
  const auto progress = std::ref(bar);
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
  // A --report directory it may not replace is refused now, not after the points have run.
  if (o.report_dir) io::check_report_directory(*o.report_dir, kReportExtensions, report_own_names(o));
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
    const report::Document d = study_report(spec, table, doc, m.common.name, summary ? &*summary : nullptr,
                                            study_notes(doc, file, dir, spec));
    stage.emplace(*o.report_dir, kReportExtensions, report_own_names(o));
    report::write_report(d, stage->path(), stem_of(o.mission));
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

}  // namespace dtes::cli::app
