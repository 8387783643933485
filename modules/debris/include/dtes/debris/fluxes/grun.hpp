#pragma once
// "kind": "grun": the Grün et al. 1985 interplanetary meteoroid flux with Earth focusing and shielding (grun_flux,
// flux.hpp; MODEL.md §8) at the mission's altitude, tabulated; one of the standard models.
#include "dtes/debris/flux.hpp"
#include "dtes/debris/flux_kind.hpp"

namespace dtes::debris {

struct GrunFlux {
  static constexpr std::string_view kName = "grun";
  static constexpr std::string_view kSummary = "Grün 1985 meteoroids";
  static constexpr std::array<std::string_view, 8> kKeys = {
      "label", "particle_density_kg_m3", "earth_focusing", "earth_shielding", "v_infinity_m_s",
      "table_min_diameter_m", "table_max_diameter_m", "points_per_decade"};
  static constexpr bool kAnalytic = true;
  GrunInputs inputs;  // at the mission's altitude
  TabulationGrid grid;

  static std::vector<FluxSource> parse(JsonObject& o, const FluxContext& ctx);
  // Focusing, shielding and the wire's geometry factor at that altitude.
  void retabulate(FluxSource& src, double altitude_km) const;
  // With its defaults.
  static std::vector<FluxSource> standard_model(const FluxContext& ctx, const std::string& json_path);
};

}  // namespace dtes::debris
