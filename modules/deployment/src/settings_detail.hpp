#pragma once
// Shared between settings.cpp (open-loop laws, the section) and settings_closed_loop.cpp (closed-loop kinds).
#include <string>

#include "dtes/deployment/deployment.hpp"
#include "dtes/json_reader.hpp"

namespace dtes::deployment::detail {

// An open-loop law object (settings.cpp): "kind", "initial_length_m", then the kind's keys (its parse).
DeploymentLaw parse_open_loop_law(JsonObject& o, const std::string& mission_dir);
// The keys of the kinds with a constant-v0 run and a brake (constant_then_brake, three_phase; settings.cpp):
// exit_velocity_m_s, final_length_m and the brake point (brake_length_m or brake_distance_m), l_init < l1 < lf.
struct CruiseBrake {
  double exit_velocity_m_s = 0, brake_length_m = 0, final_length_m = 0;
};
CruiseBrake parse_cruise_brake(JsonObject& o, double l_init);
bool is_closed_loop_kind(const std::string& kind);
void parse_closed_loop_law(JsonObject& o, const std::string& kind, Settings& s, const std::string& mission_dir);
ObservedDeployment parse_observed(JsonObject o);
// The kinds' shared pieces (settings_closed_loop.cpp): the deployer object, its brake_schedule, the tension gains.
DeployerSettings parse_deployer(JsonObject o);
void parse_schedule(JsonObject& o, DeployerSettings& d);
void parse_tension_gains(JsonObject& o, TensionGains& g);
VerdictCriteria parse_verdict_criteria(JsonObject o);  // verdict.cpp

}  // namespace dtes::deployment::detail
