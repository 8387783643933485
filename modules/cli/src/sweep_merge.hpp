#pragma once
// What sweep_merge.cpp (shards read whole: parse_sweep_csv, merge) and sweep_merge_stream.cpp (dtes merge of shards
// of any size, streamed) share: the reading of a shard's lines, with the same checks and messages.
#include <cstdint>
#include <string>
#include <vector>

#include "dtes/cli/sweep.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli::detail {

// A shard read line by line: header lines into table() (its rows are not kept), each row checked (column count,
// point index, numbers) and handed back; the "# end" checksum followed as the bytes go by. InputError naming the
// file and line, as parse_sweep_csv's.
class ShardLineReader {
 public:
  explicit ShardLineReader(std::string name) : name_(std::move(name)) {}
  // One line, without its '\n' (`ended`: it had one). Returns the row's cells when the line is a row, else null.
  const std::vector<std::string>* line(const std::string& text, bool ended = true);
  void finish();  // an empty or headless file is refused; integrity_problem() is set
  const SweepTable& table() const { return t_; }
  SweepTable& table() { return t_; }
  std::size_t lineno() const { return lineno_; }
  std::size_t rows() const { return rows_; }

 private:
  std::string name_;
  SweepTable t_;
  std::size_t lineno_ = 0, rows_ = 0;
  bool header_seen_ = false, ended_ = true;
  std::vector<std::string> cells_;
  Fnv1a64 hash_, before_last_;  // of every byte so far, and of every byte before the last line
  std::string last_;
};

// The grid axes and the dispersion's sample plan of a shard, re-derived from its header lines (so every swept and
// sampled value can be checked), and checked against the point count of its first line.
struct SweepLayout {
  std::vector<Axis> axes;
  SampleDesign design;
};
SweepLayout sweep_layout(const SweepTable& first, const std::string& name);
// InputError unless `sh` is a shard of the same sweep as `first` (fingerprint, grid, header lines) with the input
// columns `inputs` first.
void check_same_sweep(const SweepTable& sh, const SweepTable& first, const std::string& name,
                      const std::string& first_name, const std::vector<std::string>& inputs);
// InputError unless point p (row at `line` of shard `sh`) is of that shard and not seen before (`have`).
void check_point_of_shard(std::size_t p, const SweepTable& sh, std::size_t grid_points, std::vector<bool>& have,
                          const std::string& name, std::size_t line);
// The input cells point p must have (the swept values, then the sample index and sampled values).
std::vector<std::string> expected_inputs(std::size_t p, const SweepLayout& l, const SamplePlan& plan);

}  // namespace dtes::cli::detail
