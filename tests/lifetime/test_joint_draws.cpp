// The joint draws behind the compliance verdicts (issue #21 items 1 and 5, MODEL.md §15): the cut time from the
// severing hazard along each intact decay, the pieces decayed from it, one basis for every configuration, and the
// disposal reliability with its interval.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>

#include "baseline_mission.hpp"
#include "dtes/constants.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {

// A constant common-cause hazard λ per day (no strand cuts): S(t) = e^(−λt).
CutHazard constant_hazard(double lambda_per_day) {
  CutHazard h;
  h.basis = "constant hazard (test)";
  h.altitude_km = {0, 3000};
  h.cuts_per_strand_per_day = {0, 0};
  h.common_cause_per_day = {lambda_per_day, lambda_per_day};
  h.log_survival = [](double, double lambda) { return -lambda; };
  return h;
}

}  // namespace

// A constant hazard gives P(no cut before the intact re-entry at T) = e^(−λT), and the drawn cut times follow the
// exponential truncated at T: mean 1/λ − T e^(−λT)/(1 − e^(−λT)), second moment
// (2/λ² − e^(−λT)(T² + 2T/λ + 2/λ²))/(1 − e^(−λT)).
TEST(JointDraws, ConstantHazardGivesTheExponentialSurvivalAndTruncatedCutTimes) {
  const Common c = lt_test::baseline_common(20000);
  const Settings s = lt_test::settings_from(lt_test::level_section("moderate"), c);
  const double lambda = 1.0 / 1000;
  const std::vector<AtmosphereCase> cases = {{s.atmosphere, std::numeric_limits<double>::quiet_NaN()}};
  const int n = 400;
  const SeveredResult r = run_severed(s, c, cases, n, constant_hazard(lambda), "test", 0.95);
  ASSERT_EQ(r.draws.size(), static_cast<std::size_t>(n));
  const double T = r.draws[0].intact_days;
  EXPECT_NEAR(T, lifetime_days(s, c, 20000), 1e-6 * T);
  const double S = std::exp(-lambda * T);
  double sum = 0, sum2 = 0;
  for (const JointDraw& w : r.draws) {
    EXPECT_NEAR(w.p_no_cut, S, 1e-9);
    EXPECT_GT(w.cut_day, 0);
    EXPECT_LT(w.cut_day, T);
    EXPECT_GT(w.cut_fraction_from_main, 0);
    EXPECT_LT(w.cut_fraction_from_main, 1);
    // Each piece is down after its cut and, starting lower with less tether, no later than the horizon.
    for (int p = 0; p < 2; ++p) EXPECT_GT(w.piece_days[p], w.cut_day);
    sum += w.cut_day;
    sum2 += w.cut_day * w.cut_day;
  }
  const double mean = 1 / lambda - T * S / (1 - S);
  const double second = (2 / (lambda * lambda) - S * (T * T + 2 * T / lambda + 2 / (lambda * lambda))) / (1 - S);
  const double sd = std::sqrt(second - mean * mean);
  EXPECT_NEAR(sum / n, mean, 4 * sd / std::sqrt(n)) << "mean cut day vs the truncated exponential";
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), sd, 0.15 * sd);
}

// The reliability is the mean of S·1(intact complies) + (1 − S)·1(pieces comply). Wilson's 95 % interval for 9 of
// 10, by hand: centre (0.9 + z²/20)/(1 + z²/10) = 0.78898, half-width z/(1 + z²/10)·√(0.009 + z²/400) = 0.19314,
// so 0.5958–0.9821.
TEST(DisposalReliability, MeanOverTheDrawsWithAWilsonInterval) {
  const Common c = lt_test::baseline_common(20000);
  nlohmann::json sec = lt_test::level_section("moderate");
  sec["end_of_mission_utc"] = "1998-01-01";
  const Settings s = lt_test::settings_from(sec, c);
  // FCC (5 years after 1998-01-01, ≈ 2191 days from the 1997-01-01 epoch): 9 intact decays at 1 000 days pass, one
  // at 5 000 days fails; never cut.
  std::vector<JointDraw> draws(10);
  for (auto& w : draws) {
    w.p_no_cut = 1;
    w.intact_days = 1000;
    w.piece_days[0] = w.piece_days[1] = 9000;  // weight 0: no effect
  }
  draws[3].intact_days = 5000;
  DisposalReliability d = disposal_reliability(s, draws, 0);
  EXPECT_DOUBLE_EQ(d.probability, 0.9);
  EXPECT_NEAR(d.ci_low, 0.5958, 1e-4);
  EXPECT_NEAR(d.ci_high, 0.9821, 1e-4);
  // Cut with probability 1 − S = 1 − e^(−λT) before re-entry, pieces failing: P = e^(−λT) exactly.
  const double S = std::exp(-1000.0 / 700);
  for (auto& w : draws) {
    w.intact_days = 1000;
    w.p_no_cut = S;
  }
  d = disposal_reliability(s, draws, 0);
  EXPECT_NEAR(d.probability, S, 1e-12);
  EXPECT_NEAR(d.p_cut_before_reentry, 1 - S, 1e-12);
  // The 25-year rule: the pieces at 9 000 days (≈ 23.6 years after 1998) pass as well: P = 1.
  EXPECT_NEAR(disposal_reliability(s, draws, 1).probability, 1, 1e-12);
}

// One basis for every configuration: on the solar-cycle Monte Carlo the severed rows use the same draws and
// percentile as the intact row. The baseline's main body with half of the double tether (a higher ballistic
// coefficient than the whole system) outlives it there, so its FCC verdict cannot pass while the intact one fails.
TEST(JointDraws, SeveredRowsStandOnTheIntactBasis) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  JsonObject root(j, "");
  const Common c = parse_common(root);
  nlohmann::json sec = lt_test::level_section("high_short_term");
  sec["compliance"] = {{"cases", 24}};
  Settings s = lt_test::settings_from(sec, c);
  s.outputs = outputs_for({"severed"});
  const Result r = run(s, c, {}, constant_hazard(1.0));  // cut within days: the baseline is cut long before re-entry
  ASSERT_TRUE(r.compliance_monte_carlo.has_value());
  ASSERT_EQ(r.severed.draws.size(), 24u);
  for (std::size_t i = 0; i < r.severed.draws.size(); ++i) {
    EXPECT_EQ(r.severed.draws[i].start_phase, r.compliance_monte_carlo->start_phase[i]);
    EXPECT_EQ(r.severed.draws[i].intact_days, r.compliance_monte_carlo->lifetime_days[i]);
  }
  const auto& main = r.severed.bodies[0];
  EXPECT_EQ(main.compliance[0].percentile, r.compliance[0].percentile);
  EXPECT_NE(main.compliance[0].basis.find("24 draws"), std::string::npos) << main.compliance[0].basis;
  EXPECT_NE(r.compliance[0].basis.find("24 draws"), std::string::npos) << r.compliance[0].basis;
  EXPECT_GT(main.lifetime_days, r.compliance_monte_carlo->p95_days);
  EXPECT_FALSE(r.compliance[0].pass);
  EXPECT_FALSE(main.compliance[0].pass);
  // Cut with near certainty before re-entry: the reliability is the pieces' compliance (here, the 25-year rule).
  EXPECT_GT(r.severed.reliability[1].p_cut_before_reentry, 0.999);
  double pieces = 0;
  for (const JointDraw& w : r.severed.draws)
    pieces += (w.piece_days[0] * 86400 + s.epoch_unix_s - s.end_of_mission_unix_s) / constants::seconds_per_year <= 25 &&
              (w.piece_days[1] * 86400 + s.epoch_unix_s - s.end_of_mission_unix_s) / constants::seconds_per_year <= 25;
  EXPECT_NEAR(r.severed.reliability[1].probability, pieces / 24, 1e-3);
}

// A configuration down before the end of the mission is flagged (the report then says "re-enters …, before the end
// of mission", never "0 years").
TEST(JointDraws, DownBeforeTheEndOfMissionIsSaid) {
  const Common c = lt_test::baseline_common(20000);
  nlohmann::json sec = lt_test::level_section("high_long_term");
  sec["mission_duration_days"] = 3000;
  sec["compliance"] = {{"basis", "nominal"}};
  const Result r = run(lt_test::settings_from(sec, c), c, {}, constant_hazard(1.0 / 50));
  ASSERT_EQ(r.severed.draws.size(), 1u);
  EXPECT_TRUE(r.compliance[0].down_before_end_of_mission);
  EXPECT_TRUE(r.compliance[0].pass);
  for (const auto& b : r.severed.bodies) EXPECT_TRUE(b.compliance[0].down_before_end_of_mission) << b.body;
  report::Document doc;
  add_compliance_section(doc, r);
  const std::string md = report::to_markdown(doc);
  EXPECT_NE(md.find("re-enters " + format_utc_date(r.compliance[0].decay_unix_s) + ", before the end of mission"),
            std::string::npos);
  EXPECT_EQ(md.find("| 0 "), std::string::npos);
}

// NASA 4.5-1: with a flux constant in altitude, N = M0·(L W + ΣA)·T + M1·(L + 2Σ√A)·T + M2·n·T — linear in the
// area–time product — and P = 1 − e^(−N); each piece from its cut to its re-entry.
TEST(LargeObjects, ConstantFluxGivesACollisionProbabilityLinearInAreaTime) {
  const Common c = lt_test::baseline_common(20000);
  nlohmann::json sec = lt_test::level_section("high_long_term");
  sec["compliance"] = {{"basis", "nominal"}};
  const Settings s = lt_test::settings_from(sec, c);
  LargeObjectFlux f;
  f.basis = "constant flux (test)";
  f.altitude_km = {0, 3000};
  const double m0 = 2e-7, m1 = 3e-8;  // per m² per day, and m per m² per day
  f.moment0 = {m0, m0};
  f.moment1 = {m1, m1};
  f.moment2 = {0, 0};
  const Result r = run(s, c, {}, constant_hazard(1.0 / 100), f);
  ASSERT_EQ(r.large_object_collisions.size(), 3u);
  const double W = c.tether.diameter_m + c.tether.strand_separation_m;  // two strands: the bundle's width
  const auto& intact = r.large_object_collisions[0];
  const double T = r.severed.draws[0].intact_days;
  const double area = 20000 * W + 0.25 + 0.09, linear = 20000 + 2 * (0.5 + 0.3);
  EXPECT_NEAR(intact.exposure_days, T, 1e-6 * T);
  EXPECT_NEAR(intact.expected_collisions, (m0 * area + m1 * linear) * T, 1e-9 * intact.expected_collisions);
  EXPECT_NEAR(intact.probability, 1 - std::exp(-intact.expected_collisions), 1e-15);
  EXPECT_EQ(intact.pass, intact.probability < 0.001);
  const JointDraw& w = r.severed.draws[0];
  const auto& main = r.large_object_collisions[1];
  const double x = w.cut_fraction_from_main * 20000;
  EXPECT_NEAR(main.exposure_days, w.piece_days[0] - w.cut_day, 1e-6 * main.exposure_days);
  EXPECT_NEAR(main.expected_collisions, (m0 * (x * W + 0.25) + m1 * (x + 2 * 0.5)) * main.exposure_days,
              1e-9 * main.expected_collisions);
  // The matrix carries one 4.5-1 row per configuration.
  int rows = 0;
  for (const auto& m : r.compliance_matrix) rows += m.clause.rfind("4.5-1", 0) == 0;
  EXPECT_EQ(rows, 3);
}

// The matrix: every requirement of issue #21 item 7, 4.7-1 not assessed with its reason, verdicts consistent with
// the lifetime entries and the reliability.
TEST(ComplianceMatrix, EveryRequirementOnceWithItsVerdict) {
  const Common c = lt_test::baseline_common(20000);
  nlohmann::json sec = lt_test::level_section("moderate");
  sec["compliance"] = {{"basis", "nominal"}, {"cut_positions", 8}};
  const Result r = run(lt_test::settings_from(sec, c), c, {}, constant_hazard(1.0 / 2000));
  std::map<std::string, int> by_requirement;
  for (const auto& m : r.compliance_matrix) {
    ++by_requirement[m.requirement + " " + m.clause.substr(0, 5)];
    EXPECT_FALSE(m.basis.empty()) << m.clause;
    if (m.clause.rfind("4.7-1", 0) == 0) {
      EXPECT_EQ(m.verdict, "not assessed here");
      EXPECT_NE(m.basis.find("demise"), std::string::npos);
    }
  }
  EXPECT_EQ(by_requirement.count("NASA-STD-8719.14C 4.7-1"), 1u);
  EXPECT_EQ(by_requirement["NASA-STD-8719.14C 4.5-1"], 1);  // no flux given: one "not assessed" row
  EXPECT_EQ(by_requirement["NASA-STD-8719.14C 4.6-1"], 3);  // intact, main, sub
  EXPECT_EQ(by_requirement["NASA-STD-8719.14C 4.8-1"], 2);  // configurations, reliability
  const auto fcc = std::find_if(r.compliance_matrix.begin(), r.compliance_matrix.end(),
                                [](const MatrixRow& m) { return m.requirement == "FCC 22-74"; });
  ASSERT_NE(fcc, r.compliance_matrix.end());
  EXPECT_EQ(fcc->verdict, r.compliance[0].pass ? "PASS" : "FAIL");
  EXPECT_NEAR(*fcc->value_number, r.compliance[0].lifetime_years, 1e-12);
  const auto iso = std::find_if(r.compliance_matrix.begin(), r.compliance_matrix.end(), [](const MatrixRow& m) {
    return m.requirement == "ISO 24113:2023" && m.clause.find("probability") != std::string::npos;
  });
  ASSERT_NE(iso, r.compliance_matrix.end());
  EXPECT_NEAR(*iso->value_number, r.severed.reliability[1].probability, 1e-12);
  EXPECT_EQ(iso->verdict, r.severed.reliability[1].probability >= 0.9 ? "PASS" : "FAIL");
}

// Each configuration's matrix rows name that configuration's own basis (one basis, each with its own numbers): the
// intact rows end with the intact percentile's days from the epoch; a severed row never repeats them (the two-CubeSat
// report gave its severed pieces, down years later, the intact draw's "(233.7 days from the epoch)"), nor does the
// 4.8-1 row that spans every configuration.
TEST(ComplianceMatrix, EachConfigurationNamesItsOwnBasis) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  j["orbit"]["epoch_utc"] = "2025-01-01";  // inside the space-weather file: the forecast basis
  JsonObject root(j, "");
  Common c = parse_common(root);
  c.orbit.radius_m = 6378137.0 + 450e3;  // decays of months
  nlohmann::json sec = lt_test::level_section("moderate");
  sec["compliance"] = {{"basis", "forecast"}, {"cases", 6}, {"cut_positions", 1}};
  Settings s = lt_test::settings_from(sec, c);
  s.outputs = outputs_for({"compliance_matrix"});
  const Result r = run(s, c, {}, constant_hazard(1.0 / 30));
  ASSERT_FALSE(r.compliance_matrix.empty());
  ASSERT_EQ(r.severed.bodies.size(), 2u);
  const double intact_days = (r.compliance[0].decay_unix_s - r.epoch_unix_s) / 86400;
  const std::string intact_number = fmt::format("({:.4g} days from the epoch)", intact_days);
  EXPECT_NE(r.compliance[0].basis.find(intact_number), std::string::npos) << r.compliance[0].basis;
  int intact_rows = 0, severed_rows = 0;
  for (const auto& m : r.compliance_matrix) {
    if (m.configuration == "intact") {
      ++intact_rows;
      EXPECT_NE(m.basis.find(intact_number), std::string::npos) << m.clause << ": " << m.basis;
      continue;
    }
    EXPECT_EQ(m.basis.find(intact_number), std::string::npos) << m.configuration << ", " << m.clause << ": " << m.basis;
    for (const auto& b : r.severed.bodies)
      if (m.configuration == "severed: " + b.body + " body + remnant") {
        ++severed_rows;
        EXPECT_EQ(m.basis.rfind(b.compliance[0].basis, 0), 0u) << m.basis;  // its own entry's phrase
      }
  }
  EXPECT_EQ(intact_rows, 4);   // FCC, ESA, ISO, NASA 4.6-1 (4.5-1: no flux given, one "not assessed" row)
  EXPECT_EQ(severed_rows, 8);  // the same four for each piece
}

// The ESA method as a basis (issue #21 item 4): Cd 2.2 on every surface whatever the mission gives, the start epoch
// moved evenly through one cycle (phase k/N), the worst case kept for every configuration.
TEST(EsaBasis, Cd22StartEpochsSweptOverACycleWorstCaseKept) {
  nlohmann::json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  j["bodies"]["main"]["drag_coefficient"] = 1.0;
  j["bodies"]["sub"]["drag_coefficient"] = 1.0;
  JsonObject root(j, "");
  const Common c = parse_common(root);
  nlohmann::json sec = lt_test::level_section("moderate");
  sec["drag_coefficient_tether"] = 1.0;
  sec["compliance"] = {{"basis", "esa_essb"}, {"cases", 8}};
  const Settings s = lt_test::settings_from(sec, c);
  const Result r = run(s, c, {}, constant_hazard(1.0));
  ASSERT_EQ(r.severed.draws.size(), 8u);
  // Draw k: the cycle at phase k/8 with every Cd at 2.2, computed here with the model's own entry points.
  Common c22 = c;
  c22.main.drag_coefficient = c22.sub.drag_coefficient = 2.2;
  Settings s22 = s;
  s22.drag_coefficient_tether = 2.2;
  double worst = 0;
  for (int k = 0; k < 8; ++k) {
    SolarCycle cyc = s.monte_carlo.cycle;
    cyc.start_phase = k / 8.0;
    EXPECT_DOUBLE_EQ(r.severed.draws[k].start_phase, k / 8.0);
    const double days = lifetime_days(s22, c22, 20000, cycle_spec(s.atmosphere, cyc));
    EXPECT_NEAR(r.severed.draws[k].intact_days, days, 1e-9 * days) << k;
    worst = std::max(worst, days);
  }
  EXPECT_NEAR((r.compliance[0].decay_unix_s - r.epoch_unix_s) / 86400, worst, 1e-6 * worst);
  EXPECT_EQ(r.compliance[0].percentile, 1.0);
  EXPECT_NE(r.compliance[0].basis.find("worst of 8 start epochs"), std::string::npos) << r.compliance[0].basis;
  double worst_main = 0;
  for (const auto& w : r.severed.draws) worst_main = std::max(worst_main, w.piece_days[0]);
  EXPECT_NEAR(r.severed.bodies[0].lifetime_days, worst_main, 1e-9 * worst_main);
  for (const auto& m : r.compliance_matrix)
    if (m.requirement.rfind("ESA", 0) == 0) {
      EXPECT_EQ(m.basis.find("not the ESA method"), std::string::npos);
    }
  // The headline stays on the mission's own inputs (Cd 1): longer than with Cd 2.2.
  EXPECT_GT(r.chosen_atmosphere_days, lifetime_days(s22, c22, 20000));
}
