#pragma once
// "kind": "exponential": one exponential ρ0 exp(−(h − h0)/H) over a stated altitude range (MODEL.md §10).
#include "dtes/lifetime/atmosphere_kind.hpp"

namespace dtes::lifetime {

struct ExponentialSpec {
  static constexpr std::string_view kName = "exponential";
  static constexpr std::array<std::string_view, 5> kKeys = {"reference_altitude_km", "reference_density_kg_m3",
                                                            "scale_height_km", "min_altitude_km", "max_altitude_km"};
  ExponentialBands bands;

  static ExponentialSpec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
};

}  // namespace dtes::lifetime
