#pragma once
// Trade studies: a grid over numeric mission fields by JSON pointer, each point run through the chosen analyses,
// one CSV row per point. Shards (--shard K/N) take the interleaved points i with i % N == K-1; merge() joins shard
// CSVs into exactly the file a single run writes.
//
// Every sweep CSV (a single run, a shard, a merged file) starts with comment lines that say which sweep it is part of:
//   # dtes-sweep/1 fingerprint=HEX16 shard=K/N points=P     (P: points of the whole grid; a single run is 1/1)
//   # vary SPEC                                              (one per axis, as given: /tether/knots=1000:100000:5)
// and, for a dispersion (--sample), after the vary lines:
//   # sample PTR=DIST      (one per dispersed input, as given)
//   # samples N            (samples per grid point: point p is sample p % N of grid point p / N)
//   # design mc|lhs
//   # seed S
//   # success CRITERIA     (dispersion.hpp describe(): the per-sample success flags' thresholds)
// and as the last line, after the rows:
//   # end rows=R fnv1a64=HEX  (R rows; HEX: 64-bit FNV-1a of every byte before this line)
// The fingerprint hashes what decides the numbers: the mission document after --set, the axes' values, the
// analyses and the dtes version; the content of every other file the run read (flux tables, space weather: an edited
// table between shards changes it); and the dispersion lines when there are any. merge() accepts only a complete, consistent set of shards of one sweep.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/integers.hpp"
#include "dtes/progress.hpp"

namespace dtes::cli {

inline constexpr std::size_t kMaxSweepPoints = 10'000'000;  // grid points of one sweep (run_sweep refuses more)
// One rule for each number a sweep writes and a merge reads back (issue #28), checked by both: the seed's is
// dtes::kMaxSeed (dtes/integers.hpp, every seed's), and
inline constexpr unsigned kMaxShardCount = 1'000'000'000;           // N of --shard K/N

struct Axis {
  std::string pointer;          // e.g. /tether/diameter_m
  std::vector<double> values;
};
// "PTR=FROM:TO:N" (N points, linear; "log:FROM:TO:N" for geometric), or "PTR=a,b,c" / "PTR=[a,b,c]".
Axis parse_axis(const std::string& spec);

// A trade-study file (schema "dtes-sweep/1"): the mission it varies (relative to the file), its --vary and --set
// strings and the analyses to run. nullopt when `doc` is not such a file; InputError naming FILE and the path.
struct TradeStudy {
  std::string mission_file;
  std::vector<std::string> vary, set, analyses;
  std::vector<std::string> sample;               // "sample": ["PTR=DIST", ...]
  std::vector<std::string> columns;              // "columns": the result columns to keep (SweepSpec::columns)
  std::optional<std::size_t> samples;            // "samples"
  std::optional<std::uint64_t> seed;             // "seed"
  std::optional<std::string> design;             // "design": "mc" | "lhs"
  std::optional<SuccessCriteria> success;        // "success": {...}
};
inline constexpr const char* kSweepSchema = "dtes-sweep/1";
std::optional<TradeStudy> read_trade_study(const nlohmann::json& doc, const std::string& file);

struct SweepSpec {
  std::vector<Axis> axes;                 // cartesian product, first axis varies slowest
  std::vector<Analysis> analyses;         // empty: all the mission describes
  unsigned shard_index = 1, shard_count = 1;  // 1-based K of N
  RunContext context;                     // threads of the grid (the analyses inside a point run serially)
  std::vector<std::string> vary_specs;    // the --vary strings, written to the CSV (merge re-derives the axes)
  std::string fingerprint;                // sweep_fingerprint(); empty: no header lines (tests of the table only)
  std::vector<std::string> input_hashes;  // content hashes of the other files read (io::inputs_read), fingerprinted
  SampleDesign dispersion;                // samples > 0: N samples of the inputs at every grid point
  SuccessCriteria success;                // per-sample success flags (dispersions only)
  // --columns: the result columns the CSV keeps (a column, or a prefix of columns: "lifetime.severed"); the points
  // then run only the analyses and outputs those (and the success flags) read. Empty: every column.
  std::vector<std::string> columns;
  // The trade-study file the columns came from: a wrong one is blamed on its /columns/i (empty: on --columns).
  std::string columns_file;
  // > 0: a shard whose first point, timed, says it would take longer than this on its threads is refused before
  // the others run (dtes::refuse_beyond_run_time; the CLI's --max-hours, default a day). 0: no limit.
  double run_limit_s = 0;
};
// The analyses that result names ("deployment.max_tension_N", "/lifetime/compliance") belong to, in order of first
// mention; InputError for a name that starts with no analysis's name.
std::vector<Analysis> analyses_of_columns(const std::vector<std::string>& columns);
// Why `column` cannot name a result column, by its name alone (empty: it can): empty, a renamed result (the
// message names the new name), or no analysis's name in front. Whether the column exists is known only once the
// first points have run (a sweep refuses one that is not there).
std::string column_name_problem(const std::string& column);
// 64-bit FNV-1a of the mission document (after --set), the axes' values, the analyses and the tool version, as 16
// hex digits: shards of one sweep carry the same one, whatever the thread count or the mission file's name.
std::string sweep_fingerprint(const nlohmann::json& mission, const SweepSpec& s, const std::string& version);
void parse_shard(const std::string& spec, SweepSpec& s);  // "K/N"

struct SweepTable {
  std::vector<std::string> columns;       // "point", inputs, then figures ("deployment.max_tension_N", ...)
  std::vector<std::vector<std::string>> rows;
  std::string fingerprint;                // the header line's (empty: none)
  unsigned shard_index = 1, shard_count = 1;
  std::size_t grid_points = 0;            // points of the whole grid
  std::vector<std::string> vary;          // the "# vary" specs
  std::vector<std::size_t> line_of_row;   // parse_sweep_csv: 1-based line of each row, for messages
  // Dispersion header lines (samples == 0: a plain grid, no such lines).
  std::vector<std::string> sample;        // "# sample" specs
  std::size_t samples = 0;
  std::string design;                     // "mc" | "lhs"
  std::uint64_t seed = 0;
  std::string success;                    // "# success" text
  std::string integrity_problem;          // parse_sweep_csv: why the "# end" line does not match (empty: it does)
};

// One point as a sweep runs it (and `dtes optimize` runs a design): the mission through `analyses` (empty: every
// analysis it describes that runs in a sweep by default); the results document and the point's result cells as the
// sweep CSV has them (numeric leaves "a.b.c", booleans 1/0, in key order).
struct PointResults {
  nlohmann::json results;
  std::vector<std::pair<std::string, std::string>> cells;
};
PointResults run_point(const Mission& m, const std::vector<Analysis>& analyses, const RunContext& ctx);
// The same from results already run (dtes optimize reuses a design's lifetime result for designs differing only in
// what the lifetime does not read).
PointResults point_results(const Mission& m, const Results& r);

std::size_t grid_size(const SweepSpec& s);  // points: grid points × samples (saturating)
// One point's cells as run: column -> cell, in the row's order (the input cells first).
using SweepRow = std::vector<std::pair<std::string, std::string>>;
// The streaming form (the CLI's, issue #28: memory does not grow with the grid): each point's row handed to `sink`
// in point order, a block of points at a time; returns the table's header fields with the input columns only (no
// rows). run_sweep below is this with the rows collected (bounded by half the machine's memory).
SweepTable run_sweep_rows(const nlohmann::json& base, const std::string& source, const std::string& mission_dir,
                          const SweepSpec& s, const std::function<void(std::size_t point, SweepRow&& row)>& sink,
                          const std::function<void(std::size_t, std::size_t)>& progress = {});
// Runs the points of this shard. Every point is validated before any runs (InputError names the point and path).
SweepTable run_sweep(const nlohmann::json& base, const std::string& source, const std::string& mission_dir,
                     const SweepSpec& s, const std::function<void(std::size_t, std::size_t)>& progress = {});
// The "sweep" bar (dtes::Progress: elapsed time and ETA on a terminal, a line every ~10 s in a log) as the progress
// callback of run_sweep / run_sweep_rows, which call it under their lock once per finished point: made at the first,
// when the total is known. Pass it as std::ref(bar) (a Progress is not copied).
class SweepProgressBar {
 public:
  void operator()(std::size_t done, std::size_t total) {
    if (!bar_) bar_.emplace("sweep", total);
    bar_->advance(done - bar_->done());
  }

 private:
  std::optional<Progress> bar_;
};
std::string to_csv(const SweepTable& t);
SweepTable parse_sweep_csv(const std::string& text, const std::string& name);
// InputError naming the shard (its name in `names`) for: different fingerprints, grids or axes; a shard missing
// (the last ones too) or given twice; a point missing, duplicated or not of its shard; a swept value that is not
// the grid's. parse_sweep_csv already refused CRLF line ends and non-numeric cells.
SweepTable merge(const std::vector<SweepTable>& shards, const std::vector<std::string>& names);
// `mission`: the swept mission's document; each swept field's own value there (the design) is marked on every
// figure with that field on its x axis ("design: 0.1 mm"). Null: no design marks. `notes` (study_notes): the basis
// each headline column's figures state under their titles and in their captions.
report::Section sweep_section(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission = nullptr,
                              const StudyNotes& notes = {});
// Trade-study figure labels (src/sweep_labels.cpp): a column's readable name and unit ("orbit lifetime [days]"), and
// whether positive values span two decades or more (then the axis is logarithmic).
std::string sweep_column_label(const std::string& column);
bool spans_decades(const std::vector<double>& values);

// `dtes merge`: the shards read, checked and joined, written to out_file (and a dispersion's summary beside it),
// both put in place together; "merged N shards into FILE" on out unless quiet.
int merge_files(const std::vector<std::string>& shard_files, const std::string& out_file, bool quiet,
                std::ostream& out);

}  // namespace dtes::cli
