// What holds the massless baseline's step (issue #24 item 2; docs/MODEL.md §2.1): the run's equations in the tether
// frame (src/two_body.hpp, taut throughout: the baseline never goes slack), deployment + 20 000 s on station, its
// error norm at the module's tolerance 1e-8, restarted at the law's knots as the run is, integrated by
//   Dopri5         the run's Dormand–Prince 5(4) with dense output (its step and RHS counts, without the run's
//                  sampling, peaks and events);
//   Dopri5PI       Dopri5 with Hairer's PI step-size control (PiStepAdjuster) in place of odeint's default
//                  (fewer rejections, as many evaluations: BENCHMARKS.md);
//   Fehlberg78     Boost.Odeint's runge_kutta_fehlberg78, controlled (a higher-order pair, no dense output);
//   BulirschStoer  Boost.Odeint's bulirsch_stoer (extrapolation);
//   Exponential    the exponential Runge–Kutta 4(3) of axial_exponential.hpp, exact on the axial block (a
//                  prototype: MODEL.md §2.1 says what it reached and why the run does not use it);
//   QuasiStatic    Dopri5 on the transverse and centre-of-mass dynamics alone, the axial coordinate held at
//                  l = l₀(t), l̇ = l̇₀(t) (inextensible). Not the model: the step count an exact or implicit
//                  treatment of the axial mode could approach, since the transverse equations do not see T
//                  (ẇ = (d̈ − (d̈·ê)ê − 2l̇w)/l − |w|²ê: T acts along ê only).
//   ExpQuasi       the Exponential prototype on QuasiStatic's inextensible reduction (its block 0, so Krogstad's
//                  method is the classical Runge–Kutta 4 with the embedded 3rd-order estimate): what the 4(3) pair
//                  itself costs on the slow dynamics, so that Exponential / ExpQuasi is what the axial mode still
//                  costs when it is exact in the block, and QuasiStatic / ExpQuasi what the order costs.
//   ExpNoRateCoupling  Exponential with the transverse rates ẇ evaluated at l̇ = l̇₀(t) (not the model; two
//                  evaluations per call, so only its steps count): whether the axial oscillation's rate, through
//                  ẇ's −2l̇w/l, is what the axial mode still costs the exact-axial step (it is not: 4 301 steps).
// Counters: steps and rhs (right-hand-side evaluations), the figures BENCHMARKS.md records.
#include <benchmark/benchmark.h>

// odeint's controlled steppers copy a default-constructed error stepper whose std::array buffers are filled before
// use: GCC 12's -Wmaybe-uninitialized flags the copy (a false positive, in odeint's headers).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>

#include <string>

#include "../deployment/baseline_mission.hpp"
#include "tether_strands.hpp"
#include "axial_exponential.hpp"
#include "two_body.hpp"

namespace {

namespace odeint = boost::numeric::odeint;
using namespace dtes::deployment;
using namespace dtes::deployment::detail::two_body;
using S = State<2, 0>;
using Checker = dtes::deployment::detail::TwoBodyErrorChecker<2, 0>;

enum class Method { dopri5, dopri5_pi, fehlberg78, bulirsch_stoer, quasi_static, exponential, exponential_quasi_static,
                    exponential_no_rate_coupling };

struct Counts {
  long steps = 0, rhs = 0;
};

// The run's parameters and initial state (simulate.cpp's TwoBodyRun constructor, massless, no damper).
Params baseline_params(const fixture::Mission& m) {
  const dtes::Common& cm = m.common;
  Params p;
  p.g = detail::FrameGravity(cm.orbit);
  p.M1 = cm.main.mass_kg;
  p.M2 = cm.sub.mass_kg;
  p.EA = detail::axial_stiffness_N(cm.tether);
  p.damping = detail::MaterialDamping(cm.tether, cm.reduced_mass_kg());
  p.share1 = p.M2 / (p.M1 + p.M2);
  p.share2 = p.M1 / (p.M1 + p.M2);
  p.inv_mr = 1.0 / cm.reduced_mass_kg();
  return p;
}
S initial_state(const fixture::Mission& m, const Params& p) {
  const auto bodies = detail::initial_bodies(m.settings, p.M1, p.M2);
  std::array<std::array<double, 2>, 4> rv;  // r1, r2, v1, v2
  for (int b = 0; b < 2; ++b)
    for (int c = 0; c < 2; ++c) {
      rv[b][c] = bodies[b].r[detail::xyz_index(2, c)];
      rv[2 + b][c] = bodies[b].v[detail::xyz_index(2, c)];
    }
  return detail::two_body_state<2, 0>(p, rv[0], rv[1], rv[2], rv[3]);
}

// Hairer's PI step-size control (E. Hairer, S. P. Nørsett, G. Wanner, Solving ODEs I, 2nd ed., §II.4, and their
// DOPRI5 code: β = 0.04, exponent 1/5 − 0.75β, factors in [0.2, 10], no growth right after a rejection).
struct PiStepAdjuster {
  double err_old = 1e-4;
  bool rejected = false;
  double decrease_step(double dt, double err, int) {
    rejected = true;
    return dt / std::min(5.0, std::pow(err, 0.17) / 0.9);
  }
  double increase_step(double dt, double err, int) {
    const double fac = std::max(0.1, std::min(5.0, std::pow(err, 0.17) / std::pow(err_old, 0.04) / 0.9));
    err_old = std::max(err, 1e-4);
    double h = dt / fac;
    if (rejected) h = std::min(h, dt);
    rejected = false;
    return h;
  }
  bool check_step_size_limit(double) { return true; }
  double get_max_dt() const { return 0; }
};

// A stepper from t to t_end (the last step cut at t_end, as the run's segment end).
template <class Stepper, class System>
void step_segment(Stepper& st, System&& sys, S& x, double t, double t_end, double& dt, Counts& n) {
  st.initialize(x, t, dt);
  while (st.current_time() < t_end) {
    if (st.current_time() + st.current_time_step() > t_end)
      st.initialize(st.current_state(), st.current_time(), t_end - st.current_time());
    st.do_step(sys);
    ++n.steps;
  }
  x = st.current_state();
  dt = st.current_time_step();
}

// Dense-output Dopri5 from t to t_end.
template <class System>
void dopri5_segment(System&& sys, S& x, double t, double t_end, double& dt, double tol, Counts& n) {
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<S>, Checker>;
  odeint::dense_output_runge_kutta<Controlled> dense{Controlled(Checker{tol, tol})};
  step_segment(dense, sys, x, t, t_end, dt, n);
}

// The run's system with the axial block of its Jacobian (axial_exponential.hpp; taut, no damper).
struct AxialSystem {
  TwoBody<2, 0, OpenLoopReel> sys;
  bool no_rate_coupling = false;  // ExpNoRateCoupling (not the model): ẇ evaluated with l̇ = l̇₀(t)
  void operator()(const S& x, S& dxdt, double t) const {
    sys(x, dxdt, t);
    if (!no_rate_coupling) return;
    S y = x, dy;
    ReelInput in;
    in.t_s = t;
    y[Lay<2>::ldot] = sys.reel->evaluate(in, nullptr).exit_velocity_m_s;
    sys(y, dy, t);
    for (int c = 0; c < 2; ++c) dxdt[Lay<2>::w + c] = dy[Lay<2>::w + c];
  }
  std::pair<double, double> axial_block(const S& s, double t) const {
    const auto f = detail::two_body_frame<2, 0>(s, *sys.p);
    const TetherKinematics k = kinematics<2, 0, OpenLoopReel>(f, s, *sys.reel, t);
    const double inv_l0 = 1.0 / k.l0, cA = sys.p->damping.cA(k.l0);
    return {-sys.p->inv_mr * (sys.p->EA - cA * k.l0dot * inv_l0) * inv_l0, -sys.p->inv_mr * cA * inv_l0};
  }
};

// The exponential prototype from t to t_end.
template <class System>
void exponential_segment(System& sys, S& x, double t, double t_end, double& dt, double tol, Counts& n) {
  detail::AxialExponentialRK<S, Checker, Lay<2>::l> ex{Checker{tol, tol}};
  step_segment(ex, sys, x, t, t_end, dt, n);
}

// A system without an axial block (the inextensible reduction): the exponential prototype's block is 0.
template <class F>
struct NoAxialBlock {
  F* f;
  void operator()(const S& x, S& dxdt, double t) const { (*f)(x, dxdt, t); }
  std::pair<double, double> axial_block(const S&, double) const { return {0.0, 0.0}; }
};

template <class System>
void dopri5_pi_segment(System&& sys, S& x, double t, double t_end, double& dt, double tol, Counts& n) {
  using Controlled = odeint::controlled_runge_kutta<odeint::runge_kutta_dopri5<S>, Checker, PiStepAdjuster>;
  odeint::dense_output_runge_kutta<Controlled> dense{Controlled(Checker{tol, tol}, PiStepAdjuster{})};
  step_segment(dense, sys, x, t, t_end, dt, n);
}

Counts integrate(Method method, double tol) {
  const fixture::Mission m = fixture::baseline();
  const Params p = baseline_params(m);
  OpenLoopReel reel(m.settings.law);
  S x = initial_state(m, p);
  const double t_end = reel.t_deploy_end_s() + m.settings.on_station_s;
  std::vector<double> ends;
  for (double k : reel.breakpoints_s())
    if (k > 0 && k < t_end) ends.push_back(k);
  ends.push_back(t_end);
  Counts n;
  TwoBody<2, 0, OpenLoopReel> sys{&p, &reel, true, false, &n.rhs};
  // The inextensible reduction: l and l̇ from the law, their rates 0 (the state's l, l̇ stay unused).
  auto quasi_static = [&](const S& xs, S& ds, double t) {
    S y = xs;
    ReelInput in;
    in.t_s = t;
    const ReelOutput o = reel.evaluate(in, nullptr);
    y[Lay<2>::l] = o.free_length_m;
    y[Lay<2>::ldot] = o.exit_velocity_m_s;
    sys(y, ds, t);
    ds[Lay<2>::l] = ds[Lay<2>::ldot] = 0;
  };
  double t = 0, dt = 0.01;
  for (double te : ends) {
    reel.begin_segment(t);
    detail::renormalise_frame<2, 0>(x);
    if (method == Method::dopri5) {
      dopri5_segment(std::ref(sys), x, t, te, dt, tol, n);
    } else if (method == Method::dopri5_pi) {
      dopri5_pi_segment(std::ref(sys), x, t, te, dt, tol, n);
    } else if (method == Method::quasi_static) {
      dopri5_segment(quasi_static, x, t, te, dt, tol, n);
    } else if (method == Method::exponential || method == Method::exponential_no_rate_coupling) {
      AxialSystem axial{sys, method == Method::exponential_no_rate_coupling};
      exponential_segment(axial, x, t, te, dt, tol, n);
    } else if (method == Method::exponential_quasi_static) {
      NoAxialBlock<decltype(quasi_static)> reduced{&quasi_static};
      exponential_segment(reduced, x, t, te, dt, tol, n);
    } else if (method == Method::fehlberg78) {
      odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<S>, Checker> c{Checker{tol, tol}};
      n.steps += static_cast<long>(odeint::integrate_adaptive(c, std::ref(sys), x, t, te, dt));
    } else {
      odeint::bulirsch_stoer<S> bs(tol, tol);
      n.steps += static_cast<long>(odeint::integrate_adaptive(bs, std::ref(sys), x, t, te, dt));
    }
    t = te;
  }
  return n;
}

void BM_DeploymentStepLevers(benchmark::State& state, Method method) {
  Counts n;
  for (auto _ : state) {
    n = integrate(method, 1e-8);
    benchmark::DoNotOptimize(n.steps);
  }
  state.counters["steps"] = static_cast<double>(n.steps);
  state.counters["rhs"] = static_cast<double>(n.rhs);
}

}  // namespace

BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Dopri5, Method::dopri5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Dopri5PI, Method::dopri5_pi)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Fehlberg78, Method::fehlberg78)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, BulirschStoer, Method::bulirsch_stoer)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Exponential, Method::exponential)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, QuasiStatic, Method::quasi_static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, ExpQuasi, Method::exponential_quasi_static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, ExpNoRateCoupling, Method::exponential_no_rate_coupling)
    ->Unit(benchmark::kMillisecond);
