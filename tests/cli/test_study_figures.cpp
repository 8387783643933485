// What a study's figures say beside the CSV's numbers (StudyNotes, AnalysisDescriptor::column_notes): the dispersion's
// lifetime distribution marks the FCC 5-year and ISO / NASA 25-year disposal limits (as lifetimes from the epoch,
// in the unit the axis is drawn in), and a trade study's lifetime figures state their basis (intact system, the
// solar-cycle Monte Carlo median, the atmosphere) in the words the mission report's Findings use.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dtes/cli/dispersion.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/report_svg.hpp"
#include "figure_geometry.hpp"
#include "svg_figure_check.hpp"
#include "sweep_figures.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kBaseline = fs::path(DTES_SOURCE_DIR) / "mission_configs" / "dtes_baseline.json";

dtes::cli::StudyNotes notes_for(const dtes::cli::SweepSpec& spec) {
  return dtes::cli::study_notes(dtes::read_json_file(kBaseline.string()), kBaseline.string(),
                                kBaseline.parent_path().string(), spec);
}

// A dispersion summary with one headline column whose percentiles 0–100 % run linearly from lo to hi.
nlohmann::json summary_with(const std::string& column, double lo, double hi) {
  nlohmann::json pct = nlohmann::json::array();
  for (int i = 0; i <= 100; ++i) pct.push_back(lo + (hi - lo) * i / 100.0);
  nlohmann::json s = {{"success_criteria", "none"}};
  s["groups"] = nlohmann::json::array(
      {{{"grid", nlohmann::json::object()}, {"columns", {{column, {{"percentiles", pct}, {"n", 400}}}}},
        {"success", nlohmann::json::object()}}});
  return s;
}

std::size_t count(const std::vector<std::string>& texts, const std::string& t) {
  return static_cast<std::size_t>(std::count(texts.begin(), texts.end(), t));
}

}  // namespace

TEST(StudyFigures, DispersionLifetimeDistributionMarksTheDisposalLimits) {
  dtes::cli::SweepSpec spec;
  spec.dispersion.inputs = {dtes::cli::parse_dispersed_input("/lifetime/drag_coefficient_tether=triangular:2:2.2:2.6")};
  spec.dispersion.samples = 4;
  const auto notes = notes_for(spec);
  ASSERT_EQ(notes.count("lifetime.lifetime_days"), 1u);
  const auto& n = notes.at("lifetime.lifetime_days");
  // The baseline's mission ends 10 days after the epoch (/survivability/mission_days): the limits lie 5 and 25
  // Julian years after that, in days from the epoch like the column.
  ASSERT_EQ(n.notes.limits.size(), 2u);
  EXPECT_DOUBLE_EQ(n.notes.limits[0].first, 10 + 5 * 365.25);
  EXPECT_DOUBLE_EQ(n.notes.limits[1].first, 10 + 25 * 365.25);
  EXPECT_NE(n.notes.limits[0].second.find("FCC 22-74"), std::string::npos) << n.notes.limits[0].second;
  EXPECT_NE(n.notes.limits[1].second.find("ISO 24113"), std::string::npos) << n.notes.limits[1].second;
  EXPECT_NE(n.notes.limits_note.find("ISO 24113:2023 / NASA-STD-8719.14"), std::string::npos) << n.notes.limits_note;
  EXPECT_FALSE(n.limits_vary);  // the drawn drag coefficient does not move the end of the mission

  // The dispersion_baseline's lifetimes, 700 to 21 000 days: both limits drawn, on an axis in years.
  const auto figs = dtes::cli::detail::distribution_figures(summary_with("lifetime.lifetime_days", 700, 21000),
                                                            {"lifetime.lifetime_days"}, notes);
  ASSERT_EQ(figs.size(), 1u);
  const auto& f = figs[0];
  ASSERT_EQ(f.markers.size(), 2u);
  EXPECT_DOUBLE_EQ(f.markers[0].value, 1836.25);
  EXPECT_DOUBLE_EQ(f.markers[1].value, 9141.25);
  EXPECT_NE(f.caption.find("end of the mission (1997-01-11"), std::string::npos) << f.caption;
  std::string svg;
  const auto g = dtes::report::figure_geometry(f, &svg);
  const auto texts = dtes::test::svg_texts(svg);
  EXPECT_EQ(count(texts, "orbit lifetime [years]"), 1u);
  for (const auto& t : texts) EXPECT_EQ(t.find("x10"), std::string::npos) << t;
  for (const auto& mk : f.markers) EXPECT_EQ(count(texts, mk.label), 1u) << mk.label;  // named in the legend
  EXPECT_EQ(f.markers[0].label, "5-year limit (FCC 22-74)");
  EXPECT_EQ(f.markers[1].label, "25-year limit (ISO 24113)");
  for (const auto& p : dtes::test::legend_problems(f, f.id)) ADD_FAILURE() << p;  // the legend stays on the page
  // Each limit at its place along the data: the CDF's polyline first (0 to 100 %), then the two lines.
  ASSERT_EQ(g.polylines.size(), 3u);
  const double x0 = g.polylines[0].front().first, x1 = g.polylines[0].back().first;
  for (std::size_t k = 0; k < 2; ++k)
    EXPECT_NEAR((g.polylines[1 + k][0].first - x0) / (x1 - x0), (f.markers[k].value - 700) / (21000 - 700), 1e-9);

  // Lifetimes to 3000 days: the 25-year limit lies beyond twice the largest and is named in the caption instead.
  const auto short_lived = dtes::cli::detail::distribution_figures(summary_with("lifetime.lifetime_days", 100, 3000),
                                                                   {"lifetime.lifetime_days"}, notes);
  ASSERT_EQ(short_lived.size(), 1u);
  ASSERT_EQ(short_lived[0].markers.size(), 1u);
  EXPECT_DOUBLE_EQ(short_lived[0].markers[0].value, 1836.25);
  EXPECT_NE(short_lived[0].caption.find("not drawn: " + n.notes.limits[1].second), std::string::npos)
      << short_lived[0].caption;
}

TEST(StudyFigures, TradeLifetimeFiguresStateTheirBasis) {
  dtes::cli::SweepSpec spec;
  spec.axes = {dtes::cli::parse_axis("/deployment/law/final_length_m=[20000,30000,50000]"),
               dtes::cli::parse_axis("/tether/diameter_m=[1e-4,2e-4,3e-4]")};
  const auto notes = notes_for(spec);
  ASSERT_EQ(notes.count("lifetime.lifetime_days"), 1u);
  const auto& n = notes.at("lifetime.lifetime_days");
  EXPECT_FALSE(n.basis_varies);
  EXPECT_EQ(n.notes.basis,
            "intact system: solar-cycle Monte Carlo median (200 cases, F10.7 68.7459–199.13 sfu over 33.5 years)");
  // The words of the mission report's Findings (the lifetime's Result::basis), before that run's own 5–95 %.
  const std::string md = dtes::io::read_file(fs::path(DTES_SOURCE_DIR) / "reports/dtes_baseline/dtes_baseline.md");
  EXPECT_NE(md.find(n.notes.basis.substr(std::string("intact system: ").size()) + ", 5–95 %: "), std::string::npos);
  EXPECT_EQ(n.notes.basis_detail.rfind("atmosphere: density-by-activity table", 0), 0u) << n.notes.basis_detail;

  dtes::cli::SweepTable t;
  t.columns = {"point", "/deployment/law/final_length_m", "/tether/diameter_m", "debris.cuts_per_day",
               "lifetime.lifetime_days"};
  for (int i = 0; i < 9; ++i)
    t.rows.push_back({std::to_string(i), std::to_string(std::vector<int>{20000, 30000, 50000}[i / 3]), fmt::format("{}e-4", 1 + i % 3),
                      std::to_string(10 + i), std::to_string(5000 - 300 * i)});
  const std::vector<std::string> headline = {"debris.cuts_per_day", "lifetime.lifetime_days"};
  auto figures = dtes::cli::detail::carpet_figures(spec, t, nullptr, headline, notes);
  const auto maps = dtes::cli::detail::contour_figures(spec, t, nullptr, headline, notes);
  ASSERT_EQ(figures.size(), 4u);
  ASSERT_EQ(maps.size(), 2u);
  figures.insert(figures.end(), maps.begin(), maps.end());
  std::size_t lifetime_figures = 0;
  for (const auto& f : figures) {
    const bool lifetime = f.caption.find("`lifetime.lifetime_days`") != std::string::npos;
    lifetime_figures += lifetime;
    EXPECT_EQ(f.subtitle, lifetime ? "intact system: solar-cycle Monte Carlo median" : "") << f.id;
    if (!lifetime) continue;
    EXPECT_NE(f.caption.find("Basis at every point: " + n.notes.basis + "; " + n.notes.basis_detail + "."),
              std::string::npos) << f.caption;
    std::string svg;
    dtes::report::figure_geometry(f, &svg);
    EXPECT_EQ(count(dtes::test::svg_texts(svg), f.subtitle), 1u) << f.id << ": drawn under the title";
  }
  EXPECT_EQ(lifetime_figures, 3u);  // two carpets and the map

  // A swept field that changes the basis (the Monte Carlo's cases): the figures say it differs between the points.
  spec.axes = {dtes::cli::parse_axis("/lifetime/monte_carlo/cases=[20,40]")};
  const auto varying = notes_for(spec);
  EXPECT_TRUE(varying.at("lifetime.lifetime_days").basis_varies);
  t.columns = {"point", "/lifetime/monte_carlo/cases", "lifetime.lifetime_days"};
  t.rows = {{"0", "20", "3000"}, {"1", "40", "3100"}};
  const auto carpets = dtes::cli::detail::carpet_figures(spec, t, nullptr, {"lifetime.lifetime_days"}, varying);
  ASSERT_EQ(carpets.size(), 1u);
  EXPECT_EQ(carpets[0].subtitle, "the basis differs between the points (see the caption)");
  EXPECT_NE(carpets[0].caption.find("the points' own missions differ in it"), std::string::npos);
}
