// "kind": "kessler" (fluxes/kessler.hpp): the Kessler NASA-90/91 debris model's keys, validity and tabulation.
#include "dtes/debris/fluxes/kessler.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "dtes/debris/debris.hpp"
#include "dtes/error.hpp"
#include "../settings_detail.hpp"
#include "../settings_doc.hpp"

namespace dtes::debris {

namespace doc {
namespace {
const Doc year{"decimal year"};
const Doc f107_sfu{"13-month smoothed F10.7 of year t−1"};
const Doc inclination_deg{"Ψ(i)'s inclination", "/orbit/inclination_deg"};
const Doc psi{"Ψ, instead of Ψ(i) from the unconfirmed table", "Ψ(i)"};
}  // namespace
}  // namespace doc

namespace {

CumulativeFlux tabulated(const KesslerInputs& in, const TabulationGrid& g) {
  return tabulate([in](double d) { return kessler_flux(d, in); }, g.min_diameter_m, g.max_diameter_m,
                  g.points_per_decade);
}

}  // namespace

std::vector<FluxSource> KesslerFlux::parse(JsonObject& o, const FluxContext& ctx) {
  const double altitude_km = ctx.altitude_km;
  FluxSource src;
  src.population = Population::debris;
  src.geometry = Geometry::tumbling_plate;  // k = 1 in the model
  src.geometry_factor = tether_flux_factor(Geometry::tumbling_plate);
  src.geometry_basis = "orbital debris arrives nearly horizontally: a vertical tether sees 4 × the plate flux (factor 4)";
  src.label = o.string_or("label", "Kessler NASA-90/91 debris", doc::label);
  KesslerInputs in;
  in.altitude_km = altitude_km;
  in.year = o.number("year", Bound::in_closed(1988, 2100), doc::year);
  in.f107_sfu = o.number("f107_sfu", Bound::in_closed(50, 400), doc::f107_sfu);
  // The fit's validity (MODEL.md §8 "Validity"): an altitude outside it is an input error unless the mission allows
  // extrapolation (then a warning); a year past the growth fit is a warning.
  const bool outside = altitude_km < kKesslerMinAltitude_km || altitude_km > kKesslerMaxAltitude_km;
  if (outside && !ctx.allow_extrapolation)
    throw InputError::at_pointer(
        ctx.altitude_source.rfind("/debris/", 0) == 0 ? ctx.altitude_source : std::string("/orbit"),
        fmt::format("expected an altitude in [{}, {}] km, the Kessler model's range (Kessler 1991; MODEL.md section 8), "
                    "for the source at {}; got {} km. Set /debris/allow_extrapolation to true to extrapolate it",
                    kKesslerMinAltitude_km, kKesslerMaxAltitude_km, o.path(), altitude_km));
  if (outside)
    ctx.warnings.push_back(fmt::format("Kessler model EXTRAPOLATED to {} km, outside its fitted range [{}, {}] km "
                                     "(allowed by /debris/allow_extrapolation)", altitude_km, kKesslerMinAltitude_km,
                                     kKesslerMaxAltitude_km));
  if (in.year > kKesslerFitEndYear)
    ctx.warnings.push_back(fmt::format("Kessler model used for {} ({}), past the end of its growth fit ({}): the flux "
                                     "is the model's projection (q' = 4 %/yr), not a fit to observations",
                                     in.year, o.path_of("year"), kKesslerFitEndYear));
  in.inclination_deg = o.number_or("inclination_deg", ctx.common.orbit.inclination_deg, Bound::in_closed(0, 180), doc::inclination_deg);
  if (auto psi = o.optional_number("psi", Bound::positive(), doc::psi)) {
    in.psi = *psi;
    src.notes.push_back(fmt::format("Kessler Psi(i) = {} given by the user", in.psi));
  } else {
    try {
      in.psi = kessler_psi(in.inclination_deg);
    } catch (const InputError& e) {
      o.fail(o.has("inclination_deg") ? "inclination_deg" : "", e.what());
    }
    src.notes.push_back(fmt::format(
        "Kessler Psi(i = {} deg) = {:.4g} from the Psi(i) table of MODEL.md section 8, which is UNCONFIRMED "
        "(recalled from SSP 30425, not checked against the source); give \"psi\" to override",
        in.inclination_deg, in.psi));
  }
  const TabulationGrid g = detail::parse_grid(o, 1e-5, 0.1);
  src.table = tabulated(in, g);  // at the mission's altitude, extrapolated when allowed (not clamped as below)
  src.model = KesslerFlux{in, g};
  src.origin = fmt::format("Kessler model: h = {} km, i = {}°, Ψ = {:.4g}, year {}, F10.7 = {} sfu, tumbling plate; "
                           "tabulated {} points/decade over [{}, {}] m",
                           report::num(altitude_km, 5), report::num(in.inclination_deg, 4), in.psi, in.year, report::num(in.f107_sfu, 4), g.points_per_decade,
                           report::num(g.min_diameter_m), report::num(g.max_diameter_m));
  return {std::move(src)};
}

void KesslerFlux::retabulate(FluxSource& src, double altitude_km) const {
  KesslerInputs in = inputs;
  in.altitude_km = std::clamp(altitude_km, kKesslerMinAltitude_km, kKesslerMaxAltitude_km);
  src.table = tabulated(in, grid);
}

std::vector<FluxSource> KesslerFlux::standard_model(const FluxContext& ctx, const std::string& json_path) {
  const nlohmann::json keys = {{"year", kStandardModelYear}, {"f107_sfu", kStandardModelF107_sfu}};
  JsonObject o(keys, json_path);
  return parse(o, ctx);
}

}  // namespace dtes::debris
