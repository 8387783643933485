// "kind": "vallado" (atmospheres/vallado.hpp).
#include "dtes/lifetime/atmospheres/vallado.hpp"

namespace dtes::lifetime {

ValladoSpec ValladoSpec::parse(JsonObject&, const AtmosphereContext&) { return {}; }

std::unique_ptr<Atmosphere> ValladoSpec::make(const AtmosphereTables& tables) const {
  return std::make_unique<BandedAtmosphere>(tables.vallado, "Vallado exponential table (Table 8-4, ≈ mean activity)");
}

}  // namespace dtes::lifetime
