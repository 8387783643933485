// "kind": "grun" (fluxes/grun.hpp): the Grün 1985 meteoroid model's keys, its wire factor and tabulation.
#include "dtes/debris/fluxes/grun.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "dtes/constants.hpp"
#include "dtes/debris/debris.hpp"
#include "../settings_detail.hpp"
#include "../settings_doc.hpp"

namespace dtes::debris {

namespace doc {
namespace {
const Doc particle_density_kg_m3{"meteoroid density (mass to diameter)"};
const Doc earth_focusing{"gravitational focusing by the Earth"};
const Doc earth_shielding{"shielding by the Earth's body"};
const Doc v_infinity_m_s{"meteoroid speed far from the Earth"};
}  // namespace
}  // namespace doc

namespace {

CumulativeFlux tabulated(const GrunInputs& in, const TabulationGrid& g) {
  return tabulate([in](double d) { return grun_flux(d, in); }, g.min_diameter_m, g.max_diameter_m,
                  g.points_per_decade);
}

}  // namespace

std::vector<FluxSource> GrunFlux::parse(JsonObject& o, const FluxContext& ctx) {
  const double altitude_km = ctx.altitude_km;
  FluxSource src;
  src.geometry_basis = "meteoroids arrive isotropically over the sky Earth does not hide";
  src.population = Population::meteoroid;
  src.geometry = Geometry::tumbling_plate;
  src.label = o.string_or("label", "Gruen 1985 meteoroids", doc::label);
  GrunInputs in;
  in.altitude_km = altitude_km;
  in.particle_density_kg_m3 = o.number_or("particle_density_kg_m3", 2500, Bound::positive(), doc::particle_density_kg_m3);
  in.earth_focusing = o.boolean_or("earth_focusing", true, doc::earth_focusing);
  in.earth_shielding = o.boolean_or("earth_shielding", true, doc::earth_shielding);
  in.v_infinity_m_s = o.number_or("v_infinity_m_s", 20000, Bound::positive(), doc::v_infinity_m_s);
  src.geometry_factor = grun_wire_factor(in);
  src.geometry_basis += fmt::format(
      ": a vertical wire sees {} × the plate flux ({}; MODEL.md §8, isotropic flux on a wire)",
      fmt::format("{:.4g}", src.geometry_factor),
      in.earth_shielding ? fmt::format("π − (η − sin η cos η) = {:.4g} over the table's sphere shielding {:.4g}, "
                                       "η = {:.4g}°", isotropic_wire_factor(altitude_km),
                                       grun_shielding_factor(in), earth_shielding_half_angle_rad(altitude_km) * 180 /
                                       constants::pi)
                         : std::string("π, no Earth shielding"));
  const TabulationGrid g = detail::parse_grid(o, 1e-6, 1e-2);
  src.notes.push_back(
      "Gruen focusing uses one meteoroid speed v_inf (ECSS-E-ST-10-04C eq. C-1), not the mean of G over the velocity "
      "distribution (C-5, C-6); the enhancement from the spacecraft's own motion (K, C.1.3.2) is not applied");
  src.table = tabulated(in, g);
  src.model = GrunFlux{in, g};
  src.origin = fmt::format(
      "Gruen 1985 model at 1 AU: ρ_p = {} kg/m³, spheres; Earth focusing G = {:.4g}{}, shielding sf = {:.4g}{}; "
      "h = {} km; tumbling plate; tabulated {} points/decade over [{}, {}] m",
      in.particle_density_kg_m3, grun_focusing_factor(in),
      in.earth_focusing ? fmt::format(" (v_inf = {} m/s)", in.v_infinity_m_s) : " (off)", grun_shielding_factor(in),
      in.earth_shielding ? "" : " (off)", report::num(altitude_km, 5), g.points_per_decade,
      report::num(g.min_diameter_m), report::num(g.max_diameter_m));
  return {std::move(src)};
}

void GrunFlux::retabulate(FluxSource& src, double altitude_km) const {
  GrunInputs in = inputs;
  in.altitude_km = altitude_km;
  src.geometry_factor = grun_wire_factor(in);  // Earth's shielding of the wire changes with the altitude
  src.table = tabulated(in, grid);
}

std::vector<FluxSource> GrunFlux::standard_model(const FluxContext& ctx, const std::string& json_path) {
  const nlohmann::json keys = nlohmann::json::object();
  JsonObject o(keys, json_path);
  return parse(o, ctx);
}

}  // namespace dtes::debris
