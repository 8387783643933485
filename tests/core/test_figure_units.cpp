// The units a figure is drawn in and the texts that name them: a multi-year orbit lifetime reads in years (the data,
// the report's JSON and the CSV keep days), lengths in km or mm, and the Markdown's alt text and the text report's
// figure line say the unit the figure's axis shows (they said the CSV's: "deployed tether length [m]" over an axis
// in km).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "dtes/io.hpp"
#include "dtes/report.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"

using namespace dtes::report;

namespace {

constexpr double kDaysPerYear = 365.25;

// A trade study's carpet: the lifetime in days (5 400 at 10 km) against the length in metres.
Figure lifetime_carpet() {
  Figure f{"sweep_11", "orbit lifetime [days] vs deployed tether length [m]", "deployed tether length [m]",
           "orbit lifetime [days]", {}, false, false, false, "", {}};
  f.series = {Series{"tether diameter D = 0.1 mm", {1e4, 2e4, 3e4, 5e4}, {5400, 3250, 2470, 1750}},
              Series{"tether diameter D = 0.5 mm", {1e4, 2e4, 3e4, 5e4}, {1970, 1270, 1010, 800}}};
  f.markers = {{Marker::Axis::x, 2e4, "design: 20 km"}};
  return f;
}

// A dispersion's CDF of the tension, 0.4–1.8 mN: in newtons PLplot would write "(x10⁻³)", so it is drawn in mN.
Figure tension_cdf() {
  Figure f{"distribution_1", "maximum tension [N]: CDF", "maximum tension [N]", "fraction of samples ≤ x", {}, false,
           false, false, "", {}};
  f.series = {Series{"empirical CDF", {4e-4, 9e-4, 1.8e-3}, {0, 0.5, 1}}};
  return f;
}

bool has(const std::vector<std::string>& texts, const std::string& s) {
  return std::find(texts.begin(), texts.end(), s) != texts.end();
}

}  // namespace

TEST(FigureUnits, MultiYearDaysReadInYearsLengthsInKilometresOrMillimetres) {
  const auto years = shown_unit("orbit lifetime [days]", false, {800, 5400});
  ASSERT_TRUE(years.has_value());
  EXPECT_EQ(years->unit, "years");
  EXPECT_DOUBLE_EQ(years->factor, 1 / kDaysPerYear);
  // Under two years the days stay, on a log axis too, and so does a label whose unit is not last; a log axis that
  // reaches two years (lifetime vs tether length, 30 days to 137 years on the baseline) is in years like a linear one.
  EXPECT_FALSE(shown_unit("orbit lifetime [days]", false, {100, 730}).has_value());
  EXPECT_TRUE(shown_unit("orbit lifetime [days]", false, {100, 731}).has_value());
  EXPECT_FALSE(shown_unit("orbit lifetime [days]", true, {1, 730}).has_value());
  const auto log_years = shown_unit("orbit lifetime [days]", true, {30, 50000});
  ASSERT_TRUE(log_years.has_value());
  EXPECT_EQ(log_years->unit, "years");
  EXPECT_DOUBLE_EQ(log_years->factor, 1 / 365.25);
  EXPECT_FALSE(shown_unit("time [days] (after the stop)", false, {100, 30000}).has_value());
  const auto km = shown_unit("deployed tether length [m]", false, {1e4, 5e4});
  ASSERT_TRUE(km.has_value());
  EXPECT_EQ(km->unit, "km");
  EXPECT_DOUBLE_EQ(km->factor, 1e-3);
  const auto mm = shown_unit("tether diameter D [m]", false, {1e-4, 5e-4});
  ASSERT_TRUE(mm.has_value());
  EXPECT_EQ(mm->unit, "mm");
  EXPECT_FALSE(shown_unit("maximum tension [N]", false, {1e4, 5e4}).has_value());
  EXPECT_EQ(label_in_unit("orbit lifetime [days]", "years"), "orbit lifetime [years]");
  EXPECT_EQ(label_in_unit("cuts per strand per day", "years"), "cuts per strand per day");
}

// Item: the carpet plotted "5000" days on its axis. It is drawn in years (5 400 d = 14.78 years), its title and
// axis label saying so; the figure's own data and the report's JSON keep days.
TEST(FigureUnits, ALifetimeCarpetIsDrawnInYearsItsDataKeptInDays) {
  const Figure given = lifetime_carpet();
  const Figure drawn = figure_as_drawn(given);
  EXPECT_EQ(drawn.y_label, "orbit lifetime [years]");
  EXPECT_EQ(drawn.x_label, "deployed tether length [km]");
  EXPECT_EQ(drawn.title, "orbit lifetime [years] vs deployed tether length [km]");
  EXPECT_DOUBLE_EQ(drawn.series[0].y[0], 5400 / kDaysPerYear);
  EXPECT_NEAR(drawn.series[0].y[0], 14.784, 1e-3);
  EXPECT_DOUBLE_EQ(drawn.series[1].y[3], 800 / kDaysPerYear);
  EXPECT_DOUBLE_EQ(drawn.series[0].x[3], 50);
  EXPECT_DOUBLE_EQ(drawn.markers[0].value, 20);  // the design line moves with its axis
  std::string svg;
  figure_geometry(given, &svg);
  const auto texts = dtes::test::svg_texts(svg);
  EXPECT_TRUE(has(texts, "orbit lifetime [years]"));
  EXPECT_TRUE(has(texts, "14"));     // a tick at 14 years
  EXPECT_FALSE(has(texts, "5000"));  // no tick in days
  Document d;
  d.add_section("S").figure(given);
  const auto j = figures_json(d)["figures"][0];
  EXPECT_EQ(j["y_label"], "orbit lifetime [days]");
  EXPECT_EQ(j["series"][0]["y"][0].get<double>(), 5400);
}

// A map's colour bar and the title naming it read in years too, its levels nice numbers of years.
TEST(FigureUnits, AMapsColourBarOfLifetimesReadsInYears) {
  Figure f;
  f.id = "sweep_map_6";
  f.title = "Map: orbit lifetime [days]";
  f.x_label = "deployed tether length [m]";
  f.y_label = "tether diameter D [m]";
  ContourField c;
  c.x = {1e4, 2e4, 3e4, 5e4};
  c.y = {1e-4, 2e-4, 3e-4, 5e-4};
  for (double x : c.x) {
    c.z.emplace_back();
    for (double y : c.y) c.z.back().push_back(5.4e3 * 1e4 / x * std::pow(1e-4 / y, 0.6));
  }
  c.z_label = "orbit lifetime [days]";
  f.contour = c;
  const Figure drawn = figure_as_drawn(f);
  EXPECT_EQ(drawn.title, "Map: orbit lifetime [years]");
  EXPECT_EQ(drawn.contour->z_label, "orbit lifetime [years]");
  EXPECT_DOUBLE_EQ(drawn.contour->z[0][0], 5400 / kDaysPerYear);
  std::string svg;
  const auto g = figure_geometry(f, &svg);
  ASSERT_FALSE(g.levels.empty());
  EXPECT_LE(g.levels.front(), 3.0);  // the field runs from 2.9 to 14.8 years
  EXPECT_GE(g.levels.back(), 14.78);
  EXPECT_LE(g.levels.back(), 20.0);
  EXPECT_TRUE(has(dtes::test::svg_texts(svg), "orbit lifetime [years]"));
}

// Item: the Markdown's alt text said "[m]" where the figure's axis said "[km]" (and "[N]: CDF" over a figure drawn
// in mN). Every figure's alt text is now drawn, word for word, as its svg's title; the JSON keeps the data's units.
TEST(FigureUnits, TheReportNamesEachFigureByTheTitleItIsDrawnWith) {
  Document d;
  d.title = "T";
  d.add_section("S").figure(lifetime_carpet()).figure(tension_cdf());
  const auto dir = std::filesystem::temp_directory_path() / "dtes_figure_units_test";
  std::filesystem::remove_all(dir);
  write_report(d, dir, "r");
  const std::string md = dtes::io::read_file(dir / "r.md");
  EXPECT_NE(md.find("![orbit lifetime [years] vs deployed tether length [km]](figures/sweep_11.svg)"),
            std::string::npos) << md;
  EXPECT_NE(md.find("![maximum tension [mN]: CDF](figures/distribution_1.svg)"), std::string::npos) << md;
  const std::regex image(R"(!\[(.*)\]\(figures/([a-z_0-9]+)\.svg\))");
  std::size_t figures = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), image); it != std::sregex_iterator(); ++it, ++figures) {
    const auto texts = dtes::test::svg_texts(dtes::io::read_file(dir / "figures" / ((*it)[2].str() + ".svg")));
    EXPECT_TRUE(has(texts, (*it)[1].str())) << (*it)[1].str() << " is not the title drawn";
  }
  EXPECT_EQ(figures, 2u);
  const std::string txt = dtes::io::read_file(dir / "r.txt");
  EXPECT_NE(txt.find("[Figure sweep_11: orbit lifetime [years] vs deployed tether length [km]"), std::string::npos);
  const std::string json = dtes::io::read_file(dir / "r.json");
  EXPECT_NE(json.find("\"title\": \"orbit lifetime [days] vs deployed tether length [m]\""), std::string::npos);
  // Without a renderer's titles (the core's to_markdown alone) a figure is named by its own title.
  EXPECT_NE(to_markdown(d).find("![orbit lifetime [days] vs deployed tether length [m]]"), std::string::npos);
  std::filesystem::remove_all(dir);
}
