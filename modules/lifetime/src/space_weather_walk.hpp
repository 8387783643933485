#pragma once
// Walking a CelesTrak SW-All.csv file row by row (solar_activity.cpp, solar_record.cpp).
#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/solar_activity.hpp"

namespace dtes::lifetime {

// Walks a file in CelesTrak's SW-All.csv layout: '#' and blank lines skipped, a header that must name DATE and every
// one of `columns`, then each data row (as many cells as the header) with its DATE parsed and later than the
// previous row's. `row(cells, date, day, lineno, index)` gets the row (date: its DATE cell); index[k] is the cell of
// columns[k]. Returns the number of lines read.
template <class Row>
inline std::size_t walk_space_weather(const std::string& text, const std::string& file,
                                      const std::vector<std::string>& columns, Row&& row) {
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0, width = 0, date_col = 0;
  std::vector<std::size_t> index;
  bool header = false, any_row = false;
  long long last_day = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    auto cells = io::split_csv_line(line);
    if (!header) {
      width = cells.size();
      auto find = [&](const std::string& name) {
        auto it = std::find(cells.begin(), cells.end(), name);
        if (it == cells.end())
          throw_file_error(file, lineno,
                           fmt::format("header has no column \"{}\" (expected CelesTrak's SW-All.csv layout)", name));
        return static_cast<std::size_t>(it - cells.begin());
      };
      date_col = find("DATE");
      for (const auto& c : columns) index.push_back(find(c));
      header = true;
      continue;
    }
    if (cells.size() != width)
      throw_file_error(file, lineno, fmt::format("expected {} columns, found {}", width, cells.size()));
    long long day;
    if (!parse_date(cells[date_col], day))
      throw_file_error(file, lineno, fmt::format("DATE: expected YYYY-MM-DD, got \"{}\"", cells[date_col]));
    if (any_row && day <= last_day)
      throw_file_error(file, lineno, fmt::format("DATE {} does not follow the previous row's date", cells[date_col]));
    any_row = true;
    last_day = day;
    row(cells, cells[date_col], day, lineno, index);
  }
  if (!header) throw_file_error(file, lineno, "no header line");
  return lineno;
}


}  // namespace dtes::lifetime
