#pragma once
// What a reviewer checks on every figure, done by a machine on the SVG that PLplot wrote (issue #25 item 8): text
// off the page or across the frame, a reference line drawn on the frame (where it is invisible), numbers where an
// axis should name its categories, and raw JSON keys ("lifetime.lifetime_days", "/tether/diameter_m") in a title or
// axis label. Works on any figure file, rendered by a test or committed under reports/.
//
// The SVG driver's layout: one group flips y (matrix(1 0 0 -1 0 H)), so coordinates are page units with y up;
// every text is a <text> with its own matrix (rotated 90° for a y label), its glyphs as &#x..; entities and a
// superscript (the exponent of "10⁻³") as a nested <tspan>; every line is a <polyline>. The frame is the black box of
// the longest black horizontal and vertical lines; the grid is light grey.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace dtes::test {

// Width in page units of a text set in DejaVu Sans (the sans-serif an SVG viewer on Debian falls back to), from the
// font's advance widths in ems: digits 0.636; space, full stop, comma, colon 0.318; i j l 0.278, f t 0.35–0.39, r 0.41,
// m 0.97, w 0.82, other lower case about 0.61; capitals about 0.70 (M W 0.86–0.99); U+2212 minus 0.838, hyphen 0.361;
// a superscript ("^…", PLplot's tspan) at 0.8 of the size.
inline double dejavu_width(const std::string& text, double size) {
  double em = 0, scale = 1;
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    if (c == '^') {
      scale = 0.8;
      ++i;
      continue;
    }
    double w = 0.61;
    if (c >= '0' && c <= '9') w = 0.636;
    else if (c == ' ' || c == '.' || c == ',' || c == ':' || c == ';') w = 0.318;
    else if (c == 'i' || c == 'j' || c == 'l' || c == '|' || c == '\'') w = 0.278;
    else if (c == 'f' || c == 't') w = 0.37;
    else if (c == 'r') w = 0.411;
    else if (c == 'm') w = 0.974;
    else if (c == 'w') w = 0.818;
    else if (c == '-') w = 0.361;
    else if (c == '(' || c == ')' || c == '[' || c == ']') w = 0.39;
    else if (text.compare(i, 3, "\xe2\x88\x92") == 0) w = 0.838;  // −
    else if (c == 'M' || c == 'W') w = 0.92;
    else if (c >= 'A' && c <= 'Z') w = 0.70;
    em += scale * w;
    i += len;
  }
  return em * size;
}

struct SvgText {
  std::string text;         // the glyphs, a superscript written "^" + exponent ("10^-3")
  double x = 0, y = 0;      // anchor point, page units, y up
  double size = 0;          // font size
  bool vertical = false;    // rotated 90° (a y-axis label)
  char anchor = 'm';        // 's'tart, 'm'iddle, 'e'nd
  // Approximate extent: DejaVu Sans's advance widths along the text (dejavu_width), 0.72 of the size up.
  double x0() const { return vertical ? x - 0.72 * size : x - along() * (anchor == 'm' ? 0.5 : anchor == 'e' ? 1 : 0); }
  double x1() const { return vertical ? x + 0.15 * size : x0() + along(); }
  double y0() const { return vertical ? y - along() * (anchor == 'm' ? 0.5 : anchor == 'e' ? 1 : 0) : y - 0.1 * size; }
  double y1() const { return vertical ? y0() + along() : y + 0.72 * size; }
  double along() const { return dejavu_width(text, size); }
};

struct SvgLine {
  std::vector<std::pair<double, double>> points;
  std::string stroke;  // "#RRGGBB"
  double width = 1;
};

struct SvgFigure {
  double width = 0, height = 0;
  double fx0 = 0, fx1 = 0, fy0 = 0, fy1 = 0;  // the frame (page units, y up); all 0 when none was found
  std::vector<SvgText> texts;
  std::vector<SvgLine> lines;
};

namespace svg_detail {
inline std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = name + "=\"";
  for (auto at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1)) {
    if (at > 0 && tag[at - 1] != ' ' && tag[at - 1] != '\n') continue;  // "x=" inside "fill-x=" is another attribute
    const auto start = at + key.size();
    return tag.substr(start, tag.find('"', start) - start);
  }
  return "";
}
inline void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) out += static_cast<char>(cp);
  else if (cp < 0x800) { out += static_cast<char>(0xC0 | (cp >> 6)); out += static_cast<char>(0x80 | (cp & 0x3F)); }
  else {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}
// The glyphs of a <text> body; a nested <tspan> with a dy (a superscript or subscript) is written "^..." .
inline std::string text_of(const std::string& body) {
  std::string out;
  int depth = 0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (body.compare(i, 6, "<tspan") == 0) {
      const auto end = body.find('>', i);
      if (++depth > 1 && body.substr(i, end - i).find("dy=") != std::string::npos) out += '^';
      i = end;
    } else if (body.compare(i, 8, "</tspan>") == 0) {
      --depth;
      i += 7;
    } else if (body.compare(i, 3, "&#x") == 0) {
      const auto semi = body.find(';', i);
      append_utf8(out, std::stoul(body.substr(i + 3, semi - i - 3), nullptr, 16));
      i = semi;
    } else if (body[i] != '\n') {
      out += body[i];
    }
  }
  return out;
}
}  // namespace svg_detail

inline SvgFigure parse_svg_figure(const std::string& svg) {
  using namespace svg_detail;
  SvgFigure f;
  const auto root = svg.find("<svg");
  const std::string root_tag = svg.substr(root, svg.find('>', root) - root);
  const std::string box = attribute(root_tag, "viewBox");
  if (!box.empty()) std::sscanf(box.c_str(), "%*f %*f %lf %lf", &f.width, &f.height);
  for (auto a = svg.find("<polyline"); a != std::string::npos; a = svg.find("<polyline", a + 1)) {
    const std::string tag = svg.substr(a, svg.find("/>", a) - a);
    SvgLine l;
    l.stroke = attribute(tag, "stroke");
    l.width = std::atof(attribute(tag, "stroke-width").c_str());
    const std::string pts = attribute(tag, "points");
    const char* p = pts.c_str();
    char* end = nullptr;
    while (*p) {
      const double x = std::strtod(p, &end);
      if (end == p || *end != ',') break;
      const double y = std::strtod(end + 1, &end);
      l.points.emplace_back(x, y);
      p = end;
      while (*p == ' ') ++p;
    }
    f.lines.push_back(std::move(l));
  }
  for (auto a = svg.find("<text"); a != std::string::npos; a = svg.find("<text", a + 1)) {
    const auto open_end = svg.find('>', a);
    const auto close = svg.find("</text>", a);
    const std::string tag = svg.substr(a, open_end - a);
    SvgText t;
    t.text = text_of(svg.substr(open_end + 1, close - open_end - 1));
    t.size = std::atof(attribute(tag, "font-size").c_str());
    double m[6] = {1, 0, 0, 1, 0, 0};
    std::sscanf(attribute(tag, "transform").c_str(), "matrix(%lf %lf %lf %lf %lf %lf)", &m[0], &m[1], &m[2], &m[3],
                &m[4], &m[5]);
    const double lx = std::atof(attribute(tag, "x").c_str()), ly = std::atof(attribute(tag, "y").c_str());
    t.vertical = std::abs(m[0]) < 0.5;
    t.x = m[0] * lx + m[2] * ly + m[4];
    t.y = m[1] * lx + m[3] * ly + m[5];
    const std::string anchor = attribute(tag, "text-anchor");
    t.anchor = anchor == "start" ? 's' : anchor == "end" ? 'e' : 'm';
    f.texts.push_back(std::move(t));
  }
  // The frame: two black vertical lines of the same extent joined at both ends by black horizontal lines (a legend's
  // box is drawn as one open polyline and a side, so it never forms one); the largest such box.
  struct Edge { double at, from, to; };
  std::vector<Edge> vertical, horizontal;
  for (const auto& l : f.lines) {
    if (l.stroke != "#000000" || l.points.size() != 2) continue;
    const auto p = l.points[0], q = l.points[1];
    if (std::abs(p.first - q.first) < 0.01 && std::abs(p.second - q.second) > 50)
      vertical.push_back({p.first, std::min(p.second, q.second), std::max(p.second, q.second)});
    if (std::abs(p.second - q.second) < 0.01 && std::abs(p.first - q.first) > 50)
      horizontal.push_back({p.second, std::min(p.first, q.first), std::max(p.first, q.first)});
  }
  auto near = [](double a, double b) { return std::abs(a - b) < 0.5; };
  auto joined = [&](double y, double x0, double x1) {
    return std::any_of(horizontal.begin(), horizontal.end(),
                       [&](const Edge& e) { return near(e.at, y) && near(e.from, x0) && near(e.to, x1); });
  };
  double best = 0;
  for (const auto& a : vertical)
    for (const auto& b : vertical)
      if (b.at > a.at + 50 && near(a.from, b.from) && near(a.to, b.to) && joined(a.from, a.at, b.at) &&
          joined(a.to, a.at, b.at) && (b.at - a.at) * (a.to - a.from) > best) {
        best = (b.at - a.at) * (a.to - a.from);
        f.fx0 = a.at, f.fx1 = b.at, f.fy0 = a.from, f.fy1 = a.to;
      }
  return f;
}

// A JSON key as the reader writes it in a mission or a results column: a pointer "/a/b_c" or a dotted
// "module.key_name" (a word with an underscore in it), not a formula's subscript (d_c, k_geom) or a unit.
inline bool looks_like_json_key(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    auto word_end = [&](std::size_t j) {
      while (j < text.size() && (std::islower(static_cast<unsigned char>(text[j])) || text[j] == '_' ||
                                 std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == 'N' || text[j] == 'K'))
        ++j;
      return j;
    };
    const bool word_start = i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (!word_start) continue;
    if (text[i] == '/' && i + 1 < text.size() && std::islower(static_cast<unsigned char>(text[i + 1]))) {
      const std::size_t a = word_end(i + 1);
      if (a < text.size() && text[a] == '/') return true;  // "/tether/..."
    }
    if (std::islower(static_cast<unsigned char>(text[i]))) {
      const std::size_t a = word_end(i);
      if (a + 1 < text.size() && text[a] == '.' && std::islower(static_cast<unsigned char>(text[a + 1]))) {
        const std::size_t b = word_end(a + 1);
        if (text.substr(a + 1, b - a - 1).find('_') != std::string::npos) return true;  // "lifetime.lifetime_days"
      }
    }
  }
  return false;
}

inline bool is_plain_number(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return *end == '\0';
}

// Everything a reviewer would send back, one sentence each ("" items none). `name` prefixes each.
inline std::vector<std::string> figure_problems(const SvgFigure& f, const std::string& name) {
  std::vector<std::string> out;
  const double tol = 1.0;
  const bool framed = f.fx1 > f.fx0 && f.fy1 > f.fy0;
  if (!framed) out.push_back(name + ": no frame found");
  for (const auto& t : f.texts) {
    // A symbol (the design point's ×, placed on the page, over the frame when the design is on the grid's edge).
    if (t.text.empty() || t.along() < 1.2 * t.size) continue;
    if (t.x0() < -tol || t.x1() > f.width + tol || t.y0() < -tol || t.y1() > f.height + tol)
      out.push_back(name + ": text \"" + t.text + "\" runs off the page");
    if (!framed) continue;
    // Across a frame edge: the text's box reaches from one side of an edge to the other, within the edge's extent.
    const double ix0 = t.x0() + tol, ix1 = t.x1() - tol, iy0 = t.y0() + tol, iy1 = t.y1() - tol;
    const bool spans_y = iy1 > f.fy0 && iy0 < f.fy1, spans_x = ix1 > f.fx0 && ix0 < f.fx1;
    if ((spans_y && ((ix0 < f.fx0 && ix1 > f.fx0) || (ix0 < f.fx1 && ix1 > f.fx1))) ||
        (spans_x && ((iy0 < f.fy0 && iy1 > f.fy0) || (iy0 < f.fy1 && iy1 > f.fy1))))
      out.push_back(name + ": text \"" + t.text + "\" overlaps the frame");
    // Titles and axis labels (not the legend, right of the frame) name things in words.
    if (t.x0() < f.fx1 && looks_like_json_key(t.text))
      out.push_back(name + ": raw JSON key in a title or axis label: \"" + t.text + "\"");
  }
  // Two horizontal texts on top of each other or run together (tick labels too close, a title over an axis
  // exponent): their boxes come nearer than 0.4 em side by side (0.28 em between
  // "-1.0" and "-0.8" read as one string "-1.0-0.8" on the rendered tornado).
  for (std::size_t i = 0; i < f.texts.size(); ++i)
    for (std::size_t j = i + 1; j < f.texts.size(); ++j) {
      const SvgText &a = f.texts[i], &b = f.texts[j];
      // A lone glyph other than a letter or digit is a symbol (a data point's •, the design point's ×), drawn over
      // things on purpose.
      auto symbol = [](const SvgText& t) {
        std::size_t points = 0;
        for (unsigned char c : t.text) points += (c & 0xC0) != 0x80;
        return points <= 1 && !(t.text.size() == 1 && std::isalnum(static_cast<unsigned char>(t.text[0])));
      };
      if (a.vertical || b.vertical || symbol(a) || symbol(b)) continue;
      const double ax0 = a.x0(), ax1 = a.x1(), bx0 = b.x0(), bx1 = b.x1();
      const double gap = 0.2 * std::max(a.size, b.size);  // each side: labels 0.4 em apart read as two
      const bool x_overlap = std::min(ax1, bx1) - std::max(ax0, bx0) > -2 * gap + tol;
      const bool y_overlap = std::min(a.y1(), b.y1()) - std::max(a.y0(), b.y0()) > tol;
      if (x_overlap && y_overlap) out.push_back(name + ": texts \"" + a.text + "\" and \"" + b.text + "\" overlap");
    }
  if (framed) {
    // A reference or data line lying on a frame edge is hidden by it.
    for (const auto& l : f.lines) {
      // Reference lines (two points across the frame); a map's level lines may follow its edge where z does.
      if (l.stroke == "#000000" || l.stroke == "#D7D7D7" || l.points.size() != 2) continue;
      auto all_near = [&](auto coord, double edge) {
        const auto& p = l.points[0];
        const auto& q = l.points[1];
        const double along = std::abs(coord(p) - coord(q)) < 0.01 ? std::hypot(p.first - q.first, p.second - q.second) : 0;
        return along > 0.1 && std::abs(coord(p) - edge) < 1.5;
      };
      auto x = [](const std::pair<double, double>& p) { return p.first; };
      auto y = [](const std::pair<double, double>& p) { return p.second; };
      // Along an edge: a dash of a vertical line ending at the top edge is not on it.
      if (all_near(x, f.fx0) || all_near(x, f.fx1) || all_near(y, f.fy0) || all_near(y, f.fy1))
        out.push_back(name + ": a " + l.stroke + " line is drawn on the frame");
    }
    // Numbers where names belong: a y axis whose tick labels are small consecutive-ish integers while its label is a
    // category ("dispersed input"), not a count or a unit.
    std::vector<double> ticks;
    std::string y_label;
    for (const auto& t : f.texts) {
      if (t.vertical && t.x1() < f.fx0) y_label = t.text;
      else if (!t.vertical && t.x1() < f.fx0 + tol && t.y0() > f.fy0 - t.size && t.y1() < f.fy1 + t.size &&
               is_plain_number(t.text))
        ticks.push_back(std::atof(t.text.c_str()));
    }
    const bool integral = ticks.size() >= 2 && std::all_of(ticks.begin(), ticks.end(), [](double v) {
                            return v == std::floor(v) && std::abs(v) <= 50;
                          });
    // A label with a unit, a rate or a count is a quantity whose ticks may well be integers.
    bool names_a_quantity = false;
    for (const char* word : {"[", " per ", "number", "count", "knots", "strands", "days", "years"})
      names_a_quantity = names_a_quantity || y_label.find(word) != std::string::npos;
    if (integral && !names_a_quantity && !y_label.empty())
      out.push_back(name + ": y axis \"" + y_label + "\" shows numeric ticks where its categories' names belong");
  }
  return out;
}

}  // namespace dtes::test
