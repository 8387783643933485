// Linearised in-plane closed loop of the closed-loop laws (closed_loop.hpp, MODEL.md §14): characteristic
// polynomial, its roots (Durand–Kerner simultaneous iteration, then Newton polish: no linear-algebra dependency
// for a degree ≤ 4 polynomial) and the decay times they predict.
// Derivation in the paper's frame (θ > 0 subsatellite ahead, Z toward the Earth), Hill's equations for the
// relative motion of two point masses on a massless inextensible tether, τ = ω t, u = (l − l_r)/l_r:
//   u'' = 3u − 2θ' − T/(m_r ω² l_r),   θ'' = 2u' − 3θ                      (radial and tangential balance)
// tension_control / reference_tracking on station, T = m_r ω² l_r (a u + b u' + 3):
//   s⁴ + b s³ + (a + 4) s² + 3b s + 3(a − 3) = 0;  Routh: stable iff a > 3 and b > 0.
// With the tension loop (tension_servo.hpp) the bodies feel T = T_c lagged: ε T' = T_c − T, ε = ω τ. With
// T = m_r ω² l_r (3 + v): ε v' = a u + b u' − v, u'' = 3u − 2θ' − v, θ'' = 2u' − 3θ; eliminating θ and v,
//   (ε s + 1) [(s² − 3)(s² + 3) + 4 s²] + (a + b s)(s² + 3) = 0
//   ε s⁵ + s⁴ + (b + 4ε) s³ + (a + 4) s² + (3b − 9ε) s + 3(a − 3) = 0   (ε → 0: the quartic).
// length_rate_control, u' = −k_l u + k_θ θ + k_θ̇ θ':
//   s³ + (k_l − 2k_θ̇) s² + (3 − 2k_θ) s + 3k_l = 0;  Routh: all coefficients > 0 and (k_l − 2k_θ̇)(3 − 2k_θ) > 3k_l.
#include <algorithm>
#include <cmath>
#include <complex>

#include <fmt/format.h>

#include "dtes/deployment/closed_loop.hpp"

namespace dtes::deployment {

namespace {

using cplx = std::complex<double>;

cplx evaluate(const std::vector<double>& c, cplx z) {  // c highest power first, c[0] = 1
  cplx p = 0;
  for (double a : c) p = p * z + a;
  return p;
}
cplx derivative(const std::vector<double>& c, cplx z) {
  cplx d = 0;
  const int n = static_cast<int>(c.size()) - 1;
  for (int k = 0; k < n; ++k) d = d * z + c[static_cast<std::size_t>(k)] * static_cast<double>(n - k);
  return d;
}

// All roots of the monic polynomial c (Durand–Kerner from the usual (0.4 + 0.9i)^k starts, then Newton).
std::vector<cplx> polynomial_roots(const std::vector<double>& c) {
  const std::size_t n = c.size() - 1;
  std::vector<cplx> z(n);
  for (std::size_t k = 0; k < n; ++k) z[k] = std::pow(cplx(0.4, 0.9), static_cast<double>(k));
  for (int it = 0; it < 2000; ++it) {
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      cplx den = 1;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) den *= z[i] - z[j];
      const cplx dz = evaluate(c, z[i]) / den;
      z[i] -= dz;
      change = std::max(change, std::abs(dz));
    }
    if (change < 1e-15) break;
  }
  for (cplx& r : z)
    for (int it = 0; it < 3; ++it) {
      const cplx d = derivative(c, r);
      if (std::abs(d) > 0) r -= evaluate(c, r) / d;
    }
  return z;
}

}  // namespace

namespace {
// Roots of `poly` into lt (sorted slowest first), stability and the slowest decay time.
void solve(LinearTheory& lt, double w);
}  // namespace

double gravity_gradient_settling_offset_m(double a, double l_r, double R, double M1, double M2) {
  const double delta = (l_r / R) * (M1 - M2) / (M1 + M2);
  return 3 * l_r * delta / (a - 3);
}

LinearTheory tension_linear_theory(const TensionGains& g, double tau, double w) {
  LinearTheory lt;
  const double a = g.gain_length, b = g.gain_rate;
  LinearTheory ideal;
  ideal.polynomial = {1, b, a + 4, 3 * b, 3 * (a - 3)};
  solve(ideal, w);
  lt.ideal_slowest_decay_time_s = ideal.slowest_decay_time_s;
  lt.condition = "a > 3 and b > 0 (Routh, tension control about l_r)";
  const double eps = w * tau;
  if (eps > 0) {
    lt.loop_lag_s = tau;
    lt.polynomial = {1, 1 / eps, (b + 4 * eps) / eps, (a + 4) / eps, (3 * b - 9 * eps) / eps, 3 * (a - 3) / eps};
    lt.condition += fmt::format("; with the tension loop's lag τ = {:g} s the quintic's roots", tau);
  } else {
    lt.polynomial = ideal.polynomial;
  }
  solve(lt, w);
  return lt;
}

void solve_linear_theory(LinearTheory& lt, double w) { solve(lt, w); }

namespace {
void solve(LinearTheory& lt, double w) {
  const std::vector<cplx> ev = polynomial_roots(lt.polynomial);
  lt.stable = true;
  for (const cplx& root : ev) {
    LinearRoot r;
    // A real root comes out with a round-off imaginary part: clear it.
    const double im = std::abs(root.imag()) < 1e-12 * std::max(1.0, std::abs(root)) ? 0.0 : root.imag();
    r.re_per_s = w * root.real();
    r.im_rad_s = w * im;
    // Stable only with a margin above round-off (a = 3 puts a root at s = 0 exactly in theory).
    if (root.real() < -1e-9) r.decay_time_s = -1.0 / r.re_per_s;
    else lt.stable = false;
    lt.roots.push_back(r);
  }
  std::sort(lt.roots.begin(), lt.roots.end(), [](const LinearRoot& x, const LinearRoot& y) {
    return x.re_per_s != y.re_per_s ? x.re_per_s > y.re_per_s : x.im_rad_s > y.im_rad_s;
  });
  if (lt.stable) lt.slowest_decay_time_s = lt.roots.front().decay_time_s;
}
}  // namespace

}  // namespace dtes::deployment
