// A review-board pass over the figures' layout: nothing clips when a long legend widens the page (PLplot's text
// grows with the page's width), a note under a map's title clears its outward ticks, a design point on a map's edge
// is drawn whole inside the frame and labelled, and the HTML's inlined figures do not borrow each other's clip paths.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>

#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"
#include "svg_figure_check.hpp"

using namespace dtes::report;
using dtes::test::parse_svg_figure;
using dtes::test::SvgFigure;
using dtes::test::SvgText;

namespace {

// DejaVu Sans's ink, in ems of the font size, beyond what SvgText's box allows: descenders 0.236 below the baseline
// (SvgText counts 0.1), capitals and brackets 0.76 above it.
constexpr double kDescender = 0.236, kAscender = 0.76;

const SvgText& text_named(const SvgFigure& f, const std::string& s) {
  for (const auto& t : f.texts)
    if (t.text == s) return t;
  ADD_FAILURE() << "no text \"" << s << "\"";
  static const SvgText none;
  return none;
}

// The dispersion's CDF of survival: the success threshold's long legend entry widens the page to 1714 units, where
// PLplot's text is 30 units high (23 on a page with a short legend).
Figure cdf_with_legend(const std::string& threshold_label) {
  Figure f{"distribution_5", "mission survival, accumulating-cut model: CDF", "mission survival, accumulating-cut model",
           "fraction of samples ≤ x", {}, false, false, false, "", {}};
  Series cdf{"empirical CDF", {}, {}};
  for (int i = 0; i <= 100; ++i) {
    cdf.x.push_back(0.65 * std::pow(i / 100.0, 3));
    cdf.y.push_back(i / 100.0);
  }
  f.series = {cdf};
  f.markers = {{Marker::Axis::x, 0.9, threshold_label}};
  return f;
}

}  // namespace

// The x label's descenders ("p", "g") ran off the page's bottom on the 1714-unit page and the y label touched its
// left edge: the frame's margins grow with the text.
TEST(FigureLayout, AxisLabelsStayOnThePageHoweverLongTheLegend) {
  for (const std::string& label : {std::string("threshold"), std::string("success threshold: survival (accumulating) ≥ 0.9"),
                                  std::string("success threshold: survival (accumulating) ≥ 0.9, margin ≥ 2")}) {
    std::string svg;
    const auto g = figure_geometry(cdf_with_legend(label), &svg);
    const SvgFigure f = parse_svg_figure(svg);
    const SvgText& x = text_named(f, "mission survival, accumulating-cut model");
    const SvgText& y = text_named(f, "fraction of samples ≤ x");
    const SvgText& title = text_named(f, "mission survival, accumulating-cut model: CDF");
    SCOPED_TRACE(label + ": page " + std::to_string(g.page_width) + ", text " + std::to_string(x.size));
    EXPECT_GT(x.y - kDescender * x.size, 2.0);  // the x label's descenders above the page's bottom
    EXPECT_GT(y.x - kAscender * y.size, 2.0);   // the y label's capitals right of the page's left edge
    EXPECT_LT(title.y + kAscender * title.size, g.page_height - 2.0);
    EXPECT_LT(x.y + kAscender * x.size, g.plot.y0);  // and the x label below the frame, as before
    EXPECT_EQ(dtes::test::figure_problems(f, "cdf"), std::vector<std::string>{});
  }
  // A short legend keeps the fixed frame (0.16 of the page's height up, 0.16 of the plot's width in).
  const auto g = figure_geometry(cdf_with_legend("x"));
  EXPECT_NEAR(g.plot.y0, 0.16 * g.page_height, 0.5);
  EXPECT_NEAR(g.plot.x0, 0.16 * 800, 0.5);
}

namespace {
Figure grid_map(std::pair<double, double> design, const std::string& subtitle = "") {
  Figure f;
  f.id = "map";
  f.title = "Map: orbit lifetime [days]";
  f.subtitle = subtitle;
  f.x_label = "deployed tether length [km]";
  f.y_label = "tether diameter D [mm]";
  ContourField c;
  c.x = {10, 20, 30, 50};
  c.y = {0.1, 0.2, 0.3, 0.5};
  for (double x : c.x) {
    c.z.emplace_back();
    for (double y : c.y) c.z.back().push_back(60000 / x / (0.5 + 10 * y));
  }
  c.z_label = "orbit lifetime [days]";
  c.design = design;
  c.design_label = "design: 20 km, 0.1 mm";
  f.contour = c;
  return f;
}
}  // namespace

// A map's title note ("intact system: solar-cycle Monte Carlo median") sat on the frame, its descenders crossed by
// the outward ticks of the top edge.
TEST(FigureLayout, AMapsNoteClearsTheOutwardTicksAndTheTitleClearsTheNote) {
  std::string svg;
  const auto g = figure_geometry(grid_map({20, 0.3}, "intact system: solar-cycle Monte Carlo median"), &svg);
  const SvgFigure f = parse_svg_figure(svg);
  double tick_top = g.plot.y1;  // the highest tick above the frame's top edge
  for (const auto& l : f.lines)
    if (l.stroke == "#000000" && l.points.size() == 2 && std::abs(l.points[0].first - l.points[1].first) < 0.01 &&
        std::abs(std::min(l.points[0].second, l.points[1].second) - g.plot.y1) < 0.5)
      tick_top = std::max(tick_top, std::max(l.points[0].second, l.points[1].second));
  EXPECT_GT(tick_top, g.plot.y1 + 5);  // the map's ticks do point outward
  const SvgText& note = text_named(f, "intact system: solar-cycle Monte Carlo median");
  const SvgText& title = text_named(f, "Map: orbit lifetime [years]");  // 4 000 days at most
  EXPECT_GT(note.y - kDescender * note.size, tick_top + 1);
  EXPECT_GT(title.y - kDescender * title.size, note.y + kAscender * note.size);
  EXPECT_LT(title.y + kAscender * title.size, g.page_height - 2);
}

// The trade study's design (20 km, 0.1 mm) lies on the grid's bottom edge: its cross sat on the frame, half under
// the frame's line and ticks. The window now reaches past the grid, the cross lies whole inside the frame, drawn over
// a white halo, and labelled; the fills and the level labels stay on the grid.
TEST(FigureLayout, ADesignPointOnTheGridsEdgeIsWholeInsideTheFrameAndLabelled) {
  std::string svg;
  const auto g = figure_geometry(grid_map({20, 0.1}), &svg);
  ASSERT_EQ(g.polylines.size(), 1u);
  const auto [dx, dy] = g.polylines[0][0];
  const double clear = 10;  // the cross's half size (0.6 character heights) and more
  EXPECT_GT(dy - g.plot.y0, clear);
  EXPECT_GT(g.plot.y1 - dy, clear);
  EXPECT_GT(dx - g.plot.x0, clear);
  // The grid's page box: the frame less 4 % of the grid's span on each side (1.08 spans in all).
  const double gw = (g.plot.x1 - g.plot.x0) / 1.08, gh = (g.plot.y1 - g.plot.y0) / 1.08;
  const Box grid{g.plot.x0 + 0.04 * gw, g.plot.x1 - 0.04 * gw, g.plot.y0 + 0.04 * gh, g.plot.y1 - 0.04 * gh};
  EXPECT_NEAR(dy, grid.y0, 1e-6);  // still drawn at its value: the grid's bottom edge
  for (const auto& poly : g.fills)
    for (const auto& [x, y] : poly) {
      EXPECT_GE(x, grid.x0 - 1e-6);
      EXPECT_LE(y, grid.y1 + 1e-6);
    }
  for (const auto& b : g.line_labels) EXPECT_TRUE(dtes::test::inside(b, grid)) << b.x0 << " " << b.y0;
  // The label, inside the frame, beside the cross and clear of every level label.
  ASSERT_TRUE(g.design_label.has_value());
  EXPECT_TRUE(dtes::test::inside(*g.design_label, g.plot));
  EXPECT_LT(std::hypot((g.design_label->x0 + g.design_label->x1) / 2 - dx,
                       (g.design_label->y0 + g.design_label->y1) / 2 - dy), 60);
  for (const auto& b : g.line_labels) EXPECT_FALSE(dtes::test::overlaps(b, *g.design_label));
  const auto texts = dtes::test::svg_texts(svg);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "design"), 1);
  // The cross: black strokes over wider white ones through the design point.
  const SvgFigure f = parse_svg_figure(svg);
  int white = 0, black = 0;
  for (const auto& l : f.lines) {
    if (l.points.size() != 2) continue;
    const double mx = (l.points[0].first + l.points[1].first) / 2, my = (l.points[0].second + l.points[1].second) / 2;
    if (std::hypot(mx - dx, my - dy) > 0.5 || std::abs(l.points[0].first - l.points[1].first) < 1) continue;
    if (l.stroke == "#FFFFFF" && l.width >= 4) ++white;
    else if (l.stroke == "#000000" && l.width >= 1.5) ++black;
  }
  EXPECT_EQ(white, 2);
  EXPECT_EQ(black, 2);
  // A design inside the grid keeps the frame on the grid (no margin).
  const auto inner = figure_geometry(grid_map({20, 0.3}));
  EXPECT_NEAR(inner.polylines[0][0].first, inner.plot.x0 + 0.25 * (inner.plot.x1 - inner.plot.x0), 1e-6);
}

// Every inlined figure names its own clip paths: PLplot calls each figure's page box "text-clipping0", and the
// page's first definition of an id is the one every reference finds.
TEST(FigureLayout, HtmlFiguresUseTheirOwnClipPaths) {
  Document d;
  auto& s = d.add_section("S");
  s.figure(cdf_with_legend("x"));
  Figure wide = cdf_with_legend("noise: |ρ| < 0.098 (independent, 95 %) and then some more words");
  wide.id = "wide";
  s.figure(wide);
  const std::string html = to_html(d, figure_svg);
  std::map<std::string, int> defined;
  const std::regex id_re(R"re(\sid="([^"]+)")re"), url_re(R"re(url\(#([^)]+)\))re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id_re); it != std::sregex_iterator(); ++it)
    ++defined[(*it)[1].str()];
  for (const auto& [id, n] : defined) EXPECT_EQ(n, 1) << id << " defined " << n << " times";
  // Each figure's references resolve inside that figure.
  std::size_t refs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) {
    const std::string part = html.substr(at, html.find("</svg>", at) - at);
    std::set<std::string> own;
    for (auto it = std::sregex_iterator(part.begin(), part.end(), id_re); it != std::sregex_iterator(); ++it)
      own.insert((*it)[1].str());
    for (auto it = std::sregex_iterator(part.begin(), part.end(), url_re); it != std::sregex_iterator(); ++it, ++refs)
      EXPECT_TRUE(own.count((*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_GT(refs, 10u);
  EXPECT_NE(html.find("id=\"fig-wide-text-clipping0\""), std::string::npos);
}

// TiPS's locus: 2.8 km across, 3.1 km up, its y label "z₂ − z_cm [m] (toward the Earth)". The label compared whole
// with the x label's "[m]", the pair was not seen as one unit: x drawn under PLplot's "(x10³)", y in plain metres.
TEST(FigureLayout, ALocusWithWordsAfterItsUnitReadsInKilometresOnBothAxes) {
  Figure locus{"locus", "Subsatellite locus", "x₂ − x_cm [m]", "z₂ − z_cm [m] (toward the Earth)", {}, false, false,
               true, "", {}};
  locus.series = {Series{"subsatellite", {0, 2800, 0, -2800}, {0, 1400, 3100, 1400}}};
  std::string svg;
  figure_geometry(locus, &svg);
  const auto texts = dtes::test::svg_texts(svg);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "x₂ − x_cm [km]"), 1);
  EXPECT_EQ(std::count(texts.begin(), texts.end(), "z₂ − z_cm [km] (toward the Earth)"), 1);
  for (const auto& t : texts) EXPECT_EQ(t.find("(x10"), std::string::npos) << t;
}

namespace {
// DejaVu Sans's advance widths, in ems, of the legend texts below (the font's hmtx table, 2048 units an em): what the
// viewer sets them in.
constexpr double kDiameterKeyEm = 14.32861328125;  // "tether diameter D = 0.1 mm"
constexpr double kDesignEm = 11.60791015625;       // "design: 20 km, 0.1 mm"

// A trade study's carpet (reports/trade_length_diameter sweep_11): four diameters and the design length.
Figure carpet() {
  Figure f{"sweep_11", "orbit lifetime [days] vs deployed tether length [m]", "deployed tether length [m]",
           "orbit lifetime [days]", {}, false, false, false, "", {}};
  for (const char* d : {"0.1", "0.2", "0.3", "0.5"})
    f.series.push_back(Series{std::string("tether diameter D = ") + d + " mm", {1e4, 2e4, 3e4, 5e4},
                              {5400, 3200, 2500, 1750}});
  f.markers = {{Marker::Axis::x, 2e4, "design: 20 km"}};
  return f;
}

const SvgText* legend_text(const SvgFigure& f, const std::string& s) {
  for (const auto& t : f.texts)
    if (t.text == s && t.x > f.fx1) return &t;
  return nullptr;
}
}  // namespace

// The legend box took half the page, its labels a third of it: pllegend sized it by PLplot's Hershey measure of the
// text and put 2.5 character heights between sample and text. The box now holds its longest label and line sample
// with at most 15 % to spare, the label inside it, and the page ends just past it.
TEST(FigureLayout, ALegendBoxFitsItsLongestLabel) {
  std::string svg;
  const auto g = figure_geometry(carpet(), &svg);
  const SvgFigure f = parse_svg_figure(svg);
  ASSERT_TRUE(g.legend.has_value());
  const SvgText* key = legend_text(f, "tether diameter D = 0.1 mm");
  ASSERT_NE(key, nullptr);
  const double text = kDiameterKeyEm * key->size;
  // The first entry's line sample: the blue horizontal line beside the frame, level with its text.
  double sample = 0, sample_x0 = 0;
  for (const auto& l : f.lines)
    if (l.stroke == "#1F77B4" && l.points.size() == 2 && l.points[0].first > f.fx1 &&
        std::abs(l.points[0].second - key->y) < key->size) {
      sample_x0 = std::min(l.points[0].first, l.points[1].first);
      sample = std::abs(l.points[1].first - l.points[0].first);
    }
  ASSERT_GT(sample, 0);
  const double box = g.legend->x1 - g.legend->x0;
  SCOPED_TRACE("box " + std::to_string(box) + ", text " + std::to_string(text) + ", sample " + std::to_string(sample));
  EXPECT_LE(box, 1.15 * (text + sample));
  EXPECT_GT(sample_x0, g.legend->x0);                // the sample inside the box
  EXPECT_LT(key->x + text, g.legend->x1);            // and the label
  EXPECT_GT(key->x, sample_x0 + sample);             // after the sample
  EXPECT_LT(g.legend->x1, g.page_width);             // on the page,
  EXPECT_GT(g.legend->x1, g.page_width - 3 * key->size);  // which ends just past it
  EXPECT_GT(g.legend->x0, g.plot.x1);                // beside the frame
  EXPECT_LT(g.page_width, 1200);                     // was 1373
  EXPECT_EQ(dtes::test::figure_problems(f, "sweep_11"), std::vector<std::string>{});
  // The svg draws one legend box, the one the geometry reports (a black 5-point polyline).
  std::size_t boxes = 0;
  for (const auto& l : f.lines)
    if (l.stroke == "#000000" && l.points.size() == 5) {
      ++boxes;
      EXPECT_NEAR(std::max(l.points[0].first, l.points[2].first), g.legend->x1, 0.1);  // PLplot's integer device grid
    }
  EXPECT_EQ(boxes, 1u);
}

// However long the label, the box holds it and stays on the page (whose text grows with its width).
TEST(FigureLayout, ALongLegendLabelWidensThePageToHoldIt) {
  // Each label with its DejaVu Sans width in ems (the font's advance widths).
  const std::vector<std::pair<std::string, double>> labels = {
      {"x", 0.591796875},
      {"success threshold: survival (accumulating) ≥ 0.9", 24.47900390625},
      {"success threshold: survival (accumulating) ≥ 0.9, margin ≥ 2, and more", 36.21630859375}};
  for (const auto& [label, em] : labels) {
    std::string svg;
    const auto g = figure_geometry(cdf_with_legend(label), &svg);
    const SvgFigure f = parse_svg_figure(svg);
    const SvgText* t = legend_text(f, label);
    ASSERT_NE(t, nullptr) << label;
    ASSERT_TRUE(g.legend.has_value());
    EXPECT_LT(t->x + em * t->size, g.legend->x1) << label;
    EXPECT_LE(g.legend->x1, g.page_width) << label;
    EXPECT_EQ(g.page_width, std::round(g.page_width)) << label;  // whole units: the svg's page is the geometry's
  }
}

// The map's "design: 20 km, 0.1 mm" box was twice as wide as its text.
TEST(FigureLayout, AMapsDesignLegendFitsItsText) {
  std::string svg;
  const auto g = figure_geometry(grid_map({20, 0.3}), &svg);
  const SvgFigure f = parse_svg_figure(svg);
  const SvgText* t = legend_text(f, "design: 20 km, 0.1 mm");
  ASSERT_NE(t, nullptr);
  ASSERT_TRUE(g.legend.has_value());
  const double text = kDesignEm * t->size;
  EXPECT_LT(t->x + text, g.legend->x1);
  // The cross's sample and the pads: under 4 of the text's sizes (they were 9).
  EXPECT_LT(g.legend->x1 - g.legend->x0 - text, 4 * t->size);
  EXPECT_LE(g.legend->x1, g.page_width);
}
