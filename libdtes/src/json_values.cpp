// The parts of the JSON reader that are values, not reading: numeric bounds and the words of their errors, spelling
// suggestions for keys, and the rendering of values in messages and in JSON output.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/json_reader.hpp"

namespace dtes {

using nlohmann::json;

namespace {
Bound with_limits(Bound b, std::optional<double> lo, std::optional<double> hi, bool lo_open, bool hi_open) {
  b.limits = {lo, hi, lo_open, hi_open};
  return b;
}
}  // namespace

Bound Bound::any() { return {[](double v) { return std::isfinite(v); }, "a finite number"}; }
Bound Bound::positive() {
  return with_limits({[](double v) { return std::isfinite(v) && v > 0; }, "a number > 0"}, 0.0, {}, true, false);
}
Bound Bound::non_negative() {
  return with_limits({[](double v) { return std::isfinite(v) && v >= 0; }, "a number >= 0"}, 0.0, {}, false, false);
}
Bound Bound::at_least(double lo) {
  return with_limits({[lo](double v) { return std::isfinite(v) && v >= lo; }, fmt::format("a number >= {}", lo)}, lo,
                     {}, false, false);
}
Bound Bound::greater_than(double lo) {
  return with_limits({[lo](double v) { return std::isfinite(v) && v > lo; }, fmt::format("a number > {}", lo)}, lo,
                     {}, true, false);
}
Bound Bound::in_closed(double lo, double hi) {
  return with_limits({[lo, hi](double v) { return v >= lo && v <= hi; }, fmt::format("a number in [{}, {}]", lo, hi)},
                     lo, hi, false, false);
}
Bound Bound::in_open_closed(double lo, double hi) {
  return with_limits({[lo, hi](double v) { return v > lo && v <= hi; }, fmt::format("a number in ({}, {}]", lo, hi)},
                     lo, hi, true, false);
}
Bound Bound::in_open(double lo, double hi, std::string expected) {
  return with_limits({[lo, hi](double v) { return v > lo && v < hi; }, std::move(expected)}, lo, hi, true, true);
}

Bound Bound::physical(double lo, double hi, std::string quantity, std::string unit, std::vector<UnitSlip> slips) {
  Bound b{[lo, hi](double v) { return std::isfinite(v) && v >= lo && v <= hi; },
          fmt::format("{} in [{}, {}] {}", quantity, lo, hi, unit), unit};
  b.limits = {lo, hi, false, false};
  b.hint = [lo, hi, unit, slips = std::move(slips)](double v) -> std::string {
    for (const UnitSlip& s : slips) {
      // Divided by the inverse of a factor below 1, so that 0.5 mm reads as 0.0005 m, not 0.0005000000000000001.
      const double read = s.factor < 1 ? v / std::round(1 / s.factor) : v * s.factor;
      if (std::isfinite(read) && read >= lo && read <= hi)
        return fmt::format(": did you mean {} {} ({} {})?", read, unit, v, s.unit);
    }
    return "";
  };
  return b;
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json finite_or_null(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(finite_or_null(x));
  return a;
}

std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::null: return "null";
    default: {
      std::string s = v.dump();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return s;
    }
  }
}

namespace {
// Levenshtein distance (insertions, deletions, substitutions), for spelling suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string closest_spelling(std::string_view word, const std::set<std::string, std::less<>>& candidates) {
  // A misspelling is a few edits away: at most 2, and at most a third of the word (so "mass_kg" is no "l_kg").
  const std::size_t limit = std::min<std::size_t>(2, std::max<std::size_t>(1, word.size() / 3));
  std::string best;
  std::size_t best_distance = limit + 1;
  for (const std::string& c : candidates) {
    if (c == word) continue;
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) best = c, best_distance = d;
  }
  return best;
}

}  // namespace dtes
