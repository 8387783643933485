// The cut rate at another altitude than the mission's (survival until re-entry follows the decaying orbit, issue
// #12): each source re-tabulated there by its kind from the inputs it was parsed with (flux_kind.hpp retabulate);
// the integrals are run()'s.

#include "dtes/debris/model.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::debris {

std::vector<FluxSource> sources_at_altitude(const Settings& s, double altitude_km) {
  std::vector<FluxSource> out = s.sources;
  for (FluxSource& src : out) {
    if (!retabulate_at(src, altitude_km)) continue;  // its kind's flux is flat in altitude (a table)
    // As parse_settings: the dispersion's flux_scale and the environment's percentile.
    if (s.flux_scale * s.environment_scale != 1) scale_flux(src, s.flux_scale * s.environment_scale);
  }
  return out;
}

AltitudeCutRates cut_rates_at_altitude(const Settings& s, const Common& common, double altitude_km) {
  const std::vector<FluxSource> sources = sources_at_altitude(s, altitude_km);
  const double D = common.tether.diameter_m, L = common.deployed_length_m;
  AltitudeCutRates r;
  r.altitude_km = altitude_km;
  r.cuts_per_strand_per_day = cuts_per_strand_per_day(sources, s.rule, D, L);
  r.pair_cuts_per_day = tether_pair_cuts_per_day(sources, s.rule, common);
  return r;
}

}  // namespace dtes::debris
