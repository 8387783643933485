// Validation against AAS 97-406 (Nakamura), "Survivability of Double Tether": eq. (8) as reconstructed in
// MODEL.md §9 and the paper's Table 3 (q = 20 cuts per day from Table 2, 10-day mission, α¹⁰).
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/survivability/closed_forms.hpp"
#include "dtes/survivability/survivability.hpp"

using namespace dtes::survivability;

namespace {
// The paper prints survivability in percent with one decimal.
double percent_1dp(double p) { return std::round(1000 * p) / 10; }
}  // namespace

TEST(SurvivabilityAAS97406Table3, SurvivabilityOfTheDoubleTetherIn10DayMission) {
  const double q = 20, periods = 10;
  EXPECT_EQ(percent_1dp(paper_mission_survival(q, 1000, periods, 2)), 1.8);
  EXPECT_EQ(percent_1dp(paper_mission_survival(q, 4000, periods, 2)), 36.8);
  EXPECT_EQ(percent_1dp(paper_mission_survival(q, 40000, periods, 2)), 90.5);
}

TEST(SurvivabilityAAS97406Table3, NinetyPercentNeedsOnTheOrderOf40000Knots) {
  // "Considering 90 % survivability, the number of knots should be more than 40000": of the paper's rows only
  // 40 000 reaches 90 %; the smallest n that does is within 10 % of it.
  const auto n = paper_knots_for_target(20, 10, 2, 0.9);
  ASSERT_TRUE(n.has_value());
  EXPECT_LE(*n, 40000);
  EXPECT_GT(*n, 36000);
  EXPECT_GE(paper_mission_survival(20, *n, 10, 2), 0.9);
  EXPECT_LT(paper_mission_survival(20, *n - 1, 10, 2), 0.9);
  EXPECT_LT(paper_mission_survival(20, 4000, 10, 2), 0.9);
  EXPECT_GE(paper_mission_survival(20, 40000, 10, 2), 0.9);
}

TEST(SurvivabilityAAS97406Eq8, ValidOnlyForMoreSegmentsThanCuts) {
  // "If (n + 1) > q, the life of double tether can be extended."
  EXPECT_TRUE(paper_valid(20, 20));
  EXPECT_FALSE(paper_valid(20, 19));
  EXPECT_EQ(paper_mission_survival(20, 19, 10, 2), 0.0);
}

TEST(SurvivabilityAAS97406Table3, ThroughTheModuleWithTheBaselineSection) {
  // Same numbers via parse → run, with the mission's tether (2 strands, 40 000 knots, 20 km).
  nlohmann::json doc = {
      {"schema", "dtes-mission/1"},
      {"name", "DTES baseline (AAS 97-406)"},
      {"orbit", {{"radius_m", 7078140}, {"rate_rad_s", 0.00106}}},
      {"bodies", {{"main", {{"mass_kg", 35}}}, {"sub", {{"mass_kg", 15}}}}},
      {"tether",
       {{"diameter_m", 1e-4}, {"youngs_modulus_Pa", 5e10}, {"density_kg_m3", 1440}, {"breaking_stress_Pa", 2.8e9},
        {"strands", 2}, {"knots", 40000}, {"length_m", 20000}, {"knot_length_m", 0}}},  // the paper: no common cause
      {"survivability",
       {{"mission_days", 10}, {"period_days", 1}, {"target", 0.9}, {"cuts_per_strand_per_day", 20},
        {"monte_carlo", {{"trials", 10000}, {"seed", 12345}}}}}};
  dtes::JsonObject root(doc, "");
  const auto common = dtes::parse_common(root);
  auto sec = root.object("survivability");
  const auto s = parse_settings(sec, common);
  const auto r = run(s, common);
  EXPECT_EQ(percent_1dp(r.paper.mission_survival), 90.5);
  EXPECT_LE(*r.paper.knots_for_target, 40000);
  // MODEL.md §9: the accumulating model on the same inputs (μ = 200) gives ≈ e^(−μ²/S) ≈ 37 %, and needs
  // ≈ μ²/(−ln 0.9) ≈ 3.8e5 knots, about `periods` = 10 times the paper's.
  EXPECT_NEAR(r.accumulating.mission_survival, std::exp(-1.0), 0.005);
  EXPECT_NEAR(static_cast<double>(*r.accumulating.knots_for_target), 200.0 * 200 / -std::log(0.9), 4000);
}
