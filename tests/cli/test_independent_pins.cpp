// Numbers of the committed missions pinned against an independent recomputation from MODEL.md (the reviewer's
// Python scripts, kept outside the repository; the values are written here).
//
// A tether of one strand has no pair of strands for a large particle to cut at once: a particle that cuts it is one
// of that strand's own cuts, already in q. Counting the pair rate (particles ≥ 3 D) again as a common cause made the
// two CubeSats' survival e^(−(q + pair)T) = 1.473 % instead of e^(−qT) = 1.512 % (independent review: Kessler + Grün
// recomputed from MODEL.md §8 in Python, q = 0.011483 per day).
#include <gtest/gtest.h>

#include <cmath>

#include "cli_run.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/io.hpp"
#include "dtes/report.hpp"
#include "dtes/survivability/survivability.hpp"

using namespace dtes::cli;

namespace {
const std::string kDir = std::string(DTES_SOURCE_DIR) + "/mission_configs";
}  // namespace

TEST(SingleStrand, SurvivalIsTheStrandsOwnPoissonSurvivalWithoutAPairCommonCause) {
  nlohmann::json doc = dtes::read_json_file(kDir + "/two_cubesats.json");
  doc["survivability"]["monte_carlo"]["trials"] = 0;
  const Mission m = parse_mission(doc, "two_cubesats.json", kDir);
  ASSERT_EQ(m.common.tether.strands, 1);
  ASSERT_EQ(m.common.tether.knots, 0);
  const Results r = run_analyses(m, {Analysis::survivability});
  ASSERT_TRUE(r.debris && r.survivability);
  EXPECT_EQ(r.debris->pair_cuts_per_day, 0.0);
  EXPECT_EQ(r.survivability->large_particle_cuts_per_day, 0.0);
  const double q = r.debris->cuts_per_strand_per_day, T = 365;
  // The independent recomputation of the cut rate (Python, MODEL.md §8 formulas, 20 nodes a decade, W = D + d).
  EXPECT_NEAR(q, 0.011483, 1e-3 * 0.011483);
  // One strand, no knots: survival e^(−qT) exactly (accumulating), (1 − q)^periods (per-period, α with n = 0, m = 1).
  EXPECT_NEAR(r.survivability->accumulating.mission_survival, std::exp(-q * T), 1e-12);
  EXPECT_NEAR(r.survivability->accumulating.mission_survival, 0.015124, 1e-3 * 0.015124);
  EXPECT_NEAR(r.survivability->paper.mission_survival, std::pow(1 - q, T), 1e-12);
  // Two strands keep their pair rate: the same mission doubled is not touched by the one-strand rule.
  doc["tether"]["strands"] = 2;
  const Mission m2 = parse_mission(doc, "two_cubesats.json", kDir);
  const Results r2 = run_analyses(m2, {Analysis::debris});
  ASSERT_TRUE(r2.debris);
  EXPECT_NEAR(r2.debris->pair_cuts_per_day, 7.246e-5, 1e-3 * 7.246e-5);  // W = D + d − s from d ≥ s = 1.5 mm
}

// One strand: knots cannot protect it (any cut severs it), so both models size at n = 0. The per-period formula
// (1 − q/(n+1))^(n+1) rose with n towards e^(−q) (an artefact of its binomial approximation), and the report said
// "best 1.47 % at 106 knots" for the two CubeSats; two strands still search n.
TEST(SingleStrand, KnotSizingIsNoKnots) {
  nlohmann::json doc = dtes::read_json_file(kDir + "/two_cubesats.json");
  doc["survivability"]["monte_carlo"]["trials"] = 0;
  const Results r = run_analyses(parse_mission(doc, "two_cubesats.json", kDir), {Analysis::survivability});
  ASSERT_TRUE(r.survivability);
  for (const auto* model : {&r.survivability->paper, &r.survivability->accumulating}) {
    ASSERT_TRUE(model->best_knots.has_value());
    EXPECT_EQ(*model->best_knots, 0);
    EXPECT_NEAR(model->best_survival, model->mission_survival, 1e-12);  // the mission's own 0 knots
    EXPECT_FALSE(model->knots_for_target.has_value());                   // 1.5 % is far from 90 %
  }
  // Per-period at 106 knots would have been 1.476 % against 1.438 % at 0: the search would pick it.
  const double q = r.debris->cuts_per_strand_per_day;
  EXPECT_GT(std::pow(1 - q / 107, 107 * 365.0), std::pow(1 - q, 365.0));
  doc["tether"]["strands"] = 2;
  const Results r2 = run_analyses(parse_mission(doc, "two_cubesats.json", kDir), {Analysis::survivability});
  ASSERT_TRUE(r2.survivability && r2.survivability->accumulating.best_knots);
  EXPECT_GT(*r2.survivability->accumulating.best_knots, 0);
}

// MODEL.md §10: the intact decay carries the strands' mass ρ·A·m·L in the inertia and the centre of mass. The φ 0.3 mm
// variant's strands are 4.07 kg (7.5 % of the system): the independent decay (log-linear activity table, exact tether
// column, density averaged over the orbit's geodetic heights) gives 124.579 d at high long-term activity with that
// mass and 114.825 d without it. The report's lifetime note said "massless tether".
TEST(LifetimeMassBasis, StrandsMassIsInTheDecayAndTheNoteSaysSo) {
  nlohmann::json doc = dtes::read_json_file(kDir + "/dtes_phi0p3mm.json");
  doc["lifetime"]["atmosphere"]["level"] = "high_long_term";
  doc["lifetime"].erase("monte_carlo");
  doc["lifetime"]["tether_lengths_m"] = {20000};
  doc["lifetime"]["compliance"] = {{"basis", "nominal"}};
  const Mission m = parse_mission(doc, "dtes_phi0p3mm.json", kDir);
  const Results r = run_analyses(m, {Analysis::lifetime});
  ASSERT_TRUE(r.lifetime);
  EXPECT_NEAR(r.lifetime->lifetime_days, 124.579, 1e-3 * 124.579);
  const std::string md = dtes::report::to_markdown(mission_report(m, r));
  EXPECT_EQ(md.find("massless tether (gravity-gradient stable)"), std::string::npos);
  EXPECT_NE(md.find("strands' mass ρ·A·m·L is carried"), std::string::npos);
}
