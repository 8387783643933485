#include "dtes/cli/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <mutex>
#include <set>
#include <sstream>

#include "dtes/cli/registry.hpp"
#include "sweep_figures.hpp"
#include "sweep_grid.hpp"
#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/io.hpp"
#include "dtes/renamed_results.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/parallel.hpp"
#include "dtes/progress.hpp"

namespace dtes::cli {

namespace {

// Numeric leaves of a results object, "a.b.c" -> value, in the object's (sorted) key order; arrays are series
// data and are left out.
void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto& v = it.value();
    if (v.is_object()) flatten(v, key, out);
    else if (v.is_boolean()) out.emplace_back(key, v.get<bool>() ? "1" : "0");
    else if (v.is_number()) out.emplace_back(key, fmt::format("{:.10g}", v.get<double>()));
  }
}

// The survival a success flag asks for by default: the mission's own /survivability/target (its default 0.9).
double survival_target(const nlohmann::json& mission) {
  const nlohmann::json::json_pointer p("/survivability/target");
  return mission.contains(p) && mission.at(p).is_number() ? mission.at(p).get<double>() : 0.9;
}

// A sweep keeps every row until it writes the CSV (and the summary is computed from them): about 4.5 KB a point with
// every analysis (issue #28 measured 46 MB at 10^4 dispersion samples, 1.18 GB at 3·10^5). A shard that cannot fit
// in half the machine's memory is refused before any work, with the estimate, rather than swapping for hours.
constexpr double kBytesPerPoint = 4.5e3;
void refuse_beyond_memory(std::size_t points) {
  const double have = io::physical_memory_bytes();
  if (have <= 0) return;
  const double need = kBytesPerPoint * static_cast<double>(points);
  if (need > 0.5 * have)
    throw InputError(fmt::format("{} {} points in memory until it {}: about {:.1f} GB (~4.5 KB a point), more than "
                                 "half of this machine's {:.1f} GB; {}",
                                 wording::pick("the sweep holds its", "the call holds its"), points,
                                 wording::pick("writes the CSV", "returns them"), need / 1e9, have / 1e9,
                                 wording::pick("split it with --shard K/N (a shard holds only its own points) and join "
                                               "the shards with dtes merge",
                                               "split it over several calls (part of an axis's values, or fewer "
                                               "samples, in each)")));
}

void fnv1a(std::uint64_t& h, const std::string& bytes) {
  for (unsigned char c : bytes) { h ^= c; h *= 1099511628211ull; }
  h ^= 0xff;  // field separator, so ("ab","c") and ("a","bc") differ
  h *= 1099511628211ull;
}

}  // namespace

namespace detail {

// Rows as key->value lists; columns are the union in order of first appearance by point index, so a merged set
// of shards yields the same header as the single run.
// `first` are the columns every table has (point and the swept fields), so an empty shard has them too.
SweepTable assemble(const std::vector<std::vector<std::pair<std::string, std::string>>>& rows,
                    const std::vector<std::string>& first) {
  SweepTable t;
  std::set<std::string> seen;
  for (const auto& c : first)
    if (seen.insert(c).second) t.columns.push_back(c);
  for (const auto& r : rows)
    for (const auto& [k, v] : r)
      if (seen.insert(k).second) t.columns.push_back(k);
  for (const auto& r : rows) {
    std::map<std::string, std::string> m(r.begin(), r.end());
    std::vector<std::string> row;
    for (const auto& c : t.columns) row.push_back(m.count(c) ? m[c] : "");
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::string> input_columns(const std::vector<Axis>& axes, const std::vector<DispersedInput>& sampled) {
  std::vector<std::string> c{"point"};
  for (const auto& a : axes) c.push_back(a.pointer);
  if (!sampled.empty()) c.push_back("sample");
  for (const auto& in : sampled) c.push_back(in.pointer);
  return c;
}

std::string dispersion_header(const SweepTable& t) {
  if (t.samples == 0) return "";
  std::string out;
  for (const auto& v : t.sample) out += "# sample " + v + "\n";
  out += fmt::format("# samples {}\n# design {}\n# seed {}\n# success {}\n", t.samples, t.design, t.seed, t.success);
  return out;
}

// The index of grid point p along each axis (the first axis varies slowest).
std::vector<std::size_t> grid_index(std::size_t p, const std::vector<Axis>& axes) {
  std::vector<std::size_t> idx(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    idx[k] = p % axes[k].values.size();
    p /= axes[k].values.size();
  }
  return idx;
}

std::string swept_cell(double v) { return fmt::format("{:.10g}", v); }

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_head(const SweepTable& t) {
  std::string out;
  if (!t.fingerprint.empty()) {
    out += fmt::format("# dtes-sweep/1 fingerprint={} shard={}/{} points={}\n", t.fingerprint, t.shard_index,
                       t.shard_count, t.grid_points);
    for (const auto& v : t.vary) out += "# vary " + v + "\n";
    out += dispersion_header(t);
  }
  for (std::size_t i = 0; i < t.columns.size(); ++i) out += (i ? "," : "") + csv_cell(t.columns[i]);
  return out + "\n";
}

std::vector<std::string> split_fields(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

std::string Fnv1a64::hex() const { return fmt::format("{:016x}", h_); }

std::string end_line(const std::string& text_before, std::size_t rows) {
  return fmt::format("# end rows={} fnv1a64={}\n", rows, io::fnv1a64_hex(text_before));
}

bool parse_cell(const std::string& cell, double& v) {
  if (cell.empty() || std::isspace(static_cast<unsigned char>(cell[0]))) return false;
  char* end = nullptr;
  v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size() && std::isfinite(v);  // ERANGE on underflow is fine; overflow is inf
}

}  // namespace detail

using namespace detail;

std::string sweep_fingerprint(const nlohmann::json& mission, const SweepSpec& s, const std::string& version) {
  std::uint64_t h = 14695981039346656037ull;
  fnv1a(h, version);
  fnv1a(h, mission.dump());  // nlohmann's objects are key-sorted: the text is canonical
  for (const auto& a : s.axes) {
    fnv1a(h, a.pointer);
    for (double v : a.values) fnv1a(h, fmt::format("{:.17g}", v));
  }
  for (Analysis a : s.analyses) fnv1a(h, name_of(a));
  if (!s.columns.empty()) {  // only then, so a sweep of every column keeps its fingerprint
    fnv1a(h, "columns");
    for (const auto& c : s.columns) fnv1a(h, c);
  }
  if (!s.input_hashes.empty()) {  // only then, so a sweep that reads no table keeps its fingerprint
    std::vector<std::string> hashes = s.input_hashes;
    std::sort(hashes.begin(), hashes.end());  // the order of reading depends on the threads
    hashes.erase(std::unique(hashes.begin(), hashes.end()), hashes.end());
    fnv1a(h, "inputs");
    for (const auto& x : hashes) fnv1a(h, x);
  }
  if (s.dispersion.active()) {  // only then, so a plain grid keeps its fingerprint
    fnv1a(h, "dispersion");
    for (const auto& in : s.dispersion.inputs) fnv1a(h, in.spec);
    fnv1a(h, fmt::format("{} {} {}", s.dispersion.samples, design_name(s.dispersion.design), s.dispersion.seed));
    fnv1a(h, describe(s.success, survival_target(mission)));
  }
  return fmt::format("{:016x}", h);
}

std::size_t grid_size(const SweepSpec& s) {
  // Saturating product: a grid too large to run is reported, not overflowed.
  std::size_t n = 1;
  auto times = [&](std::size_t m) { n = m > SIZE_MAX / std::max<std::size_t>(n, 1) ? SIZE_MAX : n * m; };
  for (const auto& a : s.axes) times(a.values.size());
  if (s.dispersion.active()) times(s.dispersion.samples);
  return n;
}

PointResults run_point(const Mission& m, const std::vector<Analysis>& analyses, const RunContext& ctx) {
  // Some analyses (the stability maps: dozens of deployments each) run in a sweep only when asked for by name.
  auto which = analyses;
  if (which.empty())
    for (Analysis a : available_analyses(m))
      if (descriptor(a).in_sweep_by_default) which.push_back(a);
  return point_results(m, run_analyses(m, which, ctx));
}

PointResults point_results(const Mission& m, const Results& r) {
  PointResults out;
  out.results = results_json(m, r);
  // The cells of every figure but the document's schema and mission name (read in place, not from a copy).
  for (auto it = out.results.begin(); it != out.results.end(); ++it) {
    if (it.key() == "schema" || it.key() == "mission") continue;
    const auto& v = it.value();
    if (v.is_object()) flatten(v, it.key(), out.cells);
    else if (v.is_boolean() || v.is_number()) flatten(nlohmann::json{{it.key(), v}}, "", out.cells);
  }
  return out;
}

namespace {

// Points run a block at a time (all threads on a block, its rows handed on in point order), so a sweep holds one
// block of rows, whatever its size.
constexpr std::size_t kPointsPerBlock = 4096;

// A result cell the CSV keeps: every one without --columns, else those named or below a named prefix.
bool kept_column(const std::vector<std::string>& columns, const std::string& cell) {
  if (columns.empty()) return true;
  for (const auto& c : columns)
    if (cell == c || (cell.size() > c.size() && cell.compare(0, c.size(), c) == 0 && cell[c.size()] == '.')) return true;
  return false;
}

// The CSV's columns (--columns: those named, else every one) and what the success flags read: what the points
// compute (the analyses' outputs, cli::request_outputs).
ResultRequest sweep_request(const SweepSpec& s) {
  ResultRequest request{s.columns, s.columns.empty()};
  if (s.dispersion.active()) {  // what success_flags() reads
    const SuccessCriteria& c = s.success;
    if (c.stable_deployment) request.names.push_back("deployment.stable");
    if (c.tension_margin_min > 0) request.names.push_back("deployment.tension_margin");
    if (!c.survival_off) request.names.push_back("survivability." + c.survival_model + ".mission_survival");
    if (c.compliance) request.names.push_back("lifetime.compliance");
    if (c.lifetime_min_days) request.names.push_back("lifetime.lifetime_days");
  }
  return request;
}

// A wrong column name is blamed where it was given: the trade-study file's /columns/i, else the --columns option
// (the Python argument columns[i]).
InputError column_error(const SweepSpec& s, std::size_t i, const std::string& why) {
  if (!s.columns_file.empty())
    return InputError(s.columns_file, fmt::format("/columns/{}", i), fmt::format("\"{}\": {}", s.columns[i], why));
  return InputError(wording::column(i, s.columns[i]), "", why);
}

}  // namespace

std::string column_name_problem(const std::string& c) {
  if (c.empty()) return "an empty column name (names are comma-separated, e.g. deployment.max_tension_N,lifetime.severed)";
  if (const auto renamed = renamed_result(c)) return renamed_result_message(c, *renamed);
  if (!result_member(c)) return fmt::format("not a result column (it starts with an analysis name: {})", analysis_names());
  return "";
}

namespace {

// A misspelt column name is an error, not a silently missing column (checked on the first block's rows).
void check_columns_named(const SweepSpec& s, const std::vector<SweepRow>& rows) {
  for (std::size_t i = 0; i < s.columns.size(); ++i) {
    const std::string& c = s.columns[i];
    bool found = rows.empty();
    for (const auto& row : rows)
      for (const auto& cell : row) found = found || kept_column({c}, cell.first);
    if (const auto renamed = renamed_result(c); renamed && !found)
      throw column_error(s, i, renamed_result_message(c, *renamed));
    if (!found) throw column_error(s, i, "no such result column (the CSV of a sweep without columns lists them)");
  }
}

}  // namespace

std::vector<Analysis> analyses_of_columns(const std::vector<std::string>& columns) {
  std::vector<Analysis> out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& c = columns[i];
    if (const std::string why = column_name_problem(c); !why.empty()) throw InputError(wording::column(i, c), "", why);
    const auto hit = result_member(c);
    if (std::find(out.begin(), out.end(), hit->first) == out.end()) out.push_back(hit->first);
  }
  return out;
}

namespace {
// An analysis that fails on one point (a deployment that cannot be integrated, say) names that point and its swept
// values, as a point the mission reader refuses does: without them a grid of thousands gave no clue which point it
// was.
InputError at_point(const InputError& e, std::size_t p, const SweepRow& row) {
  std::string where;
  for (const auto& [name, value] : row)
    if (name != "point") where += fmt::format("{}{}={}", where.empty() ? "" : ", ", name, value);
  const std::string prefix = fmt::format("sweep point {} ({}): ", p, where);
  return e.structured() ? InputError(e.source(), e.location(), prefix + e.message()) : InputError(prefix + e.what());
}
}  // namespace

SweepTable run_sweep_rows(const nlohmann::json& base, const std::string& source, const std::string& mission_dir,
                          const SweepSpec& s, const std::function<void(std::size_t, SweepRow&&)>& sink,
                          const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t total = checked_grid_size(s);
  const SampleDesign& ds = s.dispersion;
  const std::size_t shard_points = total / s.shard_count + (total % s.shard_count >= s.shard_index ? 1 : 0);
  auto point_at = [&](std::size_t i) { return i * s.shard_count + (s.shard_index - 1); };  // i-th point of the shard
  const PointMissions point_mission(base, source, mission_dir, s);
  const double target = survival_target(base);
  const ResultRequest request = sweep_request(s);
  for (std::size_t i = 0; i < s.columns.size(); ++i) {
    if (const std::string why = column_name_problem(s.columns[i]); !why.empty()) throw column_error(s, i, why);
    // A repeat was dropped silently (each column is written once), as --analyses and --only refuse theirs.
    if (std::find(s.columns.begin(), s.columns.begin() + i, s.columns[i]) != s.columns.begin() + i)
      throw column_error(s, i, "named twice (each column once)");
  }
  const std::vector<Analysis> analyses =
      s.analyses.empty() && !s.columns.empty() ? analyses_of_columns(request.names) : s.analyses;
  auto run_row = [&](std::size_t p) {
    SweepRow row;
    Mission m = point_mission(p, &row);
    request_outputs(m, request);  // only what the CSV's columns and the success flags read
    PointResults point;
    try {
      point = run_point(m, analyses, s.context);
    } catch (const InputError& e) {
      throw at_point(e, p, row);
    }
    for (auto& cell : point.cells)
      if (kept_column(s.columns, cell.first)) row.push_back(std::move(cell));
    if (ds.active()) {
      nlohmann::json figures = std::move(point.results);
      figures.erase("schema");
      figures.erase("mission");
      for (auto& f : success_flags(s.success, target, figures)) row.push_back(std::move(f));
    }
    return row;
  };
  // A sweep the machine cannot finish is refused before any other work (issue #28 item 7): its first point is run
  // and timed (the row is kept), and points × that time over the threads is held against the limit.
  std::optional<SweepRow> first_row;
  if (s.run_limit_s > 0 && shard_points > 1) {
    const auto start = std::chrono::steady_clock::now();
    first_row = run_row(point_at(0));
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const unsigned threads = s.context.threads ? s.context.threads : default_threads();
    refuse_beyond_run_time(fmt::format("sweep: {} points, the first took {}", shard_points, describe_duration(took)),
                           static_cast<double>(shard_points), took, threads, s.run_limit_s,
                           wording::pick("lift it with --max-hours H, or split the sweep with --shard K/N over "
                                         "machines (dtes merge joins them), or run fewer points",
                                         "lift it with max_hours=H (0: no limit), or run fewer points"));
  }
  // Validate every point first (in parallel; the lowest failing point is reported), so a bad grid fails before any
  // work; the missions are parsed again by the workers so memory does not grow with the grid.
  {
    Progress checking("sweep: checking every point", shard_points);  // 10^7 samples take minutes to check
    parallel_for(shard_points, [&](std::size_t i) {
      (void)point_mission(point_at(i), nullptr);
      checking.advance();
    }, s.context.threads);
  }
  std::size_t done = 0;
  std::mutex progress_mutex;
  std::vector<SweepRow> rows;
  for (std::size_t first = 0; first < shard_points; first += kPointsPerBlock) {
    rows.assign(std::min(kPointsPerBlock, shard_points - first), {});
    parallel_for(
        rows.size(),
        [&](std::size_t i) {
          rows[i] = first + i == 0 && first_row ? std::move(*first_row) : run_row(point_at(first + i));
          if (progress) {
            std::lock_guard lock(progress_mutex);  // count and print together so the bar never goes backwards
            progress(++done, shard_points);
          }
        },
        s.context.threads);
    if (first == 0) check_columns_named(s, rows);
    for (std::size_t i = 0; i < rows.size(); ++i) sink(point_at(first + i), std::move(rows[i]));
  }
  SweepTable t;
  t.columns = input_columns(s.axes, ds.inputs);
  t.fingerprint = s.fingerprint;
  if (ds.active()) {
    for (const auto& in : ds.inputs) t.sample.push_back(in.spec);
    t.samples = ds.samples;
    t.design = design_name(ds.design);
    t.seed = ds.seed;
    t.success = describe(s.success, target);
  }
  t.shard_index = s.shard_index;
  t.shard_count = s.shard_count;
  t.grid_points = total;
  t.vary = s.vary_specs;
  return t;
}

SweepTable run_sweep(const nlohmann::json& base, const std::string& source, const std::string& mission_dir,
                     const SweepSpec& s, const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::size_t points = checked_grid_size(s);
  refuse_beyond_memory((points + s.shard_count - 1) / s.shard_count);  // the largest shard's
  std::vector<SweepRow> rows;
  SweepTable t = run_sweep_rows(base, source, mission_dir, s, [&](std::size_t, SweepRow&& r) {
    rows.push_back(std::move(r));
  }, progress);
  SweepTable table = assemble(rows, t.columns);
  table.columns.swap(t.columns);
  table.rows.swap(t.rows);
  return t;
}

std::string to_csv(const SweepTable& t) {
  std::string out = csv_head(t);
  for (const auto& r : t.rows) {
    for (std::size_t i = 0; i < r.size(); ++i) out += (i ? "," : "") + csv_cell(r[i]);
    out += "\n";
  }
  if (!t.fingerprint.empty()) out += end_line(out, t.rows.size());  // merge verifies it: no cell edited, none cut
  return out;
}

report::Section sweep_section(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission,
                              const StudyNotes& notes) {
  report::Section sec{"Trade study", {}};
  std::string axes;
  for (const auto& a : s.axes)
    axes += fmt::format("{}`{}` ({})", axes.empty() ? "" : ", ", a.pointer,
                        report::count_of(static_cast<long long>(a.values.size()), "value"));
  sec.paragraph(fmt::format("Grid over {}: {}. Each point is the mission with those fields replaced, "
                            "validated and run through the analyses; the full table is the sweep CSV.",
                            axes, report::count_of(static_cast<long long>(t.rows.size()), "point")));
  if (s.axes.empty() || t.rows.empty()) return sec;
  // The figures each analysis names as its headline sweep columns, in registry order.
  std::vector<std::string> main_figures;
  for (const auto& d : analysis_registry())
    main_figures.insert(main_figures.end(), d.sweep_columns.begin(), d.sweep_columns.end());
  // The maps first (the trade space at a glance), then the carpets (exact values): see sweep_figures.cpp.
  const MapPlan plan = plan_maps(s, t);
  auto maps = contour_figures(s, t, mission, main_figures, notes);
  if (plan.slices > 0 && maps.empty())
    sec.paragraph("No contour maps: not every point of the grid has its row here (a shard of the sweep), or no "
                  "headline result has a value; the carpets show the points there are.");
  else if (!plan.note.empty())
    sec.paragraph(plan.note);
  for (auto& f : maps) sec.figure(std::move(f));
  for (auto& f : carpet_figures(s, t, mission, main_figures, notes)) sec.figure(std::move(f));
  report::Table tab;
  tab.caption = t.rows.size() > 40 ? "First 40 points (the CSV has all)" : "All points";
  std::vector<std::size_t> show;
  for (std::size_t i = 0; i < t.columns.size(); ++i)
    if (i == 0 || t.columns[i][0] == '/' ||
        std::find(main_figures.begin(), main_figures.end(), t.columns[i]) != main_figures.end())
      show.push_back(i);
  // A reader's name and unit from the schema, the CSV column it is beside it (issue #15: never a raw key alone).
  for (auto i : show)
    tab.header.push_back(i == 0 ? t.columns[i] : fmt::format("{} (`{}`)", sweep_column_label(t.columns[i]), t.columns[i]));
  for (std::size_t r = 0; r < t.rows.size() && r < 40; ++r) {
    std::vector<std::string> row;
    // Four significant digits in the report table (the CSV keeps every digit).
    for (auto i : show) {
      double v;
      row.push_back(i > 0 && io::parse_number(t.rows[r][i], v) ? report::num(v, 4) : t.rows[r][i]);
    }
    tab.rows.push_back(std::move(row));
  }
  sec.table(std::move(tab));
  return sec;
}

}  // namespace dtes::cli
