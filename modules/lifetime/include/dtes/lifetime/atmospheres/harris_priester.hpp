#pragma once
// "kind": "harris_priester": the Harris-Priester columns, orbit-averaged (MODEL.md §10).
#include "dtes/lifetime/atmosphere_kind.hpp"

namespace dtes::lifetime {

struct HarrisPriesterSpec {
  static constexpr std::string_view kName = "harris_priester";
  static constexpr std::array<std::string_view, 2> kKeys = {"harris_priester_exponent", "harris_priester_beta_deg"};
  double exponent = 2;                // n (given, or from the inclination)
  std::optional<double> beta_rad;     // absent: averaged over orbit orientations
  std::string beta_source;            // where β came from (given, or /orbit/ltan_h + epoch)

  static HarrisPriesterSpec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
};

}  // namespace dtes::lifetime
