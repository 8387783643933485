// Reading sweep CSVs back and joining shards. A merge is accepted only for a complete, consistent set: one sweep
// (the same fingerprint line and axes), every shard 1..N exactly once, every point of each shard exactly once and
// with the swept values the grid gives it, every result cell a number, every shard's "# end" checksum line matching
// its bytes (no cell edited, no row added or dropped since dtes wrote it); otherwise an InputError names the shard.
#include <algorithm>
#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "sweep_grid.hpp"
#include "sweep_merge.hpp"

namespace dtes::cli {

using namespace detail;

namespace {

bool is_count(const std::string& s, std::uint64_t max) {
  std::uint64_t ignored = 0;
  return parse_count(s, max, ignored);
}
std::uint64_t count_of(const std::string& s) {  // of a cell is_count accepted
  std::uint64_t v = 0;
  parse_count(s, UINT64_MAX, v);
  return v;
}

// "# dtes-sweep/1 fingerprint=HEX16 shard=K/N points=P"
bool parse_fingerprint_line(const std::string& line, SweepTable& t) {
  std::istringstream in(line);
  std::string hash, schema, fp, shard, points;
  if (!(in >> hash >> schema >> fp >> shard >> points) || hash != "#" || schema != "dtes-sweep/1") return false;
  std::string extra;
  if (in >> extra) return false;
  if (fp.rfind("fingerprint=", 0) != 0 || shard.rfind("shard=", 0) != 0 || points.rfind("points=", 0) != 0) return false;
  t.fingerprint = fp.substr(12);
  const std::string kn = shard.substr(6), p = points.substr(7);
  const auto slash = kn.find('/');
  if (t.fingerprint.size() != 16 || t.fingerprint.find_first_not_of("0123456789abcdef") != std::string::npos ||
      slash == std::string::npos || !is_count(kn.substr(0, slash), kMaxShardCount) ||
      !is_count(kn.substr(slash + 1), kMaxShardCount) || !is_count(p, kMaxSweepPoints))
    return false;
  const auto k = count_of(kn.substr(0, slash)), n = count_of(kn.substr(slash + 1));
  if (k < 1 || k > n) return false;
  t.shard_index = static_cast<unsigned>(k);
  t.shard_count = static_cast<unsigned>(n);
  t.grid_points = count_of(p);
  return true;
}

// "# sample SPEC", "# samples N", "# design mc|lhs", "# seed S", "# success TEXT" (false: not such a line).
bool read_dispersion_line(const std::string& line, const std::string& name, std::size_t lineno, SweepTable& t) {
  auto value_of = [&](const char* key) -> std::optional<std::string> {
    const std::string prefix = std::string("# ") + key + " ";
    if (line.rfind(prefix, 0) != 0) return std::nullopt;
    return line.substr(prefix.size());
  };
  if (auto v = value_of("sample")) { t.sample.push_back(*v); return true; }
  if (auto v = value_of("samples")) {
    if (!is_count(*v, kMaxSamples))
      throw_file_error(name, lineno, fmt::format("# samples: expected an integer in [{}, {}]", kMinSamples, kMaxSamples));
    if (count_of(*v) < kMinSamples)  // a CSV of an older dtes that ran one sample: its summary would claim an sd
      throw_file_error(name, lineno, fmt::format("# samples {}: {}", *v, kMinSamplesWhy));
    t.samples = count_of(*v);
    return true;
  }
  if (auto v = value_of("design")) {
    if (*v != "mc" && *v != "lhs") throw_file_error(name, lineno, "# design: expected mc or lhs");
    t.design = *v;
    return true;
  }
  if (auto v = value_of("seed")) {
    if (!is_count(*v, kMaxSeed))
      throw_file_error(name, lineno, fmt::format("# seed: expected an integer in [0, {}]", kMaxSeed));
    t.seed = count_of(*v);
    return true;
  }
  if (auto v = value_of("success")) { t.success = *v; return true; }
  return false;
}

}  // namespace

namespace detail {

SweepLayout sweep_layout(const SweepTable& first, const std::string& name) {
  SweepLayout l;
  try {
    for (const auto& v : first.vary) l.axes.push_back(parse_axis(v));
  } catch (const InputError& e) {
    throw InputError(name, "", fmt::format("its \"# vary\" line is damaged: {}", e.what()));
  }
  // A dispersion: its sample plan re-derived from the header lines, so every sampled value is checked too.
  SampleDesign& design = l.design;
  if (first.samples > 0 || !first.sample.empty()) {
    if (first.samples == 0) throw InputError(name, "", "\"# sample\" lines without a \"# samples N\" line");
    try {
      for (const auto& v : first.sample) design.inputs.push_back(parse_dispersed_input(v));
      design.design = parse_design(first.design);
    } catch (const InputError& e) {
      throw InputError(name, "", fmt::format("its \"# sample\"/\"# design\" lines are damaged: {}", e.what()));
    }
    design.samples = first.samples;
    design.seed = first.seed;
    if (design.inputs.empty()) throw InputError(name, "", "\"# samples\" without any \"# sample\" line");
  }
  const std::size_t per_grid_point = design.active() ? design.samples : 1;
  std::size_t grid = l.axes.empty() && !design.active() ? 0 : 1;
  for (const auto& a : l.axes) grid = grid > kMaxSweepPoints ? grid : grid * a.values.size();  // no overflow
  grid = grid > kMaxSweepPoints ? grid : grid * per_grid_point;
  if (grid == 0 || grid != first.grid_points)
    throw InputError(name, "", fmt::format("its \"# vary\"/\"# samples\" lines give {} points, its first line "
                                           "says {}", grid, first.grid_points));
  return l;
}


void check_same_sweep(const SweepTable& sh, const SweepTable& first, const std::string& name,
                      const std::string& first_name, const std::vector<std::string>& inputs) {
  if (sh.fingerprint != first.fingerprint || sh.shard_count != first.shard_count ||
      sh.grid_points != first.grid_points || sh.vary != first.vary || sh.sample != first.sample ||
      sh.samples != first.samples || sh.design != first.design || sh.seed != first.seed ||
      sh.success != first.success)
    throw InputError(name, "", fmt::format(
        "not a shard of the same sweep as {} (fingerprint {} shard ?/{} of {} points, vs {} ?/{} of {}): the "
        "mission, --set, --vary, --analyses or the dtes version differ", first_name, sh.fingerprint, sh.shard_count,
        sh.grid_points, first.fingerprint, first.shard_count, first.grid_points));
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (i >= sh.columns.size() || sh.columns[i] != inputs[i])
      throw InputError(name, "", fmt::format("column {} should be \"{}\" (the shards' input columns differ)",
                                             i + 1, inputs[i]));
}

void check_point_of_shard(std::size_t p, const SweepTable& sh, std::size_t grid_points, std::vector<bool>& have,
                          const std::string& name, std::size_t line) {
  if (p >= grid_points || p % sh.shard_count != sh.shard_index - 1)
    throw_file_error(name, line, fmt::format("point {} is not a point of shard {}/{} of a {}-point grid", p,
                                             sh.shard_index, sh.shard_count, grid_points));
  if (have[p]) throw_file_error(name, line, fmt::format("point {} appears twice", p));
  have[p] = true;
}

std::vector<std::string> expected_inputs(std::size_t p, const SweepLayout& l, const SamplePlan& plan) {
  const std::size_t per_grid_point = l.design.active() ? l.design.samples : 1;
  const auto idx = grid_index(p / per_grid_point, l.axes);
  std::vector<std::string> expected;
  for (std::size_t k = 0; k < l.axes.size(); ++k) expected.push_back(swept_cell(l.axes[k].values[idx[k]]));
  if (l.design.active()) {
    expected.push_back(std::to_string(p % per_grid_point));
    for (std::size_t k = 0; k < l.design.inputs.size(); ++k)
      expected.push_back(swept_cell(plan.value(p % per_grid_point, k)));
  }
  return expected;
}

const std::vector<std::string>* ShardLineReader::line(const std::string& line, bool ended) {
  // The checksum covers every byte before the last line: the state before this line is that, if it is the last.
  before_last_ = hash_;
  hash_.add(line);
  if (ended) hash_.add("\n");
  last_ = line;
  ended_ = ended;
  const std::string& name = name_;
  SweepTable& t = t_;
  const std::size_t lineno = ++lineno_;
  if (!line.empty() && line.back() == '\r')
    throw_file_error(name, lineno, "the line ends in CR (CRLF line ends: the file was converted on the way; "
                                   "dtes writes LF only)");
  if (lineno == 1) {
    if (!parse_fingerprint_line(line, t))
      throw_file_error(name, 1, "not a shard of a dtes sweep (expected \"# dtes-sweep/1 fingerprint=... shard=K/N "
                                "points=P\" as the first line)");
    return nullptr;
  }
  if (!header_seen_ && line.rfind("# vary ", 0) == 0) { t.vary.push_back(line.substr(7)); return nullptr; }
  if (header_seen_ && line.rfind("# end ", 0) == 0) return nullptr;  // the checksum line (checked in finish)
  if (!header_seen_ && read_dispersion_line(line, name, lineno, t)) return nullptr;
  if (line.empty()) return nullptr;
  cells_ = split_fields(line, ',');
  if (!header_seen_) {
    header_seen_ = true;
    t.columns = cells_;
    if (t.columns.empty() || t.columns[0] != "point") throw_file_error(name, lineno, "not a dtes sweep CSV (first column must be \"point\")");
    // dtes names its columns by JSON pointers and dotted output keys: never empty, never quoted. A header cell that
    // needs CSV quoting was not written by dtes, and would not read back to itself once merged and written again.
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      const std::string& c = t.columns[i];
      const bool plain = !c.empty() && std::all_of(c.begin(), c.end(), [](unsigned char ch) {
        return ch > ' ' && ch != '"' && ch < 0x7f;
      });
      if (!plain)
        throw_file_error(name, lineno, fmt::format("column {}: \"{}\" is not a dtes column name (expected a JSON "
                                                   "pointer or a dotted output key: no blanks, quotes or control "
                                                   "characters)", i + 1, c.substr(0, 40)));
    }
    return nullptr;
  }
  const auto& cells = cells_;
  if (cells.size() != t.columns.size())
    throw_file_error(name, lineno, fmt::format("expected {} columns, found {}", t.columns.size(), cells.size()));
  if (!is_count(cells[0], kMaxSweepPoints))
    throw_file_error(name, lineno, fmt::format("point: expected a point index (digits, no leading zero), got \"{}\"",
                                               cells[0].substr(0, 40)));
  for (std::size_t i = 1; i < cells.size(); ++i) {
    double v;
    if (!cells[i].empty() && !parse_cell(cells[i], v))
      throw_file_error(name, lineno, fmt::format("{}: expected a number (or nothing), got \"{}\"", t.columns[i],
                                                 cells[i].substr(0, 40)));
  }
  ++rows_;
  return &cells_;
}

void ShardLineReader::finish() {
  if (lineno_ == 0) throw_file_error(name_, 1, "empty file (not a shard of a dtes sweep)");
  if (!header_seen_) throw_file_error(name_, lineno_, "no column header (the file is cut short)");
  // Reported by merge() after its own checks.
  if (!ended_) t_.integrity_problem = "the file does not end in a line end (cut short?)";
  else if (last_.rfind("# end ", 0) != 0)
    t_.integrity_problem = "no \"# end rows=R fnv1a64=HEX\" last line: the file is cut short, or was not written whole by dtes";
  else if (last_ + "\n" != fmt::format("# end rows={} fnv1a64={}\n", rows_, before_last_.hex()))
    t_.integrity_problem = fmt::format("its rows do not match their checksum (\"{}\"; the file has {} rows): a cell was "
                                       "edited, or rows added or removed, after dtes wrote it", last_.substr(0, 80),
                                       rows_);
}

}  // namespace detail

SweepTable parse_sweep_csv(const std::string& text, const std::string& name) {
  ShardLineReader reader(name);
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const bool ended = end != std::string::npos;
    if (const auto* row = reader.line(text.substr(at, (ended ? end : text.size()) - at), ended)) {
      rows.push_back(*row);
      lines.push_back(reader.lineno());
    }
    at = ended ? end + 1 : text.size();
  }
  reader.finish();
  SweepTable t = std::move(reader.table());
  t.rows = std::move(rows);
  t.line_of_row = std::move(lines);
  return t;
}

SweepTable merge(const std::vector<SweepTable>& shards, const std::vector<std::string>& names) {
  if (shards.empty() || shards.size() != names.size()) throw std::logic_error("merge: one name per shard");
  const SweepTable& first = shards.front();
  const SweepLayout layout = sweep_layout(first, names[0]);
  const std::vector<Axis>& axes = layout.axes;
  const SampleDesign& design = layout.design;
  const std::vector<std::string> inputs = input_columns(axes, design.inputs);
  std::map<unsigned, std::size_t> shard_of_k;  // K -> position in `shards`
  for (std::size_t s = 0; s < shards.size(); ++s) {
    const SweepTable& sh = shards[s];
    check_same_sweep(sh, first, names[s], names[0], inputs);
    if (auto [it, fresh] = shard_of_k.emplace(sh.shard_index, s); !fresh)
      throw InputError(names[s], "", fmt::format("shard {}/{} is given twice (also {})", sh.shard_index,
                                                  sh.shard_count, names[it->second]));
  }
  std::string missing;
  for (unsigned k = 1; k <= first.shard_count; ++k)
    if (!shard_of_k.count(k)) missing += fmt::format("{}{}/{}", missing.empty() ? "" : ", ", k, first.shard_count);
  if (!missing.empty()) throw InputError(fmt::format("merge: shard {} missing (every shard 1..N must be given)", missing));

  // Pass 1: every point of every shard exactly once, none missing; only then (pass 2) the sample plan is built, so
  // a file that claims a huge Latin hypercube but holds a few rows is refused before its strata are drawn.
  std::vector<bool> have(first.grid_points, false);
  auto each_row = [&](const std::function<void(std::size_t s, std::size_t line, std::size_t p,
                                               const std::vector<std::string>& row)>& f) {
    for (std::size_t s = 0; s < shards.size(); ++s)
      for (std::size_t r = 0; r < shards[s].rows.size(); ++r)
        f(s, shards[s].line_of_row.empty() ? r + 1 : shards[s].line_of_row[r],
          count_of(shards[s].rows[r][0]), shards[s].rows[r]);  // parse_sweep_csv checked: a plain integer
  };
  each_row([&](std::size_t s, std::size_t line, std::size_t p, const std::vector<std::string>&) {
    check_point_of_shard(p, shards[s], first.grid_points, have, names[s], line);
  });
  for (std::size_t p = 0; p < first.grid_points; ++p)
    if (!have[p]) {
      const unsigned k = static_cast<unsigned>(p % first.shard_count) + 1;
      throw InputError(names[shard_of_k.at(k)], "", fmt::format("point {} of shard {}/{} is missing (the file is cut "
                                                               "short?)", p, k, first.shard_count));
    }
  const SamplePlan plan(design);
  std::vector<Row> rows(first.grid_points);
  each_row([&](std::size_t s, std::size_t line, std::size_t p, const std::vector<std::string>& row) {
    const std::vector<std::string> expected = expected_inputs(p, layout, plan);  // the input cells of point p
    for (std::size_t k = 0; k < expected.size(); ++k)
      if (row[k + 1] != expected[k])
        throw_file_error(names[s], line, fmt::format("{} = {}, but point {} of the sweep has {} (edited?)",
                                                     inputs[k + 1], row[k + 1], p, expected[k]));
    for (std::size_t i = 0; i < row.size(); ++i)
      if (!row[i].empty()) rows[p].emplace_back(shards[s].columns[i], row[i]);
  });
  // Last, so that a more telling refusal above comes first: every shard as dtes wrote it, no cell edited.
  for (std::size_t s = 0; s < shards.size(); ++s)
    if (!shards[s].integrity_problem.empty()) throw InputError(names[s], "", shards[s].integrity_problem);
  SweepTable t = assemble(rows, inputs);
  t.fingerprint = first.fingerprint;
  t.grid_points = first.grid_points;
  t.vary = first.vary;
  t.sample = first.sample;
  t.samples = first.samples;
  t.design = first.design;
  t.seed = first.seed;
  t.success = first.success;
  return t;  // shard 1/1: exactly the single run's file
}

// For shards the streaming merge (sweep_merge_stream.cpp) cannot read twice (a pipe) or open side by side.
int merge_files_in_memory(const std::vector<std::string>& shard_files, const std::string& out_file, bool quiet,
                          std::ostream& out) {
  // The shards are held in memory while every point is checked against the grid (the cells, the joined table, the
  // merged text): measured 4.13 GB peak for a 301 MB shard of 10^6 points × 25 columns (BENCHMARKS.md), so 14 bytes
  // per byte of CSV. The bound is the machine, not a fixed size: shards beyond half its memory are refused with the
  // estimate (issue #28: a legitimate 288 MB single run was refused at 256 MiB).
  constexpr double kMemoryPerCsvByte = 14;
  const double memory = io::physical_memory_bytes();
  double csv_bytes = 0;
  for (const auto& f : shard_files) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(f, ec);
    if (!ec) csv_bytes += static_cast<double>(size);
  }
  if (memory > 0 && kMemoryPerCsvByte * csv_bytes > 0.5 * memory)
    throw InputError(fmt::format("merge: the shards are {:.2f} GB of CSV, about {:.1f} GB in memory, more than half "
                                 "of this machine's {:.1f} GB; merge on a larger machine", csv_bytes / 1e9,
                                 kMemoryPerCsvByte * csv_bytes / 1e9, memory / 1e9));
  const std::size_t max_shard_bytes =
      std::max(io::kMaxInputFileBytes, static_cast<std::size_t>(memory > 0 ? 0.5 * memory / kMemoryPerCsvByte : 0));
  std::vector<SweepTable> shards;
  for (const auto& f : shard_files) shards.push_back(parse_sweep_csv(io::read_file(f, max_shard_bytes), f));
  std::vector<io::NamedPath> outputs{{"OUT", out_file}};
  if (const auto path = summary_path_for(out_file); shards.front().samples > 0 && path)
    outputs.push_back({"the summary beside OUT", *path});
  io::check_outputs_distinct(outputs);  // the shards are inputs read
  const SweepTable merged = merge(shards, shard_files);
  // A dispersion's summary comes from the joined table: the same bytes the single run writes beside its CSV. Both
  // files are written aside and put in place together.
  io::PendingFile csv(out_file, to_csv(merged));
  std::optional<io::PendingFile> summary;
  if (const auto path = summary_path_for(out_file); merged.samples > 0 && path)
    summary.emplace(*path, dispersion_summary(merged).dump(1) + "\n");
  csv.commit();
  if (summary) summary->commit();
  if (!quiet) out << fmt::format("merged {} shards into {}\n", shards.size(), io::describe_output(out_file));
  return 0;
}

}  // namespace dtes::cli
