#pragma once
// Rosenbrock 4(3) stepper for the bead chain (bead_chain.hpp): Shampine's L-stable coefficients and dense output as
// in Boost.Odeint's rosenbrock4 (default_rosenbrock_coefficients), with the linear systems solved in O(nodes) by
// block-tridiagonal elimination instead of odeint's dense LU (O(n³): 1.7e7 flops a step at 100 beads).
//
// Why implicit: the elastic segments are stiff. A bead between two segments oscillates axially at up to
// 2·√(EA/(m_b l_s)) (30 rad/s per segment at 100 beads on the baseline, 60 rad/s for the chain's highest mode),
// and the material damping barely touches them (a constant c = 0.2 Pa·s is ~1e-10 of critical; the loss factor's
// cA damps mode k at ζ_k = η ω_k/(2ω₁), still an oscillation to resolve). An explicit stepper is bound to
// h < 3.3/ω_max (Dormand–Prince: ~0.05 s, 1.2 million steps for the 61 000 s baseline) and its error control at
// 1e-9 tightens that further to ~6 ms (9.3 million steps, 123 s measured). The quantities the module reports
// (tension maxima, libration, the two-body axial mode of 205 s period) are slow; the Rosenbrock step follows them,
// and the unresolved bead modes above 1/h are damped by the L-stable method instead of limiting the step.
//
// The system matrix M = I/(γh) − J, J = [[0, I], [A_r, A_v]] per node, is reduced to the velocity blocks:
//   (αI − A_r/α − A_v) g_v = b_v + A_r b_r/α,   g_r = (b_r + g_v)/α,   α = 1/(γh),
// block-tridiagonal (D×D blocks) and solved by the block Thomas algorithm (block diagonally dominant: no pivoting).
// The reel's extra states have no Jacobian rows here (g = b/α: explicit in them). ∂f/∂t by a second-order forward
// difference (time_derivative: why).
#include <boost/numeric/odeint/stepper/rosenbrock4.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bead_chain.hpp"

namespace dtes::deployment::detail {

template <int D>
Block<D> inverse(const Block<D>& a) {
  Block<D> r{};
  if constexpr (D == 2) {
    const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    r[0][0] = a[1][1] / det;
    r[1][1] = a[0][0] / det;
    r[0][1] = -a[0][1] / det;
    r[1][0] = -a[1][0] / det;
  } else {
    const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1], c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2],
                 c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    const double inv = 1.0 / (a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02);
    r[0][0] = c00 * inv;
    r[1][0] = c01 * inv;
    r[2][0] = c02 * inv;
    r[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv;
    r[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv;
    r[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv;
    r[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
    r[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
    r[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
  }
  return r;
}
template <int D>
Block<D> mul(const Block<D>& a, const Block<D>& b) {
  Block<D> r{};
  for (int i = 0; i < D; ++i)
    for (int k = 0; k < D; ++k)
      for (int j = 0; j < D; ++j) r[i][j] += a[i][k] * b[k][j];
  return r;
}
template <int D>
void mul_add(const Block<D>& a, const double* x, double f, double* y) {  // y += f·a·x
  for (int i = 0; i < D; ++i) {
    double s = 0;
    for (int j = 0; j < D; ++j) s += a[i][j] * x[j];
    y[i] += f * s;
  }
}

template <int D>
class RosenbrockChain {
 public:
  using Vec = std::vector<double>;
  const boost::numeric::odeint::default_rosenbrock_coefficients<double> c;
  // γ₄ of the time derivative: Hairer & Wanner's ROS4 (method 3, the coefficients odeint took) has
  // D4 = −0.0362; odeint's +0.0362 makes non-autonomous steps 1st order (local error ∝ h², measured:
  // BeadChain.RosenbrockStepIsFourthOrder), so the sign is restored here.
  static constexpr double kD4 = -0.3620000000000023e-01;

  // One step of size h from (x, t) to xout, error estimate into err; keeps what dense output needs.
  void do_step(const BeadChain<D>& ch, const Vec& x, double t, double h, Vec& xout, Vec& err) {
    const std::size_t n = x.size();
    for (Vec* v : {&f0_, &ft_, &ftmp_, &xtmp_, &g1_, &g2_, &g3_, &g4_, &g5_}) v->resize(n);
    ch.rhs(x.data(), f0_.data(), t);
    ch.jacobian(x.data(), J_);
    time_derivative(ch, x, t);
    factor(ch, 1.0 / (c.gamma * h));
    for (std::size_t i = 0; i < n; ++i) g1_[i] = f0_[i] + h * c.d1 * ft_[i];
    solve(ch, g1_);
    stage(ch, x, t + c.c2 * h, {c.a21}, {&g1_});
    for (std::size_t i = 0; i < n; ++i) g2_[i] = ftmp_[i] + h * c.d2 * ft_[i] + c.c21 * g1_[i] / h;
    solve(ch, g2_);
    stage(ch, x, t + c.c3 * h, {c.a31, c.a32}, {&g1_, &g2_});
    for (std::size_t i = 0; i < n; ++i)
      g3_[i] = ftmp_[i] + h * c.d3 * ft_[i] + (c.c31 * g1_[i] + c.c32 * g2_[i]) / h;
    solve(ch, g3_);
    stage(ch, x, t + c.c4 * h, {c.a41, c.a42, c.a43}, {&g1_, &g2_, &g3_});
    for (std::size_t i = 0; i < n; ++i)
      g4_[i] = ftmp_[i] + h * kD4 * ft_[i] + (c.c41 * g1_[i] + c.c42 * g2_[i] + c.c43 * g3_[i]) / h;
    solve(ch, g4_);
    stage(ch, x, t + h, {c.a51, c.a52, c.a53, c.a54}, {&g1_, &g2_, &g3_, &g4_});
    for (std::size_t i = 0; i < n; ++i)
      g5_[i] = ftmp_[i] + (c.c51 * g1_[i] + c.c52 * g2_[i] + c.c53 * g3_[i] + c.c54 * g4_[i]) / h;
    solve(ch, g5_);
    for (std::size_t i = 0; i < n; ++i) xtmp_[i] += g5_[i];
    ch.rhs(xtmp_.data(), ftmp_.data(), t + h);
    err.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      err[i] = ftmp_[i] + (c.c61 * g1_[i] + c.c62 * g2_[i] + c.c63 * g3_[i] + c.c64 * g4_[i] + c.c65 * g5_[i]) / h;
    solve(ch, err);
    xout.resize(n);
    for (std::size_t i = 0; i < n; ++i) xout[i] = xtmp_[i] + err[i];
  }
  // Dense output on the last accepted step [t0, t1] (odeint's rosenbrock4 continuous extension, 3rd order).
  void prepare_dense(const Vec& x0, double t0, const Vec& x1, double t1) {
    x0_ = x0;
    x1_ = x1;
    t0_ = t0;
    t1_ = t1;
    cont3_.resize(x0.size());
    cont4_.resize(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) {
      cont3_[i] = c.d21 * g1_[i] + c.d22 * g2_[i] + c.d23 * g3_[i] + c.d24 * g4_[i] + c.d25 * g5_[i];
      cont4_[i] = c.d31 * g1_[i] + c.d32 * g2_[i] + c.d33 * g3_[i] + c.d34 * g4_[i] + c.d35 * g5_[i];
    }
  }
  void calc_state(double t, Vec& x) const {
    const double s = (t - t0_) / (t1_ - t0_), s1 = 1.0 - s;
    x.resize(x0_.size());
    for (std::size_t i = 0; i < x0_.size(); ++i) x[i] = x0_[i] * s1 + s * (x1_[i] + s1 * (cont3_[i] + s * cont4_[i]));
  }

  // The linear algebra, public for the tests: J_ from the chain at x (after rhs), S factored for α, b ← M⁻¹ b.
  void linearise(const BeadChain<D>& ch, const Vec& x, double alpha) {
    ch.jacobian(x.data(), J_);
    factor(ch, alpha);
  }
  void solve_public(const BeadChain<D>& ch, Vec& b) { solve(ch, b); }

 private:
  // ft_ = ∂f/∂t at (x, t) (f0_ = f(x, t)): the reel's free length and exit velocity are the chain's only explicit
  // time dependence. Second-order one-sided difference (−3 f(t) + 4 f(t + δ) − f(t + 2δ))/(2δ), δ = 1 ms: it looks
  // only forward, as the reel's law piece is defined from the segment's start (reel.hpp); its truncation error is
  // (δ/τ)²/3 of f_t for a forcing on the time scale τ = l_dep/l̇₀ of the deployer segment (4e-10 at the baseline's
  // τ ≥ 30 s), its rounding ~1e-13·f/δ. The first-order difference (f(t + δ) − f(t))/δ with δ = 1e-7·t (3 ms at
  // t = 30 000 s) that this replaces was off by δ/(2τ) ~ 1e-5 of f_t: a forcing error on the short deployer
  // segment's stiff, light bead that reached the main body's axial velocity as a local error ∝ h^1.5, held the step
  // at 0.3–0.6 s during the reel-out and made the step count grow as N^0.73 (issue #24: 84 395 steps at 500 beads
  // on the baseline at 1e-8, 20 959 with this difference; on station, where f has no explicit t, the same steps).
  void time_derivative(const BeadChain<D>& ch, const Vec& x, double t) {
    const double t1 = t + kTimeStep, t2 = t + 2.0 * kTimeStep;
    const double h1 = t1 - t, h2 = t2 - t;  // the spacings as represented (the weights exact for a quadratic in t)
    const double w0 = -(h1 + h2) / (h1 * h2), w1 = h2 / (h1 * (h2 - h1)), w2 = -h1 / (h2 * (h2 - h1));
    ch.rhs(x.data(), ftmp_.data(), t1);
    ch.rhs(x.data(), ft_.data(), t2);
    for (std::size_t i = 0; i < x.size(); ++i) ft_[i] = w0 * f0_[i] + w1 * ftmp_[i] + w2 * ft_[i];
  }
  static constexpr double kTimeStep = 1e-3;  // s

  // ftmp_ = f(x + Σ a_j g_j, t) (xtmp_ holds the stage state afterwards).
  void stage(const BeadChain<D>& ch, const Vec& x, double t, std::initializer_list<double> a,
             std::initializer_list<const Vec*> g) {
    xtmp_ = x;
    auto gi = g.begin();
    for (double aj : a) {
      const Vec& gv = **gi++;
      for (std::size_t i = 0; i < x.size(); ++i) xtmp_[i] += aj * gv[i];
    }
    ch.rhs(xtmp_.data(), ftmp_.data(), t);
  }
  // Block Thomas factorisation of S = αI − A_r/α − A_v: Dinv_k = (S_kk − S_k,k−1 C_{k−1})⁻¹, C_k = Dinv_k S_k,k+1.
  void factor(const BeadChain<D>& ch, double alpha) {
    alpha_ = alpha;
    const std::size_t K = static_cast<std::size_t>(ch.nodes());
    Dinv_.resize(K);
    C_.resize(K);
    L_.resize(K);
    for (std::size_t k = 0; k < K; ++k) {
      Block<D> S{}, U{};
      for (int i = 0; i < D; ++i)
        for (int j = 0; j < D; ++j) {
          S[i][j] = -J_.Rd[k][i][j] / alpha - J_.Vd[k][i][j];
          U[i][j] = -J_.Ru[k][i][j] / alpha - J_.Vu[k][i][j];
          L_[k][i][j] = -J_.Rl[k][i][j] / alpha - J_.Vl[k][i][j];
        }
      for (int i = 0; i < D; ++i) S[i][i] += alpha;
      if (k > 0) {
        const Block<D> LC = mul<D>(L_[k], C_[k - 1]);
        for (int i = 0; i < D; ++i)
          for (int j = 0; j < D; ++j) S[i][j] -= LC[i][j];
      }
      Dinv_[k] = inverse<D>(S);
      C_[k] = mul<D>(Dinv_[k], U);
    }
  }
  // b ← M⁻¹ b (node blocks (b_r, b_v), then the reel's states).
  void solve(const BeadChain<D>& ch, Vec& b) {
    constexpr int N2 = 2 * D;
    const int K = ch.nodes();
    y_.resize(static_cast<std::size_t>(K * D));
    for (int k = 0; k < K; ++k) {  // rhs of the velocity system, then forward elimination
      std::array<double, D> rk{};
      for (int i = 0; i < D; ++i) rk[i] = b[static_cast<std::size_t>(k * N2 + D + i)];
      const std::size_t kk = static_cast<std::size_t>(k);
      mul_add<D>(J_.Rd[kk], &b[kk * N2], 1.0 / alpha_, rk.data());
      if (k > 0) mul_add<D>(J_.Rl[kk], &b[(kk - 1) * N2], 1.0 / alpha_, rk.data());
      if (k + 1 < K) mul_add<D>(J_.Ru[kk], &b[(kk + 1) * N2], 1.0 / alpha_, rk.data());
      if (k > 0) mul_add<D>(L_[kk], &y_[(kk - 1) * D], -1.0, rk.data());
      double* yk = &y_[kk * D];
      for (int i = 0; i < D; ++i) yk[i] = 0;
      mul_add<D>(Dinv_[kk], rk.data(), 1.0, yk);
    }
    for (int k = K - 2; k >= 0; --k)
      mul_add<D>(C_[static_cast<std::size_t>(k)], &y_[static_cast<std::size_t>((k + 1) * D)], -1.0,
                 &y_[static_cast<std::size_t>(k * D)]);
    for (int k = 0; k < K; ++k)
      for (int i = 0; i < D; ++i) {
        const std::size_t ir = static_cast<std::size_t>(k * N2 + i), iv = ir + D;
        b[iv] = y_[static_cast<std::size_t>(k * D + i)];
        b[ir] = (b[ir] + b[iv]) / alpha_;
      }
    for (std::size_t i = ch.reel_offset(); i < b.size(); ++i) b[i] /= alpha_;
  }

  typename BeadChain<D>::Jacobian J_;
  std::vector<Block<D>> Dinv_, C_, L_;
  Vec f0_, ft_, ftmp_, xtmp_, g1_, g2_, g3_, g4_, g5_, y_, x0_, x1_, cont3_, cont4_;
  double alpha_ = 1, t0_ = 0, t1_ = 1;
};

// Error norm: the largest err_i/(atol + rtol·max(|x_old|, |x_new|)) over the end bodies' states (nodes 0 and
// `last`), the reel's states and, while any segment is slack (`beads_free`), the beads' positions (not their
// velocities): the max norm, as odeint's explicit controllers (zero out-of-plane entries leave a 3-D run's steps
// those of 2-D). With every segment taut a bead's position is slaved to its stiff segments: its axial modes are
// damped by the L-stable step, not resolved, and what they leave in the bodies' states is controlled there;
// controlling the bead positions too made the step count grow with the bead count (115 175 steps at 100 beads
// on the baseline, 1e-8, against 33 595 without; max tension and libration equal to 5e-9 and 1e-6, issue #24).
// A slack segment's beads fly free: their positions are controlled then, to locate the segment's re-tautening.
template <int D>
double chain_error(const std::vector<double>& x_old, const std::vector<double>& x_new, const std::vector<double>& err,
                   double atol, double rtol, int last, bool beads_free) {
  double e = 0;
  for (std::size_t i = 0; i < err.size(); ++i) {
    const std::size_t node = i / (2 * D);
    if (node > 0 && node < static_cast<std::size_t>(last) &&
        (!beads_free || i % (2 * D) >= static_cast<std::size_t>(D)))
      continue;
    const double sk = atol + rtol * std::max(std::abs(x_old[i]), std::abs(x_new[i]));
    e = std::max(e, std::abs(err[i]) / sk);
  }
  return e;
}

}  // namespace dtes::deployment::detail
