#pragma once
// Prototype (issue #24 item 2; measured by BM_DeploymentStepLevers/Exponential, not used by the run: MODEL.md §2.1
// says why): an exponential Runge–Kutta 4(3) step exact on the massless model's axial stretch–damping block.
//
// Given the free length and its rate, the axial equation (src/two_body.hpp) is linear in (l, l̇):
//   l̈ = a21 l + a22 l̇ + (the rest),  a21 = −(EA/l₀ − cA l̇₀/l₀²)/m_r,  a22 = −cA/(m_r l₀).
// With A that 2×2 block (frozen at the step's start, zero on every other component), write
//   u' = A(u − s(t)) + g(t, u),   s(t) = uₙ + (t − tₙ)f(tₙ, uₙ) on the axial pair,  g = f − A(u − s) − (ṡ there),
// i.e. the method below applied to y = u − s, whose axial part starts at 0 with rate 0. The shift matters: about
// uₙ alone g carries A·(l̇ₙτ) ≈ ω₁²l̇₀τ, a forcing the internal stages (exact for a constant forcing only) get
// wrong by O(h²ω₁²l̇₀): 21 682 steps on the baseline at 1e-8; about s, g is the actual axial acceleration, small.
// The method is Krogstad's (J. Comput. Phys. 203, 72, 2005; Hochbruck & Ostermann, Acta Numerica 19, 209, 2010,
// §2.3), c = (0, ½, ½, 1), φₖ(z) = Σ zʲ/(j + k)!, φₖ,ᵢ = φₖ(cᵢhA):
//   Y₂ = h·½φ₁,₂G₁,  Y₃ = h[(½φ₁,₃ − φ₂,₃)G₁ + φ₂,₃G₂],  Y₄ = h[(φ₁ − 2φ₂)G₁ + 2φ₂G₃],
//   yₙ₊₁ = h[(φ₁ − 3φ₂ + 4φ₃)G₁ + (2φ₂ − 4φ₃)(G₂ + G₃) + (−φ₂ + 4φ₃)G₄],   Gᵢ = g(tₙ + cᵢh, Uᵢ),
// exact for the free damped oscillation at any hω₁ and for a forcing quadratic in t; for A = 0 the classical
// Runge–Kutta 4. Error estimate: the same step with G₄ replaced by G₅ = g(tₙ₊₁, uₙ₊₁) (first same as last),
// err = h(−φ₂ + 4φ₃)(G₅ − G₄), third order (for A = 0 the classical embedded RK4(3)). Dense output: the step's
// exact integral of the quadratic through G₁, (G₂ + G₃)/2, G₄ at c = 0, ½, 1, uₙ₊₁ at θ = 1.
// The φ-functions of the block: F(M) = αI + βM with α + βλ = F(λ) at M's eigenvalues (Sylvester), from the scalar
// φₖ at one complex eigenvalue (a damped oscillation) or at two real ones.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "axial_stepper_clock.hpp"

namespace dtes::deployment::detail {

// φ₀ … φ₃ of one complex argument z = x + iy (re[k], im[k]): Taylor below |z| = 0.2 (to zʲ/(j + 3)!, j = 12:
// 4e-22), else from e^z by φₖ₊₁ = (φₖ − 1/k!)/z (rounding amplified by at most 3!/|z|³ < 1e3: 1e-13 absolute). Written out in real arithmetic: std::complex's operators check for infinities and NaN
// (C99 Annex G) on every product and quotient, a third of the step's cost when this was written with them.
struct PhiValues {
  std::array<double, 4> re, im;
};
inline PhiValues phi_functions(double x, double y) {
  PhiValues p;
  const double r2 = x * x + y * y;
  if (r2 < 0.04) {
    // φ₃ by Horner to 1/15!, then φₖ = 1/k! + z φₖ₊₁ downwards.
    double sr = 0, si = 0, inv_fact = 1.0 / 1307674368000.0;  // 1/15!
    for (int j = 15; j >= 3; --j) {
      const double tr = sr * x - si * y + inv_fact;
      si = sr * y + si * x;
      sr = tr;
      inv_fact *= j;
    }
    p.re[3] = sr;
    p.im[3] = si;
    for (int k = 2; k >= 0; --k) {
      p.re[k] = (k == 2 ? 0.5 : 1.0) + x * p.re[k + 1] - y * p.im[k + 1];
      p.im[k] = y * p.re[k + 1] + x * p.im[k + 1];
    }
    return p;
  }
  const double ex = std::exp(x);
  p.re[0] = ex * std::cos(y);
  p.im[0] = ex * std::sin(y);
  const double ir = x / r2, ii = -y / r2;  // 1/z
  const double inv_k[3] = {1.0, 1.0, 0.5};  // 1/k! for k = 0, 1, 2
  for (int k = 0; k < 3; ++k) {
    const double ar = p.re[k] - inv_k[k], ai = p.im[k];
    p.re[k + 1] = ar * ir - ai * ii;
    p.im[k + 1] = ar * ii + ai * ir;
  }
  return p;
}

// A 2×2 block [[m00, m01], [m10, m11]] (row major).
using Mat2 = std::array<double, 4>;

// φ₀ … φ₃ of M = τ[[0, 1], [a21, a22]] (the axial block over a time τ).
inline std::array<Mat2, 4> axial_phi(double tau, double a21, double a22) {
  const double m = 0.5 * tau * a22, det = -tau * tau * a21, disc = m * m - det;
  const double delta = 1e-6 * (1.0 + std::abs(m));  // below this eigenvalue gap, perturbed (error ~ δ²)
  std::array<double, 4> alpha, beta;
  if (disc < delta * delta) {
    const double b = disc < -delta * delta ? std::sqrt(-disc) : delta;
    const PhiValues f = phi_functions(m, b);
    for (int k = 0; k < 4; ++k) {
      beta[k] = f.im[k] / b;
      alpha[k] = f.re[k] - beta[k] * m;
    }
  } else {
    const double s = std::sqrt(disc);
    const PhiValues f1 = phi_functions(m + s, 0.0), f2 = phi_functions(m - s, 0.0);
    for (int k = 0; k < 4; ++k) {
      beta[k] = (f1.re[k] - f2.re[k]) / (2.0 * s);
      alpha[k] = f1.re[k] - beta[k] * (m + s);
    }
  }
  std::array<Mat2, 4> out;
  for (int k = 0; k < 4; ++k)
    out[k] = {alpha[k], beta[k] * tau, beta[k] * tau * a21, alpha[k] + beta[k] * tau * a22};
  return out;
}

// The stepper, with the interface of odeint's dense-output steppers that simulate.cpp uses. State: a std::array; the axial pair
// at indices IL (l) and IL + 1 (l̇). The system: sys(x, dxdt, t) and sys.axial_block(x, t) → {a21, a22}.
template <class State, class Checker, int IL>
class AxialExponentialRK : public AxialStepperClock<State> {
  using Base = AxialStepperClock<State>;
  using Base::x_, Base::t_, Base::dt_, Base::have_f_;

 public:
  using Base::initialize, Base::current_time, Base::current_time_step, Base::current_state;
  static constexpr int IV = IL + 1;
  explicit AxialExponentialRK(Checker c) : checker_(c) {}

  const State& previous_state() const { return x_old_; }

  // One accepted step (retried with a smaller step until the error is within the tolerance).
  template <class System>
  std::pair<double, double> do_step(System& sys) {
    if (!have_f_) {
      sys(x_, f_, t_);
      have_f_ = true;
    }
    const auto [a21, a22] = sys.axial_block(x_, t_);
    a21_ = a21;
    a22_ = a22;
    for (int attempt = 0;; ++attempt) {
      const double h = dt_;
      const double err = try_step(sys, h);
      if (attempt > 500) throw std::runtime_error("AxialExponentialRK: the step was rejected 500 times");
      if (err <= 1.0) {
        x_old_ = x_;
        f_old_ = f_;
        x_ = x_new_;
        f_ = f_new_;
        t_old_ = t_;
        t_ += h;
        h_ = h;
        dt_ = h * std::clamp(0.9 / std::sqrt(std::sqrt(std::max(err, 1e-10))), 0.2, 5.0);  // err ∝ h⁴
        return {t_old_, t_};
      }
      dt_ = h * std::max(0.9 / std::cbrt(err), 0.2);
    }
  }

  // The dense output inside the last step [t_old, t].
  void calc_state(double t, State& out) const {
    const double th = (t - t_old_) / h_, tau = th * h_;
    const auto ph = axial_phi(tau, a21_, a22_);
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i] = x_old_[i] + tau * (p0_[i] + th * (0.5 * p1_[i] + th * (1.0 / 3.0) * p2_[i]));
    axial_combine(ph, tau, th, x_old_, f_old_, out);
  }

 private:
  // out's axial pair = s(τ) + τ[φ₁p₀ + θφ₂p₁ + 2θ²φ₃p₂](τA) (x, f0: the step's start and its rate).
  void axial_combine(const std::array<Mat2, 4>& ph, double tau, double th, const State& x, const State& f0,
                     State& out) const {
    const double c[3] = {1.0, th, 2.0 * th * th};
    const State* p[3] = {&p0_, &p1_, &p2_};
    for (int row = 0; row < 2; ++row) {
      double s = x[IL + row] + tau * f0[IL + row];
      for (int k = 0; k < 3; ++k)
        s += tau * c[k] * (ph[k + 1][2 * row] * (*p[k])[IL] + ph[k + 1][2 * row + 1] * (*p[k])[IV]);
      out[IL + row] = s;
    }
  }
  static void apply(const Mat2& m, double x0, double x1, double& y0, double& y1) {
    y0 = m[0] * x0 + m[1] * x1;
    y1 = m[2] * x0 + m[3] * x1;
  }
  // G = f − A(u − s(τ)) − ṡ on the axial pair (f elsewhere), τ the stage's time in the step.
  void remainder(State& g, const State& u, double tau) const {
    const double dl = u[IL] - x_[IL] - tau * f_[IL], dv = u[IV] - x_[IV] - tau * f_[IV];
    g[IV] -= f_[IV] + a21_ * dl + a22_ * dv;
    g[IL] -= f_[IL] + dv;
  }
  // One trial step of size h from (t_, x_): x_new_, f_new_, and the scaled error.
  template <class System>
  double try_step(System& sys, double h) {
    const auto ph = axial_phi(0.5 * h, a21_, a22_);  // at c = ½
    const auto p1 = axial_phi(h, a21_, a22_);        // at c = 1
    State G1 = f_, G2, G3, G4, U;
    remainder(G1, x_, 0.0);
    // Stage 2.
    for (std::size_t i = 0; i < U.size(); ++i) U[i] = x_[i] + h * 0.5 * G1[i];
    axial_stage(U, 0.5, h, {{{0.5, 0, 0}, {0, 0, 0}}}, ph, G1, G1);
    sys(U, G2, t_ + 0.5 * h);
    remainder(G2, U, 0.5 * h);
    // Stage 3: (½φ₁ − φ₂)G₁ + φ₂G₂ at ½.
    for (std::size_t i = 0; i < U.size(); ++i) U[i] = x_[i] + h * 0.5 * G2[i];
    axial_stage(U, 0.5, h, {{{0.5, -1.0, 0}, {0, 1.0, 0}}}, ph, G1, G2);
    sys(U, G3, t_ + 0.5 * h);
    remainder(G3, U, 0.5 * h);
    // Stage 4: (φ₁ − 2φ₂)G₁ + 2φ₂G₃ at 1.
    for (std::size_t i = 0; i < U.size(); ++i) U[i] = x_[i] + h * G3[i];
    axial_stage(U, 1.0, h, {{{1.0, -2.0, 0}, {0, 2.0, 0}}}, p1, G1, G3);
    sys(U, G4, t_ + h);
    remainder(G4, U, h);
    // The quadratic through G₁, Ḡ = (G₂ + G₃)/2, G₄ at c = 0, ½, 1: g(c) = p₀ + p₁c + p₂c².
    for (std::size_t i = 0; i < U.size(); ++i) {
      const double gm = 0.5 * (G2[i] + G3[i]);
      p0_[i] = G1[i];
      p1_[i] = -3.0 * G1[i] + 4.0 * gm - G4[i];
      p2_[i] = 2.0 * G1[i] - 4.0 * gm + 2.0 * G4[i];
      x_new_[i] = x_[i] + h * (p0_[i] + 0.5 * p1_[i] + p2_[i] / 3.0);
    }
    axial_combine(p1, h, 1.0, x_, f_, x_new_);
    sys(x_new_, f_new_, t_ + h);
    State G5 = f_new_, err;
    remainder(G5, x_new_, h);
    // err = h b₄ (G₅ − G₄), b₄ = −φ₂ + 4φ₃ (1/6 off the axial pair).
    for (std::size_t i = 0; i < err.size(); ++i) err[i] = h * (G5[i] - G4[i]) / 6.0;
    {
      const double d0 = G5[IL] - G4[IL], d1 = G5[IV] - G4[IV];
      Mat2 b4;
      for (int k = 0; k < 4; ++k) b4[k] = -p1[2][k] + 4.0 * p1[3][k];
      double e0, e1;
      apply(b4, d0, d1, e0, e1);
      err[IL] = h * e0;
      err[IV] = h * e1;
    }
    return checker_.error(x_, f_, err, h);
  }
  // A stage's axial pair: s(ch) + h Σⱼ Σₖ w[j][k] φₖ₊₁(chA) Gⱼ (j over the stage's inputs a, b).
  void axial_stage(State& U, double c, double h, const std::array<std::array<double, 3>, 2>& w,
                   const std::array<Mat2, 4>& ph, const State& Ga, const State& Gb) const {
    double y0 = x_[IL] + c * h * f_[IL], y1 = x_[IV] + c * h * f_[IV];
    const State* G[2] = {&Ga, &Gb};
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 3; ++k) {
        if (w[j][k] == 0) continue;
        double z0, z1;
        apply(ph[k + 1], (*G[j])[IL], (*G[j])[IV], z0, z1);
        y0 += h * w[j][k] * z0;
        y1 += h * w[j][k] * z1;
      }
    U[IL] = y0;
    U[IV] = y1;
  }

  Checker checker_;
  State x_old_{}, f_old_{}, x_new_{}, f_{}, f_new_{}, p0_{}, p1_{}, p2_{};
  double t_old_ = 0, h_ = 1, a21_ = 0, a22_ = 0;
};

}  // namespace dtes::deployment::detail
