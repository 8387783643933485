#pragma once
// Shared between settings.cpp (open-loop laws, the section) and settings_closed_loop.cpp (closed-loop kinds).
#include <string>

#include "dtes/deployment/deployment.hpp"
#include "dtes/json_reader.hpp"

namespace dtes::deployment::detail {

DeploymentLaw parse_open_loop_law(JsonObject& o, const std::string& mission_dir);  // settings.cpp
bool is_closed_loop_kind(const std::string& kind);
void parse_closed_loop_law(JsonObject& o, const std::string& kind, Settings& s, const std::string& mission_dir);
ObservedDeployment parse_observed(JsonObject o);
// The kinds' shared pieces (settings_closed_loop.cpp): the deployer object, its brake_schedule, the tension gains.
DeployerSettings parse_deployer(JsonObject o);
void parse_schedule(JsonObject& o, DeployerSettings& d);
void parse_tension_gains(JsonObject& o, TensionGains& g);
VerdictCriteria parse_verdict_criteria(JsonObject o);  // verdict.cpp

}  // namespace dtes::deployment::detail
