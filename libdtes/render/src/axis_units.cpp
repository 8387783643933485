// Units a figure's axes are drawn in: lengths in mm or km where metres would need many digits, multi-year days in
// years (report::shown_unit, which the texts naming the axes ask too), and any axis on which PLplot would write its
// "(x10ᵏ)" factor in the prefixed unit that spares it (0.06 m/s is 60 mm/s, 0.0457 rad 45.7 mrad). The values,
// markers, bands and the label's unit change together; the figure's data (the report's JSON) keep the module's units.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "plplot_page.hpp"

namespace dtes::report::detail {

// The label's unit: the text between its last " [" and the "]" closing it ("minimum v₀ [m/s]" → "m/s"; a locus's
// "z₂ − z_cm [m] (toward the Earth)" → "m": words may follow the unit).
std::optional<std::string> label_unit(const std::string& label) {
  const auto open = label.rfind(" [");
  if (open == std::string::npos) return std::nullopt;
  const auto close = label.find(']', open);
  if (close == std::string::npos) return std::nullopt;
  return label.substr(open + 2, close - open - 2);
}

namespace {

// The axis's label with `unit` for its own (the words after it kept), and the same words in the title ("survival
// vs tether diameter D [m]").
void relabel(Figure& f, std::string& label, const std::string& unit) {
  const std::string before = label;
  label = label_in_unit(label, unit);
  if (const auto at = f.title.find(before); at != std::string::npos) f.title.replace(at, before.size(), label);
}
void relabel(Figure& f, bool x, const std::string& unit) { relabel(f, x ? f.x_label : f.y_label, unit); }

// Every value drawn along one axis, times k: series, bands, markers, a map's grid and design point.
void scale_axis(Figure& f, bool x, double k) {
  if (f.contour) {
    for (double& v : x ? f.contour->x : f.contour->y) v *= k;
    if (f.contour->design) (x ? f.contour->design->first : f.contour->design->second) *= k;
    return;
  }
  for (auto& s : f.series) for (double& v : x ? s.x : s.y) v *= k;
  for (auto& b : f.bands) {
    if (x) for (double& v : b.x) v *= k;
    else { for (double& v : b.low) v *= k; for (double& v : b.high) v *= k; }
  }
  for (auto& mk : f.markers) if ((mk.axis == Marker::Axis::x) == x) mk.value *= k;
}

// Units of one quantity, each with its value per base unit. The order is the preference among those that clear
// the exponent equally near (a decade apart from the given unit counts, not the order).
struct UnitOf { const char* name; double per_base; };
const std::vector<std::vector<UnitOf>>& unit_families() {
  static const std::vector<std::vector<UnitOf>> families = {
      {{"m", 1}, {"mm", 1e3}, {"km", 1e-3}, {"µm", 1e6}},
      {{"N", 1}, {"mN", 1e3}, {"µN", 1e6}, {"kN", 1e-3}},
      {{"m/s", 1}, {"mm/s", 1e3}, {"km/s", 1e-3}},
      {{"rad", 1}, {"mrad", 1e3}, {"µrad", 1e6}},
      {{"rad/s", 1}, {"mrad/s", 1e3}, {"µrad/s", 1e6}},
      {{"days", 1}, {"years", 1 / 365.25}},
  };
  return families;
}

bool needs_exponent(const AxisSpan& a, double k) { return plplot_label_scale(a.lo * k, a.hi * k) != 1.0; }

}  // namespace

void prefer_shown_units(Figure& f) {
  auto values_along = [&](bool x) {
    std::vector<double> v;
    if (f.contour) v = x ? f.contour->x : f.contour->y;
    for (const auto& s : f.series)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) v.push_back(x ? s.x[i] : s.y[i]);
    return v;
  };
  for (const bool x : {true, false})
    if (const auto u = shown_unit(x ? f.x_label : f.y_label, x ? f.log_x : f.log_y, values_along(x))) {
      relabel(f, x, u->unit);
      scale_axis(f, x, u->factor);
    }
  if (!f.contour) return;
  ContourField& c = *f.contour;  // the colour bar's quantity, and the title naming it ("Map: orbit lifetime [days]")
  std::vector<double> z;
  for (const auto& column : c.z) z.insert(z.end(), column.begin(), column.end());
  if (const auto u = shown_unit(c.z_label, c.log_z, z)) {
    relabel(f, c.z_label, u->unit);
    for (auto& column : c.z) for (double& v : column) v *= u->factor;
  }
}

std::optional<UnitChange> unit_without_exponent(const std::string& label, const std::vector<AxisSpan>& spans) {
  const auto unit = label_unit(label);
  if (!unit || spans.empty()) return std::nullopt;
  bool any = false;
  for (const auto& a : spans) any = any || needs_exponent(a, 1.0);
  if (!any) return std::nullopt;
  for (const auto& family : unit_families()) {
    const auto own = std::find_if(family.begin(), family.end(), [&](const UnitOf& u) { return *unit == u.name; });
    if (own == family.end()) continue;
    std::vector<UnitOf> others;
    for (const auto& u : family) if (u.name != own->name) others.push_back(u);
    // The nearest unit first: 0.03 mN reads as 30 µN, not as 3 × 10⁻⁵ N.
    std::stable_sort(others.begin(), others.end(), [&](const UnitOf& a, const UnitOf& b) {
      return std::abs(std::log10(a.per_base / own->per_base)) < std::abs(std::log10(b.per_base / own->per_base));
    });
    for (const auto& u : others) {
      const double k = u.per_base / own->per_base;
      if (std::none_of(spans.begin(), spans.end(), [&](const AxisSpan& a) { return needs_exponent(a, k); }))
        return UnitChange{u.name, k};
    }
  }
  return std::nullopt;
}

void change_axis_unit(Figure& f, bool x, const UnitChange& c) {
  relabel(f, x, c.unit);
  scale_axis(f, x, c.factor);
}

}  // namespace dtes::report::detail
