// Closed-loop laws and the passive deployer (issue #13, closed_loop.hpp, MODEL.md §14): the linear theory against
// the simulation, the stability condition at input, the deployer against a closed form, actuator limits, and the
// outputs every run gained (max_libration_rad, final_length_rate_m_s).
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "baseline_mission.hpp"
#include "diagnostics.hpp"
#include "dtes/error.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;

namespace {

std::string law(const std::string& json) { return "/deployment/law=" + json; }

// The tension_control baseline: l_r = 20 km, started 1 % short at rest on the local vertical.
fixture::Mission tension_control(double a, double b, std::vector<std::string> more = {}) {
  std::vector<std::string> o{law(fmt::format(R"({{"kind":"tension_control","initial_length_m":19800,
      "reference_length_m":20000,"gain_length":{},"gain_rate":{},"deployment_time_s":1}})", a, b)),
                             "/deployment/initial_separation_rate_m_s=0", "/deployment/on_station_s=60000"};
  o.insert(o.end(), more.begin(), more.end());
  return baseline(o);
}

// Decay time of θ(t) from its extrema after t_from (least squares on ln of the half-ranges, diagnostics.hpp).
std::optional<double> simulated_theta_decay(const Result& r, double t_from) {
  std::vector<double> t, y;
  for (const Sample& q : r.samples)
    if (q.t_s >= t_from) {
      t.push_back(q.t_s);
      y.push_back(q.theta_rad);
    }
  return detail::oscillation_decay_time(t, y);
}

std::string input_error(const std::vector<std::string>& o) {
  try {
    baseline(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ClosedLoop, LinearTheoryRootsSolveTheCharacteristicPolynomial) {
  ClosedLoopSettings s;
  TensionControlLaw tc;
  tc.tension.gain_length = 4;
  tc.tension.gain_rate = 2;
  s.law = tc;
  s.tension_loop_time_s = 0;  // the ideal actuator of the literature: the quartic (the lag: TensionLoopLag… below)
  const double w = 0.00106;
  const auto lt = linear_theory(s, w);
  ASSERT_TRUE(lt);
  EXPECT_EQ(lt->polynomial, (std::vector<double>{1, 2, 8, 6, 3}));  // s⁴ + b s³ + (a+4) s² + 3b s + 3(a−3)
  ASSERT_EQ(lt->roots.size(), 4u);
  for (const auto& r : lt->roots) {
    const std::complex<double> z(r.re_per_s / w, r.im_rad_s / w);
    const std::complex<double> p = (((z + 2.0) * z + 8.0) * z + 6.0) * z + 3.0;
    EXPECT_LT(std::abs(p), 1e-10);
    ASSERT_TRUE(r.decay_time_s);
    EXPECT_NEAR(*r.decay_time_s, -1.0 / r.re_per_s, 1e-9);
  }
  EXPECT_TRUE(lt->stable);
  // Routh's boundary: a = 3 puts a root at s = 0 (the constant term 3(a − 3) vanishes).
  std::get<TensionControlLaw>(s.law).tension.gain_length = 3;
  EXPECT_FALSE(linear_theory(s, w)->stable);
  // Length-rate control, k_l = 1, k_θ = 0, k_θ̇ = −1: s³ + 3s² + 3s + 3 = (s + 1)³ + 2, roots −1 + ∛2·e^{iπ(2k+1)/3}.
  ClosedLoopSettings q;
  LengthRateControlLaw lr;
  lr.gain_length = 1;
  lr.gain_angle = 0;
  lr.gain_angle_rate = -1;
  q.law = lr;
  const auto lq = linear_theory(q, w);
  ASSERT_TRUE(lq && lq->slowest_decay_time_s);
  EXPECT_NEAR(*lq->slowest_decay_time_s, 1.0 / (w * (1.0 - std::cbrt(2.0) * 0.5)), 1e-6);
}

TEST(ClosedLoop, TensionControlDecayMatchesLinearTheoryWithin5Percent) {
  // a = 6, b = 1: slow pair −1/Re = 7413 s, fast pair 2531 s; after 12 000 s the slow pair dominates θ.
  const auto m = tension_control(6, 1);
  const Result r = run(m.settings, m.common);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->linear && r.closed_loop->linear->slowest_decay_time_s);
  // The extrema fit of θ (7 362 s) is within 5 % of the lag-free quartic (7 413 s) and of the quintic with the tension
  // loop's lag (7 930 s): it cannot tell them apart (θ barely excited, both pairs in its extrema); a two-mode fit of
  // the length signal shows the lag's slowing (MODEL.md §14, issue #22). Pinned to the quartic, the nearer.
  ASSERT_TRUE(r.closed_loop->linear->ideal_slowest_decay_time_s);
  const double theory = *r.closed_loop->linear->ideal_slowest_decay_time_s;
  const auto sim = simulated_theta_decay(r, 12000);
  ASSERT_TRUE(sim);
  std::printf("tension control a=6 b=1: simulated %.0f s, linear theory %.0f s (with the loop's lag %.0f s)\n", *sim,
              theory, *r.closed_loop->linear->slowest_decay_time_s);
  EXPECT_NEAR(*sim, theory, 0.05 * theory);
  EXPECT_EQ(r.slack_events, 0);
  EXPECT_EQ(r.closed_loop->saturated_time_s, 0.0);
}

TEST(ClosedLoop, LengthRateControlDecayMatchesLinearTheoryWithin5Percent) {
  const auto m = baseline({law(R"({"kind":"length_rate_control","initial_length_m":19800,"reference_length_m":20000,
      "gain_length":1,"gain_angle":0,"gain_angle_rate":-0.3,"deployment_time_s":1,"tension_loop_time_s":1000})"),
                           "/deployment/initial_separation_rate_m_s=0.2121", "/deployment/on_station_s=30000"});
  // The reel's yield time τ = 1000 s: its effect on the libration decay, ~2 l_r m_r ω/(EA τ |k_θ̇|) (the linear
  // theory has τ → ∞), is 0.4 % here; at the default 100 s it would be 3.7 %.
  // A speed actuator on a stiff tether: start taut at the on-station strain 3ω²m_r l/EA, at the commanded rate
  // ω l_r k_l (1 − l/l_r) = 0.212 m/s, so that the law does not start by snapping a slack tether taut.
  auto s = m.settings;
  s.initial_strain = 3 * 0.00106 * 0.00106 * m.common.reduced_mass_kg() * 19800 /
                     (m.common.tether.strands * m.common.tether.youngs_modulus_Pa * m.common.tether.area_m2());
  const Result r = run(s, m.common);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->linear);
  const double theory = *r.closed_loop->linear->slowest_decay_time_s;  // the libration pair
  const auto sim = simulated_theta_decay(r, 0);
  ASSERT_TRUE(sim);
  std::printf("length-rate control: simulated %.0f s, linear theory %.0f s\n", *sim, theory);
  EXPECT_NEAR(*sim, theory, 0.05 * theory);
  EXPECT_NEAR(r.final_free_length_m, 20000.0, 0.01 * 20000.0);
}

TEST(ClosedLoop, UnstableGainsAreInputErrorsNamingTheGain) {
  const std::string base = R"({"kind":"tension_control","initial_length_m":19800,"reference_length_m":20000,
      "deployment_time_s":1,)";
  EXPECT_NE(input_error({law(base + R"("gain_length":3,"gain_rate":2})")}).find("/deployment/law/gain_length"),
            std::string::npos);
  EXPECT_NE(input_error({law(base + R"("gain_length":2.5,"gain_rate":2})")}).find("/deployment/law/gain_length"),
            std::string::npos);
  EXPECT_NE(input_error({law(base + R"("gain_length":4,"gain_rate":0})")}).find("/deployment/law/gain_rate"),
            std::string::npos);
  EXPECT_NE(input_error({law(base + R"("gain_length":4,"gain_rate":-1})")}).find("/deployment/law/gain_rate"),
            std::string::npos);
  EXPECT_EQ(input_error({law(base + R"("gain_length":3.01,"gain_rate":0.01})")}), "");
  // Length-rate control with k_θ̇ > 0 feeds the swing back (Routh fails).
  EXPECT_NE(input_error({law(R"({"kind":"length_rate_control","initial_length_m":10,"reference_length_m":20000,
      "gain_length":1,"gain_angle_rate":2,"deployment_time_s":1})")}).find("/deployment/law/gain_angle_rate"),
            std::string::npos);
  // Beads with a closed-loop law: the laws measure the end-body distance.
  EXPECT_NE(input_error({law(base + R"("gain_length":4,"gain_rate":2})"), "/deployment/tether_model=\"beads\"",
                         "/deployment/beads={\"count\":4}"}).find("/deployment/tether_model"),
            std::string::npos);
}

TEST(ClosedLoop, PassiveDeployerStopsWhereTheStaticFrictionSaysForceFree) {
  // Gravity off (ω = 1e-7 rad/s): a constant resisting tension T₀ (C = 0, no brake) decelerates the separation at
  // T₀/m_r, so from v₀ the spool stops after Δl = v₀² m_r / (2 T₀) at t = v₀ m_r/T₀, and sticks there.
  const auto m = baseline({"/orbit/rate_rad_s=1e-7", "/deployment/initial_separation_rate_m_s=1",
                           law(R"({"kind":"passive_deployer","initial_length_m":10,"deployment_time_s":300,
      "tension_loop_time_s":0.1,"brake_schedule":0,
      "deployer":{"static_tension_N":0.1,"dynamic_coefficient":0,"spool_length_m":1000}})"),
                           "/deployment/on_station_s=500"});
  const Result r = run(m.settings, m.common);
  const double m_r = m.common.reduced_mass_kg();
  const double dl = m_r / (2 * 0.1);
  std::printf("deployer stop: %.3f m (closed form %.3f m)\n", r.final_free_length_m - 10, dl);
  EXPECT_NEAR(r.final_free_length_m - 10, dl, 0.005 * dl);
  EXPECT_NEAR(r.t_deployed_s, m_r / 0.1, 0.05 * m_r / 0.1);  // within 0.5 % of the stop length: just before it
  ASSERT_TRUE(r.closed_loop);
  EXPECT_FALSE(r.closed_loop->spool_locked);
}

TEST(ClosedLoop, PassiveDeployerLocksWhenTheSpoolIsEmpty) {
  // Same force-free deployer with T₀ = 0.01 N and a 100 m spool: l(t) = 10 + t − T₀t²/(2 m_r) reaches 100 m at
  // t = (1 − √(1 − 2·90·T₀/m_r)) m_r/T₀; the spool locks there (located event) and the free length stays 100 m.
  const auto m = baseline({"/orbit/rate_rad_s=1e-7", "/deployment/initial_separation_rate_m_s=1",
                           law(R"({"kind":"passive_deployer","initial_length_m":10,"deployment_time_s":200,
      "tension_loop_time_s":0.1,"brake_schedule":0,
      "deployer":{"static_tension_N":0.01,"dynamic_coefficient":0,"spool_length_m":100}})"),
                           "/deployment/on_station_s=100"});
  const Result r = run(m.settings, m.common);
  const double k = 0.01 / m.common.reduced_mass_kg();
  const double t_lock = (1 - std::sqrt(1 - 2 * 90 * k)) / k;
  ASSERT_TRUE(r.closed_loop);
  EXPECT_TRUE(r.closed_loop->spool_locked);
  EXPECT_NEAR(r.t_deployed_s, t_lock, 0.3);  // the tension loop's 0.1 s lag
  EXPECT_NEAR(r.final_free_length_m, 100.0, 1e-6);
}

TEST(ClosedLoop, ReferenceTrackingDeploysTheBaselineAndEndsWithLessLibration) {
  // The paper's law as the reference, Rupp feedback on an ideal tension actuator: same schedule, feedback on top.
  const auto m = baseline({law(R"({"kind":"reference_tracking","initial_length_m":1,"gain_length":4,"gain_rate":2,
      "reference":{"kind":"constant_then_brake","initial_length_m":1,"exit_velocity_m_s":0.5,
                   "brake_length_m":19500,"final_length_m":20000}})")});
  const Result r = run(m.settings, m.common);
  const auto p = baseline();
  const Result rp = run(p.settings, p.common);
  EXPECT_EQ(r.t_deploy_end_s, 40998.0);  // the reference's schedule
  EXPECT_NEAR(r.final_free_length_m, 20000.0, 0.01 * 20000.0);
  EXPECT_LT(r.libration_amplitude_rad, 0.5 * rp.libration_amplitude_rad);
  EXPECT_TRUE(r.stable);
}

TEST(ClosedLoop, ReelSpeedLimitIsReportedAsSaturation) {
  // Retrieval from 20 km to 10 km with a 0.05 m/s reel: the law asks for more, the reel runs at its limit.
  const auto m = baseline({law(R"({"kind":"tension_control","initial_length_m":20000,"reference_length_m":10000,
      "gain_length":4,"gain_rate":2,"deployment_time_s":1,"max_reel_speed_m_s":0.05})"),
                           "/deployment/initial_separation_rate_m_s=0", "/deployment/on_station_s=20000"});
  const Result r = run(m.settings, m.common);
  ASSERT_TRUE(r.closed_loop);
  EXPECT_GT(r.closed_loop->saturated_time_s, 1000.0);
  EXPECT_GT(r.closed_loop->saturation_events, 0);
  EXPECT_LT(r.final_free_length_m, 20000.0 - 0.05 * 1000.0);  // it did reel in
}

TEST(ClosedLoop, EveryRunReportsWholeRunLibrationAndFinalLengthRate) {
  // Samples every 2 s: one falls exactly on t₂ = 40 998 s.
  auto m = baseline({"/deployment/output_interval_s=2"});
  const Result r = run(m.settings, m.common);
  double max_theta = 0;
  const Sample* at_end = nullptr;
  for (const Sample& q : r.samples) {
    max_theta = std::max(max_theta, std::abs(q.theta_rad));
    if (q.t_s == r.t_deploy_end_s) at_end = &q;
  }
  std::printf("max |θ| at steps %.9f, at 2 s samples %.9f\n", r.max_libration_rad, max_theta);
  // Output samples fall between the steps it sees: steps straddling the peak miss it by θ̈h²/8 (1.5e-6 rad here).
  EXPECT_GE(r.max_libration_rad, max_theta - 1e-5);
  EXPECT_LT(r.max_libration_rad, max_theta + 1e-3);
  EXPECT_GT(r.max_libration_rad, r.libration_amplitude_rad);  // the largest swing is during deployment
  ASSERT_NE(at_end, nullptr);
  const double dx = at_end->x2_m - at_end->x1_m, dz = at_end->z2_m - at_end->z1_m;
  const double ldot = (dx * (at_end->vx2_m_s - at_end->vx1_m_s) + dz * (at_end->vz2_m_s - at_end->vz1_m_s)) /
                      at_end->length_m;
  EXPECT_NEAR(r.final_length_rate_m_s, ldot, 1e-6);
  EXPECT_LT(std::abs(r.final_length_rate_m_s), 0.05);  // the reel stopped; only the axial oscillation moves
}

TEST(ClosedLoop, StabilityPutsThePaperLawBesideTheClosedLoopOnTheSameMission) {
  // dtes stability's law comparison: the paper's law and reference_tracking (the same schedule plus Rupp feedback),
  // W = ±0.01 rad/s. Same mission, same schedule; the feedback leaves less libration after the stop, and less spread
  // of it over W (the sensitivity to the initial swing rate).
  auto m = baseline();
  m.settings.stability.comparison_swing_rates_rad_s = {-0.01, 0.01};
  const auto c = compare_laws(m.settings, m.common);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].law, "paper");
  EXPECT_EQ(c[1].law, "reference_tracking");
  EXPECT_EQ(c[0].swing_rate_rad_s, -0.01);
  EXPECT_EQ(c[3].swing_rate_rad_s, 0.01);
  for (int i = 0; i < 2; ++i) {
    const auto& paper = c[static_cast<std::size_t>(2 * i)];
    const auto& closed = c[static_cast<std::size_t>(2 * i + 1)];
    EXPECT_TRUE(paper.stable && closed.stable);
    EXPECT_LT(closed.libration_amplitude_rad, 0.5 * paper.libration_amplitude_rad);
    EXPECT_NEAR(closed.t_deployed_s, paper.t_deployed_s, 0.02 * paper.t_deployed_s);
    EXPECT_GT(paper.max_libration_rad, paper.libration_amplitude_rad);
  }
  EXPECT_LT(std::abs(c[1].libration_amplitude_rad - c[3].libration_amplitude_rad),
            std::abs(c[0].libration_amplitude_rad - c[2].libration_amplitude_rad));
  // The paper's run here is exactly the mission's run at that W.
  auto w = baseline({"/deployment/initial_swing_rate_rad_s=0.01"});
  EXPECT_EQ(run(w.settings, w.common).max_tension_N, c[2].max_tension_N);
}

TEST(ClosedLoop, DeployerAndObservedInputErrorsNameThePath) {
  const std::string dep = R"({"kind":"passive_deployer","initial_length_m":10,"deployment_time_s":100,)";
  // A brake schedule outside the brake range, non-increasing lengths, a missing spool, an initial length beyond it.
  EXPECT_NE(input_error({law(dep + R"("brake_schedule":[[0,1],[100,7]],"deployer":{"spool_length_m":1000}})")})
                .find("/deployment/law/brake_schedule/1/1"),
            std::string::npos);
  EXPECT_NE(input_error({law(dep + R"("brake_schedule":[[0,1],[0,2]],"deployer":{"spool_length_m":1000}})")})
                .find("/deployment/law/brake_schedule/1"),
            std::string::npos);
  EXPECT_NE(input_error({law(dep + R"("brake_schedule":0,"deployer":{}})")}).find("/deployment/law/deployer/spool_length_m"),
            std::string::npos);
  EXPECT_NE(input_error({law(dep + R"("brake_schedule":0,"deployer":{"spool_length_m":5}})")})
                .find("/deployment/law/initial_length_m"),
            std::string::npos);
  // A deployer with tension_control is an error; so is a misspelt key in the deployer.
  EXPECT_NE(input_error({law(R"({"kind":"tension_control","initial_length_m":10,"reference_length_m":100,
      "gain_length":4,"gain_rate":2,"deployment_time_s":1,"deployer":{"spool_length_m":1000}})")})
                .find("/deployment/law/deployer"),
            std::string::npos);
  EXPECT_NE(input_error({law(dep + R"("brake_schedule":0,"deployer":{"spool_length_m":1000,"friction":0.1}})")})
                .find("/deployment/law/deployer/friction"),
            std::string::npos);
  // observed needs its source; negative values are errors.
  EXPECT_NE(input_error({"/deployment/observed={\"final_length_m\":100}"}).find("/deployment/observed/source"),
            std::string::npos);
  EXPECT_NE(input_error({"/deployment/observed={\"final_length_m\":-1,\"source\":\"x\"}"})
                .find("/deployment/observed/final_length_m"),
            std::string::npos);
  // The flight comparison of an observed baseline: the paper's 20 km, model against it.
  const auto m = baseline({"/deployment/observed={\"final_length_m\":20000,\"final_speed_m_s\":0.02,\"source\":\"t\"}"});
  const Result r = run(m.settings, m.common);
  ASSERT_EQ(r.flight_comparison.size(), 2u);
  EXPECT_EQ(r.flight_comparison[0].quantity, "final length");
  EXPECT_EQ(r.flight_comparison[0].model, 20000.0);
  EXPECT_TRUE(r.flight_comparison[1].upper_bound());
  EXPECT_EQ(r.flight_comparison[1].model, std::abs(r.final_exit_velocity_m_s));
}

TEST(ClosedLoop, LawKindsAreVariantsWithOneNameTable) {
  // /deployment/law/kind end to end (issue #23 item 3): the open-loop kinds (the OpenLoopLaw variant,
  // open_loop_laws.hpp) and the closed-loop ones (ControllerLaw, controllers.hpp) each have one name table made from
  // their registration; the mission's kind is the closed-loop one when there is a feedback law, while the law it holds
  // keeps its own spec (the reference of reference_tracking, with its parameters).
  for (const std::string& name : open_loop_law_kind_names()) {
    const auto spec = open_loop_law_named(name);
    ASSERT_TRUE(spec) << name;
    EXPECT_EQ(open_loop_law_kind_name(*spec), name);
  }
  EXPECT_FALSE(open_loop_law_named("fixed_length"));     // not a JSON kind
  EXPECT_FALSE(open_loop_law_named("tension_control"));  // a closed-loop kind
  EXPECT_STREQ(law_kind_name(DeploymentLaw::fixed_length(10)), "fixed_length");
  EXPECT_EQ(DeploymentLaw::fixed_length(10).spec(), nullptr);
  EXPECT_EQ(controller_kind_names(), (std::vector<std::string>{"tension_control", "length_rate_control",
                                                               "passive_deployer", "reference_tracking"}));
  EXPECT_EQ(open_loop_law_kind_names(), (std::vector<std::string>{"constant_then_brake", "three_phase", "table"}));
  EXPECT_EQ(open_loop_law_kinds_text(), "`constant_then_brake`, the paper's; `three_phase`; `table`");
  EXPECT_EQ(stability_map_kind_names(), (std::vector<std::string>{"constant_then_brake"}));
  const auto m = baseline({law(R"({"kind":"reference_tracking","initial_length_m":1,"gain_length":4,"gain_rate":2,
      "reference":{"kind":"three_phase","initial_length_m":1,"exit_velocity_m_s":0.5,"acceleration_time_s":100,
                   "brake_length_m":19500,"final_length_m":20000}})")});
  EXPECT_STREQ(law_kind_name(m.settings), "reference_tracking");
  ASSERT_NE(m.settings.law.spec(), nullptr);
  const auto* reference = std::get_if<ThreePhaseLaw>(m.settings.law.spec());
  ASSERT_NE(reference, nullptr);
  EXPECT_EQ(reference->acceleration_time_s, 100);
  EXPECT_FALSE(stability_map_law(m.settings.law));  // three_phase: the maps do not vary it
  EXPECT_STREQ(law_kind_name(baseline().settings), "constant_then_brake");
  EXPECT_EQ(baseline().settings.tether_model, TetherModel::massless);
  const auto beads = baseline({"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":4}"});
  EXPECT_EQ(beads.settings.tether_model, TetherModel::beads);
  EXPECT_STREQ(tether_model_name(beads.settings.tether_model), "beads");
  // The stability maps refuse a feedback law even when its reference is a constant_then_brake law.
  const auto tracked = baseline({law(R"({"kind":"reference_tracking","initial_length_m":1,"gain_length":4,
      "gain_rate":2,"reference":{"kind":"constant_then_brake","initial_length_m":1,"exit_velocity_m_s":0.5,
                   "brake_length_m":19500,"final_length_m":20000}})")});
  EXPECT_NE(dtes::test::error_of([&] { (void)run_stability(tracked.settings, tracked.common); })
                .find("this mission has \"reference_tracking\""),
            std::string::npos);
}

// Issue #22: the tension loop's first-order lag in the linear theory (MODEL.md §14). The quintic
// ε s⁵ + s⁴ + (b + 4ε) s³ + (a + 4) s² + (3b − 9ε) s + 3(a − 3), ε = ωτ, reduces to the quartic as τ → 0, and with
// the default τ = 10 s it predicts the simulated slowest decay where the quartic is 3 % short. The loop settles long
// by the second-order gravity gradient, Δl = 3 l_r δ/(a − 3), δ = (l_r/R)(M₁ − M₂)/M = 67.8 m here.
TEST(ClosedLoop, TensionLoopLagInTheLinearTheoryAndTheSettlingOffset) {
  const double w = 0.00106;
  ClosedLoopSettings s;
  TensionControlLaw tc;
  tc.tension.gain_length = 4;
  tc.tension.gain_rate = 2;
  s.law = tc;
  s.tension_loop_time_s = 10;
  const auto lt = linear_theory(s, w);
  ASSERT_TRUE(lt && lt->slowest_decay_time_s && lt->ideal_slowest_decay_time_s);
  ASSERT_EQ(lt->roots.size(), 5u);
  const double eps = w * 10;
  for (const auto& r : lt->roots) {  // each root solves the quintic written out by hand
    const std::complex<double> z(r.re_per_s / w, r.im_rad_s / w);
    const std::complex<double> p = eps * std::pow(z, 5) + std::pow(z, 4) + (2 + 4 * eps) * std::pow(z, 3) +
                                   8.0 * z * z + (6 - 9 * eps) * z + 3.0;
    EXPECT_LT(std::abs(p), 1e-9 * std::max(1.0, std::pow(std::abs(z), 5) * eps)) << z;
  }
  // τ → 0: the quintic's slow roots are the quartic's.
  s.tension_loop_time_s = 1e-6;
  const auto l0 = linear_theory(s, w);
  EXPECT_NEAR(*l0->slowest_decay_time_s, *l0->ideal_slowest_decay_time_s, 1e-6 * *l0->ideal_slowest_decay_time_s);
  // The lag slows the slowest decay.
  EXPECT_GT(*lt->slowest_decay_time_s, *lt->ideal_slowest_decay_time_s);

  // The issue's case, a = 4, b = 1.5, τ = 10 s: an independent simulation (issue #22) found the slowest decay at
  // 3 329 s where the quartic says 3 231.75 s; the quintic gives 3 321.8 s (0.2 % from it).
  std::get<TensionControlLaw>(s.law).tension.gain_rate = 1.5;
  s.tension_loop_time_s = 10;
  const auto l15 = linear_theory(s, w);
  EXPECT_NEAR(*l15->ideal_slowest_decay_time_s, 3231.75, 0.01);
  EXPECT_NEAR(*l15->slowest_decay_time_s, 3329.0, 0.005 * 3329.0);
  EXPECT_GT(std::abs(*l15->ideal_slowest_decay_time_s - 3329.0), 0.02 * 3329.0);

  const auto m = tension_control(4, 2);
  const Result r = run(m.settings, m.common);
  ASSERT_TRUE(r.closed_loop && r.closed_loop->linear);
  const LinearTheory& q = *r.closed_loop->linear;
  // Settling offset: closed form by hand (baseline masses 35/15 kg, R = 7 078 140 m) and the simulated end length.
  const double delta = (20000.0 / 7078140.0) * (35.0 - 15.0) / 50.0;
  const double offset = 3 * 20000.0 * delta / (4 - 3);
  EXPECT_NEAR(offset, 67.8, 0.05);
  ASSERT_TRUE(q.settling_offset_m);
  EXPECT_NEAR(*q.settling_offset_m, offset, 1e-9 * offset);
  std::printf("settled %.2f m long (theory %.2f m)\n", r.final_length_m - 20000.0, offset);
  EXPECT_NEAR(r.final_length_m - 20000.0, offset, 0.05 * offset);
}
