// Knots are a common cause (issue #11 item 3, MODEL.md §9): lethal hits on the knots (n·ℓ_k·q/L per day) and
// particles larger than the strand separation cutting both strands. Survival then has a maximum over n.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/debris/model.hpp"
#include "dtes/survivability/survivability.hpp"
#include "dtes_test.hpp"

using namespace dtes;
using namespace dtes::survivability;

namespace {

nlohmann::json mission(const nlohmann::json& surv, const nlohmann::json& tether_extra = nlohmann::json::object()) {
  nlohmann::json j = dtes::test::baseline_mission_json();
  for (const char* other : {"deployment", "debris", "survivability", "lifetime"}) j.erase(other);
  j["tether"]["strands"] = 2;
  j["tether"]["knots"] = 40000;
  j["tether"]["length_m"] = 20000;
  for (const auto& [k, v] : tether_extra.items()) j["tether"][k] = v;
  j["survivability"] = surv;
  return j;
}

Result run_mission(const nlohmann::json& doc) {
  nlohmann::json copy = doc;
  JsonObject root(copy, "");
  const Common common = parse_common(root);
  JsonObject sec = root.object("survivability");
  return run(parse_settings(sec, common), common);
}

const nlohmann::json kSection = {{"mission_days", 10}, {"cuts_per_strand_per_day", 20},
                                 {"monte_carlo", {{"trials", 0}}}};

}  // namespace

TEST(TetherCommonCause, DefaultsAreStatedAndPhysical) {
  nlohmann::json doc = mission(kSection);
  JsonObject root(doc, "");
  const Common c = parse_common(root);
  EXPECT_EQ(c.tether.knot_length_m, 1e-3);                       // ≈ 10 strand diameters
  EXPECT_DOUBLE_EQ(c.tether.strand_separation_m, 3 * 1e-4);      // 3 diameters, strands side by side
  EXPECT_NE(c.tether.strand_separation_source.find("assumed"), std::string::npos);
  const std::string err = dtes::test::error_of([] {
    nlohmann::json bad = mission(kSection, {{"strand_separation_m", 0}});
    JsonObject r(bad, "");
    parse_common(r);
  });
  EXPECT_NE(err.find("/tether/strand_separation_m"), std::string::npos) << err;
}

TEST(KnotSizing, AccumulatingMaximumIsAtMuOverRootOfKnotHitRate) {
  // m = 2, μ ≪ S: ln P ≈ −μ²/S − n·λ_k, maximal at S ≈ μ/√λ_k with ln P ≈ −2μ√λ_k (baseline: μ = 200, λ_k = 1e-5).
  const double mu = 200, lk = 1e-5;
  const KnotSizing k = accumulating_knot_sizing(mu, 2, 0.9, 0, lk);
  ASSERT_TRUE(k.best_knots);
  EXPECT_NEAR(static_cast<double>(*k.best_knots), mu / std::sqrt(lk), 0.01 * mu / std::sqrt(lk));
  EXPECT_NEAR(k.best_log_survival, -2 * mu * std::sqrt(lk), 0.01);
  auto f = [&](long long n) { return accumulating_log_survival(mu, n, 2) - static_cast<double>(n) * lk; };
  EXPECT_GE(f(*k.best_knots), f(*k.best_knots - 1));  // an integer maximum
  EXPECT_GE(f(*k.best_knots), f(*k.best_knots + 1));
  EXPECT_FALSE(k.target_reachable);  // e^(−1.26) = 28 % < 90 %: no n reaches it
  EXPECT_FALSE(k.knots_for_target);
}

TEST(KnotSizing, PaperMaximumWithTheSameCommonCause) {
  // ln P ≈ −periods·q²/S − n·λ_k: S ≈ q·√(periods/λ_k) = 20 000 for q = 20, 10 periods, λ_k = 1e-5.
  const KnotSizing k = paper_knot_sizing(20, 10, 2, 0.9, 0, 1e-5);
  ASSERT_TRUE(k.best_knots);
  EXPECT_NEAR(static_cast<double>(*k.best_knots), 20000, 200);
  EXPECT_NEAR(k.best_log_survival, -2 * 20 * std::sqrt(10 * 1e-5), 0.01);
  EXPECT_FALSE(k.target_reachable);
}

TEST(KnotSizing, ReachableTargetIsTheSmallestNBelowTheMaximum) {
  const double mu = 200, lk = 1e-9, goal = std::log(0.9);
  const KnotSizing k = accumulating_knot_sizing(mu, 2, 0.9, 0, lk);
  ASSERT_TRUE(k.target_reachable && k.knots_for_target && k.best_knots);
  EXPECT_LE(*k.knots_for_target, *k.best_knots);
  auto f = [&](long long n) { return accumulating_log_survival(mu, n, 2) - static_cast<double>(n) * lk; };
  EXPECT_GE(f(*k.knots_for_target), goal);
  EXPECT_LT(f(*k.knots_for_target - 1), goal);
  // Without knot hits there is no maximum: survival rises to its limit, and the sizing is the old one.
  const KnotSizing none = accumulating_knot_sizing(mu, 2, 0.9);
  EXPECT_FALSE(none.best_knots);
  EXPECT_EQ(none.knots_for_target, accumulating_knots_for_target(mu, 2, 0.9));
}

TEST(Run, BaselineDefaultsReportTheMaximumAndThatTheTargetIsNotReachable) {
  const Result r = run_mission(mission(kSection));
  EXPECT_NEAR(r.knot_hits_per_knot_per_day, 1e-3 * 20 / 20000, 1e-15);
  EXPECT_NEAR(r.common_cause_mission, 40000 * 1e-6 * 10, 1e-9);  // no large-particle rate given: 0
  for (const ModelResult* m : {&r.paper, &r.accumulating}) {
    EXPECT_FALSE(m->target_reachable);
    EXPECT_FALSE(m->knots_for_target);
    ASSERT_TRUE(m->best_knots);
    EXPECT_LT(m->best_survival, 0.9);
  }
  EXPECT_NEAR(r.accumulating.mission_survival, accumulating_survival(200, 40000, 2) * std::exp(-0.4), 1e-12);
  EXPECT_NEAR(r.paper.mission_survival, paper_mission_survival(20, 40000, 10, 2) * std::exp(-0.4), 1e-12);
  const auto j = to_json(r);
  EXPECT_FALSE(j["accumulating"]["target_reachable"].get<bool>());
  EXPECT_TRUE(j["accumulating"]["knots_for_target"].is_null());
  EXPECT_TRUE(j["per_period"]["best_knots"].is_number_integer());
  EXPECT_TRUE(j["per_period"]["best_survival"].is_number());
}

TEST(Run, LargeParticleRateFromTheSectionMultipliesSurvival) {
  nlohmann::json sec = kSection;
  sec["large_particle_cuts_per_day"] = 0.1;
  const Result r0 = run_mission(mission(kSection)), r1 = run_mission(mission(sec));
  EXPECT_NEAR(r1.accumulating.mission_survival / r0.accumulating.mission_survival, std::exp(-1.0), 1e-12);
  EXPECT_EQ(r1.large_particle_source, "/survivability/large_particle_cuts_per_day");
}

TEST(MonteCarlo, DrawsTheKnotAndLargeParticleCommonCauseWithinThreeSigma) {
  nlohmann::json sec = {{"mission_days", 10}, {"cuts_per_strand_per_day", 5}, {"large_particle_cuts_per_day", 0.02},
                        {"monte_carlo", {{"trials", 200000}, {"seed", 7}}}};
  const Result r = run_mission(mission(sec, {{"knots", 2000}, {"knot_length_m", 0.01}}));
  EXPECT_GT(r.common_cause_mission, 0.2);  // knot hits 2000·0.01·5/20000 = 0.005/day, + 0.02/day, over 10 days
  ASSERT_TRUE(r.monte_carlo.run);
  EXPECT_LT(std::abs(r.monte_carlo.z_score), 3.0) << r.monte_carlo.output.mission_survival << " vs "
                                                  << r.monte_carlo.closed_form_mission_survival;
}

TEST(DebrisPairRate, TendsToTheSingleStrandRateAsTheSeparationVanishesAndFallsWithIt) {
  debris::FluxSource src;
  src.label = "power law";
  std::vector<double> d, F;
  for (double x = 1e-6; x <= 1.01e-2; x *= 10) d.push_back(x), F.push_back(1e-3 * std::pow(x / 1e-6, -2.5));
  src.table = debris::CumulativeFlux::from_nodes(d, F, [](std::size_t i) { return std::to_string(i); });
  const debris::CutRule rule;
  const double D = 1e-4, L = 20000;
  const double single = debris::cuts_per_strand_per_day({src}, rule, D, L);
  // Separation below the lethal size: the same particles, and W₂ = D + d − s → D + d.
  EXPECT_NEAR(debris::pair_cuts_per_day({src}, rule, D, 1e-12, L), single, 1e-7 * single);  // W₂ lacks s/D = 1e-8
  const double p1 = debris::pair_cuts_per_day({src}, rule, D, 1e-4, L);
  const double p3 = debris::pair_cuts_per_day({src}, rule, D, 3e-4, L);
  EXPECT_LT(p1, single);
  EXPECT_LT(p3, p1);
  EXPECT_GT(p3, 0);
  EXPECT_EQ(debris::pair_cuts_per_day({src}, rule, D, 1.0, L), 0.0);  // larger than any particle in the table
}
