// "kind": "exponential" (atmospheres/exponential.hpp).
#include "dtes/lifetime/atmospheres/exponential.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dtes/json_reader.hpp"
#include "../settings_doc.hpp"

namespace dtes::lifetime {

ExponentialSpec ExponentialSpec::parse(JsonObject& a, const AtmosphereContext&) {
  const double h0 = a.number("reference_altitude_km", Bound::non_negative(), doc::reference_altitude_km) * 1e3;
  const double rho0 = a.number("reference_density_kg_m3", Bound::positive(), doc::reference_density_kg_m3);
  const double H = a.number("scale_height_km", Bound::positive(), doc::scale_height_km) * 1e3;
  const double lo = a.number_or("min_altitude_km", 0.0, Bound::non_negative(), doc::min_altitude_km) * 1e3;
  const double hi = a.number_or("max_altitude_km", 2000.0, Bound::positive(), doc::max_altitude_km) * 1e3;
  if (hi <= lo) a.fail("max_altitude_km", "must exceed min_altitude_km");
  // The densest and thinnest ends of the band must be numbers: a scale height of metres against a reference
  // hundreds of km away overflows (then every drag figure is inf or NaN, far from the input that caused it).
  for (const double h : {lo, hi}) {
    const double rho = rho0 * std::exp((h0 - h) / H);
    if (!std::isfinite(rho) || rho <= 0)
      a.fail("scale_height_km", fmt::format("ρ₀ exp((h₀ − h)/H) is {:g} kg/m³ at {:g} km (the band's {} end): with "
                                            "this h₀ and ρ₀ the scale height must be larger",
                                            rho, h / 1e3, h == lo ? "lower" : "upper"));
  }
  return {single_exponential(h0, rho0, H, lo, hi)};
}

std::unique_ptr<Atmosphere> ExponentialSpec::make(const AtmosphereTables&) const {
  return std::make_unique<BandedAtmosphere>(
      bands, fmt::format("single exponential atmosphere, scale height {:g} km", bands.scale_height_m[0] / 1e3));
}

}  // namespace dtes::lifetime
