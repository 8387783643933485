// NRLMSISE-00: vertical profiles. Temperature follows the Bates-Walker form above the junction altitude za
// (≈123 km) and cubic splines of 1/T in geopotential height through node temperatures below it; densities follow
// hydrostatic (diffusive) equilibrium in that temperature, with thermal diffusion, blended with the fully mixed
// profile across the turbopause and corrected for chemistry/dissociation (Hedin 1987, 1991).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nrlmsise00_detail.hpp"

namespace dtes::lifetime::nrlmsise00::detail {

Gravity gravity_at_latitude(double latitude_deg) {
  // Surface gravity with its latitude variation, and the radius that makes the inverse-square law reproduce the
  // vertical gradient of gravity at that latitude.
  const double c2 = std::cos(2.0 * kDegree * latitude_deg);
  Gravity g;
  g.surface_cm_s2 = 980.616 * (1.0 - 0.0026373 * c2);
  g.radius_km = 2.0 * g.surface_cm_s2 / (3.085462e-6 + 2.27e-9 * c2) * 1.0e-5;
  return g;
}

namespace {

// Second derivatives of the cubic spline through (x_i, y_i) with the end slopes given (the tridiagonal sweep of
// Press et al., Numerical Recipes, §3.3).
void spline_second_derivatives(const double* x, const double* y, int n, double slope_first, double slope_last,
                               double* y2) {
  std::array<double, 5> u{};
  y2[0] = -0.5;
  u[0] = (3.0 / (x[1] - x[0])) * ((y[1] - y[0]) / (x[1] - x[0]) - slope_first);
  for (int i = 1; i < n - 1; ++i) {
    const double sig = (x[i] - x[i - 1]) / (x[i + 1] - x[i - 1]);
    const double p = sig * y2[i - 1] + 2.0;
    y2[i] = (sig - 1.0) / p;
    u[i] = (6.0 * ((y[i + 1] - y[i]) / (x[i + 1] - x[i]) - (y[i] - y[i - 1]) / (x[i] - x[i - 1])) /
                (x[i + 1] - x[i - 1]) -
            sig * u[i - 1]) /
           p;
  }
  const double qn = 0.5;
  const double un = (3.0 / (x[n - 1] - x[n - 2])) * (slope_last - (y[n - 1] - y[n - 2]) / (x[n - 1] - x[n - 2]));
  y2[n - 1] = (un - qn * u[n - 2]) / (qn * y2[n - 2] + 1.0);
  for (int k = n - 2; k >= 0; --k) y2[k] = y2[k] * y2[k + 1] + u[k];
}

}  // namespace

NodeProfile::NodeProfile(const Gravity& g, const double* altitude_km, const double* temperature_K, int nodes,
                         double top_gradient_K_km, double bottom_gradient_K_km)
    : n_(nodes), top_km_(altitude_km[0]), g_(g) {
  span_ = geopotential_km(g, altitude_km[n_ - 1], top_km_);
  for (int k = 0; k < n_; ++k) {
    x_[k] = geopotential_km(g, altitude_km[k], top_km_) / span_;
    inverse_t_[k] = 1.0 / temperature_K[k];
  }
  // dT/dz at the ends turned into d(1/T)/dx; at the bottom the geopotential scale factor ((R+z2)/(R+z1))² enters.
  const double t_top = temperature_K[0], t_bottom = temperature_K[n_ - 1];
  const double ratio = (g.radius_km + altitude_km[n_ - 1]) / (g.radius_km + top_km_);
  const double slope_top = -top_gradient_K_km / (t_top * t_top) * span_;
  const double slope_bottom = -bottom_gradient_K_km / (t_bottom * t_bottom) * span_ * ratio * ratio;
  spline_second_derivatives(x_.data(), inverse_t_.data(), n_, slope_top, slope_bottom, second_.data());
  gravity_factor_ = gravity_cm_s2(g, top_km_) * span_ / kGasConstant;
}

NodeProfile::Point NodeProfile::at(double z_km) const {
  const double x = geopotential_km(g_, z_km, top_km_) / span_;
  // 1/T on the interval holding x (the end intervals extend beyond the nodes).
  int lo = 0;
  while (lo < n_ - 2 && x_[lo + 1] <= x) ++lo;
  {
    const int hi = lo + 1;
    const double h = x_[hi] - x_[lo];
    const double a = (x_[hi] - x) / h, b = (x - x_[lo]) / h;
    const double inverse_t = a * inverse_t_[lo] + b * inverse_t_[hi] +
                             ((a * a * a - a) * second_[lo] + (b * b * b - b) * second_[hi]) * h * h / 6.0;
    // ∫ 1/T dx from the top node to x, interval by interval (the exact integral of each cubic).
    double integral = 0;
    for (int k = 0; k + 1 < n_ && x > x_[k]; ++k) {
      const int k1 = k + 1;
      const double upper = k1 == n_ - 1 ? x : std::min(x, x_[k1]);
      const double hk = x_[k1] - x_[k];
      const double ak = (x_[k1] - upper) / hk, bk = (upper - x_[k]) / hk;
      const double a2 = ak * ak, b2 = bk * bk;
      integral += ((1.0 - a2) * inverse_t_[k] / 2.0 + b2 * inverse_t_[k1] / 2.0 +
                   ((-(1.0 + a2 * a2) / 4.0 + a2 / 2.0) * second_[k] + (b2 * b2 / 4.0 - b2 / 2.0) * second_[k1]) *
                       hk * hk / 6.0) *
                  hk;
    }
    return {1.0 / inverse_t, gravity_factor_ * integral};
  }
}

ThermosphereProfile::ThermosphereProfile(const Gravity& g, double t_inf, double t_lb, double z_lb, double s,
                                         const std::array<double, 5>& node_altitude_km,
                                         const std::array<double, 5>& node_temperature_K,
                                         double bottom_gradient_K_km, bool with_spline)
    : g_(g), t_inf_(t_inf), t_lb_(t_lb), z_lb_(z_lb), s_(s), z_a_(node_altitude_km[0]),
      bottom_km_(node_altitude_km[4]), with_spline_(with_spline) {
  // The spline joins the Bates profile at za in temperature and gradient.
  zeta_a_ = geopotential_km(g_, z_a_, z_lb_);
  // Isothermal (anomalous O's profile): T = T∞ and ln(Tlb/T) = 0 exactly, what the general form gives too.
  t_a_ = t_inf_ == t_lb_ ? t_inf_ : t_inf_ - (t_inf_ - t_lb_) * std::exp(-s_ * zeta_a_);
  log_tlb_over_ta_ = t_inf_ == t_lb_ ? 0.0 : std::log(t_lb_ / t_a_);
  g_lb_ = gravity_cm_s2(g_, z_lb_);
  if (!with_spline_) return;
  const double ratio = (g_.radius_km + z_lb_) / (g_.radius_km + z_a_);
  const double gradient_a = (t_inf_ - t_a_) * s_ * ratio * ratio;
  std::array<double, 5> t = node_temperature_K;
  t[0] = t_a_;
  lower_ = NodeProfile(g_, node_altitude_km.data(), t.data(), 5, gradient_a, bottom_gradient_K_km);
}

ThermosphereProfile::Level ThermosphereProfile::level(double z_km) const {
  Level l{};
  l.z_km = z_km;
  if (z_km >= z_a_) {
    l.zeta = geopotential_km(g_, z_km, z_lb_);
    if (t_inf_ == t_lb_) {  // isothermal, as in the constructor
      l.temperature_K = t_inf_;
      l.log_tlb_over_t = 0.0;
    } else {
      l.temperature_K = t_inf_ - (t_inf_ - t_lb_) * std::exp(-s_ * l.zeta);
      l.log_tlb_over_t = std::log(t_lb_ / l.temperature_K);
    }
  } else {
    if (!with_spline_)
      throw std::logic_error("NRLMSISE-00: thermosphere profile built without its spline used below za");
    l.zeta = zeta_a_;
    l.log_tlb_over_t = log_tlb_over_ta_;
    const NodeProfile::Point p = lower_.at(std::max(z_km, bottom_km_));
    l.temperature_K = p.temperature_K;
    l.log_ta_over_t = std::log(t_a_ / p.temperature_K);
    l.exponent_per_amu = p.exponent_per_amu;
  }
  return l;
}

double ThermosphereProfile::density(const Level& at, double density_at_lb, double mass_amu, double alpha) const {
  // Diffusive equilibrium in the Bates profile has a closed form: n ∝ (Tlb/T)^(1+α+γ) e^(−s γ ζ), with
  // γ = m g(zlb) / (s R T∞). Below za, continue from za by integrating the spline's 1/T: n ∝ (T(za)/T)^(1+α)
  // e^(−m ∫ g/(R T) dz). Evaluated as one exponential of the summed logarithms.
  const double gamma = mass_amu * g_lb_ / (s_ * kGasConstant * t_inf_);
  // ln of e^(−sγζ), bounded at ln 50 as the reference bounds the factor (reached only for za below zlb).
  const double decay = std::min(-s_ * gamma * at.zeta, std::log(50.0));
  double log_n = (1.0 + alpha + gamma) * at.log_tlb_over_t + decay;
  if (at.z_km < z_a_) {
    const double power = 1.0 + alpha;
    if (at.temperature_K > 0) {
      const double exponent = std::min(mass_amu * at.exponent_per_amu, 50.0);
      log_n += power * at.log_ta_over_t - exponent;
    } else if (power == 0) {
      // The spline's 1/T has crossed zero (storm-time T∞ steepens it at za): the reference bounds the exponent at
      // 50 where T ≤ 0 and (T(za)/T)^0 is 1, a finite value that its turbopause mixing uses. Kept, to agree with it.
      log_n -= 50.0;
    } else {
      // (T(za)/T)^(1+α) of a negative temperature: the published formulation has no value here (the reference
      // returns NaN and prints "dnet log error"); the caller handles the breakdown (nrlmsise00_lower_atmosphere.cpp).
      return std::numeric_limits<double>::quiet_NaN();
    }
  }
  return density_at_lb * std::exp(log_n);
}

double turbopause_blend(double diffusive, double mixed, double zhm, double xmm, double xm) {
  // n = n_d (1 + (n_m/n_d)^A)^(1/A), A = zhm / (xmm − xm): the diffusive density well above the turbopause, the
  // mixed one well below.
  if (!(mixed > 0 && diffusive > 0)) {
    if (diffusive == 0 && mixed == 0) return 1.0;  // as the reference: its DNET sets the diffusive value to 1
    if (mixed == 0) return diffusive;
    if (diffusive == 0) return mixed;
  }
  const double a = zhm / (xmm - xm);
  const double ylog = a * std::log(mixed / diffusive);
  if (ylog < -10.0) return diffusive;
  if (ylog > 10.0) return mixed;
  return diffusive * std::pow(1.0 + std::exp(ylog), 1.0 / a);
}

double chemistry_correction(double z, double r, double h, double zh) {
  const double e = (z - zh) / h;
  if (e > 70.0) return 1.0;
  if (e < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + std::exp(e)));
}

ChemistryTransition chemistry_transition(double z, double h1, double zh, double h2) {
  ChemistryTransition t;
  t.e1 = (z - zh) / h1;
  t.e2 = (z - zh) / h2;
  if (!(t.e1 > 70.0 || t.e2 > 70.0) && !(t.e1 < -70.0 && t.e2 < -70.0)) t.sum = std::exp(t.e1) + std::exp(t.e2);
  return t;
}

double chemistry_correction2(const ChemistryTransition& t, double r) {
  if (t.e1 > 70.0 || t.e2 > 70.0) return 1.0;
  if (t.e1 < -70.0 && t.e2 < -70.0) return std::exp(r);
  return std::exp(r / (1.0 + 0.5 * t.sum));
}

double chemistry_correction2(double z, double r, double h1, double zh, double h2) {
  return chemistry_correction2(chemistry_transition(z, h1, zh, h2), r);
}

}  // namespace dtes::lifetime::nrlmsise00::detail
