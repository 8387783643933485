#include "dtes/lifetime/decay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>

#include "dtes/error.hpp"

namespace dtes::lifetime {

namespace odeint = boost::numeric::odeint;

namespace {

std::atomic<std::uint64_t> g_decays_started{0};
constexpr double kAbsoluteTolerance_s = 1e-12;  // floor of the per-step error tolerance on t

// The last rate evaluated. Dormand-Prince's sixth stage and its first-same-as-last derivative are both taken at the
// step's end s + ds; the rate depends on t only through the atmosphere's resolved state (At reads nothing else), so
// when that state is the same (a constant flux, a fixed activity level) the second evaluation is the first's value,
// bit for bit: one density/column evaluation in six saved per step.
struct RateMemo {
  bool holds(double s_m, const AtmosphereState& st) const {
    return valid && s_m == s && st.lower_level == state.lower_level && st.weight == state.weight && st.day == state.day;
  }
  void keep(double s_m, const AtmosphereState& st, double k_value) {
    valid = true;
    s = s_m;
    state = st;
    k = k_value;
  }
  bool valid = false;
  double s = 0, k = 0;
  AtmosphereState state;
};
// A time corner closer than this is taken as passed (the step that landed on it ended that little short).
constexpr double kPassedCorner_s = 1.0;

// The height still to lose [m] before a tether end reaches the atmosphere's next corner height; a corner an end is
// already on (within round-off) is passed.
double to_height_corner(const TetheredSystem& sys, const Atmosphere& atm, double h) {
  constexpr double kOnCorner_m = 1e-3;
  double ds = HUGE_VAL;
  for (const double end : {h + sys.upper_offset_m(), h - sys.lower_offset_m()}) {
    double corner = atm.corner_height_below_m(end);
    if (end - corner < kOnCorner_m) corner = atm.corner_height_below_m(corner);
    ds = std::min(ds, end - corner);
  }
  return ds;
}

// The step ds cut to end on the atmosphere's next corner rather than across it: across one a step has the error of a
// low-order method and is rejected, several times, until it is small enough (issue #24: this halved the NRLMSISE-00
// decays' right-hand sides). At height h with `left` still to lose, time t and rate dt/ds; rate(Δs, t) is the rate
// Δs further down at time t.
template <class Rate>
double to_next_corner(double ds, const TetheredSystem& sys, const Atmosphere& atm, double h, double left, double t,
                      double dt_ds, Rate&& rate) {
  ds = std::min(ds, to_height_corner(sys, atm, h));
  const double corner_t = atm.corner_time_after_s(t), gap = corner_t - t;
  if (gap > kPassedCorner_s && t + ds * dt_ds > corner_t && gap / dt_ds < left) {
    // The height lost when t reaches the corner: the trapezoid rule between the rate here and the rate there (at the
    // first estimate's height), within O(ds³) of it. A step that ends a little short or past it crosses the corner
    // by seconds, which the error control does not notice.
    ds = std::min(ds, 2 * gap / (dt_ds + rate(gap / dt_ds, corner_t)));
  }
  return ds;
}
}  // namespace

double TetheredSystem::drag_factor_kg_m(const Atmosphere& atm, double h, double t) const {
  return drag_factor_kg_m(atm.at_time(t), h);  // the solar flux and its level bracket once for all three terms
}

double TetheredSystem::drag_factor_kg_m(const Atmosphere::At& at, double h) const {
  const double h_low = h - lower_offset_m(), h_up = h + upper_offset_m();
  // An end without drag area (a severed piece's free end) adds 0 · ρ = +0 exactly: its density is not evaluated, but
  // its altitude is still checked against the model's range.
  auto end = [&at](double cd_area_m2, double altitude_m) {
    if (cd_area_m2 != 0) return cd_area_m2 * at.density_kg_m3(altitude_m);
    at.check_range(altitude_m);
    return 0.0;
  };
  double b = end(upper_cd_area_m2, h_up) + end(lower_cd_area_m2, h_low);
  if (tether_length_m > 0 && tether_cd_width_m > 0) b += tether_cd_width_m * at.column_kg_m2(h_low, h_up);
  return b;
}

std::uint64_t decays_started() { return g_decays_started.load(std::memory_order_relaxed); }

DecayResult decay(const TetheredSystem& sys, const Atmosphere& atm, double h0, const DecayOptions& o) {
  g_decays_started.fetch_add(1, std::memory_order_relaxed);
  if (o.initial_eccentricity > 0) return decay_eccentric(sys, atm, h0, o);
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
  RateMemo memo;
  auto rate = [&](double s, double t) {
    const Atmosphere::At at = atm.at_time(t);
    if (memo.holds(s, at.state())) return memo.k;
    const double h = h0 - s;
    const double a = o.earth_radius_m + h;
    const double B = sys.drag_factor_kg_m(at, h) * o.drag_factor_scale;
    const double k = M / (std::sqrt(o.mu_m3_s2 * a) * B);
    // B = 0 (nothing feels drag) gives k = ∞ and a NaN error estimate that no step size cures: stop, don't spin.
    if (!std::isfinite(k) || !(k > 0))
      throw InputError(fmt::format("tether length {:g} km: the decay rate is not finite at a centre-of-mass altitude "
                                   "of {:.3f} km (drag factor B = {:g} kg/m): nothing feels drag",
                                   L_km, h / 1e3, B));
    memo.keep(s, at.state(), k);
    return k;
  };

  // Odeint's Dormand–Prince 5(4) (first same as last) under its step-size controller, with the error measured
  // relative to the step's time increment (a_x = 0, a_dxdt = 1: tol = abs + rel·|ds·dt/ds|), as the lifetime is a
  // sum of increments, and a maximum step that keeps the history smooth enough to plot.
  using State = std::array<double, 1>;  // t(s)
  using Stepper = odeint::runge_kutta_dopri5<State>;
  const double span = h0 - h_end;
  const double max_step = span / 60;
  using Controlled = odeint::controlled_runge_kutta<Stepper>;
  Controlled stepper(Controlled::error_checker_type(kAbsoluteTolerance_s, o.relative_tolerance, 0.0, 1.0),
                     Controlled::step_adjuster_type(max_step));
  auto rhs = [&](const State& x, State& dxdt, double s) { dxdt[0] = rate(s, x[0]); };

  DecayResult r;
  double s = 0, ds = span / 100;
  State x{0.0}, dxdt{};
  rhs(x, dxdt, s);
  auto record = [&] {
    if (!o.record_history) return;
    r.time_s.push_back(x[0]);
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
    const double ds_wanted = ds;
    ds = to_next_corner(ds, sys, atm, h0 - s, span - s, x[0], dxdt[0],
                        [&](double further_m, double t) { return rate(s + further_m, t); });
    const bool clipped = ds < ds_wanted;
    // The last step lands on the span exactly (s is set, not summed), so the end condition is met exactly.
    const bool last = s + ds >= span;
    if (last) ds = span - s;
    const double s_before = s;
    if (stepper.try_step(rhs, x, dxdt, s, ds) == odeint::success) {
      if (last) s = span;
      ++r.steps;
      record();
      if (x[0] >= o.horizon_s && s < span) {
        r.beyond_horizon = true;
        break;
      }
      if (clipped) ds = std::max(ds, ds_wanted);  // past the corner, the step the control had chosen before it
      ds = std::min(ds, max_step);
    } else {
      ++r.rejected_steps;
      if (!(s_before + ds > s_before))
        throw std::runtime_error(fmt::format("lifetime decay: step size underflow at centre-of-mass altitude {:.3f} km",
                                             (h0 - s) / 1e3));
    }
  }
  r.lifetime_s = x[0];
  return r;
}

}  // namespace dtes::lifetime
