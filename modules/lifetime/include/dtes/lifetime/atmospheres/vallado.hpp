#pragma once
// "kind": "vallado": Vallado's exponential table (Fundamentals of Astrodynamics, Table 8-4; MODEL.md §10).
#include "dtes/lifetime/atmosphere_kind.hpp"

namespace dtes::lifetime {

struct ValladoSpec {
  static constexpr std::string_view kName = "vallado";
  static constexpr std::array<std::string_view, 0> kKeys = {};

  static ValladoSpec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
};

}  // namespace dtes::lifetime
