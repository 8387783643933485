#pragma once
// The paper's baseline mission (AAS 97-406; mission_configs/dtes_baseline.json) for the lifetime tests, built
// through the real parsers so the tests exercise the JSON path too.
#include <string>

#include "dtes/json_reader.hpp"
#include "dtes/lifetime/lifetime.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::lifetime::lt_test {

// Bodies: main 35 kg 0.25 m², sub 15 kg 0.09 m², Cd 2.2; tether φ 0.1 mm × 2 strands; 700 km (R = 7 078 140 m).
inline nlohmann::json baseline_json() {
  return nlohmann::json::parse(R"json({
    "schema": "dtes-mission/1",
    "name": "DTES baseline (AAS 97-406)",
    "orbit": { "radius_m": 7078140, "rate_rad_s": 0.00106, "inclination_deg": 98.18 },
    "bodies": {
      "main": { "mass_kg": 35, "drag_area_m2": 0.25, "drag_coefficient": 2.2 },
      "sub":  { "mass_kg": 15, "drag_area_m2": 0.09, "drag_coefficient": 2.2 }
    },
    "tether": { "diameter_m": 1.0e-4, "youngs_modulus_Pa": 5.0e10, "damping_Pa_s": 0.2, "density_kg_m3": 1440,
                "breaking_stress_Pa": 2.8e9, "strands": 2, "knots": 40000, "length_m": 20000 }
  })json");
}

inline Common baseline_common(double length_m = 20000) {
  nlohmann::json j = baseline_json();
  j["tether"]["length_m"] = length_m;
  JsonObject root(j, "");
  Common c = parse_common(root, nullptr);
  return c;
}

// Settings from a /lifetime JSON object for the given mission.
inline Settings settings_from(const nlohmann::json& section, const Common& c) {
  JsonObject o(section, "/lifetime");
  return parse_settings(o, c);
}

inline nlohmann::json level_section(const std::string& level) {
  return {{"atmosphere", {{"kind", "activity_table"}, {"level", level}}},
          {"drag_coefficient_tether", 2.2},
          {"reentry_altitude_km", 120},
          {"lower_body", "sub"}};
}

}  // namespace dtes::lifetime::lt_test
