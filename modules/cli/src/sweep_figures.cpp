// The trade-study figures of a sweep report (issue #15): filled contour maps of each headline result over the first
// two swept fields, and carpets (each result against each swept field, a line per value of the other).
#include "sweep_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "dtes/io.hpp"
#include "dtes/report_svg.hpp"

namespace dtes::cli::detail {

namespace {

// The mission's own (unswept) value of a swept field, when it has one.
std::optional<double> design_value(const nlohmann::json& mission, const std::string& pointer) {
  if (!mission.is_object()) return std::nullopt;
  const nlohmann::json::json_pointer p(pointer);
  if (!mission.contains(p) || !mission.at(p).is_number()) return std::nullopt;
  return mission.at(p).get<double>();
}
// "0.0001 m" from the value and the field's label "tether diameter [m]"; "0.1 mm" or "20 km" where the figure shows
// that field in another unit (report::shown_unit), so that a label and its axis speak one unit.
std::string value_with_unit(const std::string& pointer, double v, const std::optional<report::ShownUnit>& shown) {
  if (shown) return report::num(v * shown->factor, 4) + " " + shown->unit;
  const std::string label = sweep_column_label(pointer);
  const auto open = label.rfind('['), close = label.rfind(']');
  const std::string unit = open != std::string::npos && close > open ? " " + label.substr(open + 1, close - open - 1) : "";
  return report::num(v, 4) + unit;
}
std::string design_label(const std::string& pointer, double v, const std::optional<report::ShownUnit>& shown) {
  return "design: " + value_with_unit(pointer, v, shown);
}
// The unit of a field named outside any axis (a carpet's legend key, a map's slice): as an axis of its values would
// be drawn.
std::optional<report::ShownUnit> field_unit(const std::string& pointer, const std::vector<double>& values) {
  return report::shown_unit(sweep_column_label(pointer), false, values);
}
// "tether diameter D = 0.2 mm" (the unit moved from the label to the value), or "knots n = 1000".
std::string field_equals(const std::string& pointer, double v, const std::optional<report::ShownUnit>& shown) {
  std::string label = sweep_column_label(pointer);
  if (!shown) return fmt::format("{} = {}", label, report::num(v, 4));
  label.erase(label.rfind(" ["));  // " [m]"
  return fmt::format("{} = {}", label, value_with_unit(pointer, v, shown));
}

// An axis's distinct values, ascending (a --vary list may be given in any order).
std::vector<double> sorted_values(const Axis& a) {
  std::vector<double> v = a.values;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}
// The index of a CSV cell among an axis's values (the cell is the value written with 10 significant digits).
std::optional<std::size_t> value_index(const std::vector<double>& values, const std::string& cell) {
  double v;
  if (!io::parse_number(cell, v)) return std::nullopt;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (std::abs(v - values[i]) <= 1e-9 * std::max(std::abs(v), std::abs(values[i]))) return i;
  return std::nullopt;
}

// A map needs three values on each axis: on a 2 × n grid the interpolated map says nothing the carpet does not.
constexpr std::size_t kMinMapValues = 3;
// With a third swept field, one map per result per combination of the further axes' values, up to this many.
constexpr std::size_t kMaxMapSlices = 4;

// Each row's place in the grid: {slice indices of the further axes..., i, j} -> row; nullopt when a row is off the
// grid or a grid point appears twice (then no maps).
std::optional<std::map<std::vector<std::size_t>, std::size_t>> rows_by_grid_place(
    const SweepSpec& s, const SweepTable& t, const std::vector<std::vector<double>>& values,
    const std::vector<std::size_t>& axis_col) {
  std::map<std::vector<std::size_t>, std::size_t> row_of;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<std::size_t> key;
    for (std::size_t a = 2; a < s.axes.size(); ++a) {
      const auto k = value_index(values[a], t.rows[r][axis_col[a]]);
      if (!k) return std::nullopt;
      key.push_back(*k);
    }
    const auto i = value_index(values[0], t.rows[r][axis_col[0]]), j = value_index(values[1], t.rows[r][axis_col[1]]);
    if (!i || !j) return std::nullopt;
    key.push_back(*i);
    key.push_back(*j);
    if (!row_of.emplace(key, r).second) return std::nullopt;
  }
  return row_of;
}

// The caption's sentence on a map's contour levels, in the unit its colour bar shows (the renderer's, from the same
// report::shown_unit): levels of the values drawn, and the unit named when it is not the CSV column's.
std::string level_description(const std::vector<double>& finite, bool log_z, const std::string& z_label) {
  const auto shown = report::shown_unit(z_label, log_z, finite);
  const double k = shown ? shown->factor : 1;
  const auto [lo, hi] = std::minmax_element(finite.begin(), finite.end());
  const auto levels = report::contour_levels(*lo * k, *hi * k, log_z);
  const auto open = z_label.rfind('[');
  const std::string in = shown ? ", in " + shown->unit : "";
  const std::string column =
      shown ? fmt::format("the column is in {}; ", z_label.substr(open + 1, z_label.find(']', open) - open - 1)) : "";
  return log_z ? fmt::format("{} log-spaced levels from {} to {}{} ({}contours of log₁₀ of the value, interpolated "
                             "linearly in it between grid points)", levels.size(), report::num(levels.front(), 3),
                             report::num(levels.back(), 3), in, column)
               : fmt::format("{} levels from {} to {} in steps of {}{} ({}interpolated linearly between grid points)",
                             levels.size(), report::num(levels.front(), 4), report::num(levels.back(), 4),
                             report::num(levels[1] - levels[0], 4), in, column);
}

// A headline column's basis (study_notes: the lifetime's "intact system: solar-cycle Monte Carlo median (…)") under
// the figure's title (its words before their parenthesis) and in full in its caption: the same at every point checked, or the swept mission's, said to differ.
void state_basis(report::Figure& f, const StudyNotes& notes, const std::string& column) {
  const auto n = notes.find(column);
  if (n == notes.end() || n->second.notes.basis.empty()) return;
  const ColumnNotes& c = n->second.notes;
  const std::string detail = c.basis_detail.empty() ? "" : "; " + c.basis_detail;
  if (n->second.basis_varies) {
    f.subtitle = "the basis differs between the points (see the caption)";
    f.caption += fmt::format(" Basis of the swept mission: {}{}; the points' own missions differ in it (a swept field "
                             "changes it): each point's is in its own mission report.", c.basis, detail);
  } else {
    // Its words before their parenthesis ("intact system: solar-cycle Monte Carlo median"): the whole basis, at the
    // subtitle's size beside a legend, shrank to an unreadable line; the caption has it.
    f.subtitle = c.basis.substr(0, c.basis.find(" ("));
    f.caption += fmt::format(" Basis at every point: {}{}.", c.basis, detail);
  }
}

}  // namespace

MapPlan plan_maps(const SweepSpec& s, const SweepTable& t) {
  MapPlan plan;
  if (s.axes.size() < 2 || t.samples > 0) return plan;
  if (sorted_values(s.axes[0]).size() < kMinMapValues || sorted_values(s.axes[1]).size() < kMinMapValues) {
    plan.note = fmt::format("No contour maps: they need at least {} values of each of the first two swept fields.",
                            kMinMapValues);
    return plan;
  }
  std::size_t slices = 1;
  for (std::size_t a = 2; a < s.axes.size(); ++a) slices *= sorted_values(s.axes[a]).size();
  if (slices > kMaxMapSlices) {
    plan.note = fmt::format("No contour maps: with more than two swept fields the maps are drawn over the first two "
                            "at each combination of the others' values only when there are at most {} (here {}); "
                            "the carpets show every point.", kMaxMapSlices, slices);
    return plan;
  }
  plan.slices = slices;
  plan.note = slices == 1 ? fmt::format("Filled contour maps of each headline result over `{}` and `{}` come first: "
                                        "the whole trade space at a glance, the design point marked; the carpets "
                                        "after them read off the exact values.", s.axes[0].pointer, s.axes[1].pointer)
                          : fmt::format("Filled contour maps of each headline result over `{}` and `{}`, one per "
                                        "combination of the other swept fields' values ({}), come first; the carpets "
                                        "after them read off the exact values.", s.axes[0].pointer,
                                        s.axes[1].pointer, slices);
  return plan;
}

// The maps come before the carpets: a review board reads the trade space as a whole first (where the result is
// large, where it falls off, where the design sits in it), then the carpets for numbers.
std::vector<report::Figure> contour_figures(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission,
                                            const std::vector<std::string>& main_figures, const StudyNotes& notes) {
  std::vector<report::Figure> out;
  if (plan_maps(s, t).slices == 0) return out;
  auto col = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < t.columns.size(); ++i)
      if (t.columns[i] == name) return i;
    return std::nullopt;
  };
  std::vector<std::vector<double>> values;
  std::vector<std::size_t> axis_col;
  for (const auto& a : s.axes) {
    values.push_back(sorted_values(a));
    const auto c = col(a.pointer);
    if (!c) return out;
    axis_col.push_back(*c);
  }
  const std::size_t nx = values[0].size(), ny = values[1].size();
  const auto found = rows_by_grid_place(s, t, values, axis_col);
  if (!found) return out;
  const auto& row_of = *found;
  const std::size_t slices = plan_maps(s, t).slices;
  if (row_of.size() != slices * nx * ny) return out;  // an incomplete grid (a shard): the carpets only

  const auto design_x = design_value(mission, s.axes[0].pointer), design_y = design_value(mission, s.axes[1].pointer);
  int k = 0;
  for (const auto& fname : main_figures) {
    const auto zc = col(fname);
    if (!zc) continue;
    for (std::size_t slice = 0; slice < slices; ++slice) {
      // The further axes' value indices of this slice (the last further axis varies fastest).
      std::vector<std::size_t> at(s.axes.size() > 2 ? s.axes.size() - 2 : 0);
      std::string where;
      for (std::size_t a = s.axes.size(), rest = slice; a-- > 2;) {
        at[a - 2] = rest % values[a].size();
        rest /= values[a].size();
      }
      for (std::size_t a = 2; a < s.axes.size(); ++a)
        where += fmt::format("{}{}", where.empty() ? "" : ", ",
                             field_equals(s.axes[a].pointer, values[a][at[a - 2]],
                                          field_unit(s.axes[a].pointer, values[a])));
      report::ContourField c;
      c.x = values[0];
      c.y = values[1];
      c.z.assign(nx, std::vector<double>(ny, NAN));
      std::vector<double> finite;
      std::size_t blank = 0;
      for (std::size_t i = 0; i < nx; ++i)
        for (std::size_t j = 0; j < ny; ++j) {
          std::vector<std::size_t> key = at;
          key.push_back(i);
          key.push_back(j);
          double z;
          if (io::parse_number(t.rows[row_of.at(key)][*zc], z) && std::isfinite(z)) {
            c.z[i][j] = z;
            finite.push_back(z);
          } else {
            ++blank;
          }
        }
      if (finite.empty()) continue;
      c.z_label = sweep_column_label(fname);
      c.log_z = spans_decades(finite);
      if (design_x && design_y) {
        c.design = std::pair{*design_x, *design_y};
        // In the units the map's axes are drawn in (millimetres for a fine diameter, km for a long tether).
        const auto x_unit = report::shown_unit(sweep_column_label(s.axes[0].pointer), spans_decades(c.x), c.x);
        const auto y_unit = report::shown_unit(sweep_column_label(s.axes[1].pointer), spans_decades(c.y), c.y);
        c.design_label = fmt::format("design: {}, {}", value_with_unit(s.axes[0].pointer, *design_x, x_unit),
                                     value_with_unit(s.axes[1].pointer, *design_y, y_unit));
      }
      report::Figure f;
      f.id = fmt::format("sweep_map_{}", ++k);
      f.x_label = sweep_column_label(s.axes[0].pointer);
      f.y_label = sweep_column_label(s.axes[1].pointer);
      f.title = "Map: " + c.z_label + (where.empty() ? "" : " at " + where);
      f.log_x = spans_decades(c.x);
      f.log_y = spans_decades(c.y);
      const std::string level_text = level_description(finite, c.log_z, c.z_label);
      f.caption = fmt::format(
          "Column `{}` of the sweep CSV over `{}` (x) and `{}` (y){}: {}; the grid points are the corners of the "
          "cells.{}{}", fname, s.axes[0].pointer, s.axes[1].pointer, where.empty() ? "" : " at " + where, level_text,
          c.design ? " The cross is the design point (the mission's own values)." : "",
          blank ? fmt::format(" {} of the {} grid points have no value (the point failed or gives no number): the "
                              "cells touching them are left grey.", blank, nx * ny)
                : "");
      state_basis(f, notes, fname);
      f.contour = std::move(c);
      out.push_back(std::move(f));
    }
  }
  return out;
}

// One figure per result against each swept field (a carpet: with two fields, the result against the first with a
// line per value of the second, and against the second with a line per value of the first), axes and legends named
// from the schema, log scales where the values span decades.
std::vector<report::Figure> carpet_figures(const SweepSpec& s, const SweepTable& t, const nlohmann::json& mission,
                                           const std::vector<std::string>& main_figures, const StudyNotes& notes) {
  std::vector<report::Figure> out;
  auto col = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < t.columns.size(); ++i)
      if (t.columns[i] == name) return i;
    return std::nullopt;
  };
  int k = 0;
  const std::size_t plotted_axes = std::min<std::size_t>(s.axes.size(), 2);
  for (const auto& fname : main_figures)
    for (std::size_t a = 0; a < plotted_axes; ++a) {
      const auto xi = col(s.axes[a].pointer), yi = col(fname);
      if (!xi || !yi) continue;
      std::vector<std::size_t> other;
      for (std::size_t o = 0; o < s.axes.size(); ++o)
        if (o != a)
          if (auto c = col(s.axes[o].pointer)) other.push_back(*c);
      std::map<std::string, report::Series> groups;
      std::vector<std::string> order;
      std::vector<double> all_x, all_y;
      std::vector<std::optional<report::ShownUnit>> key_unit;  // each key field's unit (mm when all below 10 cm, ...)
      for (auto c : other) {
        std::vector<double> column;
        for (const auto& r : t.rows)
          if (double v; io::parse_number(r[c], v)) column.push_back(v);
        key_unit.push_back(field_unit(t.columns[c], column));
      }
      for (const auto& r : t.rows) {
        std::string key;
        for (std::size_t o = 0; o < other.size(); ++o) {
          const auto c = other[o];
          double v;
          key += (key.empty() ? "" : ", ") +
                 (io::parse_number(r[c], v) ? field_equals(t.columns[c], v, key_unit[o])
                                            : fmt::format("{} = {}", sweep_column_label(t.columns[c]), r[c]));
        }
        if (!groups.count(key)) { order.push_back(key); groups[key].name = key; }
        double x, y;
        if (io::parse_number(r[*xi], x) && io::parse_number(r[*yi], y)) {
          groups[key].x.push_back(x);
          groups[key].y.push_back(y);
          all_x.push_back(x);
          all_y.push_back(y);
        }
      }
      report::Figure f;
      f.id = fmt::format("sweep_{}", ++k);
      f.x_label = sweep_column_label(s.axes[a].pointer);
      f.y_label = sweep_column_label(fname);
      f.title = fmt::format("{} vs {}", f.y_label, f.x_label);
      f.log_x = spans_decades(all_x);
      f.log_y = spans_decades(all_y);
      f.caption = fmt::format("Columns `{}` and `{}` of the sweep CSV.", fname, s.axes[a].pointer);
      for (const auto& key : order) f.series.push_back(groups[key]);
      // The design point: the mission's own value of the field on the x axis.
      if (const auto v = design_value(mission, s.axes[a].pointer))
        f.markers.push_back({report::Marker::Axis::x, *v,
                             design_label(s.axes[a].pointer, *v, report::shown_unit(f.x_label, f.log_x, all_x))});
      state_basis(f, notes, fname);
      out.push_back(std::move(f));
    }
  return out;
}

}  // namespace dtes::cli::detail
