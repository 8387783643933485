#pragma once
// The exit-tension formulation shared by tension_control, reference_tracking and the passive deployer
// (closed_loop.hpp, MODEL.md §14). The reel holds the free length l₀ as its state and pays out so that the tether
// tension at the exit follows the tension T_c the law (or the deployer's friction) prescribes, through a first-order
// tension loop of time constant τ (a reel motor's tension loop, or the compliance of the tether leaving a spool):
//   T_el = EA (l − l₀)/l₀,   dT_el/dt = EA (l̇ l₀ − l l̇₀)/l₀² ≡ (T_c − T_el)/τ
//   ⇒ l̇₀ = (l₀/l) [l̇ − l₀ (T_c − T_el)/(EA τ)]      (exact for the elastic part; c·A·ξ̇ is ≪ EAξ here)
// so the tension the bodies feel is T_c lagged by τ, whatever the tether's stiffness (no stiff axial mode enters
// the reel). For τ ≪ 1/ω the closed loop is the ideal law of the literature (Rupp 1975; Beletsky & Levin 1993,
// ch. 3: the tension is the control, l₀ follows). The exit speed is then clamped to the actuator's range
// [lo, hi] (max reel speed; a passive spool only pays out, lo = 0: it sticks while T_el < T_c and slips when the
// tether pulls harder, Carroll 1993). Extra states: l₀, time spent at a limit.
#include <algorithm>
#include <cmath>

#include "dtes/deployment/closed_loop.hpp"
#include "dtes/deployment/deployment.hpp"
#include "dtes/mission_common.hpp"
#include "tether_strands.hpp"

namespace dtes::deployment::detail {

// What every closed-loop reel shares: extra states l₀ and the time spent at an actuator limit, the end of the
// deployment at the law's deployment time and reference length, and the saturation bookkeeping of the report.
class ClosedLoopReel : public ReelModel {
 public:
  ClosedLoopReel(const ClosedLoopSettings& s, const Common& c)
      : s_(s), m_r_(c.reduced_mass_kg()), w_(c.orbit.rate_rad_s),
        EA_(axial_stiffness_N(c.tether)), orbit_radius_m_(c.orbit.radius_m), main_mass_kg_(c.main.mass_kg),
        sub_mass_kg_(c.sub.mass_kg) {}
  int state_count() const override { return 2; }
  void initial_state(double* x) const override {
    x[0] = s_.initial_length_m;
    x[1] = 0;
  }
  void on_event(int, double, double*) override { ++crossings_; }
  void on_finish(double, const double* x) override {
    saturated_s_ = x[1];
    final_free_length_m_ = x[0];
  }
  double t_decel_start_s() const override { return s_.deployment_time_s; }
  double t_deploy_end_s() const override { return s_.deployment_time_s; }
  double final_length_m() const override { return s_.reference_length_m; }
  std::vector<double> breakpoints_s() const override { return {s_.deployment_time_s}; }

 protected:
  // The report's closed-loop block with the shared fields filled; the law adds its own.
  ClosedLoopReport& report_saturation(Result& r) const {
    ClosedLoopReport& q = r.closed_loop.emplace();
    q.kind = controller_kind_name(s_);
    r.final_free_length_m = final_free_length_m_;
    q.saturated_time_s = saturated_s_;
    q.saturation_events = crossings_;
    q.max_reel_speed_m_s = s_.max_reel_speed_m_s;
    q.linear = linear_theory(s_, w_);
    if (const TensionGains* g = tension_gains(s_); q.linear && g)
      q.linear->settling_offset_m = gravity_gradient_settling_offset_m(g->gain_length, s_.reference_length_m,
                                                                       orbit_radius_m_, main_mass_kg_, sub_mass_kg_);
    return q;
  }

  const ClosedLoopSettings& s_;
  double m_r_, w_, EA_;
  double orbit_radius_m_, main_mass_kg_, sub_mass_kg_;  // the settling offset (LinearTheory::settling_offset_m)
  int crossings_ = 0;
  double saturated_s_ = 0, final_free_length_m_ = 0;
};

class TensionServoReel : public ClosedLoopReel {
 public:
  // `gains`: the law's Rupp gains and tension floor (rupp_tension); null for the deployer (the default floor).
  TensionServoReel(const ClosedLoopSettings& s, const Common& c, const TensionGains* gains)
      : ClosedLoopReel(s, c), g_(gains ? *gains : TensionGains{}) {
    t_min_ = g_.min_tension_N >= 0 ? g_.min_tension_N : 1e-3 * 3 * w_ * w_ * m_r_ * s.reference_length_m;
  }
  ReelOutput evaluate(const ReelInput& in, double* rate) const override {
    const Command c = command(in);
    if (rate) {
      rate[0] = c.v;
      rate[1] = c.limited ? 1.0 : 0.0;
    }
    return {in.reel_state[0], c.v};
  }
  // Events: the exit speed reaches either end of its range; the law's own limits (tension floor, brake range).
  int event_count() const override { return 2 + law_event_count(); }
  double event(int i, const ReelInput& in) const override {
    const Command c = command(in);
    if (i == 0) return c.v_raw - speed_hi();
    if (i == 1) return speed_lo() - c.v_raw;
    return law_event(i - 2, in, c.T);
  }
  void report(Result& r) const override {
    ClosedLoopReport& q = report_saturation(r);
    q.min_tension_N = t_min_;
    law_report(q);
  }

 protected:
  struct Tension {
    double T_N;        // what the exit is to hold (after the law's own limits)
    bool limited;      // a law limit is active (tension floor, brake range)
    double raw = 0;    // the law's value before its limits (for its event functions)
  };
  // The tension the law prescribes at this instant (sep: body distance and rate).
  virtual Tension commanded(const ReelInput& in, const Separation& sep) const = 0;
  virtual int law_event_count() const { return 1; }
  // Default law event: the tension floor.
  virtual double law_event(int, const ReelInput&, const Tension& T) const { return t_min_ - T.raw; }
  virtual void law_report(ClosedLoopReport&) const {}
  virtual double speed_lo() const { return -s_.max_reel_speed_m_s; }
  virtual double speed_hi() const { return s_.max_reel_speed_m_s; }

  struct Command {
    double v_raw, v;
    bool limited;
    Tension T;
  };
  Command command(const ReelInput& in) const {
    const Separation sep = separation(in);
    const double l0 = in.reel_state[0];
    const double T_el = EA_ * (sep.length_m - l0) / l0;
    const Tension T = commanded(in, sep);
    const double v_raw = (l0 / sep.length_m) * (sep.rate_m_s - l0 * (T.T_N - T_el) / (EA_ * s_.tension_loop_time_s));
    const double v = std::clamp(v_raw, speed_lo(), speed_hi());
    return {v_raw, v, T.limited || v != v_raw, T};
  }
  // The Rupp/Kissel tension about a reference: m_r ω² [a (l − l_ref) + b (l̇ − l̇_ref)/ω + 3 l_ref] − m_r l̈_ref.
  double rupp_tension(const Separation& sep, double l_ref, double ldot_ref, double lddot_ref) const {
    return m_r_ * (w_ * w_ * (g_.gain_length * (sep.length_m - l_ref) + 3 * l_ref) +
                   w_ * g_.gain_rate * (sep.rate_m_s - ldot_ref) - lddot_ref);
  }

  TensionGains g_;
  double t_min_ = 0;
};

}  // namespace dtes::deployment::detail

namespace dtes::deployment::detail {

// The passive deployer's resisting tension (MODEL.md §14, Carroll 1993): e^(2π μ n) (T₀ + C ρ_lin v² g(L)),
// g(L) = 1/(f + (1 − f)(1 − L/L_spool)) (1 on a full spool, 1/f on an empty one). v ≥ 0 is the pay-out speed.
struct Brake {
  const DeployerSettings* d;
  double rho_lin;  // kg/m
  double base_N(double L_m, double v_m_s) const {
    const double fill = std::clamp(1.0 - L_m / d->spool_length_m, 0.0, 1.0);
    const double g = 1.0 / (d->core_radius_ratio_squared + (1.0 - d->core_radius_ratio_squared) * fill);
    const double v = std::max(v_m_s, 0.0);
    return d->static_tension_N + d->dynamic_coefficient * rho_lin * v * v * g;
  }
  double factor(double n_turns) const { return std::exp(2.0 * 3.141592653589793 * d->friction_coefficient * n_turns); }
  // Turns that would give tension T_N at this base (unclamped; −∞ for T_N ≤ 0).
  double turns_for(double T_N, double base_N) const {
    if (!(T_N > 0)) return -1e9;
    if (!(base_N > 0)) return 1e9;
    return std::log(T_N / base_N) / (2.0 * 3.141592653589793 * d->friction_coefficient);
  }
  // n(L) from the open-loop schedule (linear between rows, constant beyond the ends).
  double scheduled_turns(double L_m) const {
    const auto& x = d->schedule_length_m;
    const auto& y = d->schedule_turns;
    if (x.empty()) return 0;
    if (L_m <= x.front()) return y.front();
    if (L_m >= x.back()) return y.back();
    const auto it = std::upper_bound(x.begin(), x.end(), L_m);
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    return y[i - 1] + (y[i] - y[i - 1]) * (L_m - x[i - 1]) / (x[i] - x[i - 1]);
  }
};
// A spool that locks when it is empty (l₀ = spool_length_m, a located event; the passive deployer's and reference
// tracking's on a deployer): while locked the exit pays out nothing.
struct SpoolLock {
  bool locked = false;
  double t_locked_s = -1;
  double event(double free_length_m, const DeployerSettings& d) const { return free_length_m - d.spool_length_m; }
  bool lock(double t) {  // true when this crossing locks it (the first)
    if (locked) return false;
    locked = true;
    t_locked_s = t;
    return true;
  }
  double speed_hi(double unlocked_m_s) const { return locked ? 0.0 : unlocked_m_s; }
  void report(ClosedLoopReport& q) const {
    q.spool_locked = locked;
    q.t_spool_locked_s = t_locked_s;
  }
};

inline double deployer_linear_density(const DeployerSettings& d, const Common& c) {
  return d.linear_density_kg_m > 0 ? d.linear_density_kg_m
                                   : c.tether.mass_per_metre_kg_m();
}

}  // namespace dtes::deployment::detail
