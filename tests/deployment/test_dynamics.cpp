// Physics of the two-body model independent of the paper (MODEL.md §2–3, §6 analytic checks).
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <cstdio>

#include "../bench/axial_exponential.hpp"
#include "baseline_mission.hpp"

using namespace dtes;
using namespace dtes::deployment;
using dtes::deployment::fixture::baseline;
using dtes::deployment::fixture::Mission;

namespace {
using State6 = std::array<double, 6>;

State6 integrate_free_body(const Orbit& o, State6 s, double t_end) {
  namespace odeint = boost::numeric::odeint;
  auto rhs = [&](const State6& x, State6& dx, double) {
    const auto a = free_body_acceleration(o, {x[0], x[1], x[2]}, {x[3], x[4], x[5]});
    for (int i = 0; i < 3; ++i) {
      dx[i] = x[3 + i];
      dx[3 + i] = a[i];
    }
  };
  odeint::integrate_adaptive(odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<State6>()), rhs, s,
                             0.0, t_end, 1.0);
  return s;
}

// Zero crossings of θ (linear interpolation between samples), t >= t_from.
std::vector<double> theta_crossings(const Result& r, double t_from) {
  std::vector<double> c;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    const Sample &a = r.samples[i - 1], &b = r.samples[i];
    if (a.t_s < t_from) continue;
    if ((a.theta_rad < 0) != (b.theta_rad < 0))
      c.push_back(a.t_s + (b.t_s - a.t_s) * a.theta_rad / (a.theta_rad - b.theta_rad));
  }
  return c;
}
}  // namespace

TEST(Gravity, TauMinusOneIsStableNearTheReferenceOrbit) {
  EXPECT_EQ(tau_minus_one(0.0), 0.0);
  // Series (1+u)^(-3/2) − 1 = −3u/2 + 15u²/8 − 35u³/16 for tiny u: no cancellation.
  for (double u : {1e-12, -3e-9, 5.6e-6}) {
    const double series = -1.5 * u + 1.875 * u * u - 2.1875 * u * u * u;
    EXPECT_NEAR(tau_minus_one(u), series, 1e-15 * std::abs(series)) << u;
  }
  for (double u : {-0.3, 0.2, 1.5}) EXPECT_NEAR(tau_minus_one(u), std::pow(1 + u, -1.5) - 1, 1e-15) << u;
}

TEST(Gravity, BodyAtRestAtTheOriginStaysThere) {
  const Orbit o = baseline().common.orbit;
  const State6 s = integrate_free_body(o, {0, 0, 0, 0, 0, 0}, 10 * 2 * M_PI / o.rate_rad_s);
  for (double v : s) EXPECT_EQ(v, 0.0);
}

TEST(Gravity, RadialOffsetDriftsLikeClohessyWiltshire) {
  // Body at rest 1 m below O (z toward the Earth): z = z0(4 − 3 cos ωt), x = 6 z0 (ωt − sin ωt) (linear CW);
  // nonlinear corrections are O(z0/R).
  const Orbit o = baseline().common.orbit;
  const double z0 = 1.0, t = 1500.0, w = o.rate_rad_s;
  const State6 s = integrate_free_body(o, {0, 0, z0, 0, 0, 0}, t);
  const double z_cw = z0 * (4 - 3 * std::cos(w * t)), x_cw = 6 * z0 * (w * t - std::sin(w * t));
  EXPECT_NEAR(s[2], z_cw, 1e-5 * z_cw);
  EXPECT_NEAR(s[0], x_cw, 1e-5 * x_cw);
  EXPECT_GT(s[0], 0.0);  // the lower body moves forward (MODEL.md §6 locus)
}

namespace {
// Tether held at length l, pre-stretched to the gravity-gradient equilibrium strain 3ω² m_r l / EA.
Mission fixed_length_mission(double length_m, double swing_rate_rad_s, double horizon_s) {
  Mission m = baseline();
  const Common& c = m.common;
  Settings& s = m.settings;
  s.law = DeploymentLaw::fixed_length(length_m);
  s.initial_separation_rate_m_s = 0;
  s.initial_swing_rate_rad_s = swing_rate_rad_s;
  const double EA = c.tether.strands * c.tether.youngs_modulus_Pa * c.tether.area_m2();  // every strand (MODEL.md §3)
  s.initial_strain = 3 * c.orbit.rate_rad_s * c.orbit.rate_rad_s * c.reduced_mass_kg() * length_m / EA;
  s.horizon_s = horizon_s;
  s.output_interval_s = 5;
  return m;
}
}  // namespace

TEST(TwoBody, InPlaneLibrationPeriodIsTwoPiOverRootThreeOmega) {
  // Rigid-dumbbell gravity-gradient libration: period 2π/(√3 ω) (MODEL.md §2 checks).
  const Mission m = fixed_length_mission(20000, 1e-4, 30000);
  const Result r = run(m.settings, m.common);
  const auto c = theta_crossings(r, 0);
  ASSERT_GE(c.size(), 9u);
  const double period = 2 * (c.back() - c.front()) / static_cast<double>(c.size() - 1);
  const double expected = 2 * M_PI / (std::sqrt(3.0) * m.common.orbit.rate_rad_s);
  std::printf("libration period %.2f s, 2π/(√3ω) = %.2f s\n", period, expected);
  EXPECT_NEAR(period, expected, 0.01 * expected);
  EXPECT_EQ(r.slack_events, 0);
}

TEST(TwoBody, OnStationTensionApproachesGravityGradientValue) {
  // T → 3ω² m_r l on station (MODEL.md §6): for a tether held at l, and for the baseline after the stop.
  const Mission m = fixed_length_mission(20000, 0, 20000);
  const Result r = run(m.settings, m.common);
  const double T_gg = 3 * std::pow(m.common.orbit.rate_rad_s, 2) * m.common.reduced_mass_kg() * 20000;
  EXPECT_NEAR(r.on_station_mean_tension_N, T_gg, 0.01 * T_gg);
  EXPECT_NEAR(r.max_tension_N, T_gg, 0.01 * T_gg);  // started in equilibrium: no oscillation to speak of
  const Mission b = baseline();
  const Result rb = run(b.settings, b.common);
  EXPECT_NEAR(rb.gravity_gradient_tension_N, T_gg, 1e-12);
  EXPECT_NEAR(rb.on_station_mean_tension_N, T_gg, 0.01 * T_gg);
}

TEST(TwoBody, SlackTetherHasExactlyZeroTension) {
  // Bodies approaching each other along a 100 m tether: it goes slack, then gravity gradient re-tensions it.
  Mission m = fixed_length_mission(100, 0, 4000);
  m.settings.initial_strain = 0;
  m.settings.initial_separation_rate_m_s = -0.02;
  m.settings.output_interval_s = 1;
  const Result r = run(m.settings, m.common);
  EXPECT_GE(r.slack_events, 1);
  int slack = 0, taut = 0;
  for (const Sample& q : r.samples) {
    if (q.length_m < q.free_length_m) {
      ++slack;
      EXPECT_EQ(q.tension_N, 0.0) << "t = " << q.t_s;
    } else if (q.tension_N > 0) {
      ++taut;
    }
  }
  EXPECT_GT(slack, 10);
  EXPECT_GT(taut, 10);
}

TEST(TwoBody, ResultsConvergeAsToleranceTightens) {
  Mission m = baseline();
  m.settings.keep_samples = false;
  auto at = [&](double tol) {
    Settings s = m.settings;
    s.relative_tolerance = s.absolute_tolerance = tol;
    return run(s, m.common);
  };
  const Result a = at(1e-8), b = at(1e-10);
  const double dT = std::abs(a.max_tension_N - b.max_tension_N);
  const double dth = std::abs(a.libration_amplitude_rad - b.libration_amplitude_rad);
  const double dsw = std::abs(a.max_swing_m - b.max_swing_m);
  std::printf("tolerance 1e-8 vs 1e-10: |ΔT_max| = %.3g N, |Δθ_amp| = %.3g rad, |Δswing| = %.3g m, steps %ld vs %ld\n",
              dT, dth, dsw, a.steps, b.steps);
  EXPECT_LT(dT, 1e-4 * b.max_tension_N);
  EXPECT_LT(dth, 1e-4 * b.libration_amplitude_rad);
  EXPECT_LT(dsw, 1e-4 * b.max_swing_m);
  EXPECT_EQ(a.slack_events, b.slack_events);
}

TEST(TwoBody, ThreeDimensionalModelWithZeroOutOfPlaneStateReproducesTwoD) {
  Mission m = baseline();
  m.settings.keep_samples = false;
  const Result r2 = run(m.settings, m.common);
  m.settings.dimensions = 3;
  const Result r3 = run(m.settings, m.common);
  EXPECT_NEAR(r3.max_tension_N, r2.max_tension_N, 1e-6 * r2.max_tension_N);
  EXPECT_NEAR(r3.libration_amplitude_rad, r2.libration_amplitude_rad, 1e-6 * r2.libration_amplitude_rad);
  EXPECT_NEAR(r3.max_swing_m, r2.max_swing_m, 1e-6 * r2.max_swing_m);
  EXPECT_EQ(r3.out_of_plane_amplitude_rad, 0.0);
}

TEST(TwoBody, CsvHasTheDocumentedHeaderAndOneRowPerSample) {
  Mission m = baseline({"/deployment/on_station_s=100", "/deployment/output_interval_s=1000"});
  const Result r = run(m.settings, m.common);
  const std::string csv = time_series_csv(r);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,x1_m,z1_m,x2_m,z2_m,vx1_m_s,vz1_m_s,vx2_m_s,vz2_m_s,free_length_m,length_m,tension_N,theta_rad");
  const auto rows = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(static_cast<std::size_t>(rows), r.samples.size() + 1);
  // 0, 1000, ..., 41000 plus the end 41098
  EXPECT_EQ(r.samples.size(), 43u);
  EXPECT_EQ(r.samples.back().t_s, 41098.0);
  EXPECT_EQ(r.samples[39].t_s, 39000.0);
}

// The exponential Runge–Kutta prototype of the step-lever benchmark (tests/bench/axial_exponential.hpp, MODEL.md
// §2.1) is exact on the free damped axial oscillator with a constant forcing, u'' + 2ζωu' + ω²u = F, at any hω (its
// point: the stiff mode no longer limits the step), step end and dense output, against the closed form
// u = F/ω² + e^(−ζωt)(A cos ω_d t + B sin ω_d t). An explicit pair is unstable beyond hω ≈ 3.3.

namespace {
using Pair = std::array<double, 2>;
struct NoError {  // the step is taken as asked: this checks the formula, not the control
  double error(const Pair&, const Pair&, const Pair&, double) const { return 0.0; }
};
struct DampedOscillator {
  double w, zeta, F;
  void operator()(const Pair& u, Pair& du, double) const {
    du[0] = u[1];
    du[1] = -w * w * u[0] - 2 * zeta * w * u[1] + F;
  }
  std::pair<double, double> axial_block(const Pair&, double) const { return {-w * w, -2 * zeta * w}; }
};
}  // namespace

TEST(AxialExponential, ExactOnTheForcedDampedOscillatorAtAnyStep) {
  const DampedOscillator sys{2.0, 0.01, 3.0};
  const double wd = sys.w * std::sqrt(1 - sys.zeta * sys.zeta), A = 1 - sys.F / (sys.w * sys.w),
               B = sys.zeta * sys.w * A / wd;
  auto exact = [&](double t) {
    return sys.F / (sys.w * sys.w) + std::exp(-sys.zeta * sys.w * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
  };
  for (double hw : {0.2, 2.0, 20.0, 100.0}) {
    const double h = hw / sys.w;
    detail::AxialExponentialRK<Pair, NoError, 0> step{NoError{}};
    step.initialize({1.0, 0.0}, 0.0, h);
    DampedOscillator s = sys;
    step.do_step(s);
    Pair mid;
    step.calc_state(0.37 * h, mid);
    EXPECT_NEAR(step.current_state()[0], exact(h), 1e-13) << hw;
    EXPECT_NEAR(mid[0], exact(0.37 * h), 1e-13) << hw;
  }
}
