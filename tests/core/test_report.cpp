#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dtes/io.hpp"
#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"

using namespace dtes::report;

static Document sample() {
  Document d;
  d.title = "T";
  auto& s = d.add_section("S");
  s.paragraph("hello").note("an assumption");
  s.table(Table{"cap", {"a", "bb"}, {{"1", "2|3"}}});
  s.figure(Figure{"fig1", "Title", "x [s]", "y [N]", {Series{"one", {1, 2, 3}, {1, 4, 9}}}, false, true, false, "", {}});
  return d;
}

TEST(Report, MarkdownHasTableFigureAndNote) {
  auto md = to_markdown(sample());
  EXPECT_NE(md.find("| a   | bb   |"), std::string::npos) << md;
  EXPECT_NE(md.find("2\\|3"), std::string::npos);
  EXPECT_NE(md.find("![Title](figures/fig1.svg)"), std::string::npos);
  EXPECT_NE(md.find("**Assumption.** an assumption"), std::string::npos);
}

TEST(Report, FigureJsonCarriesData) {
  auto j = figures_json(sample());
  ASSERT_EQ(j["figures"].size(), 1u);
  EXPECT_EQ(j["figures"][0]["series"][0]["y"][2].get<double>(), 9.0);
}

TEST(Report, NumFormatting) {
  EXPECT_EQ(num(0.75), "0.75");
  EXPECT_EQ(num(38998.0, 6), "38998");
  // One typography everywhere (issue #15): Unicode minus, m × 10ⁿ, no ASCII e-notation.
  EXPECT_EQ(num(1.25e-7, 3), "1.25 × 10⁻⁷");
  EXPECT_EQ(num(-2.92, 3), "−2.92");
  EXPECT_EQ(num(3.9e7, 2), "3.9 × 10⁷");
  EXPECT_EQ(num(2.93e-261, 3), "2.93 × 10⁻²⁶¹");
  EXPECT_EQ(num(1e-5), "10⁻⁵");
  EXPECT_EQ(num(7078140.0, 8), "7078140");
  EXPECT_EQ(num(-INFINITY), "−∞");
  EXPECT_EQ(num(9.99996e-5, 4), "10⁻⁴");
  // Probabilities below 10⁻¹² carry no meaningful digits.
  EXPECT_EQ(dtes::report::probability(2.93e-261), "< 10⁻¹²");
  EXPECT_EQ(dtes::report::probability(0.25), "0.25");
  EXPECT_EQ(dtes::report::probability(0), "0");
  EXPECT_EQ(dtes::report::count_of(1, "strand"), "1 strand");
  EXPECT_EQ(dtes::report::count_of(2, "strand"), "2 strands");
}

TEST(Report, WritesSvgFiles) {
  auto dir = std::filesystem::temp_directory_path() / "dtes_report_test";
  std::filesystem::remove_all(dir);
  write_report(sample(), dir, "r");
  auto svg = dtes::io::read_file(dir / "figures" / "fig1.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "r.md"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r.json"));
  EXPECT_NE(dtes::io::read_file(dir / "r.html").find("<svg"), std::string::npos);
  std::filesystem::remove_all(dir);
}

// ---- issue #15: legends off the data, markers, warnings, the self-contained HTML report ----

// Data filling the top right corner, where PLplot's inside-top-right legend used to sit on it.
static Figure crowded_figure() {
  Figure f{"crowded", "Crowded", "x [s]", "y [N]", {}, false, false, false, "", {}};
  Series a{"rising to the top right corner", {}, {}}, b{"flat at the top", {}, {}};
  for (int i = 0; i <= 100; ++i) {
    a.x.push_back(i); a.y.push_back(i * i / 100.0);
    b.x.push_back(i); b.y.push_back(100);
  }
  f.series = {a, b};
  f.markers = {{Marker::Axis::x, 90, "t₂ reel stops"}, {Marker::Axis::y, 50, "target"}};
  return f;
}


TEST(ReportFigures, LegendLeavesEveryDataPointAndSegmentVisible) {
  const auto g = figure_geometry(crowded_figure());
  ASSERT_TRUE(g.legend.has_value());
  EXPECT_GT(g.legend->x1 - g.legend->x0, 10);
  EXPECT_GT(g.legend->y1 - g.legend->y0, 10);
  EXPECT_LE(g.legend->x1, g.page_width);  // on the page
  for (const auto& line : g.polylines)
    for (std::size_t i = 0; i < line.size(); ++i)
      EXPECT_FALSE(dtes::test::touches(*g.legend, line[i], line[i + 1 < line.size() ? i + 1 : i]))
          << "data at (" << line[i].first << ", " << line[i].second << ") under the legend";
  // The top right data point is drawn inside the frame, at its corner region.
  EXPECT_GT(g.polylines[0].back().first, g.plot.x0 + 0.9 * (g.plot.x1 - g.plot.x0));
}

TEST(ReportFigures, MarkersAreDrawnAcrossTheFrameAndNamedInTheLegend) {
  std::string svg;
  const auto g = figure_geometry(crowded_figure(), &svg);
  ASSERT_EQ(g.polylines.size(), 4u);  // two series, two markers
  const auto& vertical = g.polylines[2];
  EXPECT_NEAR(vertical[0].first, vertical[1].first, 1e-9);
  EXPECT_NEAR(vertical[0].second, g.plot.y0, 1e-6);
  EXPECT_NEAR(vertical[1].second, g.plot.y1, 1e-6);
  auto j = figures_json([] { Document d; d.add_section("S").figure(crowded_figure()); return d; }());
  EXPECT_EQ(j["figures"][0]["markers"][0]["label"], "t₂ reel stops");
  EXPECT_EQ(j["figures"][0]["markers"][1]["axis"], "y");
}

TEST(ReportFigures, LogAxisSpanningLessThanADecadeStillGetsTwoLabelledDecades) {
  Figure f{"narrow", "Narrow", "x", "y", {Series{"", {2, 3, 5}, {20, 30, 50}}}, false, true, false, "", {}};
  std::string svg;
  figure_geometry(f, &svg);
  // The y axis is widened to 10…100: both decade labels are drawn (PLplot writes "10" and the exponent as glyph
  // entities).
  std::size_t tens = 0;
  for (auto p = svg.find("&#x31;&#x30;"); p != std::string::npos; p = svg.find("&#x31;&#x30;", p + 1)) ++tens;
  EXPECT_GE(tens, 2u);
}

TEST(Report, WarningsComeFirstInEveryFormat) {
  Document d = sample();
  d.warnings.push_back({"mission_outlives_orbit", "the mission lasts 365 days but the orbit decays after 200 days",
                        "/lifetime"});
  const auto md = to_markdown(d);
  EXPECT_LT(md.find("## Warnings"), md.find("## S"));
  EXPECT_NE(md.find("**mission_outlives_orbit** (`/lifetime`)"), std::string::npos);
  const auto txt = to_text(d);
  EXPECT_LT(txt.find("WARNINGS"), txt.find("1. S"));
  EXPECT_EQ(figures_json(d)["warnings"][0]["path"], "/lifetime");
  EXPECT_EQ(to_markdown(sample()).find("Warnings"), std::string::npos);  // none: no section
}

TEST(Report, HtmlIsSelfContainedWithEveryFigureInline) {
  Document d = sample();
  d.warnings.push_back({"w", "a <warning> & more", "/x"});
  d.sections[0].paragraph("list:\n\n- `code` item\n- **bold** item");
  const auto html = to_html(d, [](const Figure& f) { return figure_svg(f); });
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<figure id=\"fig-fig1\">\n<svg"), std::string::npos);  // inline, without the XML prolog
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("http://", html.find("<body>")) , html.find("http://www.w3.org", html.find("<body>")));
  EXPECT_NE(html.find("a &lt;warning&gt; &amp; more"), std::string::npos);
  EXPECT_NE(html.find("<li><code>code</code> item</li>"), std::string::npos);
  EXPECT_NE(html.find("<td>2|3</td>"), std::string::npos);
  EXPECT_LT(html.find("id=\"warnings\""), html.find("<h2>S</h2>"));
  // Balanced: every opened section and figure is closed.
  auto count = [&](const std::string& s) { std::size_t n = 0; for (auto p = html.find(s); p != std::string::npos; p = html.find(s, p + 1)) ++n; return n; };
  EXPECT_EQ(count("<section"), count("</section>"));
  EXPECT_EQ(count("<figure"), count("</figure>"));
  EXPECT_EQ(count("<svg"), count("</svg>"));
}

// A compliance matrix reads at a glance: a cell that is a verdict alone is shaded by it, the word kept; a cell that
// merely mentions one is not.
TEST(Report, HtmlShadesVerdictCells) {
  Document d;
  d.title = "T";
  Table t;
  t.header = {"rule", "verdict"};
  t.rows = {{"FCC", "PASS"}, {"ISO", "FAIL"}, {"deployment", "marginal: slack events (marginal)"},
            {"deployment", "nominal"}, {"note", "PASS or FAIL per rule"}};
  d.add_section("S").table(std::move(t));
  const auto html = to_html(d, [](const Figure& f) { return figure_svg(f); });
  EXPECT_NE(html.find("<td class=\"pass\">PASS</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"fail\">FAIL</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"marginal\">marginal: slack events (marginal)</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"pass\">nominal</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>PASS or FAIL per rule</td>"), std::string::npos);
  EXPECT_NE(html.find("td.fail{"), std::string::npos);  // the style that shades them is in the page
}

TEST(Report, TextKeepsBulletsAsAListAndDropsMarkdownEmphasis) {
  // Issue #25 item 9: the text report ran the Assumptions bullets into one paragraph.
  Document d;
  d.title = "T";
  d.add_section("Assumptions").paragraph(
      "Every model choice, with its source:\n\n- **Deployment**: first\n  continued\n- **Debris**: second\n\nAfter.");
  const auto txt = to_text(d);
  EXPECT_NE(txt.find("Every model choice, with its source:\n\n- Deployment: first continued\n- Debris: second\n\nAfter.\n"),
            std::string::npos)
      << txt;
  EXPECT_EQ(txt.find("**"), std::string::npos);
  // A long bullet wraps with a hanging indent under its text, within 100 columns.
  Document l;
  l.title = "L";
  l.add_section("S").paragraph("- " + std::string(60, 'a') + " " + std::string(60, 'b'));
  EXPECT_NE(to_text(l).find("- " + std::string(60, 'a') + "\n  " + std::string(60, 'b') + "\n"), std::string::npos)
      << to_text(l);
}

TEST(Report, CommandTextNamesNoFigureFileItDoesNotWrite) {
  // Issue #25 item 9: `dtes deploy` printed "-> figures/ID.svg" for figures only `dtes report` writes.
  EXPECT_NE(to_text(sample()).find("-> figures/fig1.svg"), std::string::npos);
  const auto stdout_text = to_text(sample(), false);
  EXPECT_EQ(stdout_text.find("figures/"), std::string::npos) << stdout_text;
  EXPECT_NE(stdout_text.find("[Figure fig1: Title (drawn by dtes report)]"), std::string::npos) << stdout_text;
}
