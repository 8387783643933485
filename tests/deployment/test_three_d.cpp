// 3-D model (MODEL.md §2 full nonlinear gravity, §7 out-of-plane motion).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "baseline_mission.hpp"

using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;

namespace {
std::vector<double> phi_crossings(const Result& r, double t_from) {
  std::vector<double> c;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const Sample &a = r.samples[i - 1], &b = r.samples[i];
    if (a.t_s < t_from) continue;
    if ((a.phi_rad < 0) != (b.phi_rad < 0))
      c.push_back(a.t_s + (b.t_s - a.t_s) * a.phi_rad / (a.phi_rad - b.phi_rad));
  }
  return c;
}
double max_abs_phi(const Result& r, double t0, double t1) {
  double m = 0;
  for (const Sample& q : r.samples)
    if (q.t_s >= t0 && q.t_s < t1) m = std::max(m, std::abs(q.phi_rad));
  return m;
}
}  // namespace

TEST(ThreeD, OutOfPlaneLibrationPeriodAfterDeploymentIsTwoPiOverTwoOmega) {
  // Gravity-gradient out-of-plane libration of a dumbbell: frequency 2ω (MODEL.md §2 checks, §7).
  auto m = baseline();
  m.settings.dimensions = 3;
  m.settings.initial_out_of_plane_angle_rad = 0.3;
  const Result r = run(m.settings, m.common);
  const auto c = phi_crossings(r, r.t_deploy_end_s);
  ASSERT_GE(c.size(), 10u);
  const double period = 2 * (c.back() - c.front()) / static_cast<double>(c.size() - 1);
  const double expected = 2 * M_PI / (2 * m.common.orbit.rate_rad_s);
  std::printf("out-of-plane period on station %.1f s, 2π/(2ω) = %.1f s\n", period, expected);
  EXPECT_NEAR(period, expected, 0.01 * expected);
  EXPECT_GT(r.out_of_plane_amplitude_rad, 0.0);
}

TEST(ThreeD, OutOfPlaneAngleShrinksDuringReelOut) {
  // Angular momentum m_r l² φ̇ is nearly conserved while l grows: the out-of-plane swing decays during reel-out
  // (paper: "in deployment, tether in-plane and out-of-plane swing angle decreases").
  for (double rate : {0.0, 0.002}) {
    auto m = baseline();
    m.settings.dimensions = 3;
    m.settings.initial_out_of_plane_angle_rad = 0.3;
    m.settings.initial_out_of_plane_rate_rad_s = rate;
    const Result r = run(m.settings, m.common);
    const double early = max_abs_phi(r, 3000, 9000), mid = max_abs_phi(r, 15000, 21000),
                 late = max_abs_phi(r, 30000, 36000);
    std::printf("max|φ| for l0 in 1.5–4.5 km: %.4f, 7.5–10.5 km: %.4f, 15–18 km: %.4f rad\n", early, mid, late);
    EXPECT_GT(early, 1.5 * mid);
    EXPECT_GT(mid, 1.3 * late);
    EXPECT_LT(r.out_of_plane_amplitude_rad, 0.1 * 0.3);
    EXPECT_TRUE(r.stable);
  }
}

TEST(ThreeD, CsvAddsOutOfPlaneColumns) {
  auto m = baseline({"/deployment/dimensions=3", "/deployment/initial_out_of_plane_angle_rad=0.1",
                     "/deployment/on_station_s=0", "/deployment/output_interval_s=5000"});
  const Result r = run(m.settings, m.common);
  const std::string csv = time_series_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,x1_m,z1_m,x2_m,z2_m,vx1_m_s,vz1_m_s,vx2_m_s,vz2_m_s,free_length_m,length_m,tension_N,theta_rad,"
            "y1_m,y2_m,vy1_m_s,vy2_m_s,phi_rad");
  EXPECT_NEAR(r.samples.front().phi_rad, 0.1, 1e-12);
  EXPECT_NEAR(r.samples.front().y2_m - r.samples.front().y1_m, std::sin(0.1), 1e-12);
  EXPECT_TRUE(to_json(r).contains("out_of_plane_amplitude_rad"));
}
