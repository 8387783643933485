#pragma once
// A sweep's rows on their way to the CSV without being held (issue #28 item 8: a 10^7-sample dispersion held
// ≈ 4 KB a sample): each row as it is run goes to an unnamed temporary file (the spool), and the CSV is written from
// it at the end, with the columns every row contributed (the same union, in the same order, as assemble()), so the
// text is byte for byte to_csv's. Memory: the column names and the distinct column layouts, not the rows.
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "dtes/cli/sweep.hpp"

namespace dtes::cli::detail {

class SweepSpool {
 public:
  // `first`: the columns every table has (point, the swept fields), as assemble()'s.
  explicit SweepSpool(const std::vector<std::string>& first);
  ~SweepSpool();
  SweepSpool(const SweepSpool&) = delete;
  SweepSpool& operator=(const SweepSpool&) = delete;

  void add(const SweepRow& row);  // rows in point order (a duplicated column in a row: its first cell, as assemble)
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }
  // Every row read back in order, as its cells under columns() ("" where the row has none).
  void for_each_row(const std::function<void(const std::vector<std::string>&)>& f) const;
  // The CSV of `header` (its header fields; columns and rows from here) handed to `write` in pieces: to_csv's text.
  void write_csv(SweepTable header, const std::function<void(std::string_view)>& write) const;
  SweepTable table(SweepTable header) const;  // the rows in memory (a plain grid's report needs them)

 private:
  std::FILE* file_ = nullptr;  // unlinked at once: nothing is left behind, whatever ends the process
  std::vector<std::string> columns_;
  std::unordered_map<std::string, std::size_t> column_index_;
  std::map<std::vector<std::size_t>, std::uint32_t> layout_id_;
  std::vector<std::vector<std::size_t>> layouts_;  // layout id -> the column of each cell
  std::size_t rows_ = 0;
};

}  // namespace dtes::cli::detail
