#include "dtes/lifetime/decay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dtes/error.hpp"

namespace dtes::lifetime {

double TetheredSystem::drag_factor_kg_m(const Atmosphere& atm, double h, double t) const {
  const double h_low = h - lower_offset_m(), h_up = h + upper_offset_m();
  const Atmosphere::At at = atm.at_time(t);  // the solar flux and its level bracket once for all three terms
  double b = upper_cd_area_m2 * at.density_kg_m3(h_up) + lower_cd_area_m2 * at.density_kg_m3(h_low);
  if (tether_length_m > 0 && tether_cd_width_m > 0) b += tether_cd_width_m * at.column_kg_m2(h_low, h_up);
  return b;
}

DecayResult decay(const TetheredSystem& sys, const Atmosphere& atm, double h0, const DecayOptions& o) {
  const double h_end = o.reentry_altitude_m + sys.lower_offset_m();  // centre of mass when the lower end re-enters
  const double L_km = sys.tether_length_m / 1e3;
  if (h0 - sys.lower_offset_m() <= o.reentry_altitude_m)
    throw InputError(fmt::format("tether length {:g} km: the lower end starts at {:.1f} km, at or below the re-entry "
                                 "altitude {:g} km",
                                 L_km, (h0 - sys.lower_offset_m()) / 1e3, o.reentry_altitude_m / 1e3));
  if (h0 + sys.upper_offset_m() > atm.max_altitude_m() + 1e-6)
    throw InputError(fmt::format("tether length {:g} km: the upper end starts at {:.1f} km, above the valid range of "
                                 "{} ({:g}–{:g} km)",
                                 L_km, (h0 + sys.upper_offset_m()) / 1e3, atm.name(), atm.min_altitude_m() / 1e3,
                                 atm.max_altitude_m() / 1e3));
  if (o.reentry_altitude_m < atm.min_altitude_m() - 1e-6)
    throw InputError(fmt::format("re-entry altitude {:g} km is below the valid range of {} ({:g}–{:g} km)",
                                 o.reentry_altitude_m / 1e3, atm.name(), atm.min_altitude_m() / 1e3,
                                 atm.max_altitude_m() / 1e3));

  const double M = sys.total_mass_kg();
  // dt/ds with s = h0 − h the height lost: M / (√(μ a) B).
  auto rate = [&](double s, double t) {
    const double h = h0 - s;
    const double a = o.earth_radius_m + h;
    const double B = sys.drag_factor_kg_m(atm, h, t) * o.drag_factor_scale;
    const double k = M / (std::sqrt(o.mu_m3_s2 * a) * B);
    // B = 0 (nothing feels drag) gives k = ∞ and a NaN error estimate that no step size cures: stop, don't spin.
    if (!std::isfinite(k) || !(k > 0))
      throw InputError(fmt::format("tether length {:g} km: the decay rate is not finite at a centre-of-mass altitude "
                                   "of {:.3f} km (drag factor B = {:g} kg/m): nothing feels drag",
                                   L_km, h / 1e3, B));
    return k;
  };

  // Dormand-Prince 5(4), first same as last.
  static constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  static constexpr double a21 = 1.0 / 5, a31 = 3.0 / 40, a32 = 9.0 / 40, a41 = 44.0 / 45, a42 = -56.0 / 15,
                          a43 = 32.0 / 9, a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                          a54 = -212.0 / 729, a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                          a64 = 49.0 / 176, a65 = -5103.0 / 18656;
  static constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
  static constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                          e6 = 22.0 / 525, e7 = -1.0 / 40;

  DecayResult r;
  const double span = h0 - h_end;
  const double max_step = span / 60;  // keeps the history smooth enough to plot
  double s = 0, t = 0, ds = span / 100;
  double k1 = rate(s, t);
  auto record = [&] {
    if (!o.record_history) return;
    r.time_s.push_back(t);
    r.cm_altitude_m.push_back(h0 - s);
    r.lower_altitude_m.push_back(h0 - s - sys.lower_offset_m());
  };
  record();
  // Accepted and rejected steps both count: a step that is always rejected must end here too.
  while (s < span) {
    if (r.steps + r.rejected_steps >= o.max_steps)
      throw std::runtime_error(fmt::format("lifetime decay: step limit exceeded ({} steps, {} of them rejected, at "
                                           "centre-of-mass altitude {:.3f} km)",
                                           r.steps + r.rejected_steps, r.rejected_steps, (h0 - s) / 1e3));
    bool last = false;
    if (s + ds >= span) {
      ds = span - s;
      last = true;
    }
    const double k2 = rate(s + c2 * ds, t + ds * a21 * k1);
    const double k3 = rate(s + c3 * ds, t + ds * (a31 * k1 + a32 * k2));
    const double k4 = rate(s + c4 * ds, t + ds * (a41 * k1 + a42 * k2 + a43 * k3));
    const double k5 = rate(s + c5 * ds, t + ds * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const double k6 = rate(s + ds, t + ds * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const double dt = ds * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const double k7 = rate(s + ds, t + dt);
    const double err = std::abs(ds * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7));
    const double tol = o.relative_tolerance * std::abs(dt) + 1e-12;
    const double ratio = err / tol;
    const double grow = ratio > 0 ? std::clamp(0.9 * std::pow(ratio, -0.2), 0.2, 5.0) : 5.0;
    if (ratio <= 1.0) {
      s = last ? span : s + ds;
      t += dt;
      k1 = k7;
      ++r.steps;
      record();
      ds = std::min(ds * grow, max_step);
    } else {
      ++r.rejected_steps;
      ds *= std::max(grow, 0.1);
      if (!(s + ds > s))
        throw std::runtime_error(fmt::format("lifetime decay: step size underflow at centre-of-mass altitude {:.3f} km",
                                             (h0 - s) / 1e3));
    }
  }
  r.lifetime_s = t;
  return r;
}

}  // namespace dtes::lifetime
