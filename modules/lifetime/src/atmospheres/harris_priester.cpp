// "kind": "harris_priester" (atmospheres/harris_priester.hpp).
#include "dtes/lifetime/atmospheres/harris_priester.hpp"

#include <fmt/format.h>

#include "dtes/constants.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/lifetime/sso_geometry.hpp"
#include "dtes/mission_common.hpp"
#include "../settings_doc.hpp"

namespace dtes::lifetime {

HarrisPriesterSpec HarrisPriesterSpec::parse(JsonObject& a, const AtmosphereContext& ctx) {
  const Common& common = ctx.common;
  HarrisPriesterSpec spec;
  auto n = a.optional_number("harris_priester_exponent", Bound::in_closed(1, 12), doc::harris_priester_exponent);
  spec.exponent = n ? *n : HarrisPriesterAtmosphere::exponent_from_inclination(common.orbit.inclination_deg);
  if (auto beta = a.optional_number("harris_priester_beta_deg", Bound::in_closed(-90, 90), doc::harris_priester_beta_deg)) {
    spec.beta_rad = *beta * constants::pi / 180;
    spec.beta_source = a.path_of("harris_priester_beta_deg");
  } else if (common.orbit.ltan_h || common.orbit.raan_deg) {
    // A fixed node (sun-synchronous: /orbit/ltan_h) fixes β at the epoch instead of averaging orientations.
    const double raan = common.orbit.ltan_h ? raan_from_ltan_rad(*common.orbit.ltan_h, ctx.epoch_unix_s)
                                            : *common.orbit.raan_deg * constants::pi / 180;
    spec.beta_rad = bulge_beta_rad(common.orbit.inclination_deg * constants::pi / 180, raan, ctx.epoch_unix_s);
    spec.beta_source =
        fmt::format("{} at the epoch {} (Sun: Astronomical Almanac low-precision formula; bulge apex 30° east of "
                    "the Sun): β = {:.2f}°",
                    common.orbit.ltan_h ? "/orbit/ltan_h" : "/orbit/raan_deg", format_utc_date(ctx.epoch_unix_s),
                    *spec.beta_rad * 180 / constants::pi);
  }
  return spec;
}

std::unique_ptr<Atmosphere> HarrisPriesterSpec::make(const AtmosphereTables& tables) const {
  const double f = beta_rad ? HarrisPriesterAtmosphere::orbit_average_fraction(exponent, *beta_rad)
                            : HarrisPriesterAtmosphere::sphere_average_fraction(exponent);
  return std::make_unique<HarrisPriesterAtmosphere>(tables, exponent, f);
}

}  // namespace dtes::lifetime
