// The Monte Carlo's median case re-run with its history (median_case.hpp): the re-run is the same decay as the
// Monte Carlo's case (same start phase, same lifetime to round-off), and "median" is the upper middle case.
#include <gtest/gtest.h>

#include <algorithm>

#include "baseline_mission.hpp"
#include "dtes/lifetime/median_case.hpp"

namespace dtes::lifetime {
namespace {

TEST(MedianCase, UpperMiddleCaseForAnEvenCountTiesInCaseOrder) {
  MonteCarloResult mc;
  mc.lifetime_days = {40, 10, 30, 20};
  EXPECT_EQ(median_case_index(mc), 2u);  // sorted 10 20 30 40: the upper middle, 30 days (case 2)
  mc.lifetime_days = {5, 7, 7, 9, 1};
  EXPECT_EQ(median_case_index(mc), 1u);  // sorted 1 5 7 7 9: the middle 7, the first of the tie (case 1)
  EXPECT_THROW(median_case_index(MonteCarloResult{}), std::logic_error);
}

TEST(MedianCase, ReRunReproducesTheMonteCarloCaseAndEndsAtReentry) {
  // 5 cases of a 400 km orbit (decays of months: quick), the headline only.
  nlohmann::json j = lt_test::baseline_json();
  j["orbit"].erase("radius_m");
  j["orbit"]["altitude_km"] = 400;
  j["tether"]["length_m"] = 20000;
  JsonObject root(j, "");
  const Common c = parse_common(root);
  nlohmann::json sec = lt_test::level_section("moderate");
  sec["monte_carlo"] = {{"cases", 5}, {"seed", 11}};
  Settings s = lt_test::settings_from(sec, c);
  s.outputs = Outputs::headline();
  const Result r = run(s, c);
  ASSERT_TRUE(r.monte_carlo.has_value());
  const CaseHistory h = median_case_history(s, c, *r.monte_carlo);
  const std::size_t k = h.case_index;
  EXPECT_EQ(h.start_phase, r.monte_carlo->start_phase[k]);
  // The re-run is the Monte Carlo's own decay: same lifetime, which is the median (odd count).
  EXPECT_NEAR(h.lifetime_days, r.monte_carlo->lifetime_days[k], 1e-9 * h.lifetime_days);
  EXPECT_NEAR(h.lifetime_days, r.monte_carlo->median_days, 1e-9 * h.lifetime_days);
  EXPECT_FALSE(h.beyond_horizon);
  ASSERT_GE(h.time_days.size(), 2u);
  EXPECT_EQ(h.time_days.front(), 0.0);
  EXPECT_NEAR(h.time_days.back(), h.lifetime_days, 1e-9 * h.lifetime_days);
  EXPECT_NEAR(h.cm_altitude_km.front(), 400, 1e-9);
  EXPECT_TRUE(std::is_sorted(h.time_days.begin(), h.time_days.end()));
  EXPECT_LT(h.cm_altitude_km.back(), 200);  // down: the lower end has reached the 120 km re-entry altitude
}

}  // namespace
}  // namespace dtes::lifetime
