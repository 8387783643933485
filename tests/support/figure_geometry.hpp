#pragma once
// Geometry checks on a rendered figure (dtes::report::figure_geometry): does a legend cover any of the data? Does a
// contour map's colour bar stay off the frame and on the page?
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "dtes/report_svg.hpp"

namespace dtes::test {
// A segment from p to q crosses the box, or (p == q) the point lies inside it (Liang–Barsky clipping).
inline bool touches(const report::Box& b, std::pair<double, double> p, std::pair<double, double> q) {
  double t0 = 0, t1 = 1;
  const double dx = q.first - p.first, dy = q.second - p.second;
  const double pe[4] = {-dx, dx, -dy, dy}, qe[4] = {p.first - b.x0, b.x1 - p.first, p.second - b.y0, b.y1 - p.second};
  for (int i = 0; i < 4; ++i) {
    if (pe[i] == 0) {
      if (qe[i] < 0) return false;
      continue;
    }
    const double r = qe[i] / pe[i];
    if (pe[i] < 0) t0 = std::max(t0, r); else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}
// The two boxes share some area (touching edges do not count).
inline bool overlaps(const report::Box& a, const report::Box& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
inline bool inside(const report::Box& inner, const report::Box& outer) {
  return inner.x0 >= outer.x0 && inner.x1 <= outer.x1 && inner.y0 >= outer.y0 && inner.y1 <= outer.y1;
}
inline bool on_page(const report::Box& b, const report::FigureGeometry& g) {
  return inside(b, report::Box{0, g.page_width, 0, g.page_height});
}
// The text strings PLplot's SVG driver drew: each <text> element's content with its tags removed and its character
// entities (&#x4d;, which is how the driver writes every glyph) decoded to UTF-8. A superscript's tspan is appended
// to its base ("10" "-5" → "10-5").
inline std::vector<std::string> svg_texts(const std::string& svg) {
  std::vector<std::string> out;
  for (auto a = svg.find("<text"); a != std::string::npos; a = svg.find("<text", a + 1)) {
    const auto open_end = svg.find('>', a), close = svg.find("</text>", a);
    if (open_end == std::string::npos || close == std::string::npos) break;
    std::string text;
    bool in_tag = false;
    for (auto i = open_end + 1; i < close; ++i) {
      const char c = svg[i];
      if (c == '<') in_tag = true;
      else if (c == '>') in_tag = false;
      else if (!in_tag && c == '&' && svg.compare(i, 3, "&#x") == 0) {
        const auto semi = svg.find(';', i);
        const unsigned long cp = std::stoul(svg.substr(i + 3, semi - i - 3), nullptr, 16);
        if (cp < 0x80) text += static_cast<char>(cp);
        else if (cp < 0x800) { text += static_cast<char>(0xC0 | (cp >> 6)); text += static_cast<char>(0x80 | (cp & 0x3F)); }
        else {
          text += static_cast<char>(0xE0 | (cp >> 12));
          text += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
          text += static_cast<char>(0x80 | (cp & 0x3F));
        }
        i = semi;
      } else if (!in_tag) text += c;
    }
    out.push_back(text);
  }
  return out;
}
// Issue #15: a legend never on the data, never off the page. Empty when the figure is clear; else what is wrong,
// prefixed by `where`.
inline std::vector<std::string> legend_problems(const report::Figure& f, const std::string& where) {
  const auto g = report::figure_geometry(f);
  std::vector<std::string> out;
  if (!g.legend) return out;
  if (g.legend->x1 > g.page_width + 1) out.push_back(where + ": legend off the page");
  for (const auto& line : g.polylines)
    for (std::size_t i = 0; i < line.size(); ++i)
      if (touches(*g.legend, line[i], line[std::min(i + 1, line.size() - 1)])) {
        out.push_back(fmt::format("{}: data at ({}, {}) under the legend", where, line[i].first, line[i].second));
        return out;
      }
  return out;
}
}  // namespace dtes::test
