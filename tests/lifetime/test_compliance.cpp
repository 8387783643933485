// The headline basis, dates, compliance verdicts and severed configurations (issue #11 item 1, issue #12).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "baseline_mission.hpp"
#include "dtes/constants.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {
// The baseline with 20 km of tether, computing only `outputs` (what the test reads: each decay of the 700 km
// baseline costs tens of milliseconds, and every output asked for needs its own decays).
Result baseline_run(nlohmann::json sec, const std::string& epoch, const Outputs& outputs, int compliance_cases = 10,
                    Settings* settings = nullptr, Common* common = nullptr) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  if (!epoch.empty()) j["orbit"]["epoch_utc"] = epoch;
  JsonObject root(j, "");
  const Common c = parse_common(root);
  sec["compliance"] = {{"cases", compliance_cases}, {"cut_positions", 4}};
  Settings s = lt_test::settings_from(sec, c);
  s.outputs = outputs;
  if (settings) *settings = s;
  if (common) *common = c;
  return run(s, c);
}
}  // namespace

// ECSS-E-ST-10-04C: short-term activity only for a week or less. The baseline's high short-term atmosphere no
// longer sets the headline: the high long-term level does, and the short-term one is the worst case.
TEST(LifetimeBasis, ShortTermLevelIsTheWorstCaseNotTheHeadline) {
  Settings s;
  Common c;
  const Result r = baseline_run(lt_test::level_section("high_short_term"), "2025-01-01",
                                outputs_for({"worst_case"}), 10, &s, &c);
  ASSERT_TRUE(r.worst_case_days.has_value());
  // The headline is the high long-term level's decay, computed here on its own.
  EXPECT_NEAR(r.lifetime_days,
              lifetime_days(s, c, 20000, activity_level_spec(s.atmosphere, ActivityLevel::high_long_term)), 1e-9);
  EXPECT_NEAR(*r.worst_case_days, r.chosen_atmosphere_days, 1e-9);
  EXPECT_GT(r.lifetime_days, 1.5 * *r.worst_case_days);
  EXPECT_NE(r.basis.find("high long-term"), std::string::npos) << r.basis;
  // A study states this basis from the settings alone (headline_basis: the trade-study figures' subtitle), the same
  // words, and the long-term level's model as the atmosphere the headline decays through.
  const HeadlineBasis b = headline_basis(s);
  EXPECT_EQ(b.text, r.basis);
  EXPECT_EQ(b.atmosphere, make_atmosphere(activity_level_spec(s.atmosphere, ActivityLevel::high_long_term))->name());
  EXPECT_NE(b.atmosphere, r.atmosphere_name);  // the chosen high short-term level is not what the headline flies
}

TEST(LifetimeBasis, MonteCarloMedianIsTheHeadlineWhenGiven) {
  nlohmann::json sec = lt_test::level_section("high_short_term");
  sec["monte_carlo"] = {{"cases", 9}, {"seed", 3}};
  Settings s;
  Common c;
  const Result r = baseline_run(sec, "2025-01-01", Outputs::headline(), 10, &s, &c);
  ASSERT_TRUE(r.monte_carlo.has_value());
  EXPECT_EQ(r.lifetime_days, r.monte_carlo->median_days);
  // An odd number of cases: the median is the middle case's lifetime itself.
  std::vector<double> sorted = r.monte_carlo->lifetime_days;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(r.lifetime_days, sorted[4]);
  EXPECT_NE(r.basis.find("Monte Carlo median (9 cases"), std::string::npos) << r.basis;
  // The basis every run of these cases stands on (a study's, headline_basis) is this run's without its 5–95 %.
  const HeadlineBasis b = headline_basis(s);
  EXPECT_EQ(r.basis.rfind(b.text + ", 5–95 %: ", 0), 0u) << r.basis << " | " << b.text;
  EXPECT_EQ(b.text.find("5–95"), std::string::npos) << b.text;
  EXPECT_EQ(b.atmosphere, make_atmosphere(cycle_spec(s.atmosphere, s.monte_carlo.cycle))->name());
}

// Dates: decay = epoch + lifetime; compliance lifetime is measured from the end of the mission.
TEST(Compliance, VerdictsFollowTheLimitsFromTheEndOfMission) {
  nlohmann::json sec = lt_test::level_section("high_long_term");
  sec["mission_duration_days"] = 365.25;
  const Result r = baseline_run(sec, "2025-01-01", outputs_for({"compliance"}));
  EXPECT_NEAR(r.decay_unix_s - r.epoch_unix_s, r.lifetime_days * 86400, 1e-3);
  ASSERT_EQ(r.compliance.size(), 2u);
  for (const auto& e : r.compliance) {
    EXPECT_NEAR(e.lifetime_years, (e.decay_unix_s - r.epoch_unix_s) / constants::seconds_per_year - 1.0, 1e-9);
    EXPECT_EQ(e.pass, e.lifetime_years <= e.limit_years);
    EXPECT_NEAR(e.margin_years, e.limit_years - e.lifetime_years, 1e-12);
    EXPECT_EQ(e.percentile, 0.95);
  }
  EXPECT_EQ(r.compliance[0].limit_years, 5);
  EXPECT_EQ(r.compliance[1].limit_years, 25);
  ASSERT_TRUE(r.compliance_monte_carlo.has_value());
  EXPECT_EQ(r.compliance_monte_carlo->cases, 10);
}

TEST(Compliance, EndOfMissionBeforeTheEpochIsAnInputError) {
  nlohmann::json sec = lt_test::level_section("high_long_term");
  sec["end_of_mission_utc"] = "2024-01-01";
  EXPECT_THROW(baseline_run(sec, "2025-01-01", Outputs::headline()), InputError);
  sec["end_of_mission_utc"] = "2025-1-1";
  try {
    baseline_run(sec, "2025-01-01", Outputs::headline());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/lifetime/end_of_mission_utc"), std::string::npos) << e.what();
  }
}

// Severed: with one draw the cut is at the middle, so each end body keeps half the tether (mass ρ A n L/2) and,
// without a severing hazard, decays alone from the epoch; the light subsatellite with its 10 km remnant (more drag
// per kg) decays first.
TEST(Severed, EachBodyKeepsHalfTheTetherAndDecaysAlone) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  j["orbit"]["epoch_utc"] = "2025-01-01";
  JsonObject root(j, "");
  const Common c = parse_common(root);
  nlohmann::json sec = lt_test::level_section("high_long_term");
  sec["compliance"] = {{"cases", 4}, {"cut_positions", 1}};
  Settings s = lt_test::settings_from(sec, c);
  s.outputs = outputs_for({"severed"});
  const Result r = run(s, c);
  ASSERT_EQ(r.severed.bodies.size(), 2u);
  ASSERT_EQ(r.severed.draws.size(), 4u);  // one cut per solar-cycle phase: joint draws
  const auto& main = r.severed.bodies[0];
  const auto& sub = r.severed.bodies[1];
  EXPECT_NE(r.severed.cut_basis.find("at the epoch"), std::string::npos) << r.severed.cut_basis;
  for (const auto& w : r.severed.draws) EXPECT_EQ(w.cut_day, 0);
  const double remnant_mass = 1440 * 3.14159265358979 * 0.25e-8 * 2 * 10000;  // Kevlar 1440 kg/m³, φ 0.1 mm, 2 strands
  EXPECT_NEAR(main.remnant_length_m + sub.remnant_length_m, 20000, 1e-6);
  EXPECT_NEAR(main.mass_kg - 35, remnant_mass * main.remnant_length_m / 10000, 1e-3 * remnant_mass);
  EXPECT_NEAR(sub.mass_kg - 15, remnant_mass * sub.remnant_length_m / 10000, 1e-3 * remnant_mass);
  EXPECT_LT(sub.lifetime_days, main.lifetime_days);
  EXPECT_NEAR(main.decay_unix_s - r.epoch_unix_s, main.lifetime_days * 86400, 1e-3);
}

TEST(Epoch, AbsentEpochIsTheStatedPaperYear) {
  const Result r = baseline_run(lt_test::level_section("high_long_term"), "", outputs_for({"epoch_note"}));
  EXPECT_EQ(format_utc_date(r.epoch_unix_s), "1997-01-01");
  EXPECT_NE(r.epoch_note.find("assumed"), std::string::npos);
}

// /lifetime/compliance/basis "space_weather": one decay under the space-weather file (NRLMSISE-00). When the
// mission's atmosphere already is NRLMSISE-00 on the shipped file, that decay is the atmosphere's own nominal
// lifetime; the basis string says so and no Monte Carlo runs for it.
TEST(Compliance, SpaceWeatherBasisIsTheAtmospheresNominalDecay) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  j["orbit"]["epoch_utc"] = "2026-05-01";
  JsonObject root(j, "");
  Common c = parse_common(root);
  c.orbit.radius_m = 6378137.0 + 500e3;  // 500 km: a decay of months
  nlohmann::json sec = {{"atmosphere", {{"kind", "nrlmsise00"}}},
                        {"compliance", {{"basis", "space_weather"}, {"cut_positions", 1}}}};
  const Result r = run(lt_test::settings_from(sec, c), c);
  ASSERT_EQ(r.compliance.size(), 2u);
  for (const auto& e : r.compliance) {
    EXPECT_NEAR((e.decay_unix_s - r.epoch_unix_s) / 86400, r.chosen_atmosphere_days, 1e-9);
    EXPECT_TRUE(std::isnan(e.percentile));
    EXPECT_NE(e.basis.find("space-weather forecast"), std::string::npos) << e.basis;
  }
  // The long description, once: the atmosphere and its file.
  EXPECT_NE(r.compliance_atmosphere.find("SW-All.csv"), std::string::npos) << r.compliance_atmosphere;
  EXPECT_FALSE(r.compliance_monte_carlo.has_value());

  // Another atmosphere: the basis is NRLMSISE-00 on the shipped file all the same (not the table's decay).
  sec["atmosphere"] = {{"kind", "activity_table"}, {"level", "moderate"}};
  const Result t = run(lt_test::settings_from(sec, c), c);
  EXPECT_NEAR((t.compliance[0].decay_unix_s - t.epoch_unix_s) / 86400, r.chosen_atmosphere_days, 1e-9);
}

TEST(Compliance, BasisErrorsNameTheField) {
  const Common c = lt_test::baseline_common();
  auto error = [&](nlohmann::json compliance) {
    nlohmann::json sec = lt_test::level_section("moderate");
    sec["compliance"] = compliance;
    return dtes::test::error_of([&] { lt_test::settings_from(sec, c); });
  };
  EXPECT_NE(error({{"basis", "not_a_basis"}}).find("/lifetime/compliance/basis"), std::string::npos);
  const std::string p = error({{"basis", "space_weather"}, {"percentile", 0.9}});
  EXPECT_NE(p.find("/lifetime/compliance/percentile"), std::string::npos) << p;
  EXPECT_NE(p.find("space_weather"), std::string::npos) << p;
}

// The Monte Carlo verdicts carry their percentile's interval (quantile_interval_sorted; 10 cases here, too few for
// an upper end at the 95th percentile), in years after the end of the mission; a limit inside [low, +inf) is
// unsettled, one below low settled.
TEST(Compliance, MonteCarloVerdictsCarryTheirPercentileInterval) {
  nlohmann::json sec = lt_test::level_section("high_long_term");
  const Result r = baseline_run(sec, "2025-01-01", outputs_for({"compliance"}));
  ASSERT_EQ(r.compliance.size(), 2u);
  ASSERT_TRUE(r.compliance_monte_carlo.has_value());
  std::vector<double> days = r.compliance_monte_carlo->lifetime_days;
  std::sort(days.begin(), days.end());
  const QuantileInterval q = quantile_interval_sorted(days, 0.95);
  ASSERT_TRUE(std::isinf(q.high)) << "10 draws: no upper end";
  for (const ComplianceEntry& e : r.compliance) {
    const double low_years = std::max(0.0, (r.epoch_unix_s + q.low * constants::seconds_per_day -
                                            r.end_of_mission_unix_s) / constants::seconds_per_year);
    EXPECT_NEAR(e.interval_low_years, low_years, 1e-9);
    EXPECT_TRUE(std::isinf(e.interval_high_years));
    EXPECT_LE(e.interval_low_years, e.lifetime_years);
    EXPECT_EQ(e.settled(), e.limit_years < e.interval_low_years) << e.limit_years << " vs " << e.interval_low_years;
  }
}
