// The deployment verdict (verdict.hpp, MODEL.md §6.1): the paper's baseline is nominal; the issue #22 CubeSat case
// that the paper's criterion calls "stable" is not; each criterion against a hand-made Result.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "baseline_mission.hpp"
#include "dtes/constants.hpp"
#include "dtes/error.hpp"

using namespace dtes;
using namespace dtes::deployment;

namespace {

// mission_configs/two_cubesats.json shortened to the 1 km case: constant_then_brake at 0.5 m/s with a 100 m
// brake (brake at 900 m, final 1 000 m), the rest of the file as it is.
fixture::Mission cubesat_1km() {
  nlohmann::json doc = read_json_file(test::source_path("mission_configs/two_cubesats.json").string());
  for (const char* section : {"debris", "survivability", "lifetime"}) doc.erase(section);
  doc["deployment"]["law"]["brake_length_m"] = 900;
  doc["deployment"]["law"]["final_length_m"] = 1000;
  JsonObject root(doc, "");
  JsonObject dep = root.object("deployment");
  fixture::Mission m;
  m.settings = parse_settings(dep, Common{});  // only its mission_dir is read
  m.common = parse_common(root, deployed_length(m.settings));
  root.finish();
  return m;
}

bool has_reason(const Verdict& v, const std::string& criterion, VerdictLevel level) {
  for (const auto& r : v.reasons)
    if (r.criterion == criterion && r.level == level) return true;
  return false;
}

// A run that meets every default criterion: 3° final libration, never slack, tension margin 20.
Result clean_run() {
  Result r;
  r.libration_amplitude_rad = 3 * constants::pi / 180;
  r.max_tension_N = 1.0;
  r.breaking_load_N = 20.0;
  r.taut_at_end = true;
  r.orbital_period_s = 5900;
  r.gravity_gradient_tension_N = 0.7;
  return r;
}

}  // namespace

TEST(Verdict, PaperBaselineIsNominal) {
  const auto m = fixture::baseline();
  const Result r = run(m.settings, m.common);
  EXPECT_TRUE(r.stable);
  EXPECT_EQ(r.verdict.level, VerdictLevel::nominal) << verdict_summary(r.verdict);
  EXPECT_TRUE(r.verdict.reasons.empty());
  // Every default criterion was checked (libration, slack events, tension, recontact, the paper's criterion).
  EXPECT_GE(r.verdict.checks.size(), 5u);
}

// Issue #22: the paper's criterion calls this deployment stable, yet it librates far beyond 30° after the stop. (At
// the default tolerance 1e-8 it also counted 177 slack events, a 0.2 s longest: an integrator artefact — 0 from 1e-9
// to 1e-11 with the same libration to 1e-9 rad; two_cubesats.json now sets 1e-10, so the run here is converged.)
TEST(Verdict, CubeSatOneKilometreWithShortBrakeIsNotNominal) {
  const auto m = cubesat_1km();
  const Result r = run(m.settings, m.common);
  EXPECT_TRUE(r.stable) << "the paper's criterion alone would pass it";
  EXPECT_NE(r.verdict.level, VerdictLevel::nominal);
  EXPECT_EQ(r.verdict.level, VerdictLevel::fails) << verdict_summary(r.verdict);
  EXPECT_GT(r.libration_amplitude_rad * 180 / constants::pi, 30.0);
  EXPECT_TRUE(has_reason(r.verdict, "final_libration", VerdictLevel::fails)) << verdict_summary(r.verdict);
  EXPECT_NEAR(r.libration_amplitude_rad * 180 / constants::pi, 64.84, 0.01);
  EXPECT_EQ(r.slack_events, 0);
  EXPECT_FALSE(has_reason(r.verdict, "slack_events", VerdictLevel::fails)) << verdict_summary(r.verdict);
  EXPECT_EQ(r.longest_slack_s, 0.0);
  std::printf("1 km CubeSat case: libration %.1f deg, %d slack events, longest slack %.1f s, snap load %.4g N: %s\n",
              r.libration_amplitude_rad * 180 / constants::pi, r.slack_events, r.longest_slack_s, r.snap_load_N,
              verdict_summary(r.verdict).c_str());
}

TEST(Verdict, EachCriterionAgainstItsLimits) {
  const VerdictCriteria c;
  EXPECT_EQ(assess_deployment(clean_run(), c, false).level, VerdictLevel::nominal);

  Result lib = clean_run();
  lib.libration_amplitude_rad = 15 * constants::pi / 180;  // between 10° and 30°
  EXPECT_TRUE(has_reason(assess_deployment(lib, c, false), "final_libration", VerdictLevel::marginal));
  lib.libration_amplitude_rad = 31 * constants::pi / 180;
  EXPECT_TRUE(has_reason(assess_deployment(lib, c, false), "final_libration", VerdictLevel::fails));

  Result slack = clean_run();
  slack.slack_events = 1;
  slack.longest_slack_s = 100;  // < 0.1 × 5 900 s
  const Verdict vs = assess_deployment(slack, c, false);
  EXPECT_EQ(vs.level, VerdictLevel::marginal);
  EXPECT_TRUE(has_reason(vs, "slack_events", VerdictLevel::marginal));
  slack.longest_slack_s = 600;  // > 590 s
  EXPECT_TRUE(has_reason(assess_deployment(slack, c, false), "longest_slack", VerdictLevel::fails));
  slack.longest_slack_s = 100;
  slack.slack_events = 11;
  EXPECT_TRUE(has_reason(assess_deployment(slack, c, false), "slack_events", VerdictLevel::fails));

  Result tension = clean_run();
  tension.max_tension_N = 15;  // margin 20/15 = 1.33: below 2, above 1
  EXPECT_TRUE(has_reason(assess_deployment(tension, c, false), "tension_margin", VerdictLevel::marginal));
  tension.max_tension_N = 25;  // breaks
  EXPECT_TRUE(has_reason(assess_deployment(tension, c, false), "tension_margin", VerdictLevel::fails));

  Result snap = clean_run();
  snap.slack_events = 1;
  snap.longest_slack_s = 10;
  snap.snap_load_N = 21;  // above the breaking load
  EXPECT_TRUE(has_reason(assess_deployment(snap, c, false), "snap_load", VerdictLevel::fails));

  Result hit = clean_run();
  hit.collided = true;
  hit.stable = false;
  EXPECT_TRUE(has_reason(assess_deployment(hit, c, false), "recontact", VerdictLevel::fails));

  Result paper = clean_run();
  paper.stable = false;
  paper.t_unstable_s = 100;
  EXPECT_TRUE(has_reason(assess_deployment(paper, c, false), "reel_out_criterion", VerdictLevel::fails));
  VerdictCriteria lenient = c;
  lenient.reel_out_criterion = "ignore";
  EXPECT_EQ(assess_deployment(paper, lenient, false).level, VerdictLevel::nominal);

  Result spool = clean_run();
  spool.closed_loop = ClosedLoopReport{};
  spool.closed_loop->spool_locked = true;
  spool.closed_loop->t_spool_locked_s = 3000;
  spool.spool_lock_speed_m_s = 2.5;
  EXPECT_TRUE(has_reason(assess_deployment(spool, c, true), "spool_exhaustion", VerdictLevel::fails));
  spool.spool_lock_speed_m_s = 0.01;
  EXPECT_EQ(assess_deployment(spool, c, true).level, VerdictLevel::nominal);
}

TEST(Verdict, CriteriaAreConfigurableAndChecked) {
  const auto m = fixture::baseline({"/deployment/verdict={\"marginal_libration_deg\": 1, \"fail_libration_deg\": 2}"});
  EXPECT_DOUBLE_EQ(m.settings.verdict.marginal_libration_deg, 1);
  const Result r = run(m.settings, m.common);  // the baseline librates ≈ 2.6° after the stop
  EXPECT_TRUE(has_reason(r.verdict, "final_libration", VerdictLevel::fails)) << verdict_summary(r.verdict);
  const std::string e = test::error_of(
      [] { fixture::baseline({"/deployment/verdict={\"marginal_libration_deg\": 20, \"fail_libration_deg\": 10}"}); });
  EXPECT_NE(e.find("/deployment/verdict/fail_libration_deg"), std::string::npos) << e;
  const std::string e2 = test::error_of([] { fixture::baseline({"/deployment/verdict={\"reel_out_criterion\": \"maybe\"}"}); });
  EXPECT_NE(e2.find("/deployment/verdict/reel_out_criterion"), std::string::npos) << e2;
  const std::string e3 = test::error_of([] { fixture::baseline({"/deployment/verdict={\"libration\": 3}"}); });
  EXPECT_NE(e3.find("/deployment/verdict/libration"), std::string::npos) << e3;
}

// 3-D: the final libration is the angle from the local vertical, acos(cos θ cos φ), so an out-of-plane swing counts;
// a 2-D run is judged on |θ| as before.
TEST(Verdict, ThreeDimensionalLibrationIsTheAngleFromTheLocalVertical) {
  const VerdictCriteria c;
  Result r = clean_run();
  r.dimensions = 3;
  r.libration_amplitude_rad = 5 * constants::pi / 180;
  r.out_of_plane_amplitude_rad = 34 * constants::pi / 180;
  r.vertical_amplitude_rad = std::acos(std::cos(5 * constants::pi / 180) * std::cos(34 * constants::pi / 180));
  EXPECT_TRUE(has_reason(assess_deployment(r, c, false), "final_libration", VerdictLevel::fails));
  r.dimensions = 2;  // the same numbers read as a plane run: |θ| = 5° only
  EXPECT_EQ(assess_deployment(r, c, false).level, VerdictLevel::nominal);
  // A run: the two CubeSats in 3-D, released 0.5 rad out of the orbit plane. The angle from the vertical bounds both
  // swings from above (|θ| < 90° here) and their sum from below (the spherical triangle inequality).
  auto m = cubesat_1km();
  m.settings.dimensions = 3;
  m.settings.initial_out_of_plane_angle_rad = 0.5;
  const Result run3 = run(m.settings, m.common);
  ASSERT_LT(run3.libration_amplitude_rad, constants::pi / 2);
  EXPECT_GT(run3.out_of_plane_amplitude_rad, 0.01);
  EXPECT_GE(run3.vertical_amplitude_rad, run3.libration_amplitude_rad);
  EXPECT_GE(run3.vertical_amplitude_rad, run3.out_of_plane_amplitude_rad);
  EXPECT_LE(run3.vertical_amplitude_rad, run3.libration_amplitude_rad + run3.out_of_plane_amplitude_rad);
  const auto& check = run3.verdict.checks.front();
  EXPECT_EQ(check.criterion, "final_libration");
  EXPECT_NE(check.text.find("from the local vertical"), std::string::npos) << check.text;
}
