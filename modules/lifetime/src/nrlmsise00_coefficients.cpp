// NRLMSISE-00 coefficients: the reader of the data file's format ("ARRAY name dim1 [dim2]" then the values,
// row-major) and the shipped set, embedded at build time and parsed once.
#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "dtes/error.hpp"
#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00 {
namespace {

// Where each array of the file goes, and its shape in the reference release.
struct ArraySlot {
  const char* name;
  std::size_t rows, columns;
  double* (*data)(Coefficients&);
};

const std::vector<ArraySlot>& array_slots() {
  static const std::vector<ArraySlot> slots = {
      {"pt", 1, 150, [](Coefficients& c) { return c.pt.data(); }},
      {"pd", 9, 150, [](Coefficients& c) { return c.pd[0].data(); }},
      {"ps", 1, 150, [](Coefficients& c) { return c.ps.data(); }},
      {"pdl", 2, 25, [](Coefficients& c) { return c.pdl[0].data(); }},
      {"ptm", 1, 50, [](Coefficients& c) { return c.ptm.data(); }},
      {"pdm", 8, 10, [](Coefficients& c) { return c.pdm[0].data(); }},
      {"ptl", 4, 100, [](Coefficients& c) { return c.ptl[0].data(); }},
      {"pma", 10, 100, [](Coefficients& c) { return c.pma[0].data(); }},
      {"sam", 1, 100, [](Coefficients& c) { return c.sam.data(); }},
      {"pavgm", 1, 10, [](Coefficients& c) { return c.pavgm.data(); }},
  };
  return slots;
}

std::string shape(std::size_t rows, std::size_t columns) {
  return rows == 1 ? fmt::format("{}", columns) : fmt::format("{} {}", rows, columns);
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

bool parse_double(std::string_view word, double& value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end;
}

bool parse_count(std::string_view word, std::size_t& value) {
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end && value > 0;
}

}  // namespace

Coefficients Coefficients::parse(std::string_view text, const std::string& source) {
  Coefficients c;
  c.source = source;
  std::vector<bool> seen(array_slots().size(), false);
  const ArraySlot* open = nullptr;  // the array being filled
  std::size_t filled = 0, open_line = 0;
  double* out = nullptr;

  auto close_array = [&](std::size_t line) {
    if (open && filled != open->rows * open->columns)
      throw_file_error(source, line,
                       fmt::format("array {} (line {}) has {} values, expected {}", open->name, open_line, filled,
                                   open->rows * open->columns));
    open = nullptr;
  };

  std::size_t line_no = 0, pos = 0;
  while (pos <= text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    const auto words = split_words(line);
    if (words.empty() || words[0].front() == '#') continue;
    if (words[0] == "ARRAY") {
      close_array(line_no);
      if (words.size() < 3 || words.size() > 4)
        throw_file_error(source, line_no, "expected 'ARRAY name dim1 [dim2]'");
      std::size_t d1 = 0, d2 = 1;
      if (!parse_count(words[2], d1) || (words.size() == 4 && !parse_count(words[3], d2)))
        throw_file_error(source, line_no, "expected positive integer dimensions after 'ARRAY name'");
      const std::size_t rows = words.size() == 4 ? d1 : 1, columns = words.size() == 4 ? d2 : d1;
      std::size_t k = 0;
      while (k < array_slots().size() && words[1] != array_slots()[k].name) ++k;
      if (k == array_slots().size())
        throw_file_error(source, line_no,
                         fmt::format("unknown array '{}' (expected pt, pd, ps, pdl, ptm, pdm, ptl, pma, sam, pavgm)",
                                     words[1]));
      const ArraySlot& slot = array_slots()[k];
      if (seen[k]) throw_file_error(source, line_no, fmt::format("array {} given twice", slot.name));
      if (rows != slot.rows || columns != slot.columns)
        throw_file_error(source, line_no,
                         fmt::format("array {} must be '{}' as in the reference release, got '{}'", slot.name,
                                     shape(slot.rows, slot.columns), shape(rows, columns)));
      seen[k] = true;
      open = &slot;
      open_line = line_no;
      filled = 0;
      out = slot.data(c);
      continue;
    }
    if (!open) throw_file_error(source, line_no, "expected '#' comment or 'ARRAY name dim1 [dim2]' before values");
    for (const auto word : words) {
      double v = 0;
      if (!parse_double(word, v))
        throw_file_error(source, line_no, fmt::format("expected a number, got \"{}\"", word));
      if (filled == open->rows * open->columns)
        throw_file_error(source, line_no,
                         fmt::format("array {} has more than {} values", open->name, open->rows * open->columns));
      out[filled++] = v;
    }
  }
  close_array(line_no);
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k]) throw InputError(fmt::format("{}: array {} is missing", source, array_slots()[k].name));
  // The lower-atmosphere sets carry the reference's parameter-set marker (GLOB7S refuses any other): a check that
  // the file holds NRLMSISE-00's arrays in its order.
  auto check_marker = [&](const char* name, std::size_t row, double value) {
    if (value != 2.0)
      throw InputError(fmt::format("{}: array {} row {}: element 100 is the parameter-set marker, expected 2, got {}",
                                   source, name, row + 1, value));
  };
  for (std::size_t r = 0; r < c.ptl.size(); ++r) check_marker("ptl", r, c.ptl[r][99]);
  for (std::size_t r = 0; r < c.pma.size(); ++r) check_marker("pma", r, c.pma[r][99]);
  return c;
}

Coefficients Coefficients::read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the NRLMSISE-00 coefficient file", path));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, path);
}

const Coefficients& Coefficients::shipped() {
  static const Coefficients shipped_set =
      parse(detail::kShippedCoefficientsText, std::string(detail::kShippedCoefficientsName));
  return shipped_set;
}

namespace detail {

// The coefficient sets in the fixed order of nrlmsise00_detail.hpp (the shared parts are tabulated in it).
const Coefficients::Row150& thermosphere_set(const Coefficients& c, int k) {
  return k == kSetPt ? c.pt : k == kSetPs ? c.ps : c.pd[static_cast<std::size_t>(k - kSetPd0)];
}

const Coefficients::Row100& lower_set(const Coefficients& c, int k) {
  return k < kSetPma0 ? c.ptl[static_cast<std::size_t>(k)] : c.pma[static_cast<std::size_t>(k - kSetPma0)];
}

// Every set's part of a day, a place and a weather (nrlmsise00_detail.hpp's DayPhases and the two below).
DayPhases day_phases(const Coefficients& c, double day_of_year, bool middle_atmosphere) {
  DayPhases d;
  for (int k = 0; k < kThermosphereSets; ++k)
    d.thermosphere[k] = thermosphere_season(thermosphere_set(c, k), day_of_year);
  // The lower thermosphere's nodes and the 72.5 km gradient (pma[8]) serve every altitude; the rest only below 72.5 km.
  for (int k = 0; k < kLowerSets; ++k)
    if (middle_atmosphere || k < kSetPma0 || k == kSetPma0 + 8)
      d.lower[k] = lower_atmosphere_season(lower_set(c, k), day_of_year);
  return d;
}

std::array<PlaceCosines, kThermosphereSets> place_phases(const Coefficients& c, const Situation& at, bool history) {
  std::array<PlaceCosines, kThermosphereSets> p;
  for (int k = 0; k < kThermosphereSets; ++k) p[k] = thermosphere_place(thermosphere_set(c, k), at, history);
  return p;
}

std::array<double, kThermosphereSets> weather_phases(const Coefficients& c, double ap_daily) {
  std::array<double, kThermosphereSets> w;
  for (int k = 0; k < kThermosphereSets; ++k) w[k] = daily_ap_activity(thermosphere_set(c, k), ap_daily);
  return w;
}

}  // namespace detail

}  // namespace dtes::lifetime::nrlmsise00
