#pragma once
// The massless model's state and right-hand side (MODEL.md §2–5), integrated by simulate.cpp.
//
// Coordinates: centre of mass and tether frame, not the two bodies' Cartesian states. The elastic tether's axial
// mode is stiff (ω₁ = √(EA/(m_r l₀)), 0.06–8.6 rad/s on the baseline against the orbit's 1e-3 rad/s). In body
// coordinates the slow solution's curvature (the Coriolis turn of a paying-out tether, ~5e-4 m/s²) projects onto
// that mode, and an explicit Runge–Kutta step's error on it grows as h⁵ω₁³·(curvature): on the baseline at
// 1e-8 the step was held at 1/17 of the axial period, 13 555 steps (the Rosenbrock 4(3) pair, L-stable, took
// 15 869: not a stability limit). In the tether frame the axial coordinate l is the body distance itself, whose
// slow part is almost straight (l ≈ l₀(1 + ξ)): 5 098 steps on the same run at the same tolerance (issue #24),
// still held by the explicit pair on the stiff axial mode at hω₁ ≈ 1.5 (MODEL.md §2.1 says what would move it).
// The state:
//   r_c, v_c   centre of mass (D components each), r̈_c = (M₁ g(r₁, v₁) + M₂ g(r₂, v₂))/M (tension is internal);
//   e, w       the direction ê = e/|e| from the main body to the subsatellite and its rate ê̇ (D each);
//   l, l̇       the body distance and its rate;
// then the end damper's extension (0 without one) and R reel states. With d = l ê the relative acceleration
// d̈ = g₂ − g₁ − T ê/m_r gives l̈ = d̈·ê + l|w|², ẇ = (d̈ − (d̈·ê)ê − 2 l̇ w)/l − |w|² ê, ė = |e| w: the exact flow
// keeps |e| and e·w = 0; the evaluation uses ê = e/|e| and w's part normal to ê, so their numerical drift (a
// tolerance-level random walk) never enters the physics, and every restart renormalises them.
// Error control: odeint's max norm, err_i/(atol + rtol(|x_i| + h|ẋ_i|)), over this state, with w's error taken as
// a transverse velocity l·w (m/s) like l̇'s and v_c's, so that the tolerance means what it did on the bodies'
// velocities (the angles' 1e-8 rad is 1e-8 of the length in transverse position, as the bodies' coordinates had).
#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include "dtes/deployment/deployment.hpp"
#include "dtes/deployment/reel.hpp"
#include "dynamics.hpp"

namespace dtes::deployment::detail {

template <int D>
struct TwoBodyLayout {
  static constexpr int rc = 0, vc = D, e = 2 * D, w = 3 * D, l = 4 * D, ldot = 4 * D + 1, damper = 4 * D + 2,
                       reel = 4 * D + 3;
};
template <int D, int R>
using TwoBodyState = std::array<double, 4 * D + 3 + R>;

struct TwoBodyParams {
  FrameGravity g;  // rotating-frame gravity (MODEL.md §2)
  double M1 = 0, M2 = 0, EA = 0;
  double share1 = 0, share2 = 0, inv_mr = 0;  // M₂/M, M₁/M: r₁ = r_c − share1·d, r₂ = r_c + share2·d; 1/m_r
  MaterialDamping damping;  // cA at the free length l0
  double k_d = 0, c_d = 0;  // end damper spring and dashpot (series with the tether, massless junction)
};

// The two bodies' Cartesian states (main body 1, subsatellite 2) and the tether frame at one state.
template <int D>
struct TwoBodyFrame {
  std::array<double, D> e, w;  // unit direction body 1 → body 2, its rate (normal to e)
  double l, ldot, e_norm;
  std::array<double, D> r1, r2, v1, v2;
};
// |e| stays within the integration's drift of 1 (renormalised at every restart), so 1/|e| and |e| are one Newton
// step from 1: 1/√n² ≈ (3 − n²)/2 and √n² ≈ (1 + n²)/2, both exact to O((n² − 1)²): |n² − 1| measured 2e-11 at the
// end of the baseline's 39 000 s reel-out segment (1e-8), so 1e-22. The evaluation is the model's hot path, and a
// square root and a division were a sixth of it.
template <int D, int R>
[[gnu::always_inline]] inline TwoBodyFrame<D> two_body_frame(const TwoBodyState<D, R>& s, const TwoBodyParams& p) {
  using L = TwoBodyLayout<D>;
  TwoBodyFrame<D> f;
  double n2 = 0;
  for (int c = 0; c < D; ++c) n2 += s[L::e + c] * s[L::e + c];
  f.e_norm = 0.5 * (1.0 + n2);
  const double inv_n = 0.5 * (3.0 - n2);
  double we = 0;
  for (int c = 0; c < D; ++c) {
    f.e[c] = s[L::e + c] * inv_n;
    we += s[L::w + c] * f.e[c];
  }
  f.l = s[L::l];
  f.ldot = s[L::ldot];
  for (int c = 0; c < D; ++c) {
    f.w[c] = s[L::w + c] - we * f.e[c];
    const double d = f.l * f.e[c], dv = f.ldot * f.e[c] + f.l * f.w[c];
    f.r1[c] = s[L::rc + c] - p.share1 * d;
    f.r2[c] = s[L::rc + c] + p.share2 * d;
    f.v1[c] = s[L::vc + c] - p.share1 * dv;
    f.v2[c] = s[L::vc + c] + p.share2 * dv;
  }
  return f;
}

// The tether-frame state of two bodies' Cartesian states (initial conditions), damper and reel states 0.
template <int D, int R>
inline TwoBodyState<D, R> two_body_state(const TwoBodyParams& p, const std::array<double, D>& r1,
                                         const std::array<double, D>& r2, const std::array<double, D>& v1,
                                         const std::array<double, D>& v2) {
  using L = TwoBodyLayout<D>;
  TwoBodyState<D, R> s{};
  std::array<double, D> d, dv;
  double l2 = 0;
  for (int c = 0; c < D; ++c) {
    d[c] = r2[c] - r1[c];
    dv[c] = v2[c] - v1[c];
    l2 += d[c] * d[c];
    s[L::rc + c] = (p.M1 * r1[c] + p.M2 * r2[c]) / (p.M1 + p.M2);
    s[L::vc + c] = (p.M1 * v1[c] + p.M2 * v2[c]) / (p.M1 + p.M2);
  }
  const double l = std::sqrt(l2);
  double ldot = 0;
  for (int c = 0; c < D; ++c) {
    s[L::e + c] = d[c] / l;
    ldot += s[L::e + c] * dv[c];
  }
  for (int c = 0; c < D; ++c) s[L::w + c] = (dv[c] - ldot * s[L::e + c]) / l;
  s[L::l] = l;
  s[L::ldot] = ldot;
  return s;
}

// |e| = 1 and e·w = 0 again (at a restart: the drift is the integration's, the direction and rate are kept).
template <int D, int R>
inline void renormalise_frame(TwoBodyState<D, R>& s) {
  using L = TwoBodyLayout<D>;
  double n2 = 0, we = 0;
  for (int c = 0; c < D; ++c) n2 += s[L::e + c] * s[L::e + c];
  const double inv_n = 1.0 / std::sqrt(n2);
  for (int c = 0; c < D; ++c) {
    s[L::e + c] *= inv_n;
    we += s[L::w + c] * s[L::e + c];
  }
  for (int c = 0; c < D; ++c) s[L::w + c] -= we * s[L::e + c];
}

// odeint's max-norm error checker (default_error_checker with a_x = a_dxdt = 1) with w's error scaled by l, a
// transverse velocity (see the header comment).
template <int D, int R>
struct TwoBodyErrorChecker {
  using value_type = double;
  using algebra_type = boost::numeric::odeint::array_algebra;
  using operations_type = boost::numeric::odeint::default_operations;
  double eps_abs = 1e-6, eps_rel = 1e-6;

  template <class State, class Deriv, class Err, class Time>
  double error(algebra_type&, const State& x, const Deriv& dxdt, Err& err, Time dt) const {
    return error(x, dxdt, err, dt);
  }
  template <class State, class Deriv, class Err, class Time>
  double error(const State& x, const Deriv& dxdt, Err& err, Time dt) const {
    using L = TwoBodyLayout<D>;
    const double h = std::abs(dt), l = std::abs(x[L::l]);
    double e = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double scale = i >= L::w && i < L::w + D ? l : 1.0;
      const double sk = eps_abs + eps_rel * scale * (std::abs(x[i]) + h * std::abs(dxdt[i]));
      e = std::max(e, scale * std::abs(err[i]) / sk);
    }
    return e;
  }
};

// The right-hand side and what the run evaluates on a state (simulate.cpp), named for that file only.
namespace two_body {

// State: centre of mass and tether frame (above), then the end damper's extension d (MODEL.md §7), 0
// without a damper, then R reel states (0, or kMaxReelStates slots for a reel that declares any: unused slots stay
// 0 and do not affect the max-norm error control).
template <int D, int R>
using State = TwoBodyState<D, R>;
using Params = TwoBodyParams;
template <int D>
using Lay = TwoBodyLayout<D>;

// The reel's view of one state: the bodies' Cartesian states (in f, which must outlive the input).
template <int D, int R>
inline ReelInput reel_input(const TwoBodyFrame<D>& f, const State<D, R>& s, double t) {
  ReelInput in;
  in.t_s = t;
  in.dimensions = D;
  in.r1 = f.r1.data();
  in.r2 = f.r2.data();
  in.v1 = f.v1.data();
  in.v2 = f.v2.data();
  if constexpr (R > 0) in.reel_state = &s[Lay<D>::reel];
  return in;
}

struct TetherKinematics {
  double l, ldot, l0, l0dot, xi, xidot;
};

// The reel's l0 and l̇0 (its extra states' rates to reel_rate if not null) and the tether strain at frame f.
template <int D, int R, class Reel>
inline TetherKinematics kinematics(const TwoBodyFrame<D>& f, const State<D, R>& s, const Reel& reel,
                                   double t, double* reel_rate = nullptr) {
  TetherKinematics k;
  k.l = f.l;
  k.ldot = f.ldot;
  const ReelOutput o = reel.evaluate(reel_input<D, R>(f, s, t), reel_rate);
  k.l0 = o.free_length_m;
  k.l0dot = o.exit_velocity_m_s;
  const double lt = k.l - s[Lay<D>::damper];  // tether length: body distance − damper
  const Strain sn = tether_strain(lt, k.ldot, k.l0, k.l0dot);  // eq. 12, ξ̇ at ḋ = 0
  k.xi = sn.xi;
  k.xidot = sn.xidot;
  return k;
}

// Tether tension if taut, and the damper rate. Without a damper T = EAξ + cAξ̇. With the damper (spring k_d,
// dashpot c_d in parallel, in series with the tether): k_d d + c_d ḋ = T = a − (cA/l0) ḋ, a = EAξ + cAξ̇|ḋ=0.
struct TetherForce {
  double T_taut, ddot_taut, ddot_slack;
};
inline TetherForce tether_force(const Params& p, const TetherKinematics& k, double d, bool damper_on) {
  const double cA = p.damping.cA(k.l0);
  const double a = viscoelastic_force(p.EA, cA, {k.xi, k.xidot});
  if (!damper_on) return {a, 0.0, 0.0};
  const double b = cA / k.l0;
  const double ddot = (a - p.k_d * d) / (p.c_d + b);
  return {a - b * ddot, ddot, -p.k_d * d / p.c_d};
}
// Switching function: > 0 taut, <= 0 slack (MODEL.md §3 clamp: ξ > 0 and T > 0).
inline double switching(const Params& p, const TetherKinematics& k, const TetherForce& f) {
  return std::min(k.xi, f.T_taut / p.EA);
}

// The right-hand side in the tether frame (two_body.hpp): +Tê on the main body, −Tê on the subsatellite.
template <int D, int R, class Reel>
struct TwoBody {
  const Params* p;
  const Reel* reel;
  bool taut;
  bool damper_on;
  long* evals;

  void operator()(const State<D, R>& s, State<D, R>& ds, double t) const {
    using L = Lay<D>;
    ++*evals;
    double* reel_rate = nullptr;
    if constexpr (R > 0) {
      std::fill(ds.begin() + L::reel, ds.end(), 0.0);
      reel_rate = &ds[L::reel];
    }
    const auto f = two_body_frame<D, R>(s, *p);
    const TetherKinematics k = kinematics<D, R, Reel>(f, s, *reel, t, reel_rate);
    const TetherForce tf = tether_force(*p, k, s[L::damper], damper_on);
    const double T = taut ? tf.T_taut : 0.0;  // unclamped inside a taut segment
    ds[L::damper] = taut ? tf.ddot_taut : tf.ddot_slack;
    std::array<double, D> g1, g2;
    p->g.accel<D>(f.r1.data(), f.v1.data(), g1.data());
    p->g.accel<D>(f.r2.data(), f.v2.data(), g2.data());
    const double a_T = T * p->inv_mr, inv_l = 1.0 / f.l;
    double a_e = 0, w2 = 0;  // d̈·ê, |w|²
    std::array<double, D> a;
    for (int c = 0; c < D; ++c) {
      ds[L::rc + c] = s[L::vc + c];
      ds[L::vc + c] = p->share2 * g1[c] + p->share1 * g2[c];  // (M₁g₁ + M₂g₂)/M
      a[c] = g2[c] - g1[c] - a_T * f.e[c];
      a_e += a[c] * f.e[c];
      w2 += f.w[c] * f.w[c];
    }
    for (int c = 0; c < D; ++c) {
      ds[L::e + c] = f.e_norm * f.w[c];
      ds[L::w + c] = (a[c] - a_e * f.e[c] - 2.0 * f.ldot * f.w[c]) * inv_l - w2 * f.e[c];
    }
    ds[L::l] = f.ldot;
    ds[L::ldot] = a_e + f.l * w2;
  }
};

}  // namespace two_body
}  // namespace dtes::deployment::detail
