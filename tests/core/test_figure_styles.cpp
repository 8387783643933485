// How series are told apart on a figure: line styles cycle with the colours (curves that coincide both show, and a
// greyscale print still separates them), the legend shows each series' own line style and point glyph, and an axis
// whose labels PLplot scales ("(x10⁻¹)") keeps the title clear of the exponent.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"
#include "svg_figure_check.hpp"

using dtes::report::Figure;
using dtes::report::Series;

namespace {

Figure lines_figure(int n) {
  Figure f{"styles", "Styles", "x [s]", "y [N]", {}, false, false, false, "", {}};
  for (int k = 0; k < n; ++k)  // every curve the same: only the styles can tell them apart
    f.series.push_back(Series{"curve " + std::to_string(k), {0, 1, 2, 3, 4}, {0, 1, 4, 9, 16}});
  return f;
}

// Polylines of each stroke colour in the SVG: a dashed line is drawn as many short polylines, a solid one as one.
std::map<std::string, int> polylines_by_colour(const std::string& svg) {
  std::map<std::string, int> out;
  for (const auto& l : dtes::test::parse_svg_figure(svg).lines) ++out[l.stroke];
  return out;
}

std::size_t count(const std::vector<std::string>& texts, const std::string& glyph) {
  std::size_t n = 0;
  for (const auto& t : texts) n += t == glyph;
  return n;
}

}  // namespace

TEST(FigureStyles, ConsecutiveLineSeriesGetDifferentLineStyles) {
  const auto g = dtes::report::figure_geometry(lines_figure(9), nullptr);
  ASSERT_EQ(g.series_styles.size(), 9u);
  EXPECT_EQ(g.series_styles[0], 1);  // the first (often only) curve solid
  for (std::size_t k = 1; k < 8; ++k) EXPECT_NE(g.series_styles[k], g.series_styles[k - 1]) << k;
  EXPECT_EQ(std::set<int>(g.series_styles.begin(), g.series_styles.begin() + 8).size(), 8u);  // all 8 used
}

TEST(FigureStyles, TheSecondCurveIsDashedInTheSvg) {
  std::string svg;
  dtes::report::figure_geometry(lines_figure(2), &svg);
  const auto by_colour = polylines_by_colour(svg);
  // Palette colours 1 and 2 (#1F77B4, #D62728): one solid polyline, then dashes.
  ASSERT_TRUE(by_colour.count("#1F77B4") && by_colour.count("#D62728"));
  EXPECT_GT(by_colour.at("#D62728"), by_colour.at("#1F77B4") + 3);
}

TEST(FigureStyles, LegendShowsThePlottedGlyph) {
  Figure f{"glyphs", "Glyphs", "x [s]", "y [N]", {}, false, false, false, "", {}};
  f.series = {Series{"filled", {1, 2, 3}, {1, 2, 3}, true}, Series{"open bound", {1.5, 2.5}, {2, 3}, true, false, true}};
  std::string svg;
  dtes::report::figure_geometry(f, &svg);
  const auto texts = dtes::test::svg_texts(svg);
  // Each point drawn as its glyph, and one more of the same glyph in the legend; no other legend symbol ("*").
  EXPECT_EQ(count(texts, "●"), 3u + 1u);
  EXPECT_EQ(count(texts, "○"), 2u + 1u);
  EXPECT_EQ(count(texts, "*") + count(texts, "∗"), 0u);
}

TEST(FigureStyles, AFixedColourSurvivesAMissingSeries) {
  Figure f{"fixed", "Fixed", "x [s]", "y [N]", {}, false, false, false, "", {}};
  f.series = {Series{"third source", {1, 2}, {1, 2}, true, false, false, 2}};
  const auto g = dtes::report::figure_geometry(f, nullptr);
  ASSERT_EQ(g.series_colors.size(), 1u);
  EXPECT_EQ(g.series_colors[0], 2 + 2);  // palette entry 2 (PLplot colour 4), not the first series' colour
}

// PLplot scales these labels though they lie between 0.1 and 10⁴ ("7.486 … (x10⁻¹)", "−2 … 2 (x10³)"): a title wider
// than the frame must leave the exponent at the y axis's top clear.
TEST(FigureStyles, TitleClearsExponentsPLplotWritesInsideTheOldRange) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{0.7486, 0.7496}, {-2400, 2400}, {12000, 13000}}) {
    // In solar flux units: a unit with no prefixed form, so PLplot's exponent stays (one in N reads in mN or kN).
    Figure f{"exponent", "maximum tension of the tethered subsatellite during deployment: CDF over the samples",
             "x [s]", "y [sfu]", {Series{"", {0, 1, 2}, {lo, (lo + hi) / 2, hi}}}, false, false, false, "", {}};
    std::string svg;
    dtes::report::figure_geometry(f, &svg);
    const auto fig = dtes::test::parse_svg_figure(svg);
    bool exponent = false;
    for (const auto& t : fig.texts) exponent = exponent || t.text.find("(x10") != std::string::npos;
    EXPECT_TRUE(exponent) << lo << " … " << hi;  // the case under test: PLplot did write one
    const auto problems = dtes::test::figure_problems(fig, f.id);
    EXPECT_TRUE(problems.empty()) << lo << " … " << hi << ": " << (problems.empty() ? "" : problems[0]);
  }
}

// A linear length axis reaching 10 km reads in km (trade maps and carpets over 10–50 km wrote "(x10⁴)" under metres),
// its design line with it; a log axis keeps metres.
TEST(FigureStyles, LongLengthsReadInKilometres) {
  Figure f{"km", "maximum tension [N] vs deployed tether length [m]", "deployed tether length [m]", "maximum tension [N]",
           {Series{"", {10000, 20000, 50000}, {0.4, 0.75, 1.8}}}, false, false, false, "", {}};
  f.markers = {{dtes::report::Marker::Axis::x, 20000, "design: 20 km"}};
  std::string svg;
  const auto g = dtes::report::figure_geometry(f, &svg);
  const auto texts = dtes::test::svg_texts(svg);
  EXPECT_EQ(count(texts, "deployed tether length [km]"), 1u);
  EXPECT_EQ(count(texts, "maximum tension [N] vs deployed tether length [km]"), 1u);
  for (const auto& t : texts) EXPECT_EQ(t.find("x10"), std::string::npos) << t;
  // The design line at 20 km: 1/4 of the way from 10 to 50 km along the data, whatever the margins.
  ASSERT_EQ(g.polylines.size(), 2u);
  const double x10 = g.polylines[0][0].first, x50 = g.polylines[0][2].first, xd = g.polylines[1][0].first;
  EXPECT_NEAR((xd - x10) / (x50 - x10), 0.25, 1e-9);
  EXPECT_EQ(dtes::report::length_axis_unit("tether length L [m]", true, {1e4, 1e5}), dtes::report::LengthUnit::m);
  EXPECT_EQ(dtes::report::length_axis_unit("tether diameter D [m]", false, {1e-4, 5e-4}), dtes::report::LengthUnit::mm);
}

namespace {
bool has_exponent(const std::vector<std::string>& texts) {
  return std::any_of(texts.begin(), texts.end(), [](const std::string& t) { return t.find("x10") != std::string::npos; });
}
}  // namespace

// An axis PLplot would label under "(x10ᵏ)" reads in the prefixed unit that spares it (issue: the stability figure's
// "6 (x10⁻²) m/s", the dispersion's "7.486 (x10⁻¹) N"): values, label and the title's copy of it change together.
TEST(FigureStyles, ExponentAxesReadInAPrefixedUnit) {
  Figure v{"v", "Minimum exit velocity", "initial swing rate W [rad/s]", "minimum v₀ [m/s]",
           {Series{"", {-0.01, 0, 0.01}, {0.0045, 0.0007, 0.058}, true}}, false, false, false, "", {}};
  Figure t{"t", "maximum tension [N]: CDF", "maximum tension [N]", "fraction of samples ≤ x",
           {Series{"", {0.74851, 0.7491, 0.74968}, {0, 0.5, 1}}}, false, false, false, "", {}};
  Figure u{"u", "Tether tension", "time [h]", "tension [mN]", {Series{"", {0, 1, 2}, {0, 0.031, 0.012}}}, false,
           false, false, "", {}};
  Figure r{"r", "libration amplitude after the stop [rad]: CDF", "libration amplitude after the stop [rad]", "F",
           {Series{"", {0.04562, 0.04568, 0.04574}, {0, 0.5, 1}}}, false, false, false, "", {}};
  for (const auto& [f, words] : std::vector<std::pair<Figure, std::vector<std::string>>>{
           {v, {"initial swing rate W [mrad/s]", "minimum v₀ [mm/s]"}},
           {t, {"maximum tension [mN]", "maximum tension [mN]: CDF"}},
           {u, {"tension [µN]"}},
           {r, {"libration amplitude after the stop [mrad]"}}}) {
    std::string svg;
    dtes::report::figure_geometry(f, &svg);
    const auto texts = dtes::test::svg_texts(svg);
    EXPECT_FALSE(has_exponent(texts)) << f.id;
    for (const auto& w : words) EXPECT_EQ(count(texts, w), 1u) << f.id << ": " << w;
  }
}

// Days beyond PLplot's four digits read in years, the disposal limits with them at their place along the data; an
// equal-scales locus of ±2.8 km keeps one unit on both axes (km) and stays at equal scales.
TEST(FigureStyles, LongDecaysReadInYearsAndALocusKeepsOneUnit) {
  Figure d{"decay", "Decay with a 4 km tether", "time [days]", "altitude [km]",
           {Series{"centre of mass", {0, 15000, 31298}, {1020, 900, 120}}}, false, false, false, "", {}};
  d.markers = {{dtes::report::Marker::Axis::x, 1836.25, "5-year limit"}};
  std::string svg;
  const auto g = dtes::report::figure_geometry(d, &svg);
  auto texts = dtes::test::svg_texts(svg);
  EXPECT_FALSE(has_exponent(texts));
  EXPECT_EQ(count(texts, "time [years]"), 1u);
  ASSERT_EQ(g.polylines.size(), 2u);  // the curve, then the limit
  const double x0 = g.polylines[0][0].first, x1 = g.polylines[0][2].first, xl = g.polylines[1][0].first;
  EXPECT_NEAR((xl - x0) / (x1 - x0), 1836.25 / 31298, 1e-9);
  // The tick labels are years: 0 … 80 in steps of 20 (31 298 days is 85.7 years).
  EXPECT_EQ(count(texts, "80"), 1u);

  Figure locus{"locus", "Subsatellite locus", "x₂ − x_cm [m]", "z₂ − z_cm [m] (toward the Earth)", {}, false, false,
               true, "", {}};
  locus.y_label = "z₂ − z_cm [m]";
  locus.series = {Series{"subsatellite", {0, 2800, 0, -2800}, {0, 1400, 3100, 1400}}};
  svg.clear();
  const auto gl = dtes::report::figure_geometry(locus, &svg);
  texts = dtes::test::svg_texts(svg);
  EXPECT_FALSE(has_exponent(texts));
  EXPECT_EQ(count(texts, "x₂ − x_cm [km]"), 1u);
  EXPECT_EQ(count(texts, "z₂ − z_cm [km]"), 1u);
  EXPECT_EQ(count(texts, "(equal scales)"), 1u);
  // Equal scales: 5.6 km across and 3.1 km up keep their ratio on the page.
  const auto& p = gl.polylines[0];
  EXPECT_NEAR((p[1].first - p[3].first) / (p[2].second - p[0].second), 5600.0 / 3100.0, 1e-4);  // plvpas rounds
}
