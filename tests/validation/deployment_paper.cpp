// Validation against the paper: Nakamura, AAS 97-406, "The Simplest Tether Control Law in a Small Satellite"
// (targets in MODEL.md §4 and §6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../deployment/baseline_mission.hpp"
#include "dtes_test.hpp"

using namespace dtes::deployment;

namespace {
const Result& baseline_result() {
  static const Result r = [] {
    const auto m = fixture::baseline();
    return run(m.settings, m.common);
  }();
  return r;
}
}  // namespace

TEST(AAS97406, PhaseTimesAreExact) {
  // Paper, "Motion of the Satellite": deceleration starts at t = 38998 s, deployment completes at t = 40998 s.
  EXPECT_EQ(baseline_result().t_decel_start_s, 38998.0);
  EXPECT_EQ(baseline_result().t_deploy_end_s, 40998.0);
}

TEST(AAS97406, MaximumTensionIs075N) {
  // Paper, "Deceleration Phase" / Fig. 6: "The maximum value of the tension is 0.75 N" (within 3 %).
  const Result& r = baseline_result();
  std::printf("max tension %.4f N at t = %.0f s (paper 0.75 N)\n", r.max_tension_N, r.t_max_tension_s);
  EXPECT_NEAR(r.max_tension_N, 0.75, 0.03 * 0.75);
  EXPECT_GT(r.t_max_tension_s, r.t_decel_start_s);  // the peak comes with the stop, not during reel-out
}

TEST(AAS97406, FinalLibrationAmplitudeAtMost005rad) {
  // Paper, abstract and conclusion: "the final libration amplitude ... is controlled down to 0.05 rad".
  const Result& r = baseline_result();
  std::printf("libration amplitude after the stop %.4f rad (paper 0.05 rad)\n", r.libration_amplitude_rad);
  EXPECT_LE(r.libration_amplitude_rad, 0.05);
  EXPECT_GT(r.libration_amplitude_rad, 0.005);  // a real libration remains (the paper's 0.05 is its size)
}

TEST(AAS97406, SwingRelativeToCentreOfMassAtMost1km) {
  // Paper, Fig. 7 (right): "effective swing width can be seen as at most 1.0 km".
  const Result& r = baseline_result();
  std::printf("max swing |x2 - x_cm| %.1f m (paper <= 1.0 km)\n", r.max_swing_m);
  EXPECT_LE(r.max_swing_m, 1000.0);
  EXPECT_GT(r.max_swing_m, 100.0);
}

TEST(AAS97406, BaselineDeploysStablyAndTheSubsatelliteMovesForward) {
  // Paper, Fig. 5 (W = 0 deploys stably) and Fig. 7 (left: "the satellite moves forward").
  const Result& r = baseline_result();
  EXPECT_TRUE(r.stable);
  EXPECT_FALSE(r.collided);
  EXPECT_TRUE(r.taut_at_end);
  EXPECT_EQ(r.slack_events, 0);
  EXPECT_GT(r.samples.back().x2_m, 0.0);
  // On station the tether sits near the local vertical at its stretched length: l = lf (1 + T/(2EA)), the two
  // strands sharing the load (MODEL.md §3).
  EXPECT_NEAR(r.final_length_m, 20000 * (1 + r.on_station_mean_tension_N / (2 * 5e10 * 7.853981633974483e-09)), 5.0);
}

TEST(AAS97406, FiftyKilometreVariantDeploysStably) {
  // Paper's abstract: "Tether is deployed from 0 m to 50000 m"; mission_configs/dtes_50km.json, same law shape.
  const std::string file = dtes::test::source_path("mission_configs/dtes_50km.json").string();
  nlohmann::json doc = dtes::read_json_file(file);
  dtes::JsonObject root(doc, "");
  dtes::JsonObject dep = root.object("deployment");
  const Settings s = parse_settings(dep, dtes::Common{});
  const dtes::Common c = dtes::parse_common(root, deployed_length(s));
  const Result r = run(s, c);
  EXPECT_EQ(r.t_decel_start_s, 98998.0);  // (49 500 − 1)/0.5
  EXPECT_EQ(r.t_deploy_end_s, 100998.0);  // + 2·500/0.5
  EXPECT_TRUE(r.stable);
  const double T_gg = 3 * std::pow(0.00106, 2) * c.reduced_mass_kg() * 50000;
  EXPECT_NEAR(r.on_station_mean_tension_N, T_gg, 0.01 * T_gg);
  EXPECT_LT(r.max_tension_N, r.breaking_load_N);
  std::printf("50 km: max tension %.3f N, libration %.4f rad, swing %.0f m\n", r.max_tension_N,
              r.libration_amplitude_rad, r.max_swing_m);
}
