// Figures checked by a machine (issue #25 item 8): every committed figure under reports/ and figures rendered here
// from the cases a first real mission tripped on pass tests/support/svg_figure_check.hpp's checks — no text off the
// page or across the frame, no reference line on the frame, no numbers where an axis should name categories, no raw
// JSON key in a title or axis label.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include "dtes/io.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"
#include "svg_figure_check.hpp"

using dtes::report::Figure;
using dtes::report::Marker;
using dtes::report::Series;
using dtes::test::figure_problems;
using dtes::test::parse_svg_figure;

namespace {

std::string problems_text(const std::vector<std::string>& problems) {
  std::string out;
  for (const auto& p : problems) out += "\n  " + p;
  return out;
}

// The survival-vs-knots figure of a CubeSat pair: per-period model reaching the target at n = 1 (the design), the
// curves computed to 2.5 × 10⁴ knots, best survival 2.5 %.
Figure survival_vs_knots() {
  Figure f{"survivability_vs_knots", "Mission survival vs number of knots", "knots n", "mission survival", {},
           true, false, false, "", {}};
  Series acc{"accumulating cuts", {}, {}}, per{"per-period model", {}, {}};
  for (double n = 1; n <= 25000; n *= 1.5) {
    acc.x.push_back(n);
    acc.y.push_back(0.025 * std::exp(-std::pow(std::log10(n) - 2, 2)));
    per.x.push_back(n);
    per.y.push_back(0.02 * std::exp(-std::pow(std::log10(n) - 2.5, 2)));
  }
  f.series = {acc, per};
  f.markers = {{Marker::Axis::y, 0.9, "target 90 %"},
               {Marker::Axis::x, 1, "design: n = 1"},
               {Marker::Axis::x, 1, "per-period model reaches target: n = 1"}};
  return f;
}

}  // namespace

TEST(FigureChecks, TheCheckerFindsEachKindOfProblem) {
  // A marker at the lower end of a decade-rounded axis sits on the frame; a long title and y label leave the page; a
  // raw column key in the title; integer ticks under a category label.
  const std::string on_frame = R"svg(<svg viewBox="0 0 1000 560"><g transform="matrix(1 0 0 -1 0 560)">
    <polyline stroke-width="1" stroke="#000000" points="100,80 800,80"/>
    <polyline stroke-width="1" stroke="#000000" points="100,490 800,490"/>
    <polyline stroke-width="1" stroke="#000000" points="100,80 100,490"/>
    <polyline stroke-width="1" stroke="#000000" points="800,80 800,490"/>
    <polyline stroke-width="1" stroke="#3C3C3C" points="100,80 100,490"/>
    <text font-size="28" transform="matrix(1 0 0 -1 150 530)" text-anchor="middle" x="0" y="0">&#x6c;&#x69;&#x66;&#x65;&#x74;&#x69;&#x6d;&#x65;&#x2e;&#x6c;&#x69;&#x66;&#x65;&#x74;&#x69;&#x6d;&#x65;&#x5f;&#x64;&#x61;&#x79;&#x73; &#x76;&#x73; &#x61; &#x76;&#x65;&#x72;&#x79; &#x6c;&#x6f;&#x6e;&#x67; &#x74;&#x69;&#x74;&#x6c;&#x65; &#x72;&#x75;&#x6e;&#x6e;&#x69;&#x6e;&#x67; &#x6f;&#x66;&#x66;</text>
    <text font-size="28" transform="matrix(1 0 0 -1 90 200)" text-anchor="end" x="0" y="0">&#x32;</text>
    <text font-size="28" transform="matrix(1 0 0 -1 90 300)" text-anchor="end" x="0" y="0">&#x34;</text>
    <text font-size="28" transform="matrix(0 1 1 0 30 285)" text-anchor="middle" x="0" y="0">&#x69;&#x6e;&#x70;&#x75;&#x74;</text>
  </g></svg>)svg";
  const auto p = figure_problems(parse_svg_figure(on_frame), "made-up");
  const std::string all = problems_text(p);
  EXPECT_NE(all.find("line is drawn on the frame"), std::string::npos) << all;
  EXPECT_NE(all.find("runs off the page"), std::string::npos) << all;
  EXPECT_NE(all.find("raw JSON key"), std::string::npos) << all;
  EXPECT_NE(all.find("numeric ticks where its categories' names belong"), std::string::npos) << all;
  EXPECT_TRUE(dtes::test::looks_like_json_key("Sensitivity of lifetime.lifetime_days"));
  EXPECT_TRUE(dtes::test::looks_like_json_key("/tether/diameter_m"));
  EXPECT_FALSE(dtes::test::looks_like_json_key("lethal diameter d_c = 0.033 mm"));
  EXPECT_FALSE(dtes::test::looks_like_json_key("F(≥d) × k_geom [m⁻² yr⁻¹]"));
}

// The cases of the issue, rendered: the design and the per-period sizing answer at n = 1 are one line inside the
// frame, the axis ends near the data's 2.5 × 10⁴ (not at 10⁵), and the few-percent survival is not hidden.
TEST(FigureChecks, SurvivalVsKnotsOfACubeSatPairPasses) {
  Figure f = survival_vs_knots();
  std::string svg;
  const auto g = dtes::report::figure_geometry(f, &svg);
  EXPECT_EQ(figure_problems(parse_svg_figure(svg), f.id), std::vector<std::string>{}) << problems_text(
      figure_problems(parse_svg_figure(svg), f.id));
  ASSERT_EQ(g.polylines.size(), 4u);  // two curves, the target, one line for design and sizing answer
  const auto& vertical = g.polylines[3];
  EXPECT_GT(vertical[0].first, g.plot.x0 + 5);  // n = 1 is inside the frame, not on its left edge
  // The last curve point (n ≈ 1.9 × 10⁴) lies within 10 % of the frame's right edge (an axis to 10⁵ put it at 88 %).
  EXPECT_GT(g.polylines[0].back().first, g.plot.x1 - 0.1 * (g.plot.x1 - g.plot.x0));
  const auto j = dtes::report::figures_json([&] {
    dtes::report::Document d;
    d.add_section("S").figure(f);
    return d;
  }());
  EXPECT_EQ(j["figures"][0]["markers"].size(), 3u);  // the document keeps every marker; only the drawing merges them
  EXPECT_NE(svg.find("&#x3b;&#x20;&#x70;&#x65;&#x72;"), std::string::npos);  // "; per" joins the two names
}

// A carpet plot's long title and y label fit the page; a diameter axis in metres reads in millimetres.
TEST(FigureChecks, LongLabelsFitAndSmallLengthsReadInMillimetres) {
  Figure f{"sweep_10", "mission survival, accumulating-cut model vs tether diameter D [m]", "tether diameter D [m]",
           "mission survival, accumulating-cut model", {}, false, true, false, "", {}};
  f.series = {Series{"deployed tether length [m] = 10000", {1e-4, 2e-4, 3e-4, 5e-4}, {0.1, 0.3, 0.45, 0.6}},
              Series{"deployed tether length [m] = 50000", {1e-4, 2e-4, 3e-4, 5e-4}, {4e-7, 1e-3, 1e-2, 6e-2}}};
  f.markers = {{Marker::Axis::x, 1e-4, "design: 10⁻⁴ m"}};
  std::string svg;
  dtes::report::figure_geometry(f, &svg);
  const auto fig = parse_svg_figure(svg);
  EXPECT_EQ(figure_problems(fig, f.id), std::vector<std::string>{}) << problems_text(figure_problems(fig, f.id));
  bool mm = false;
  bool title_mm = false;
  for (const auto& t : fig.texts) {
    mm = mm || t.text == "tether diameter D [mm]";
    title_mm = title_mm || t.text == "mission survival, accumulating-cut model vs tether diameter D [mm]";
  }
  EXPECT_TRUE(mm);
  EXPECT_TRUE(title_mm);
  for (const auto& t : fig.texts) EXPECT_EQ(t.text.find("x10"), std::string::npos) << t.text;  // no "(x10⁻⁴)"
}

// A log axis over a survival of 10⁻²²⁴ at one knot (the baseline's 95 % environment) to 0.9: drawn over
// kMaxLogDecades (12) below the top, not 230 decades whose labels were one black smear; the curve leaves the frame.
TEST(FigureChecks, ALogAxisSpansAtMostTwelveDecades) {
  Figure f{"survivability_vs_knots", "Mission survival vs number of knots", "knots n", "mission survival", {},
           true, true, false, "", {}};
  Series s{"accumulating cuts", {}, {}};
  for (double n = 1; n <= 1e6; n *= 1.3) {
    s.x.push_back(n);
    s.y.push_back(std::pow(10.0, -224.0 * std::exp(-std::log10(n))));  // 1e-224 at n = 1, → 1 at large n
  }
  f.series = {s};
  f.markers = {{Marker::Axis::y, 0.9, "target 90 %"}};
  // The y axis's decade labels: how many, and the lowest exponent.
  auto y_decades = [](const dtes::test::SvgFigure& fig) {
    int lowest = 0, labels = 0;
    for (const auto& t : fig.texts)
      if (t.x1() < fig.fx0 && !t.vertical && t.text.rfind("10^", 0) == 0) {
        ++labels;
        lowest = std::min(lowest, std::atoi(t.text.c_str() + 3));
      }
    return std::pair{labels, lowest};
  };
  std::string svg;
  const auto g = dtes::report::figure_geometry(f, &svg);
  const auto fig = parse_svg_figure(svg);
  EXPECT_EQ(figure_problems(fig, f.id), std::vector<std::string>{}) << problems_text(figure_problems(fig, f.id));
  const auto [labels, lowest] = y_decades(fig);
  EXPECT_LE(labels, 14);  // 10⁰ … 10⁻¹² and at most one more for the margin
  EXPECT_GE(lowest, -13);
  EXPECT_LE(lowest, -11);  // and the axis does go down the twelve decades
  // A figure may ask for fewer (the survival-vs-knots figure: 8).
  f.log_decades = 8;
  std::string svg8;
  dtes::report::figure_geometry(f, &svg8);
  const auto [labels8, lowest8] = y_decades(parse_svg_figure(svg8));
  EXPECT_LE(labels8, 10);
  EXPECT_GE(lowest8, -9);
  EXPECT_LE(lowest8, -7);
  // The curve runs off the frame's bottom rather than being squeezed into it: some of its points lie below.
  ASSERT_FALSE(g.polylines.empty());
  EXPECT_TRUE(std::any_of(g.polylines[0].begin(), g.polylines[0].end(),
                          [&](const auto& p) { return p.second < g.plot.y0; }) ||
              g.polylines[0].front().first > g.plot.x0 + 1);
  EXPECT_EQ(dtes::report::kMaxLogDecades, 12);
}

// A log axis over one decade between two (a cut rate per size decade from 3 mm to 3 cm, 2 × 10⁻⁵ to 8 × 10⁻⁴ a day)
// showed one label on each axis: it is widened to whole decades, two or more labelled on each.
TEST(FigureChecks, ALogAxisShowsAtLeastTwoLabelledDecades) {
  Figure f{"debris_cuts_by_source", "Cut rate by source and particle size", "particle diameter, decade centre [m]",
           "cuts per strand per day in the decade", {}, true, true, false, "", {}};
  f.series = {Series{"Kessler NASA-90/91 debris", {3.16e-3, 1e-2, 3.16e-2}, {8e-4, 1.2e-4, 2e-5}}};
  std::string svg;
  dtes::report::figure_geometry(f, &svg);
  const auto fig = parse_svg_figure(svg);
  int x_labels = 0, y_labels = 0;
  for (const auto& t : fig.texts) {
    if (t.vertical || t.text.rfind("10^", 0) != 0) continue;
    if (t.y1() < fig.fy0) ++x_labels;
    else if (t.x1() < fig.fx0) ++y_labels;
  }
  EXPECT_GE(x_labels, 2);
  EXPECT_GE(y_labels, 2);
  EXPECT_EQ(figure_problems(fig, f.id), std::vector<std::string>{}) << problems_text(figure_problems(fig, f.id));
}

// A tornado's frame beside its input names is narrow (about 390 units): PLplot's 0.2 interval over −1 … 0.1 wrote
// "−1.0−0.8−0.6−0.4−0.2 0.0" as one string; the interval is widened until the labels stand apart.
TEST(FigureChecks, TickLabelsOnANarrowFrameStandApart) {
  Figure f{"tornado_4", "Sensitivity of mission survival, per-period model", "Spearman rank correlation with the result",
           "", {}, false, false, false, "", {}};
  f.y_names = {{4, "debris: flux scale"}, {3, "tether diameter D [m]"}, {2, "lifetime atmosphere: f107 [sfu]"},
               {1, "lifetime: drag coefficient tether"}};
  // The legend of the committed figure (its width sets the page's, and PLplot's character height with it).
  f.series = {Series{"ρ = −0.0102 (within noise)", {-0.0102, 0.0}, {1, 1}},
              Series{"ρ = −0.0479 (within noise)", {-0.0479, 0.0}, {2, 2}}, Series{"ρ = 0.111", {0.0, 0.111}, {3, 3}},
              Series{"ρ = −0.998", {-0.998, 0.0}, {4, 4}}};
  f.markers = {{Marker::Axis::x, 0, "ρ = 0"}};
  f.bands = {{"noise: |ρ| < 0.098 (independent, 95 %)", {-0.098, 0.098}, {0.5, 0.5}, {4.5, 4.5}, 7}};
  std::string svg;
  dtes::report::figure_geometry(f, &svg);
  const auto fig = parse_svg_figure(svg);
  std::vector<std::string> ticks;
  for (const auto& t : fig.texts)
    if (!t.vertical && t.y1() < fig.fy0 && dtes::test::is_plain_number(t.text)) ticks.push_back(t.text);
  EXPECT_GE(ticks.size(), 2u);
  EXPECT_EQ(figure_problems(fig, f.id), std::vector<std::string>{}) << problems_text(figure_problems(fig, f.id));
}

// Every figure the committed reports hold (scripts/regenerate-reports writes them), without exception.
TEST(FigureChecks, EveryCommittedReportFigurePasses) {
  namespace fs = std::filesystem;
  const fs::path reports = fs::path(DTES_SOURCE_DIR) / "reports";
  ASSERT_TRUE(fs::exists(reports));
  std::size_t checked = 0;
  std::string failures;
  for (const auto& e : fs::recursive_directory_iterator(reports)) {
    if (e.path().extension() != ".svg") continue;
    const std::string name = fs::relative(e.path(), reports).string();
    failures += problems_text(figure_problems(parse_svg_figure(dtes::io::read_file(e.path())), name));
    ++checked;
  }
  EXPECT_GT(checked, 50u);
  EXPECT_EQ(failures, "") << "run scripts/regenerate-reports after a render change";
}
