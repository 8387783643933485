#pragma once
// Stability maps (the paper's Fig. 4 and Fig. 6; MODEL.md §6):
//  * for each initial swing rate W, the minimum exit velocity v0 that deploys stably over a horizon under the
//    paper's criterion (unstable if the subsatellite's z falls below its initial value), by bisection on v0
//    (assumes the stable set is v0 >= v*; the result is the smallest stable v0 found, within the tolerance);
//  * the tension oscillation after the stop as a function of the brake length l1.
// Both use the mission's constant_then_brake law with v0 (and l1) replaced; the map runs on all cores via
// dtes::parallel_for and is deterministic whatever the thread count.
#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/report.hpp"

namespace dtes::deployment {

struct Settings;

struct StabilitySettings {
  double swing_rate_from_rad_s = -0.01, swing_rate_to_rad_s = 0.01;
  int swing_rate_points = 41;
  double exit_velocity_min_m_s = 0.001, exit_velocity_max_m_s = 1.0;  // bisection bracket
  double exit_velocity_tolerance_m_s = 1e-3;
  double horizon_s = 10000;
  // Brake lengths l1 to scan; absent: the mission's l1 and lf − (lf − l1)/5 (19 500 and 19 900 m, the paper's
  // pair); empty: no scan.
  std::optional<std::vector<double>> brake_lengths_m;
  unsigned threads = 0;  // 0: dtes::default_threads() (not in the JSON)
};

// Reads /deployment/stability (ends with finish()); law lengths are checked against the deployment law.
StabilitySettings parse_stability_settings(JsonObject& o, double initial_length_m, double final_length_m);

struct SwingRatePoint {
  double swing_rate_rad_s = 0;
  std::optional<double> min_exit_velocity_m_s;  // none: unstable even at exit_velocity_max_m_s
  bool at_bracket_minimum = false;              // stable already at exit_velocity_min_m_s (true minimum <= it)
  int runs = 0;                                 // deployments simulated for this point
};

struct BrakeLengthPoint {
  double brake_length_m = 0;
  double t_decel_start_s = 0, t_deploy_end_s = 0;
  double max_tension_N = 0;
  double on_station_tension_half_range_N = 0;  // the tension oscillation after the stop (Fig. 6)
  double on_station_length_half_range_m = 0;
  double libration_amplitude_rad = 0;
  std::vector<double> t_s, tension_N;  // thinned time series for the figure
};

struct StabilityResult {
  StabilitySettings settings;
  double mission_exit_velocity_m_s = 0;
  std::vector<SwingRatePoint> swing_rate_map;
  std::vector<BrakeLengthPoint> brake_scan;
};

// Throws InputError if the mission's law is not constant_then_brake (the map varies its v0 and l1).
StabilityResult run_stability(const Settings& s, const Common& common);
nlohmann::json to_json(const StabilityResult& r);
void add_stability_report_section(report::Document& doc, const Common& common, const Settings& s,
                                  const StabilityResult& r);

}  // namespace dtes::deployment
