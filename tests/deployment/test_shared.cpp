// The dynamics and diagnostics shared by the massless and bead models (src/dynamics.hpp, src/diagnostics.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "baseline_mission.hpp"
#include "diagnostics.hpp"
#include "dtes_test.hpp"
#include "dynamics.hpp"
#include "events.hpp"
#include "two_body.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;
using dtes::test::error_of;

TEST(Shared, InitialBodiesHaveTheCentreOfMassAtRestAtO) {
  auto m = baseline({"/deployment/dimensions=3", "/deployment/initial_out_of_plane_angle_rad=0.3",
                     "/deployment/initial_out_of_plane_rate_rad_s=0.002", "/deployment/initial_swing_rate_rad_s=-0.01",
                     "/deployment/initial_separation_rate_m_s=0.7"});
  m.settings.initial_strain = 0.01;
  const double M1 = m.common.main.mass_kg, M2 = m.common.sub.mass_kg;
  const auto b = detail::initial_bodies(m.settings, M1, M2);
  double sep2 = 0, rate = 0;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(M1 * b[0].r[c] + M2 * b[1].r[c], 0.0, 1e-13) << c;
    EXPECT_NEAR(M1 * b[0].v[c] + M2 * b[1].v[c], 0.0, 1e-13) << c;
    sep2 += (b[1].r[c] - b[0].r[c]) * (b[1].r[c] - b[0].r[c]);
  }
  const double sep = std::sqrt(sep2);
  EXPECT_NEAR(sep, 1.01, 1e-15);
  for (int c = 0; c < 3; ++c) rate += (b[1].r[c] - b[0].r[c]) / sep * (b[1].v[c] - b[0].v[c]);
  EXPECT_NEAR(rate, 0.7, 1e-15);  // the rotations add no separation rate
  EXPECT_NEAR(b[1].r[1] - b[0].r[1], 1.01 * std::sin(0.3), 1e-15);
  // 2-D ignores the out-of-plane settings: y stays 0.
  m.settings.dimensions = 2;
  for (const auto& body : detail::initial_bodies(m.settings, M1, M2)) {
    EXPECT_EQ(body.r[1], 0.0);
    EXPECT_EQ(body.v[1], 0.0);
  }
  EXPECT_EQ(detail::xyz_index(2, 1), 2);
  EXPECT_EQ(detail::xyz_index(3, 1), 1);
}

TEST(Shared, FrameGravityIsThePublicFreeBodyAcceleration) {
  const auto m = baseline();
  const detail::FrameGravity g(m.common.orbit);
  const std::array<double, 3> r{120.0, -35.0, 800.0}, v{0.3, 0.05, -0.2};
  double a3[3], a2[2];
  g.accel<3>(r.data(), v.data(), a3);
  const auto pub = free_body_acceleration(m.common.orbit, r, v);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(a3[c], pub[c]) << c;
  const double r2[2] = {120.0, 800.0}, v2[2] = {0.3, -0.2};
  g.accel(2, r2, v2, a2);  // run-time dimension (bead model) = the 3-D one at y = 0
  const auto p0 = free_body_acceleration(m.common.orbit, {120.0, 0.0, 800.0}, {0.3, 0.0, -0.2});
  EXPECT_EQ(a2[0], p0[0]);
  EXPECT_EQ(a2[1], p0[2]);
  EXPECT_EQ(detail::tau_minus_one_inline(0.2), tau_minus_one(0.2));
}

TEST(Shared, StrainAndTension) {
  const detail::Strain s = detail::tether_strain(11.0, 1.0, 10.0, 0.5);  // ξ = 0.1, ξ̇ = (10 − 5.5)/100
  EXPECT_DOUBLE_EQ(s.xi, 0.1);
  EXPECT_DOUBLE_EQ(s.xidot, 0.045);
  EXPECT_DOUBLE_EQ(detail::viscoelastic_force(100.0, 2.0, s), 10.09);
  EXPECT_TRUE(detail::pulls(s, 10.09));
  EXPECT_FALSE(detail::pulls({-1e-3, 1.0}, 1.0));  // slack: no compression, whatever the rate
  EXPECT_FALSE(detail::pulls({1e-3, -1.0}, -0.5));  // taut length but shortening fast: no push either
}

TEST(Shared, CollisionAlwaysRecordsTheTimeOfInstability) {
  Result r;
  detail::Diagnostics d(r, 0.0, false);
  d.collision(12.5);
  EXPECT_TRUE(r.collided);
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.t_unstable_s, 12.5);
  // An earlier violation of the paper's criterion stays the recorded time.
  Result r2;
  detail::Diagnostics d2(r2, 0.0, false);
  Sample q{};
  q.t_s = 3.0;
  q.z2_m = -1.0;
  d2.observe(q, 0.0);
  d2.collision(7.0);
  EXPECT_EQ(r2.t_unstable_s, 3.0);
}

TEST(Shared, BeadModelWithoutBeadsReproducesTheMasslessModel) {
  // A segment longer than the tether: no bead is ever inserted, the chain is the two-body system with the same
  // gravity, initial conditions and tension law (the slack clamp in the RHS instead of located switches).
  auto m = baseline({"/deployment/on_station_s=2000", "/deployment/relative_tolerance=1e-9",
                     "/deployment/absolute_tolerance=1e-9"});
  m.settings.keep_samples = false;
  const Result a = run(m.settings, m.common);
  m.settings.tether_model = TetherModel::beads;
  m.settings.beads.segment_length_m = 30000;
  const Result b = run(m.settings, m.common);
  EXPECT_EQ(b.bead_count, 0);
  EXPECT_NEAR(b.max_tension_N, a.max_tension_N, 1e-4 * a.max_tension_N);
  EXPECT_NEAR(b.libration_amplitude_rad, a.libration_amplitude_rad, 1e-4 * a.libration_amplitude_rad);
  EXPECT_NEAR(b.final_length_m, a.final_length_m, 1e-3);
  EXPECT_EQ(b.axial_period_s, a.axial_period_s);
  EXPECT_NEAR(b.axial_amplitude_start_m, a.axial_amplitude_start_m, 0.02 * a.axial_amplitude_start_m);
}

TEST(Shared, OnStationLengthRecordIsBoundedForBothModels) {
  // 1e9 s on station would need ~1.4e8 records of the 145 s axial period's twentieths: rejected before the run.
  for (const char* model : {"massless", "beads"}) {
    auto m = baseline({"/deployment/on_station_s=1e9", "/deployment/output_interval_s=1000"});
    m.settings.keep_samples = false;
    if (std::string(model) == "beads") {
      m.settings.tether_model = TetherModel::beads;
      m.settings.beads.count = 3;
    }
    const std::string e = error_of([&] { run(m.settings, m.common); });
    EXPECT_NE(e.find("/deployment/on_station_s"), std::string::npos) << model << ": " << e;
  }
}

// The massless model's tether-frame state (two_body.hpp) against the bodies' Cartesian form it replaces: the round
// trip gives the bodies back, and the frame's accelerations are the Cartesian equations (MODEL.md §2) of both
// bodies with the tension +Tê/M₁, −Tê/M₂, transformed by hand: r̈_c, l̈ = d̈·ê + l|ê̇|², ê̈ from d̈.
TEST(Shared, TetherFrameStateIsTheTwoBodiesCartesianState) {
  const auto m = dtes::deployment::fixture::baseline();
  detail::TwoBodyParams p;
  p.g = detail::FrameGravity(m.common.orbit);
  p.M1 = 35;
  p.M2 = 15;
  p.share1 = 15.0 / 50;
  p.share2 = 35.0 / 50;
  p.inv_mr = 50.0 / (35.0 * 15.0);
  const std::array<double, 3> r1{-120.0, 8.0, -3000.0}, r2{450.0, -20.0, 7000.0}, v1{0.01, 0.002, -0.15},
      v2{-0.03, 0.001, 0.35};
  const auto s = detail::two_body_state<3, 0>(p, r1, r2, v1, v2);
  const auto f = detail::two_body_frame<3, 0>(s, p);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f.r1[c], r1[c], 1e-9) << c;
    EXPECT_NEAR(f.r2[c], r2[c], 1e-9) << c;
    EXPECT_NEAR(f.v1[c], v1[c], 1e-15) << c;
    EXPECT_NEAR(f.v2[c], v2[c], 1e-15) << c;
  }
  const double l = std::sqrt(570.0 * 570.0 + 28.0 * 28.0 + 10000.0 * 10000.0);
  EXPECT_NEAR(f.l, l, 1e-9);
  // Accelerations with a tension T (slack mode off: taut, no damper): Cartesian form of both bodies.
  const double T = 0.75;
  std::array<double, 3> a1, a2, e;
  p.g.accel<3>(r1.data(), v1.data(), a1.data());
  p.g.accel<3>(r2.data(), v2.data(), a2.data());
  for (int c = 0; c < 3; ++c) {
    e[c] = (r2[c] - r1[c]) / l;
    a1[c] += T * e[c] / p.M1;
    a2[c] -= T * e[c] / p.M2;
  }
  // The frame's rates from the same physics, assembled as TwoBody does (with the tension given).
  using L = detail::TwoBodyLayout<3>;
  double dd_e = 0, w2 = 0;
  for (int c = 0; c < 3; ++c) {
    dd_e += (a2[c] - a1[c]) * f.e[c];
    w2 += f.w[c] * f.w[c];
  }
  const double ldd = dd_e + f.l * w2;  // l̈
  // l̈ by differentiating l = |r₂ − r₁| twice: l̈ = (|ḋ|² + d·d̈ − l̇²)/l.
  double dv2 = 0, d_dd = 0;
  for (int c = 0; c < 3; ++c) {
    dv2 += (v2[c] - v1[c]) * (v2[c] - v1[c]);
    d_dd += (r2[c] - r1[c]) * (a2[c] - a1[c]);
  }
  EXPECT_NEAR(ldd, (dv2 + d_dd - s[L::ldot] * s[L::ldot]) / l, 1e-15);
  EXPECT_NEAR(s[L::ldot], ((r2[0] - r1[0]) * (v2[0] - v1[0]) + (r2[1] - r1[1]) * (v2[1] - v1[1]) +
                           (r2[2] - r1[2]) * (v2[2] - v1[2])) / l, 1e-15);
}

// The run's maxima are located inside a step (events.hpp refine_maximum): a cosine peak bracketed far off-centre.
TEST(Shared, PeakInsideAStepIsLocated) {
  int calls = 0;
  auto f = [&](double t) {
    ++calls;
    return std::cos(0.061 * (t - 7.3));  // the baseline's axial mode on station, peak at t = 7.3 s
  };
  const double t = detail::refine_maximum(f, 0.0, f(0.0), 5.0, f(5.0), 20.0, f(20.0));
  EXPECT_NEAR(t, 7.3, 1e-5);
  EXPECT_LT(calls, 3 + 9);
  // Beside the middle: the parabola's vertex brackets it (a rising to past c's value is not needed).
  const double u = detail::parabola_vertex(0.0, f(0.0), 2.0, f(2.0), 4.0, f(4.0));
  EXPECT_GT(u, 4.0);  // the peak at 7.3 is outside [0, 4]: the caller skips it
  EXPECT_TRUE(std::isnan(detail::parabola_vertex(0.0, 0.0, 1.0, -1.0, 2.0, 0.0)));  // convex: no maximum
}
