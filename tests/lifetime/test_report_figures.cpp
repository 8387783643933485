// The lifetime section's figures: the chosen atmosphere's curve, when it is one of the activity levels (the paper's
// high short-term), stays visible over that level's line (open circles, named "= high short-term") instead of one
// line hiding the other; when it is no level, it stays a line of its own.
#include <gtest/gtest.h>

#include <algorithm>

#include "baseline_mission.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {
// The lifetime-vs-length figure of the baseline (20 km, two tether lengths) under the chosen atmosphere `section`.
report::Figure lifetime_vs_length(nlohmann::json section) {
  const Common c = lt_test::baseline_common();
  section["tether_lengths_m"] = {20000, 50000};
  Settings s = lt_test::settings_from(section, c);
  s.outputs = Outputs::headline();
  s.outputs.by_length = s.outputs.bands = s.outputs.worst_case = true;
  const Result r = run(s, c);
  report::Document doc;
  add_report_section(doc, c, s, r);
  for (const auto& b : doc.sections.at(0).blocks)
    if (const auto* f = std::get_if<report::Figure>(&b); f && f->id == "lifetime_vs_length") return *f;
  ADD_FAILURE() << "no lifetime_vs_length figure";
  return {};
}
}  // namespace

TEST(LifetimeFigures, ChosenAtmosphereOnALevelIsDrawnOverItsLine) {
  const report::Figure f = lifetime_vs_length(lt_test::level_section("high_short_term"));
  ASSERT_EQ(f.series.size(), 5u);  // the four levels, then the chosen atmosphere on top
  const report::Series& chosen = f.series.back();
  EXPECT_EQ(chosen.name, "chosen atmosphere (= high short-term)");
  EXPECT_TRUE(chosen.points && chosen.open);
  const auto level = std::find_if(f.series.begin(), f.series.end(),
                                  [](const report::Series& s) { return s.name == "high short-term"; });
  ASSERT_NE(level, f.series.end());
  EXPECT_FALSE(level->points);       // the level keeps its line
  EXPECT_EQ(chosen.y, level->y);     // the values it stands for are that line's
  EXPECT_NE(chosen.color, level->color);
  EXPECT_NE(f.caption.find("open circles on that level's line"), std::string::npos) << f.caption;
}

TEST(LifetimeFigures, ChosenAtmosphereOffTheLevelsKeepsItsLine) {
  const report::Figure f = lifetime_vs_length({{"atmosphere", {{"kind", "f107"}, {"f107_sfu", 180}}},
                                               {"drag_coefficient_tether", 2.2},
                                               {"reentry_altitude_km", 120},
                                               {"lower_body", "sub"}});
  ASSERT_EQ(f.series.size(), 5u);
  EXPECT_EQ(f.series.front().name, "chosen atmosphere");
  EXPECT_FALSE(f.series.front().points);
  EXPECT_EQ(f.caption.find("open circles"), std::string::npos) << f.caption;
}

// The decay history's limit lines stand at the end of mission + 5 and + 25 years on a time axis from the epoch:
// each is dated and the caption says where they count from (TiPS's "5-year limit" stood at 15 years unexplained).
TEST(LifetimeFigures, DecayHistoryLimitLinesAreDatedFromTheEndOfMission) {
  const Common c = lt_test::baseline_common();
  Settings s = lt_test::settings_from(lt_test::level_section("moderate"), c);
  const Result r = run(s, c);
  report::Document doc;
  add_report_section(doc, c, s, r);
  const report::Figure* f = nullptr;
  for (const auto& b : doc.sections.at(0).blocks)
    if (const auto* fig = std::get_if<report::Figure>(&b); fig && fig->id == "lifetime_decay_history") f = fig;
  ASSERT_NE(f, nullptr);
  ASSERT_FALSE(f->markers.empty()) << "the moderate level's decay (about 5 years) reaches the 5-year limit";
  const double eom_days = (r.end_of_mission_unix_s - r.epoch_unix_s) / 86400.0;
  EXPECT_NEAR(f->markers[0].value, eom_days + 5 * 365.25, 1e-9);
  const std::string date = format_utc_date(r.epoch_unix_s + f->markers[0].value * 86400);
  EXPECT_EQ(f->markers[0].label, "5-year limit (" + date + ")");
  EXPECT_NE(f->caption.find("dashed lines: the disposal limits, end of mission (" +
                            format_utc_date(r.end_of_mission_unix_s) + ") + 5 years"),
            std::string::npos)
      << f->caption;
}
