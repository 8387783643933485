#pragma once
// The paper's baseline mission (AAS 97-406; MODEL.md §1, §3, §4) as the deployment tests' fixture: the common parts
// and /deployment of mission_configs/dtes_baseline.json (tests/support: the one loader), parsed through the same
// readers as a mission file.
#include <string>
#include <vector>

#include "dtes/deployment/deployment.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"
#include "dtes_test.hpp"

namespace dtes::deployment::fixture {

// The baseline's document without the other analyses' sections (the deployment tests read only their own), at the
// module's default integration tolerances (1e-8; the file asks 1e-9 for its report) and without the file's
// 41-point stability maps (a test that maps sets its own): the numbers the deployment tests pin were computed so.
inline nlohmann::json baseline_json() {
  nlohmann::json doc = dtes::test::baseline_mission_json();
  for (const char* section : {"debris", "survivability", "lifetime"}) doc.erase(section);
  for (const char* key : {"relative_tolerance", "absolute_tolerance", "stability"}) doc["deployment"].erase(key);
  return doc;
}

struct Mission {  // NOLINT
  Common common;
  Settings settings;
};

// Parses the baseline after applying `overrides` ("--set" style "/pointer=value").
inline Mission baseline(const std::vector<std::string>& overrides = {}) {
  nlohmann::json doc = baseline_json();
  for (const auto& o : overrides) apply_override(doc, o);
  JsonObject root(doc, "");
  JsonObject dep = root.object("deployment");
  Mission m;
  m.settings = parse_settings(dep, Common{});  // only its mission_dir is read
  m.common = parse_common(root, deployed_length(m.settings));
  root.finish();
  return m;
}

}  // namespace dtes::deployment::fixture
