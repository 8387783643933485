// JSON and CSV views of a deployment Result and a StabilityResult (no I/O here: the CLI writes the files).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

nlohmann::json to_json(const LinearTheory& lt) {
  nlohmann::json roots = nlohmann::json::array();
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  for (const LinearRoot& x : lt.roots)
    roots.push_back({{"re_per_s", x.re_per_s}, {"im_rad_s", x.im_rad_s}, {"decay_time_s", opt(x.decay_time_s)}});
  return {{"polynomial_in_s_over_omega", lt.polynomial}, {"roots", roots}, {"stable", lt.stable},
          {"condition", lt.condition}, {"slowest_decay_time_s", opt(lt.slowest_decay_time_s)},
          {"tension_loop_time_s", lt.loop_lag_s}, {"ideal_slowest_decay_time_s", opt(lt.ideal_slowest_decay_time_s)},
          {"settling_offset_m", opt(lt.settling_offset_m)}};
}

namespace {

// The flight rows (with the flight's stated precision) and the verdict against the flight (flight.hpp).
void add_flight_json(nlohmann::json& j, const Result& r) {
  if (!r.flight_comparison.empty()) {
    nlohmann::json f = nlohmann::json::array();
    // null: the flight states no precision for the figure (no within/outside to say).
    auto if_precise = [](const FlightComparison& x, nlohmann::json v) { return x.has_precision() ? v : nullptr; };
    for (const FlightComparison& x : r.flight_comparison)
      f.push_back({{"quantity", x.quantity}, {"key", x.key}, {"unit", x.unit}, {"flight", x.flight},
                   {"model", x.model}, {"difference", x.difference()}, {"flight_is_upper_bound", x.upper_bound()},
                   {"within_bound", x.upper_bound() ? nlohmann::json(x.within_bound()) : nlohmann::json(nullptr)},
                   {"flight_tolerance", x.tolerance > 0 ? nlohmann::json(x.tolerance) : nlohmann::json(nullptr)},
                   {"within_flight_precision", if_precise(x, x.within_precision())},
                   {"outside_by", if_precise(x, x.outside_by())}, {"reading", x.reading}, {"basis", x.basis}});
    j["flight_comparison"] = f;
  }
  if (r.flight_verdict) {
    const FlightVerdictComparison& c = *r.flight_verdict;
    nlohmann::json informed = nlohmann::json::array(), not_observed = nlohmann::json::array();
    for (const InformedCriterion& i : c.informed)
      informed.push_back({{"criterion", i.criterion}, {"informed_by", i.informed_by}});
    for (const VerdictReason& x : c.not_observed)
      not_observed.push_back({{"criterion", x.criterion}, {"level", verdict_level_name(x.level)}});
    const nlohmann::json level = c.model_level ? nlohmann::json(verdict_level_name(*c.model_level)) : nullptr;
    j["flight_verdict"] = {{"flight_outcome", c.flight_outcome}, {"informed", informed},
                           {"model_level_on_informed", level}, {"disagree", c.disagree},
                           {"not_observed_in_flight", not_observed}};
  }
}

}  // namespace

nlohmann::json to_json(const Result& r) {
  nlohmann::json j;
  j["dimensions"] = r.dimensions;
  j["t_decel_start_s"] = r.t_decel_start_s;
  j["t_deploy_end_s"] = r.t_deploy_end_s;
  j["t_end_s"] = r.t_end_s;
  j["max_tension_N"] = r.max_tension_N;
  j["t_max_tension_s"] = r.t_max_tension_s;
  j["libration_amplitude_rad"] = r.libration_amplitude_rad;
  j["max_libration_rad"] = r.max_libration_rad;
  j["final_length_rate_m_s"] = r.final_length_rate_m_s;
  j["final_exit_velocity_m_s"] = r.final_exit_velocity_m_s;
  j["t_deployed_s"] = r.t_deployed_s >= 0 ? nlohmann::json(r.t_deployed_s) : nlohmann::json(nullptr);
  if (r.dimensions == 3) {
    j["out_of_plane_amplitude_rad"] = r.out_of_plane_amplitude_rad;
    j["vertical_amplitude_rad"] = r.vertical_amplitude_rad;
    j["max_vertical_angle_rad"] = r.max_vertical_angle_rad;
  }
  j["max_swing_m"] = r.max_swing_m;
  j["final_length_m"] = r.final_length_m;
  j["final_free_length_m"] = r.final_free_length_m;
  j["slack_events"] = r.slack_events;
  j["longest_slack_s"] = r.longest_slack_s;
  if (r.bead_count == 0) {  // the massless model's depth test (diagnostics.hpp)
    j["max_slack_depth_m"] = r.max_slack_depth_m;
    j["unresolved_slack_switches"] = r.unresolved_slack_switches;
    if (r.unresolved_slack_switches > 0)
      j["unresolved_slack"] = {{"max_depth_m", r.unresolved_slack_max_depth_m},
                               {"first_s", r.unresolved_slack_first_s},
                               {"last_s", r.unresolved_slack_last_s}};
  }
  j["snap_load_N"] = r.snap_load_N;
  j["t_snap_load_s"] = r.t_snap_load_s >= 0 ? nlohmann::json(r.t_snap_load_s) : nlohmann::json(nullptr);
  if (r.spool_lock_speed_m_s >= 0) j["spool_lock_speed_m_s"] = r.spool_lock_speed_m_s;
  j["verdict"] = to_json(r.verdict);
  j["stable"] = r.stable;
  j["t_unstable_s"] = r.t_unstable_s >= 0 ? nlohmann::json(r.t_unstable_s) : nlohmann::json(nullptr);
  j["collided"] = r.collided;
  j["taut_at_end"] = r.taut_at_end;
  if (r.bead_count > 0) {
    nlohmann::json slack = nlohmann::json::array(), inserted = nlohmann::json::array();
    for (const auto& e : r.bead_slack_events) slack.push_back({{"t_s", e.t_s}, {"segment", e.segment}});
    for (const auto& e : r.bead_insertions) inserted.push_back({{"t_s", e.t_s}, {"free_length_m", e.free_length_m}});
    j["beads"] = {{"count", r.bead_count},
                  {"segment_length_m", r.bead_segment_length_m},
                  {"bead_mass_kg", r.bead_mass_kg},
                  {"total_mass_kg", r.total_mass_kg},
                  {"slack_events", std::move(slack)},
                  {"insertions", std::move(inserted)}};
  }
  j["on_station_mean_tension_N"] = r.on_station_mean_tension_N;
  j["on_station_tension_half_range_N"] = r.on_station_tension_half_range_N;
  j["on_station_length_half_range_m"] = r.on_station_length_half_range_m;
  j["gravity_gradient_tension_N"] = r.gravity_gradient_tension_N;
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  j["axial_period_s"] = r.axial_period_s;
  j["length_decay_time_s"] = opt(r.length_decay_time_s);
  j["axial_amplitude_start_m"] = r.axial_amplitude_start_m;
  j["axial_amplitude_end_m"] = r.axial_amplitude_end_m;
  if (r.undamped_length_decay_time_s || r.undamped_length_half_range_m > 0) {
    j["end_damper"] = {{"final_extension_m", r.final_damper_extension_m},
                       {"undamped_length_decay_time_s", opt(r.undamped_length_decay_time_s)},
                       {"undamped_axial_amplitude_start_m", r.undamped_axial_amplitude_start_m},
                       {"undamped_axial_amplitude_end_m", r.undamped_axial_amplitude_end_m},
                       {"undamped_length_half_range_m", r.undamped_length_half_range_m},
                       {"undamped_tension_half_range_N", r.undamped_tension_half_range_N}};
  }
  if (r.closed_loop) {
    const ClosedLoopReport& c = *r.closed_loop;
    j["closed_loop"] = {{"kind", c.kind},
                        {"saturated_time_s", c.saturated_time_s},
                        {"limit_crossings", c.saturation_events},
                        {"min_tension_N", c.min_tension_N},
                        {"max_reel_speed_m_s", c.max_reel_speed_m_s},
                        {"brake_turns_range", {c.min_brake_turns, c.max_brake_turns}},
                        {"spool_locked", c.spool_locked},
                        {"t_spool_locked_s", c.spool_locked ? nlohmann::json(c.t_spool_locked_s) : nlohmann::json(nullptr)}};
    if (c.linear) j["linear_theory"] = to_json(*c.linear);
  }
  add_flight_json(j, r);
  j["breaking_load_N"] = r.breaking_load_N;
  j["tension_margin"] = r.max_tension_N > 0 ? nlohmann::json(r.breaking_load_N / r.max_tension_N) : nlohmann::json(nullptr);
  j["steps"] = r.steps;
  j["rhs_evaluations"] = r.rhs_evaluations;
  return j;
}

std::string time_series_csv(const Result& r) {
  std::string out =
      "t_s,x1_m,z1_m,x2_m,z2_m,vx1_m_s,vz1_m_s,vx2_m_s,vz2_m_s,free_length_m,length_m,tension_N,theta_rad";
  if (r.dimensions == 3) out += ",y1_m,y2_m,vy1_m_s,vy2_m_s,phi_rad";
  out += '\n';
  out.reserve(r.samples.size() * 260);
  for (const Sample& q : r.samples) {
    out += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}",
                       q.t_s, q.x1_m, q.z1_m, q.x2_m, q.z2_m, q.vx1_m_s, q.vz1_m_s, q.vx2_m_s, q.vz2_m_s,
                       q.free_length_m, q.length_m, q.tension_N, q.theta_rad);
    if (r.dimensions == 3)
      out += fmt::format(",{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}", q.y1_m, q.y2_m, q.vy1_m_s, q.vy2_m_s, q.phi_rad);
    out += '\n';
  }
  return out;
}

nlohmann::json to_json(const StabilityResult& r) {
  nlohmann::json j;
  j["horizon_s"] = r.settings.horizon_s;
  j["exit_velocity_range_m_s"] = {r.settings.exit_velocity_min_m_s, r.settings.exit_velocity_max_m_s};
  j["exit_velocity_tolerance_m_s"] = r.settings.exit_velocity_tolerance_m_s;
  j["mission_exit_velocity_m_s"] = r.mission_exit_velocity_m_s;
  j["swing_rate_map"] = nlohmann::json::array();
  for (const auto& p : r.swing_rate_map)
    j["swing_rate_map"].push_back({{"swing_rate_rad_s", p.swing_rate_rad_s},
                                   {"min_exit_velocity_m_s", p.min_exit_velocity_m_s
                                                                 ? nlohmann::json(*p.min_exit_velocity_m_s)
                                                                 : nlohmann::json(nullptr)},
                                   {"at_bracket_minimum", p.at_bracket_minimum},
                                   {"runs", p.runs}});
  j["brake_scan"] = nlohmann::json::array();
  for (const auto& b : r.brake_scan)
    j["brake_scan"].push_back({{"brake_length_m", b.brake_length_m},
                               {"t_decel_start_s", b.t_decel_start_s},
                               {"t_deploy_end_s", b.t_deploy_end_s},
                               {"max_tension_N", b.max_tension_N},
                               {"on_station_tension_half_range_N", b.on_station_tension_half_range_N},
                               {"on_station_length_half_range_m", b.on_station_length_half_range_m},
                               {"libration_amplitude_rad", b.libration_amplitude_rad}});
  j["law_comparison"] = nlohmann::json::array();
  for (const auto& p : r.law_comparison)
    j["law_comparison"].push_back({{"law", p.law},
                                   {"swing_rate_rad_s", p.swing_rate_rad_s},
                                   {"t_deployed_s", p.t_deployed_s >= 0 ? nlohmann::json(p.t_deployed_s) : nlohmann::json(nullptr)},
                                   {"max_tension_N", p.max_tension_N},
                                   {"max_libration_rad", p.max_libration_rad},
                                   {"libration_amplitude_rad", p.libration_amplitude_rad},
                                   {"final_length_rate_m_s", p.final_length_rate_m_s},
                                   {"stable", p.stable}});
  return j;
}

}  // namespace dtes::deployment
