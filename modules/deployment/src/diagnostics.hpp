#pragma once
// Per-sample run diagnostics shared by the massless (simulate.cpp) and bead (beads.cpp) models, so that both
// report maxima, the stability criterion and the on-station statistics the same way. Header-only: it sits on the
// massless model's per-step path and should inline there.
#include <algorithm>
#include <cmath>
#include <limits>

#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment::detail {

class Diagnostics {
 public:
  Diagnostics(Result& res, double z2_initial, bool stop_when_unstable)
      : res_(res), z2_initial_(z2_initial), stop_when_unstable_(stop_when_unstable) {}

  // One sample; samples come in non-decreasing time (trapezoid average). x_cm is the caller's centre-of-mass x
  // (two bodies, or every bead node). Returns true if the run should stop.
  bool observe(const Sample& q, double x_cm) {
    if (q.tension_N > res_.max_tension_N) {
      res_.max_tension_N = q.tension_N;
      res_.t_max_tension_s = q.t_s;
    }
    res_.max_swing_m = std::max(res_.max_swing_m, std::abs(q.x2_m - x_cm));
    if (q.t_s >= res_.t_deploy_end_s) {
      res_.libration_amplitude_rad = std::max(res_.libration_amplitude_rad, std::abs(q.theta_rad));
      res_.out_of_plane_amplitude_rad = std::max(res_.out_of_plane_amplitude_rad, std::abs(q.phi_rad));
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

  // The bodies met (the caller ends the run). record_t_unstable: the massless model also records the time, the
  // bead model never did; kept as is.
  void collision(double t_s, bool record_t_unstable) {
    res_.collided = true;
    res_.stable = false;
    if (record_t_unstable && res_.t_unstable_s < 0) res_.t_unstable_s = t_s;
  }

  // On-station mean tension and tension/length half-ranges, left at 0 if nothing was seen on station.
  void finish() const {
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
  double t_prev_ = -1, T_prev_ = 0, station_time_ = 0;  // previous on-station sample; -1: none yet
};

}  // namespace dtes::deployment::detail
