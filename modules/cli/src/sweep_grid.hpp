#pragma once
// What sweep.cpp (running a grid) and sweep_merge.cpp (checking and joining shards) must agree on byte for byte:
// the grid's indexing, the text of a swept value, the fixed leading columns and how rows become a table.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "dtes/cli/mission.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/integers.hpp"

namespace dtes::cli::detail {

using Row = SweepRow;  // column -> cell, in the row's order

// "point", each axis pointer; for a dispersion then "sample" and each dispersed input's pointer.
std::vector<std::string> input_columns(const std::vector<Axis>& axes, const std::vector<DispersedInput>& sampled = {});
std::vector<std::size_t> grid_index(std::size_t p, const std::vector<Axis>& axes);
std::string swept_cell(double v);                                              // the CSV text of a swept value
// s cut at every sep, empty fields kept ("a,,b," -> {"a", "", "b", ""}): option values and sweep-CSV lines
// (which dtes writes without quoting: its cells are numbers, its column names are refused if they need quotes).
std::vector<std::string> split_fields(const std::string& s, char sep);
// A result cell read back: a finite number, subnormals included (a survival of 1e-319 is a value dtes writes;
// io::parse_number, for tables, refuses strtod's underflow).
bool parse_cell(const std::string& cell, double& v);
// A count as dtes writes it (shard K and N, points, seed, samples, a point index): io::parse_count, the one integer
// rule. The writer's limits are the reader's (kMaxSeed, kMaxShardCount, kMaxSweepPoints, kMaxSamples).
using io::parse_count;
// The last line of every sweep CSV dtes writes: "# end rows=R fnv1a64=HEX", HEX the hash of every byte before it.
std::string end_line(const std::string& text_before, std::size_t rows);
// The "# sample/samples/design/seed/success" lines of a table (empty for a plain grid).
std::string dispersion_header(const SweepTable& t);
// A CSV cell as to_csv writes it (quoted only when it holds a comma, quote or line end).
std::string csv_cell(const std::string& s);
// Everything to_csv writes before the rows: the "# dtes-sweep/1", "# vary" and dispersion lines, the column line.
std::string csv_head(const SweepTable& t);
// io::fnv1a64_hex of text handed over in pieces (the "# end" line of a CSV streamed out).
class Fnv1a64 {
 public:
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) { h_ ^= c; h_ *= 1099511628211ull; }
  }
  std::string hex() const;
 private:
  std::uint64_t h_ = 14695981039346656037ull;
};
SweepTable assemble(const std::vector<Row>& rows, const std::vector<std::string>& first);
// The points of a sweep (sweep_points.cpp). The refusals that need no point run (an axis or a dispersed input
// given twice, or both; a grid beyond kMaxSweepPoints); returns the grid's size.
std::size_t checked_grid_size(const SweepSpec& s);
// The mission document of point p (grid point p / N, sample p % N), and its input cells.
class PointMissions {
 public:
  PointMissions(const nlohmann::json& base, const std::string& source, const std::string& dir, const SweepSpec& s)
      : base_(base), source_(source), dir_(dir), s_(s), plan_(s.dispersion),
        per_grid_point_(s.dispersion.active() ? s.dispersion.samples : 1) {}

  // Point p's mission; its input cells appended to *in (unless null). InputError naming the point (and the --vary).
  Mission operator()(std::size_t p, SweepRow* in) const;

 private:
  const nlohmann::json& base_;
  const std::string &source_, &dir_;
  const SweepSpec& s_;
  const SamplePlan plan_;
  const std::size_t per_grid_point_;
};


}  // namespace dtes::cli::detail
