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
//   Imex           the additive Runge–Kutta 5(4) of axial_imex.hpp, implicit (L-stable) on the tension and stretch
//                  rate only: whether an implicit axial treatment lets the step grow (it does not: 7 577 steps);
//   Dopri5Tight, ImexTight  the same at 1e-11, whose final state is the others' reference.
// Counters: steps and rhs (right-hand-side evaluations), the figures BENCHMARKS.md records, and the final l, l̇, θ.
#include <benchmark/benchmark.h>

// odeint's controlled steppers copy a default-constructed error stepper whose std::array buffers are filled before
// use: GCC 12's -Wmaybe-uninitialized flags the copy (a false positive, in odeint's headers).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>

#include <string>

#include "../deployment/baseline_mission.hpp"
#include "tether_strands.hpp"
#include "axial_exponential.hpp"
#include "axial_imex.hpp"
#include "two_body.hpp"

namespace {

namespace odeint = boost::numeric::odeint;
using namespace dtes::deployment;
using namespace dtes::deployment::detail::two_body;
using S = State<2, 0>;
using Checker = dtes::deployment::detail::TwoBodyErrorChecker<2, 0>;

enum class Method { dopri5, dopri5_pi, fehlberg78, bulirsch_stoer, quasi_static, exponential, exponential_quasi_static,
                    exponential_no_rate_coupling, imex };

struct Counts {
  long steps = 0, rhs = 0;
  double l_end = 0, theta_end = 0, ldot_end = 0;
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
  // The block and the law's (l₀, l̇₀), about which the IMEX prototype takes it (axial_imex.hpp).
  std::array<double, 4> axial_affine(const S& s, double t) const {
    const auto f = detail::two_body_frame<2, 0>(s, *sys.p);
    const TetherKinematics k = kinematics<2, 0, OpenLoopReel>(f, s, *sys.reel, t);
    const double inv_l0 = 1.0 / k.l0, cA = sys.p->damping.cA(k.l0);
    return {-sys.p->inv_mr * (sys.p->EA - cA * k.l0dot * inv_l0) * inv_l0, -sys.p->inv_mr * cA * inv_l0, k.l0,
            k.l0dot};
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
    } else if (method == Method::imex) {
      AxialSystem axial{sys, false};
      detail::AxialImexARK<S, Checker, Lay<2>::l> ark{Checker{tol, tol}};
      step_segment(ark, axial, x, t, te, dt, n);
    } else if (method == Method::fehlberg78) {
      odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<S>, Checker> c{Checker{tol, tol}};
      n.steps += static_cast<long>(odeint::integrate_adaptive(c, std::ref(sys), x, t, te, dt));
    } else {
      odeint::bulirsch_stoer<S> bs(tol, tol);
      n.steps += static_cast<long>(odeint::integrate_adaptive(bs, std::ref(sys), x, t, te, dt));
    }
    t = te;
  }
  n.l_end = x[Lay<2>::l];
  n.ldot_end = x[Lay<2>::ldot];
  n.theta_end = std::atan2(x[Lay<2>::e], x[Lay<2>::e + 1]);
  return n;
}

void BM_DeploymentStepLevers(benchmark::State& state, Method method, double tol = 1e-8) {
  Counts n;
  for (auto _ : state) {
    n = integrate(method, tol);
    benchmark::DoNotOptimize(n.steps);
  }
  state.counters["steps"] = static_cast<double>(n.steps);
  state.counters["rhs"] = static_cast<double>(n.rhs);
  state.counters["l_end"] = n.l_end;
  state.counters["ldot_end"] = n.ldot_end;
  state.counters["theta_end"] = n.theta_end;
}

// StepProbe (MODEL.md §2.1): one step of size h = 1 … 64 s from the reference state at t0 (Dormand–Prince at
// 1e-13), by the IMEX prototype and by the run's Dormand–Prince, each against the reference integrated over the
// same step: the errors in l, l̇ and w, the embedded estimates of l̇'s, and the IMEX step's error norm (stderr);
// then whether the reference carries an axial oscillation there (l̇'s second differences on a 0.5 s grid).
void BM_DeploymentStepProbe(benchmark::State& state) {
  const fixture::Mission m = fixture::baseline();
  const Params p = baseline_params(m);
  OpenLoopReel reel(m.settings.law);
  Counts n;
  TwoBody<2, 0, OpenLoopReel> sys{&p, &reel, true, false, &n.rhs};
  AxialSystem axial{sys, false};
  const double t0 = state.range(0);
  reel.begin_segment(0);
  S x = initial_state(m, p);
  double dt = 0.01;
  dopri5_segment(std::ref(sys), x, 0, t0, dt, 1e-13, n);
  for (auto _ : state) {
  }
  for (double h : {1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0}) {
    S ref = x;
    double dt2 = 0.01;
    dopri5_segment(std::ref(sys), ref, t0, t0 + h, dt2, 1e-13, n);
    detail::AxialImexARK<S, Checker, Lay<2>::l> ark{Checker{1e-8, 1e-8}};
    ark.initialize(x, t0, h);
    const double en = ark.trial(axial, h);
    const S& y = ark.trial_state();
    using odeint_dp = odeint::runge_kutta_dopri5<S>;
    odeint_dp dp;
    S ydp = x, edp;
    dp.do_step(std::ref(sys), ydp, t0, h, edp);
    std::fprintf(stderr, "h %5.1f s  IMEX: δl %.3e δl̇ %.3e δw %.3e est. δl̇ %.3e norm %.3g | Dormand–Prince: δl %.3e δl̇ %.3e δw %.3e est. δl̇ %.3e\n", h,
                 y[Lay<2>::l] - ref[Lay<2>::l], y[Lay<2>::ldot] - ref[Lay<2>::ldot], y[Lay<2>::w] - ref[Lay<2>::w],
                 ark.trial_error()[Lay<2>::ldot], en, ydp[Lay<2>::l] - ref[Lay<2>::l],
                 ydp[Lay<2>::ldot] - ref[Lay<2>::ldot], ydp[Lay<2>::w] - ref[Lay<2>::w], edp[Lay<2>::ldot]);
  }
  // The reference's l̇ on a 0.5 s grid over 200 s, minus its cubic fit: the axial oscillation left.
  std::vector<double> ts, vs;
  S y = x;
  double dt3 = 0.01;
  for (int i = 0; i <= 400; ++i) {
    const double ta = t0 + 0.5 * i;
    if (i > 0) dopri5_segment(std::ref(sys), y, ta - 0.5, ta, dt3, 1e-13, n);
    ts.push_back(ta - t0);
    vs.push_back(y[Lay<2>::ldot]);
  }
  double vmax = -1e9, vmin = 1e9;
  for (std::size_t i = 1; i + 1 < vs.size(); ++i) {
    const double curv = vs[i + 1] - 2 * vs[i] + vs[i - 1];
    vmax = std::max(vmax, curv);
    vmin = std::min(vmin, curv);
  }
  ReelInput at0;
  at0.t_s = t0;
  std::fprintf(stderr, "l̇'s second difference on 0.5 s over 200 s: %.3e … %.3e m/s (ω₁ = %.4f rad/s)\n", vmin, vmax,
               std::sqrt(p.EA * p.inv_mr / reel.evaluate(at0, nullptr).free_length_m));
}
BENCHMARK(BM_DeploymentStepProbe)->Arg(20000)->Iterations(1);

}  // namespace

BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Dopri5, Method::dopri5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Dopri5Tight, Method::dopri5, 1e-11)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Imex, Method::imex)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, ImexTight, Method::imex, 1e-11)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Dopri5PI, Method::dopri5_pi)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Fehlberg78, Method::fehlberg78)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, BulirschStoer, Method::bulirsch_stoer)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, Exponential, Method::exponential)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, QuasiStatic, Method::quasi_static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, ExpQuasi, Method::exponential_quasi_static)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DeploymentStepLevers, ExpNoRateCoupling, Method::exponential_no_rate_coupling)
    ->Unit(benchmark::kMillisecond);
