// The dispersion report's success figure (issue #25 items 7-8): a probability of exactly 0 or 1 (a criterion every
// sample meets, or none does) and its Wilson interval stand off the frame, on an axis spanning 0 to 1 whatever the
// data (its ends drawn as reference lines) and with each criterion half a row from the top and bottom edges; the
// drawn figure passes the figure checks (tests/support/svg_figure_check.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "dtes/report_svg.hpp"
#include "svg_figure_check.hpp"
#include "sweep_figures.hpp"

namespace {

// Wilson's 95 % score interval for k successes in n (the summary's wilson95_low/high).
std::pair<double, double> wilson95(double k, double n) {
  const double z = 1.959963984540054, p = k / n, d = 1 + z * z / n;
  const double mid = (p + z * z / (2 * n)) / d, half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
  return {std::max(0.0, mid - half), std::min(1.0, mid + half)};
}

nlohmann::json success_of(double k, double n) {
  const auto [lo, hi] = wilson95(k, n);
  return {{"probability", k / n}, {"wilson95_low", lo}, {"wilson95_high", hi},
          {"successes", static_cast<std::size_t>(k)}, {"n", static_cast<std::size_t>(n)}};
}

}  // namespace

TEST(SuccessFigure, ProbabilitiesOfZeroAndOneStandOffTheFrame) {
  // 400 samples: every deployment stable (P = 1, interval 0.9905–1), no sample survives (P = 0, 0–0.0095).
  nlohmann::json s = {{"success_criteria", "stable_deployment survival.accumulating>=0.9"}};
  s["groups"] = nlohmann::json::array({{{"grid", nlohmann::json::object()},
                                        {"success",
                                         {{"success.stable_deployment", success_of(400, 400)},
                                          {"success.survival", success_of(0, 400)},
                                          {"success.all", success_of(0, 400)}}}}});
  const auto f = dtes::cli::detail::success_figure(s);
  ASSERT_TRUE(f.has_value());
  EXPECT_NEAR(s["groups"][0]["success"]["success.stable_deployment"]["wilson95_low"].get<double>(), 0.990488, 1e-6);
  // The probability axis's ends are drawn (so the axis spans 0 to 1 whatever the data, with the renderer's margin).
  ASSERT_EQ(f->markers.size(), 2u);
  EXPECT_EQ(f->markers[0].value, 0.0);
  EXPECT_EQ(f->markers[1].value, 1.0);

  std::string svg;
  const dtes::report::FigureGeometry g = dtes::report::figure_geometry(*f, &svg);
  const double width = g.plot.x1 - g.plot.x0, height = g.plot.y1 - g.plot.y0;
  // The series' points and interval ends come first, the two reference lines (frame top to bottom) last.
  ASSERT_GT(g.polylines.size(), f->markers.size());
  const std::size_t data_lines = g.polylines.size() - f->markers.size();
  for (std::size_t k = data_lines; k < g.polylines.size(); ++k)
    for (const auto& [x, y] : g.polylines[k]) EXPECT_GT(std::min(x - g.plot.x0, g.plot.x1 - x), 0.035 * width) << x;
  std::size_t points = 0;
  for (std::size_t k = 0; k < data_lines; ++k)
    for (const auto& [x, y] : g.polylines[k]) {
      ++points;
      // The axis's 4 % margin beyond 0 and 1 (0.04 of −0.04…1.04) from the left and right edges; half a row of
      // three (1/6 of the height) from the top and bottom.
      EXPECT_GT(x - g.plot.x0, 0.035 * width) << x;
      EXPECT_GT(g.plot.x1 - x, 0.035 * width) << x;
      EXPECT_GT(y - g.plot.y0, 0.15 * height) << y;
      EXPECT_GT(g.plot.y1 - y, 0.15 * height) << y;
    }
  EXPECT_GE(points, 3u);
  EXPECT_EQ(dtes::test::figure_problems(dtes::test::parse_svg_figure(svg), "success_1.svg"), std::vector<std::string>{});
}

// A Wilson interval at P = 0 or 1 (0.0095 wide over 400 samples) was shorter than the point's glyph and hidden under
// it. Each interval's ends are now capped, the caps drawn after (over) the points and reaching beyond the glyph; the
// caps stand at the Wilson interval's ends, on the point's row.
TEST(SuccessFigure, WilsonIntervalsShowTheirEndsBeyondThePoints) {
  nlohmann::json s = {{"success_criteria", "stable_deployment survival.accumulating>=0.9 compliance"}};
  s["groups"] = nlohmann::json::array({{{"grid", nlohmann::json::object()},
                                        {"success",
                                         {{"success.stable_deployment", success_of(400, 400)},
                                          {"success.survival", success_of(0, 400)},
                                          {"success.compliance", success_of(203, 400)}}}}});
  const auto f = dtes::cli::detail::success_figure(s);
  ASSERT_TRUE(f.has_value());
  std::string svg;
  const auto g = dtes::report::figure_geometry(*f, &svg);
  // Page x of probability 0 and 1: the two reference lines, drawn last.
  ASSERT_GE(g.polylines.size(), 2u);
  const double x0 = g.polylines[g.polylines.size() - 2][0].first, x1 = g.polylines.back()[0].first;
  auto probability_at = [&](double x) { return (x - x0) / (x1 - x0); };
  auto row_at = [&](double y) {  // rows 3 (top) to 1 on an axis from 0.5 to 3.5
    return 0.5 + (y - g.plot.y0) / (g.plot.y1 - g.plot.y0) * 3;
  };
  // The point glyph's radius: half its DejaVu Sans advance (0.873 em) at the size drawn.
  double glyph_radius = 0;
  for (const auto& t : dtes::test::parse_svg_figure(svg).texts)
    if (t.text == "●") glyph_radius = std::max(glyph_radius, 0.5 * 0.873 * t.size);
  ASSERT_GT(glyph_radius, 0);
  ASSERT_EQ(g.caps.size(), 6u);  // two per criterion, in the rows' order (top down)
  const std::vector<std::pair<double, double>> expected = {wilson95(400, 400), wilson95(0, 400), wilson95(203, 400)};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t end = 0; end < 2; ++end) {
      const auto& [a, b] = g.caps[2 * r + end];
      SCOPED_TRACE("row " + std::to_string(r) + " end " + std::to_string(end));
      EXPECT_NEAR(a.first, b.first, 1e-9);  // across the horizontal interval
      EXPECT_NEAR(probability_at(a.first), end == 0 ? expected[r].first : expected[r].second, 1e-9);
      EXPECT_NEAR(row_at(0.5 * (a.second + b.second)), 3.0 - static_cast<double>(r), 1e-9);
      EXPECT_GT(0.5 * std::abs(b.second - a.second), 1.5 * glyph_radius);  // beyond the point's glyph
    }
  EXPECT_NEAR(probability_at(g.caps[0].first.first), 0.990488, 1e-6);  // P = 1's interval: 0.9905 to 1
  EXPECT_NEAR(probability_at(g.caps[3].first.first), 0.009512, 1e-6);  // P = 0's: 0 to 0.0095
  // Over the points: the six caps are lines drawn after the points' three glyphs in the svg (blue, across the rows;
  // the legend's glyph comes later).
  std::size_t last_glyph = 0;
  for (int k = 0; k < 3; ++k) {
    last_glyph = svg.find("&#x25cf;", last_glyph + 1);
    ASSERT_NE(last_glyph, std::string::npos);
  }
  const auto after = dtes::test::parse_svg_figure("<svg viewBox=\"0 0 1 1\">" + svg.substr(last_glyph));
  std::size_t caps_after = 0;
  for (const auto& l : after.lines)
    caps_after += l.stroke == "#1F77B4" && l.points.size() == 2 && std::abs(l.points[0].first - l.points[1].first) < 0.01 &&
                  std::abs(l.points[0].second - l.points[1].second) > 3 * glyph_radius;
  EXPECT_EQ(caps_after, 6u);
  EXPECT_EQ(dtes::test::figure_problems(dtes::test::parse_svg_figure(svg), "success_1.svg"), std::vector<std::string>{});
}

// The tornado: bars by |ρ| from the bottom up, inputs named on the axis, and the legend's entries in the bars' order
// from the top down (the largest |ρ| first), each saying whether it lies within the independence band.
TEST(TornadoFigure, LegendStandsInTheBarsOrder) {
  nlohmann::json s;
  s["groups"] = nlohmann::json::array({{{"grid", nlohmann::json::object()},
                                        {"sensitivity", {{"survivability.tether_mass_kg",
                                                          {{"/tether/diameter_m", 0.97},
                                                           {"/debris/flux_scale", -0.02},
                                                           {"/tether/knots", -0.4}}}}},
                                        {"columns", {{"survivability.tether_mass_kg", {{"n", 101}}}}}}});
  const auto figures = dtes::cli::detail::tornado_figures(s, {"survivability.tether_mass_kg"});
  ASSERT_EQ(figures.size(), 1u);
  const auto& f = figures[0];
  ASSERT_EQ(f.series.size(), 3u);
  EXPECT_EQ(f.series[0].name, "ρ = 0.97");  // the top bar (y = 3) first
  EXPECT_EQ(f.series[1].name, "ρ = −0.4");
  EXPECT_EQ(f.series[2].name, "ρ = −0.02 (within noise)");  // |ρ| < 1.96/√100 = 0.196
  for (std::size_t k = 1; k < f.series.size(); ++k) EXPECT_GT(f.series[k - 1].y[0], f.series[k].y[0]);
  EXPECT_NE(f.caption.find("inside it (no evidence of an influence): `/debris/flux_scale`"), std::string::npos)
      << f.caption;
  std::string svg;
  dtes::report::figure_geometry(f, &svg);
  EXPECT_EQ(dtes::test::figure_problems(dtes::test::parse_svg_figure(svg), f.id), std::vector<std::string>{});
}

// A lifetime criterion is named in the days it is given in, and in years from two years on, as the lifetime axes
// read (report::shown_unit): "lifetime ≥ 3650 days" alone left the reader to divide by 365.25.
TEST(SuccessFigure, ALifetimeCriterionOfYearsSaysItsYears) {
  auto names_of = [](const std::string& criteria) {
    nlohmann::json s = {{"success_criteria", criteria}};
    s["groups"] = nlohmann::json::array({{{"grid", nlohmann::json::object()},
                                          {"success", {{"success.lifetime", success_of(10, 40)},
                                                       {"success.all", success_of(10, 40)}}}}});
    const auto f = dtes::cli::detail::success_figure(s);
    std::vector<std::string> names;
    if (f) for (const auto& [y, name] : f->y_names) names.push_back(name);
    return names;
  };
  const auto years = names_of("lifetime_days>=3650");
  EXPECT_NE(std::find(years.begin(), years.end(), "lifetime ≥ 3650 days (9.993 years)"), years.end())
      << ::testing::PrintToString(years);
  const auto days = names_of("lifetime_days>=100");
  EXPECT_NE(std::find(days.begin(), days.end(), "lifetime ≥ 100 days"), days.end()) << ::testing::PrintToString(days);
}
