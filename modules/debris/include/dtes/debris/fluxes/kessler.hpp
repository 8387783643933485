#pragma once
// "kind": "kessler": the Kessler NASA-90/91 orbital-debris model (kessler_flux, flux.hpp; MODEL.md §8) at the
// mission's altitude and inclination, tabulated; one of the standard models.
#include "dtes/debris/flux.hpp"
#include "dtes/debris/flux_kind.hpp"

namespace dtes::debris {

struct KesslerFlux {
  static constexpr std::string_view kName = "kessler";
  static constexpr std::string_view kSummary = "NASA-90/91 debris";
  static constexpr std::array<std::string_view, 8> kKeys = {
      "label", "year", "f107_sfu", "inclination_deg", "psi", "table_min_diameter_m", "table_max_diameter_m",
      "points_per_decade"};
  static constexpr bool kAnalytic = true;
  KesslerInputs inputs;  // at the mission's altitude
  TabulationGrid grid;

  static std::vector<FluxSource> parse(JsonObject& o, const FluxContext& ctx);
  // Outside its fitted [200, 2000] km the fit is held at the range's end (a decaying orbit's last days below 200 km:
  // the flux there is overstated, conservatively), not extrapolated.
  void retabulate(FluxSource& src, double altitude_km) const;
  // At the paper's epoch (kStandardModelYear, kStandardModelF107_sfu; debris.hpp).
  static std::vector<FluxSource> standard_model(const FluxContext& ctx, const std::string& json_path);
};

}  // namespace dtes::debris
