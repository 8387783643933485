// The MSAFE reader (msafe.hpp; issue #21 item 3, MODEL.md §15).
#include "dtes/lifetime/msafe.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/solar_activity.hpp"

namespace dtes::lifetime {

namespace {

constexpr std::array<const char*, 12> kMonths = {"JAN", "FEB", "MAR", "APR", "MAY", "JUN",
                                                 "JUL", "AUG", "SEP", "OCT", "NOV", "DEC"};

bool starts_with_number(const std::string& line) {
  const auto i = line.find_first_not_of(" \t");
  return i != std::string::npos && std::isdigit(static_cast<unsigned char>(line[i]));
}

MsafeTable::Row parse_row(const std::string& line, const std::string& file, std::size_t lineno) {
  std::istringstream in(line);
  std::vector<std::string> t;
  for (std::string w; in >> w;) t.push_back(w);
  if (t.size() != 8)
    throw_file_error(file, lineno, fmt::format("expected 8 fields (decimal year, month, F10.7 95/50/5 %, Ap 95/50/5 "
                                               "%), found {}",
                                               t.size()));
  double year;
  if (!io::parse_number(t[0], year) || !(year >= 1900 && year < 2200))
    throw_file_error(file, lineno, fmt::format("decimal year: expected a number in [1900, 2200), got \"{}\"", t[0]));
  const auto m = std::find(kMonths.begin(), kMonths.end(), t[1]);
  if (m == kMonths.end())
    throw_file_error(file, lineno, fmt::format("month: expected JAN … DEC, got \"{}\"", t[1]));
  const int month = static_cast<int>(m - kMonths.begin()) + 1;
  // The decimal year of a month's row is year + (month − 1)/12 (2026.9170 for DEC 2026): within half a month.
  const int y = static_cast<int>(std::floor(year + 1.0 / 24));
  if (std::abs(year - (y + (month - 1) / 12.0)) > 1.0 / 24)
    throw_file_error(file, lineno, fmt::format("month {} does not match the decimal year {} (expected {:.4f})", t[1],
                                               t[0], y + (month - 1) / 12.0));
  MsafeTable::Row r;
  r.line = lineno;
  r.month = fmt::format("{:04d}-{:02d}", y, month);
  if (!parse_date(r.month + "-01", r.day))
    throw_file_error(file, lineno, fmt::format("no such month {}", r.month));
  const char* names[6] = {"F10.7 (95 %)", "F10.7 (50 %)", "F10.7 (5 %)", "Ap (95 %)", "Ap (50 %)", "Ap (5 %)"};
  for (int k = 0; k < 6; ++k) {
    double v;
    const double hi = k < 3 ? 1000 : 400;
    if (!io::parse_number(t[2 + k], v) || !(v >= 0 && v <= hi) || (k < 3 && !(v > 0)))
      throw_file_error(file, lineno, fmt::format("{}: expected a number in {}, got \"{}\"", names[k],
                                                 k < 3 ? "(0, 1000]" : "[0, 400]", t[2 + k]));
    (k < 3 ? r.f107_sfu[k] : r.ap[k - 3]) = v;
  }
  if (!(r.f107_sfu[0] >= r.f107_sfu[1] && r.f107_sfu[1] >= r.f107_sfu[2]))
    throw_file_error(file, lineno, fmt::format("F10.7 percentiles out of order: expected 95 % ≥ 50 % ≥ 5 %, got {} "
                                               "{} {}",
                                               t[2], t[3], t[4]));
  return r;
}

// Linear in z on each side of the median through the 5 / 50 / 95 % values.
double at_z(const double v[3], double z) {
  const double side = z >= 0 ? v[0] - v[1] : v[1] - v[2];
  return std::max(0.0, v[1] + z / kMsafeZ95 * side);
}

}  // namespace

MsafeTable parse_msafe(const std::string& text, const std::string& file) {
  MsafeTable t;
  t.file = file;
  std::istringstream in(text);
  std::string line;
  std::size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (!starts_with_number(line)) {
      // The title block (and column headings) come before the rows; text after a row is not the layout.
      if (!t.rows.empty())
        throw_file_error(file, lineno, "expected a row (decimal year, month, F10.7 95/50/5 %, Ap 95/50/5 %) after "
                                       "the first row, got text");
      continue;
    }
    t.rows.push_back(parse_row(line, file, lineno));
  }
  if (t.rows.empty())
    throw_file_error(file, lineno, "no rows (expected NASA MSFC's MSAFE layout: a title block, then rows "
                                   "\"decimal-year MON F10.7(95%) F10.7(50%) F10.7(5%) Ap(95%) Ap(50%) Ap(5%)\")");
  std::stable_sort(t.rows.begin(), t.rows.end(), [](const auto& a, const auto& b) { return a.day < b.day; });
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    const auto& a = t.rows[i - 1];
    const auto& b = t.rows[i];
    if (a.month == b.month)
      throw_file_error(file, b.line, fmt::format("month {} repeats line {}", b.month, a.line));
    if (b.day - a.day > 31)
      throw_file_error(file, b.line, fmt::format("month {} follows {} (line {}): the months between are missing",
                                                 b.month, a.month, a.line));
  }
  return t;
}

bool MsafeTable::at(long long day, double z, double& f107, double& ap) const {
  if (day < first_day() || day > last_day()) return false;
  const auto it = std::upper_bound(rows.begin(), rows.end(), day, [](long long d, const Row& r) { return d < r.day; });
  const std::size_t i = static_cast<std::size_t>(it - rows.begin()) - 1;  // rows[i].day ≤ day
  const Row& a = rows[i];
  if (i + 1 == rows.size()) {
    f107 = at_z(a.f107_sfu, z);
    ap = at_z(a.ap, z);
    return true;
  }
  const Row& b = rows[i + 1];
  const double w = static_cast<double>(day - a.day) / static_cast<double>(b.day - a.day);
  f107 = (1 - w) * at_z(a.f107_sfu, z) + w * at_z(b.f107_sfu, z);
  ap = (1 - w) * at_z(a.ap, z) + w * at_z(b.ap, z);
  return true;
}

}  // namespace dtes::lifetime
