// Orbit-averaged drag decay of an eccentric orbit (decay.hpp, decay_eccentric): King-Hele's equations in eccentric
// anomaly, averaged numerically with the vertical tether's drag at each point of the ellipse.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>

#include "dtes/error.hpp"
#include "dtes/lifetime/decay.hpp"

namespace dtes::lifetime {

namespace odeint = boost::numeric::odeint;

namespace {

constexpr double kAbsoluteTolerance = 1e-12;  // floor of the per-step error tolerance on t [s] and e
constexpr double kPi = 3.14159265358979323846;

// ⟨da/dt⟩, ⟨de/dt⟩ = (n/π) ∫_0^π (da/dE, de/dE) dE: the integrands are even in E, so the trapezoid on [0, π] with
// halved endpoints is the periodic trapezoid rule (spectrally accurate for a smooth density; the piecewise-exponential
// tables' kinks make it algebraic, still < 1e-4 at 64 samples, tests/lifetime/test_eccentric_decay.cpp).
}  // namespace

OrbitAveragedRates orbit_averaged_rates(const TetheredSystem& sys, const Atmosphere& atm, double a, double e, double t,
                                        const DecayOptions& o) {
  const Atmosphere::At at = atm.at_time(t);
  const int N = std::max(4, o.eccentric_anomaly_samples);
  double sa = 0, se = 0;
  for (int k = 0; k <= N; ++k) {
    const double E = kPi * k / N, c = std::cos(E);
    const double w = (k == 0 || k == N) ? 0.5 : 1.0;
    const double r = a * (1 - e * c);
    const double B = sys.drag_factor_kg_m(at, r - o.earth_radius_m);
    const double ratio = (1 + e * c) / (1 - e * c);
    sa += w * B * a * a * (1 + e * c) * std::sqrt(ratio);  // (1+ec)^{3/2}/(1−ec)^{1/2}
    se += w * B * a * (1 - e * e) * c * std::sqrt(ratio);
  }
  const double n = std::sqrt(o.mu_m3_s2 / (a * a * a));
  const double k = -(n / kPi) * (kPi / N) * o.drag_factor_scale / sys.total_mass_kg();
  return {k * sa, k * se};
}

namespace {

// The decay's start and end must lie in the atmosphere's range: the lower end above re-entry at perigee, the upper
// end inside the model at apogee, the re-entry altitude inside the model.
void check_eccentric_range(const TetheredSystem& sys, const Atmosphere& atm, double a0, double e0,
                           const DecayOptions& o) {
  const double L_km = sys.tether_length_m / 1e3;
  auto lower_perigee = [&](double a, double e) { return a * (1 - e) - o.earth_radius_m - sys.lower_offset_m(); };
  const double upper_apogee = a0 * (1 + e0) - o.earth_radius_m + sys.upper_offset_m();
  if (lower_perigee(a0, e0) <= o.reentry_altitude_m)
    throw InputError(fmt::format("tether length {:g} km: the lower end starts at {:.1f} km at perigee, at or below "
                                 "the re-entry altitude {:g} km",
                                 L_km, lower_perigee(a0, e0) / 1e3, o.reentry_altitude_m / 1e3));
  if (upper_apogee > atm.max_altitude_m() + 1e-6)
    throw InputError(fmt::format("tether length {:g} km: the upper end reaches {:.1f} km at apogee, above the valid "
                                 "range of {} ({:g}–{:g} km)",
                                 L_km, upper_apogee / 1e3, atm.name(), atm.min_altitude_m() / 1e3,
                                 atm.max_altitude_m() / 1e3));
  if (o.reentry_altitude_m < atm.min_altitude_m() - 1e-6)
    throw InputError(fmt::format("re-entry altitude {:g} km is below the valid range of {} ({:g}–{:g} km)",
                                 o.reentry_altitude_m / 1e3, atm.name(), atm.min_altitude_m() / 1e3,
                                 atm.max_altitude_m() / 1e3));
}

}  // namespace

DecayResult decay_eccentric(const TetheredSystem& sys, const Atmosphere& atm, double h0, const DecayOptions& o) {
  const double a0 = o.earth_radius_m + h0, e0 = o.initial_eccentricity;
  const double L_km = sys.tether_length_m / 1e3;
  if (!(e0 >= 0 && e0 < 1)) throw InputError(fmt::format("eccentricity {:g} is outside [0, 1)", e0));
  // The lower end's perigee height in the decay's coordinate.
  auto lower_perigee = [&](double a, double e) { return a * (1 - e) - o.earth_radius_m - sys.lower_offset_m(); };
  check_eccentric_range(sys, atm, a0, e0, o);

  // State (t, e) as functions of s = a0 − a, the semi-major axis lost: dt/ds = −1/⟨ȧ⟩, de/ds = −⟨ė⟩/⟨ȧ⟩.
  using State = std::array<double, 2>;
  auto rhs = [&](const State& x, State& dxdt, double s) {
    const double a = a0 - s, e = std::max(0.0, x[1]);
    const OrbitAveragedRates r = orbit_averaged_rates(sys, atm, a, e, x[0], o);
    const double k = -1 / r.da_dt_m_s;
    // B = 0 (nothing feels drag) gives k = ∞ and a NaN error estimate that no step size cures: stop, don't spin.
    if (!std::isfinite(k) || !(k > 0))
      throw InputError(fmt::format("tether length {:g} km: the decay rate is not finite at a semi-major-axis altitude "
                                   "of {:.3f} km: nothing feels drag",
                                   L_km, (a - o.earth_radius_m) / 1e3));
    dxdt[0] = k;
    dxdt[1] = r.de_dt_per_s * k;
  };
  // The end: the lower end's perigee at the re-entry altitude; a can fall at most to the circular end.
  const double r_end = o.earth_radius_m + o.reentry_altitude_m + sys.lower_offset_m();
  const double span = a0 - r_end;
  auto ended = [&](double s, const State& x) { return lower_perigee(a0 - s, std::max(0.0, x[1])) <= o.reentry_altitude_m; };

  using Stepper = odeint::runge_kutta_dopri5<State>;
  using Controlled = odeint::controlled_runge_kutta<Stepper>;
  const double max_step = span / 60;
  Controlled stepper(Controlled::error_checker_type(kAbsoluteTolerance, o.relative_tolerance, 0.0, 1.0),
                     Controlled::step_adjuster_type(max_step));
  DecayResult res;
  double s = 0, ds = span / 100;
  State x{0.0, e0}, dxdt{};
  rhs(x, dxdt, s);
  auto record = [&] {
    if (!o.record_history) return;
    const double a = a0 - s, e = std::max(0.0, x[1]);
    res.time_s.push_back(x[0]);
    res.cm_altitude_m.push_back(a - o.earth_radius_m);
    res.lower_altitude_m.push_back(lower_perigee(a, e));
    res.eccentricity.push_back(e);
    res.cm_perigee_altitude_m.push_back(a * (1 - e) - o.earth_radius_m);
    res.cm_apogee_altitude_m.push_back(a * (1 + e) - o.earth_radius_m);
  };
  record();
  while (true) {
    if (res.steps + res.rejected_steps >= o.max_steps)
      throw std::runtime_error(fmt::format("lifetime decay (eccentric): step limit exceeded ({} steps) at a − R_E = "
                                           "{:.3f} km", res.steps + res.rejected_steps, (a0 - s) / 1e3));
    if (s + ds > span) ds = span - s;
    const State x_before = x;
    const double s_before = s;
    if (stepper.try_step(rhs, x, dxdt, s, ds) != odeint::success) {
      ++res.rejected_steps;
      if (!(s_before + ds > s_before))
        throw std::runtime_error(fmt::format("lifetime decay (eccentric): step size underflow at a − R_E = {:.3f} km",
                                             (a0 - s) / 1e3));
      continue;
    }
    ++res.steps;
    if (ended(s, x) || s >= span * (1 - 1e-15)) {
      // Bisect the accepted step for the crossing, with single Dormand–Prince steps from the step's start (the
      // step was accurate over its whole length, so over any part of it).
      double lo = 0, hi = s - s_before;
      State x_hi = x;
      for (int it = 0; it < 60 && hi - lo > 1e-6; ++it) {
        const double mid = 0.5 * (lo + hi);
        State xm = x_before;
        Stepper().do_step(rhs, xm, s_before, mid);
        if (ended(s_before + mid, xm)) {
          hi = mid;
          x_hi = xm;
        } else {
          lo = mid;
        }
      }
      s = s_before + hi;
      x = x_hi;
      record();
      break;
    }
    record();
    ds = std::min(ds, max_step);
  }
  res.lifetime_s = x[0];
  return res;
}

}  // namespace dtes::lifetime
