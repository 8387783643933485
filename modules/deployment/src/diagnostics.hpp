#pragma once
// Per-sample run diagnostics shared by the massless (simulate.cpp) and bead (beads.cpp) models, so that both
// report maxima, the stability criterion and the on-station statistics the same way. Header-only: it sits on the
// massless model's per-step path and should inline there.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "dtes/constants.hpp"
#include "dtes/deployment/deployment.hpp"
#include "dtes/error.hpp"
#include "tether_strands.hpp"

namespace dtes::deployment::detail {

// The integrator could not finish: with tolerances inside their bounds this is the input's doing (tolerances far
// tighter than the physics needs, or a stiff design), so an InputError (exit code 2) naming the fields to loosen.
inline InputError integration_failed(const Settings& st, const char* what, double t_s) {
  return InputError::at_pointer("/deployment/relative_tolerance",
                                fmt::format("the deployment could not be integrated: {} at t = {:.6g} s with "
                                            "relative_tolerance {:g} and absolute_tolerance {:g}; loosen them (the "
                                            "default 1e-8 suits most missions: check that slack events and "
                                            "libration do not change ten times tighter)",
                                            what, t_s, st.relative_tolerance, st.absolute_tolerance));
}

class Diagnostics {
 public:
  Diagnostics(Result& res, double z2_initial, bool stop_when_unstable)
      : res_(res), z2_initial_(z2_initial), stop_when_unstable_(stop_when_unstable) {}
  // For the snap-load window (one axial period 2π√(m_r l₀/EA) at the free length when the tether comes taut).
  void set_axial_mode(double reduced_mass_kg, double axial_stiffness_N) {
    reduced_mass_kg_ = reduced_mass_kg;
    axial_stiffness_N_ = axial_stiffness_N;
  }
  // Massless model: slack intervals come from the located switches (slack_begins / slack_ends), and one counts
  // only if its depth l₀ − (l − d) exceeded the integration's length tolerance atol + rtol·l at some observation.
  // Shallower, the integration does not resolve whether the tether was slack at all: the explicit pair's error on
  // the stiff axial mode (≈ the tolerance in l) exceeds the stretch when the tension is near zero, and such
  // switches vanish at a tighter tolerance (MODEL.md §6.1). Those are Result::unresolved_slack_*.
  void use_located_switches(double absolute_tolerance, double relative_tolerance) {
    located_ = true;
    atol_ = absolute_tolerance;
    rtol_ = relative_tolerance;
  }
  void slack_begins(double t_s) {
    slack_since_ = t_s;
    depth_max_ = 0;
    resolved_ = false;
  }
  void slack_ends(double t_s, double free_length_m) {
    if (slack_since_ < 0) return;
    if (close_slack(t_s)) snap_until_ = t_s + axial_period_s(free_length_m);
  }

  // One sample; samples come in non-decreasing time (trapezoid average). x_cm is the caller's centre-of-mass x
  // (two bodies, or every bead node). Returns true if the run should stop.
  bool observe(const Sample& q, double x_cm) {
    if (q.tension_N > res_.max_tension_N) {
      res_.max_tension_N = q.tension_N;
      res_.t_max_tension_s = q.t_s;
    }
    res_.max_swing_m = std::max(res_.max_swing_m, std::abs(q.x2_m - x_cm));
    res_.max_libration_rad = std::max(res_.max_libration_rad, std::abs(q.theta_rad));
    const double from_vertical =
        q.phi_rad == 0 ? std::abs(q.theta_rad) : std::acos(std::cos(q.theta_rad) * std::cos(q.phi_rad));
    res_.max_vertical_angle_rad = std::max(res_.max_vertical_angle_rad, from_vertical);
    observe_slack(q);
    if (!have_end_rate_ && q.t_s >= res_.t_deploy_end_s) {  // first sample at the end of deployment
      const double dx = q.x2_m - q.x1_m, dy = q.y2_m - q.y1_m, dz = q.z2_m - q.z1_m;
      res_.final_length_rate_m_s =
          (dx * (q.vx2_m_s - q.vx1_m_s) + dy * (q.vy2_m_s - q.vy1_m_s) + dz * (q.vz2_m_s - q.vz1_m_s)) / q.length_m;
      res_.final_exit_velocity_m_s = q.exit_velocity_m_s;
      have_end_rate_ = true;
    }
    if (q.t_s >= res_.t_deploy_end_s) {
      res_.libration_amplitude_rad = std::max(res_.libration_amplitude_rad, std::abs(q.theta_rad));
      res_.out_of_plane_amplitude_rad = std::max(res_.out_of_plane_amplitude_rad, std::abs(q.phi_rad));
      res_.vertical_amplitude_rad = std::max(res_.vertical_amplitude_rad, from_vertical);
      tension_min_ = std::min(tension_min_, q.tension_N);
      tension_max_ = std::max(tension_max_, q.tension_N);
      length_min_ = std::min(length_min_, q.length_m);
      length_max_ = std::max(length_max_, q.length_m);
      if (t_prev_ >= 0) {
        tension_sum_ += 0.5 * (q.tension_N + T_prev_) * (q.t_s - t_prev_);
        station_time_ += q.t_s - t_prev_;
      }
      t_prev_ = q.t_s;
      T_prev_ = q.tension_N;
    }
    if (res_.stable && q.z2_m < z2_initial_ - 1e-12) {  // the paper's criterion (Fig. 4)
      res_.stable = false;
      res_.t_unstable_s = q.t_s;
      if (stop_when_unstable_) return true;
    }
    return false;
  }

  // The bodies met (the caller ends the run): unstable, and t_unstable_s is the collision time unless the paper's
  // criterion was violated earlier.
  void collision(double t_s) {
    res_.collided = true;
    res_.stable = false;
    if (res_.t_unstable_s < 0) res_.t_unstable_s = t_s;
  }

  // On-station mean tension and tension/length half-ranges, left at 0 if nothing was seen on station; a slack
  // interval still open at the end counts to the last sample.
  void finish() {
    if (slack_since_ >= 0) {
      if (located_) close_slack(t_last_);
      else res_.longest_slack_s = std::max(res_.longest_slack_s, t_last_ - slack_since_);
    }
    if (station_time_ > 0) res_.on_station_mean_tension_N = tension_sum_ / station_time_;
    if (tension_max_ > 0) res_.on_station_tension_half_range_N = 0.5 * (tension_max_ - tension_min_);
    if (length_max_ > 0) res_.on_station_length_half_range_m = 0.5 * (length_max_ - length_min_);
  }

 private:
  Result& res_;
  double z2_initial_;
  bool stop_when_unstable_;
  double tension_sum_ = 0, tension_min_ = std::numeric_limits<double>::infinity(), tension_max_ = 0;
  double length_min_ = std::numeric_limits<double>::infinity(), length_max_ = 0;
  double t_prev_ = -1, T_prev_ = 0, station_time_ = 0;
  bool have_end_rate_ = false;  // previous on-station sample; -1: none yet
  // Slack intervals and snap loads (Result::longest_slack_s, snap_load_N): a slack interval starts when a taut
  // tether's tension drops to 0 (the start at zero strain is not slack) and ends when it pulls again; the snap
  // window is one axial period from then.
  bool was_taut_ = false;
  double slack_since_ = -1, snap_until_ = -1, t_last_ = 0;
  double reduced_mass_kg_ = 0, axial_stiffness_N_ = 0;
  bool located_ = false, resolved_ = false;  // located_: the massless model's switches and depth test
  double atol_ = 0, rtol_ = 0, depth_max_ = 0;

  double axial_period_s(double free_length_m) const {
    return axial_stiffness_N_ > 0 ? 2.0 * constants::pi * std::sqrt(reduced_mass_kg_ * free_length_m / axial_stiffness_N_)
                                  : 0.0;
  }
  // Ends the open slack interval at t_s; true if it counted (resolved).
  bool close_slack(double t_s) {
    const double start = slack_since_;
    slack_since_ = -1;
    if (!resolved_) {
      ++res_.unresolved_slack_switches;
      res_.unresolved_slack_max_depth_m = std::max(res_.unresolved_slack_max_depth_m, depth_max_);
      if (res_.unresolved_slack_first_s < 0) res_.unresolved_slack_first_s = start;
      res_.unresolved_slack_last_s = t_s;
      return false;
    }
    ++res_.slack_events;
    res_.longest_slack_s = std::max(res_.longest_slack_s, t_s - start);
    res_.max_slack_depth_m = std::max(res_.max_slack_depth_m, depth_max_);
    return true;
  }

  void observe_slack(const Sample& q) {
    t_last_ = q.t_s;
    if (located_) {
      if (slack_since_ >= 0) {
        const double depth = q.free_length_m - (q.length_m - q.damper_extension_m);
        depth_max_ = std::max(depth_max_, depth);
        if (depth > atol_ + rtol_ * std::abs(q.length_m)) resolved_ = true;
      } else if (q.tension_N > 0 && q.t_s <= snap_until_ && q.tension_N > res_.snap_load_N) {
        res_.snap_load_N = q.tension_N;
        res_.t_snap_load_s = q.t_s;
      }
      return;
    }
    if (q.tension_N > 0) {
      if (slack_since_ >= 0) {
        res_.longest_slack_s = std::max(res_.longest_slack_s, q.t_s - slack_since_);
        slack_since_ = -1;
        snap_until_ = q.t_s + axial_period_s(q.free_length_m);
      }
      if (q.t_s <= snap_until_ && q.tension_N > res_.snap_load_N) {
        res_.snap_load_N = q.tension_N;
        res_.t_snap_load_s = q.t_s;
      }
      was_taut_ = true;
    } else if (was_taut_ && slack_since_ < 0) {
      slack_since_ = q.t_s;
    }
  }
};

// Decay time of an oscillation sampled as (t, y): half-ranges between successive extrema, least-squares fit of
// ln A = a − t/τ over the cycles until A falls below 5 % of the first. None if fewer than 4 cycles or no decay.
inline std::optional<double> oscillation_decay_time(const std::vector<double>& t, const std::vector<double>& y) {
  std::vector<double> ext_t, ext_y;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const bool mx = y[i] > y[i - 1] && y[i] >= y[i + 1], mn = y[i] < y[i - 1] && y[i] <= y[i + 1];
    if (mx || mn) {
      ext_t.push_back(t[i]);
      ext_y.push_back(y[i]);
    }
  }
  std::vector<double> at, aln;
  for (std::size_t i = 1; i < ext_y.size(); ++i) {
    const double a = 0.5 * std::abs(ext_y[i] - ext_y[i - 1]);
    if (a <= 0) continue;
    if (!aln.empty() && a < 0.05 * std::exp(aln.front())) break;
    at.push_back(0.5 * (ext_t[i] + ext_t[i - 1]));
    aln.push_back(std::log(a));
  }
  if (at.size() < 4) return std::nullopt;
  double mt = 0, ma = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    mt += at[i];
    ma += aln[i];
  }
  mt /= static_cast<double>(at.size());
  ma /= static_cast<double>(at.size());
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    sxy += (at[i] - mt) * (aln[i] - ma);
    sxx += (at[i] - mt) * (at[i] - mt);
  }
  const double slope = sxy / sxx;
  if (!(slope < 0)) return std::nullopt;
  return -1.0 / slope;
}

// Axial (length) period 2π√(m_r/k) of the two-body system, k = EA/l_f in series with a damper spring k_d (0: none).
inline double axial_period_s(const Common& cm, double final_length_m, double k_d) {
  const double EA = axial_stiffness_N(cm.tether);  // every strand
  const double k_series = 1.0 / (final_length_m / EA + (k_d > 0 ? 1.0 / k_d : 0.0));
  return 2.0 * constants::pi * std::sqrt(cm.reduced_mass_kg() / k_series);
}

// On-station record of the body distance, 1/20 of the axial period apart, for the axial-mode decay time and
// amplitudes (Result::axial_*). Bounded: more than kMaxRecords records is rejected before the run starts (InputError
// naming /deployment/on_station_s), never silently truncated.
class AxialRecord {
 public:
  static constexpr double kMaxRecords = 2e7;

  AxialRecord(Result& res, double axial_period_s) : res_(res), dt_rec_(axial_period_s / 20.0) {
    res_.axial_period_s = axial_period_s;
    const double span = res_.t_end_s - res_.t_deploy_end_s;
    if (span > 0 && !(span / dt_rec_ <= kMaxRecords))
      throw InputError(fmt::format(
          "/deployment/on_station_s: {} s on station gives {:.3g} on-station length records (one per 1/20 of the "
          "axial period, {:.4g} s), more than {:.0e}: shorten the run",
          span, span / dt_rec_, dt_rec_, kMaxRecords));
    next_rec_ = static_cast<long>(std::ceil(res_.t_deploy_end_s / dt_rec_));
    if (span > 0) {  // the record at once, not reallocated during the run (up to 2²⁰ records: a run may stop early)
      t_.reserve(static_cast<std::size_t>(std::min(span / dt_rec_ + 2.0, 1048576.0)));
      l_.reserve(t_.capacity());
    }
  }

  double next_time() const { return static_cast<double>(next_rec_) * dt_rec_; }
  void add(double t, double length_m) {
    t_.push_back(t);
    l_.push_back(length_m);
    ++next_rec_;
  }
  std::size_t size() const { return l_.size(); }

  // Axial mode = length minus its running mean over one axial period (removes the slow, libration-driven part).
  void finish() const {
    const std::size_t w = 20, n = l_.size();
    std::vector<double> rt, rl;
    for (std::size_t i = w / 2; i + w / 2 < n; ++i) {
      double m = 0;
      for (std::size_t j = i - w / 2; j < i + w / 2; ++j) m += 0.5 * (l_[j] + l_[j + 1]);
      rt.push_back(t_[i]);
      rl.push_back(l_[i] - m / static_cast<double>(w));
    }
    res_.length_decay_time_s = oscillation_decay_time(rt, rl);
    // A fitted time far beyond the on-station span is noise on a non-decaying oscillation.
    if (res_.length_decay_time_s && *res_.length_decay_time_s > 10.0 * (res_.t_end_s - res_.t_deploy_end_s))
      res_.length_decay_time_s.reset();
    double a0 = 0, a1 = 0;  // axial amplitude in the first and the last axial period on station
    for (std::size_t i = 0; i < rl.size(); ++i) {
      if (i < 20) a0 = std::max(a0, std::abs(rl[i]));
      if (i + 20 >= rl.size()) a1 = std::max(a1, std::abs(rl[i]));
    }
    res_.axial_amplitude_start_m = a0;
    res_.axial_amplitude_end_m = a1;
  }

 private:
  Result& res_;
  double dt_rec_;
  long next_rec_ = 0;
  std::vector<double> t_, l_;
};

}  // namespace dtes::deployment::detail
