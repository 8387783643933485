// Flights flown again (issue #13; FLIGHTS.md, MODEL.md §14): mission_configs/seds2.json (closed-loop reference
// tracking on the barberpole brake), tips.json (passive deployer, open-loop brake schedule), yes2.json (stage 1,
// reference tracking). The bands are the must-show bands against the flight facts each config carries in
// /deployment/observed. Where a config reconstructs or calibrates (its /deployment/law/note), the band checks the
// model with those assumptions, not an independent prediction: TiPS's ejection speed is calibrated to the time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dtes/deployment/deployment.hpp"
#include "dtes_test.hpp"

using namespace dtes::deployment;

namespace {

struct Flight {
  Settings s;
  dtes::Common c;
  Result r;
};
Flight fly(const std::string& name) {
  nlohmann::json doc = dtes::read_json_file(dtes::test::source_path("mission_configs/" + name).string());
  dtes::JsonObject root(doc, "");
  dtes::JsonObject dep = root.object("deployment");
  Flight f;
  f.s = parse_settings(dep, dtes::Common{});
  f.c = dtes::parse_common(root, deployed_length(f.s));
  f.r = run(f.s, f.c);
  return f;
}
const FlightComparison& row(const Result& r, const std::string& quantity) {
  for (const auto& x : r.flight_comparison)
    if (x.quantity == quantity) return x;
  throw std::runtime_error("no flight comparison row " + quantity);
}
constexpr double kDeg = 180.0 / 3.14159265358979323846;

}  // namespace

TEST(DeploymentFlights, Seds2ReachesItsLengthInOneHour48WithSmallLibrationAndSpeed) {
  // Lorenzini et al. 1996: 19.8 km in 1 h 48 min; libration < 4 deg, final speed < 0.02 m/s.
  const Flight f = fly("seds2.json");
  const Result& r = f.r;
  ASSERT_TRUE(f.s.observed);
  EXPECT_TRUE(std::holds_alternative<ReferenceTrackingLaw>(f.s.closed_loop->law));
  const auto& t = row(r, "deployment time");
  const auto& l = row(r, "final length");
  std::printf("SEDS-2: %.0f s (flight %.0f), %.0f m (flight %.0f), libration after %.2f deg (whole run %.1f), "
              "l̇₀ end %.4f m/s (body l̇ %.4f)\n", t.model, t.flight, l.model, l.flight, r.libration_amplitude_rad * kDeg,
              r.max_libration_rad * kDeg, r.final_exit_velocity_m_s, r.final_length_rate_m_s);
  EXPECT_NEAR(t.model, 6480.0, 0.10 * 6480.0);
  EXPECT_NEAR(l.model, 19800.0, 0.02 * 19800.0);
  EXPECT_LT(r.libration_amplitude_rad * kDeg, 4.0);
  EXPECT_TRUE(row(r, "libration after deployment").within_bound());
  EXPECT_LT(std::abs(r.final_exit_velocity_m_s), 0.02);  // the tether's speed at the deployer (what flew)
  EXPECT_TRUE(row(r, "final tether speed").within_bound());
  EXPECT_EQ(r.slack_events, 0);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->linear);
  EXPECT_TRUE(r.closed_loop->linear->stable);
  EXPECT_LE(r.closed_loop->max_brake_turns, deployer_of(*f.s.closed_loop)->brake_turns_max);
}

TEST(DeploymentFlights, TipsDeploysFourKilometresIn42Minutes) {
  // NRL: 4 km in 42 min. The spool locks when it is empty: that is the model's deployment time.
  const Flight f = fly("tips.json");
  const Result& r = f.r;
  ASSERT_TRUE(r.closed_loop);
  EXPECT_TRUE(r.closed_loop->spool_locked);
  std::printf("TiPS: spool empty at %.0f s (flight 2520 s), final free length %.1f m, libration %.1f deg\n",
              r.t_deployed_s, r.final_free_length_m, r.libration_amplitude_rad * kDeg);
  EXPECT_NEAR(r.t_deployed_s, 2520.0, 0.10 * 2520.0);
  EXPECT_NEAR(row(r, "deployment time").model, r.t_deployed_s, 0.0);
  EXPECT_NEAR(r.final_free_length_m, 4000.0, 1e-6 * 4000.0);  // locked at the spool length
}

TEST(DeploymentFlights, TipsBrakeStartsWhenTheFreeLengthReachesTheSchedulesRamp) {
  // tips.json's schedule brakes from 3 500 m of free length (0 turns until then, a ramp to 3 at 4 000 m): t₁ is
  // when the run's free length reaches 3 500 m, not the law's nominal 2 520 s (it was, before the independent
  // review). The crossing on the 10 s samples, interpolated, is the check; the spool empties after it.
  const Flight f = fly("tips.json");
  const Result& r = f.r;
  double t_cross = std::nan("");
  for (std::size_t i = 1; i < r.samples.size() && std::isnan(t_cross); ++i) {
    const Sample &a = r.samples[i - 1], &b = r.samples[i];
    if (a.free_length_m < 3500.0 && b.free_length_m >= 3500.0)
      t_cross = a.t_s + (b.t_s - a.t_s) * (3500.0 - a.free_length_m) / (b.free_length_m - a.free_length_m);
  }
  ASSERT_FALSE(std::isnan(t_cross));
  std::printf("TiPS: brake starts at %.2f s (free length 3500 m on the samples at %.2f s), spool empty at %.1f s\n",
              r.t_decel_start_s, t_cross, r.closed_loop->t_spool_locked_s);
  EXPECT_NEAR(r.t_decel_start_s, t_cross, 0.5);  // l̇₀ ≈ 1.6 m/s: 0.5 s is under a metre of free length
  EXPECT_GT(r.t_decel_start_s, 1000.0);
  EXPECT_LT(r.t_decel_start_s, r.closed_loop->t_spool_locked_s - 300.0);
}

TEST(DeploymentFlights, Yes2StageOneEndsAt34km) {
  // van der Heide et al. 2009: stage 1 ended at 3.4 km (within ~20 m) with a ~10 deg swing.
  const Flight f = fly("yes2.json");
  const Result& r = f.r;
  const auto& l = row(r, "final length");
  std::printf("YES2 stage 1: %.0f m (flight 3400 m), swing %.1f deg (flight ~10)\n", l.model,
              r.libration_amplitude_rad * kDeg);
  EXPECT_NEAR(l.model, 3400.0, 0.02 * 3400.0);
  EXPECT_LT(r.libration_amplitude_rad * kDeg, 20.0);  // "~10 deg" is a recollection-grade figure: a loose band
  EXPECT_GT(r.libration_amplitude_rad * kDeg, 3.0);
}

// Issue #22: each flight config says how the model's deployment verdict (MODEL.md §6.1) compares with the flight's
// outcome (/deployment/observed/outcome). SEDS-2 flew nominally and the model agrees; TiPS deployed its 4 km, but the
// model's passive deployment ends in a libration far beyond 30° (the flight's post-deployment libration is not in
// FLIGHTS.md), so the model fails it on that criterion: a disagreement the report states, not hidden.
TEST(DeploymentFlights, VerdictsBesideTheFlightOutcomes) {
  for (const char* name : {"seds2.json", "tips.json", "yes2.json"}) {
    const Flight f = fly(name);
    ASSERT_TRUE(f.s.observed) << name;
    EXPECT_FALSE(f.s.observed->outcome.empty()) << name;
    std::printf("%s: flight %s, model %s\n", name, f.s.observed->outcome.c_str(), verdict_summary(f.r.verdict).c_str());
    if (std::string(name) == "seds2.json") {
      EXPECT_EQ(f.s.observed->outcome, "nominal");
      EXPECT_EQ(f.r.verdict.level, VerdictLevel::nominal) << verdict_summary(f.r.verdict);
    }
    if (std::string(name) == "tips.json") {
      bool libration_fails = false;
      for (const auto& x : f.r.verdict.reasons)
        libration_fails |= x.criterion == "final_libration" && x.level == VerdictLevel::fails;
      EXPECT_TRUE(libration_fails) << verdict_summary(f.r.verdict);
      EXPECT_GT(f.r.libration_amplitude_rad * kDeg, 30.0);
    }
  }
}

// Independent review: each config against the FLIGHTS.md facts it states. TiPS's 4 km weighed 5.5 kg [Q] (the
// deployer's 1.375 g/m): with solid Spectra's 970 kg/m³ over the 2 mm envelope the tether was 12.2 kg, and the
// lifetime carried that mass. YES2's note assumes a 280 km circular orbit (R = R_eq + 280 km, as the other flights'
// radii are) and a reference that ends at 3.42 km: the radius was 273 km and the note said 3.30 km.
TEST(DeploymentFlights, ConfigsCarryTheFlownMassesAndTheirNotesAssumptions) {
  const Flight tips = fly("tips.json");
  EXPECT_NEAR(tips.c.tether.mass_per_metre_kg_m() * 4000.0, 5.5, 0.001 * 5.5);
  const Flight yes2 = fly("yes2.json");
  EXPECT_NEAR(yes2.c.orbit.radius_m - 6378137.0, 280e3, 1.0);
  const auto* ref = std::get_if<ReferenceTrackingLaw>(&yes2.s.closed_loop->law);
  ASSERT_TRUE(ref);
  // The reference table's integral (trapezoids of the exit speed): 10 + 570 + 2520 + 320 m.
  EXPECT_NEAR(deployed_length(yes2.s).length_m, 3420.0, 1e-9 * 3420.0);
  const double slip = row(yes2.r, "final length").model - 3420.0;
  EXPECT_GT(slip, 5.0);
  EXPECT_LT(slip, 30.0);  // the note's "~17 m"
}
