// The report's Warnings (issue #15): what a reader must see before the numbers, each with a code, a sentence with
// the numbers, and the mission's JSON path it concerns. Gathered from every analysis that ran; the same list goes
// to the report's Warnings section and to the JSON (`warnings`).
#include <fmt/format.h>

#include <cmath>

#include "dtes/cli/mission.hpp"
#include "dtes/constants.hpp"

namespace dtes::cli {

using report::num;

namespace {
// Libration beyond this during deployment is no longer the small-angle swing the deployment law assumes, and the
// subsatellite's track departs visibly from the local vertical (a review threshold, stated in the message).
constexpr double kLibrationWarningDeg = 30;
// A debris altitude further than this from the orbit's height is a different flux environment (Kessler's flux
// changes by tens of percent per 50 km near 800 km).
constexpr double kDebrisAltitudeToleranceKm = 10;
}  // namespace

std::vector<report::Warning> mission_warnings(const Mission& m, const Results& r) {
  std::vector<report::Warning> w;
  const Common& c = m.common;
  if (r.deployment) {
    const auto& d = *r.deployment;
    // Every criterion the deployment verdict finds not met (MODEL.md §6.1), each a warning of its own.
    for (const auto& reason : d.verdict.reasons)
      w.push_back({std::string("deployment_") + deployment::verdict_level_name(reason.level),
                   fmt::format("the deployment {} on {}: {}",
                               reason.level == deployment::VerdictLevel::fails ? "fails" : "is marginal",
                               deployment::verdict_criterion_prose(reason.criterion), reason.text),
                   "/deployment/verdict"});
    const double max_deg = d.max_libration_rad * 180 / constants::pi;
    if (max_deg > kLibrationWarningDeg)
      w.push_back({"large_libration",
                   fmt::format("libration reaches {}° during the run (more than {}°)", num(max_deg, 3),
                               num(kLibrationWarningDeg)),
                   "/deployment"});
  }
  if (c.tether.strands == 1 && c.tether.knots > 0)
    w.push_back({"knots_on_single_strand",
                 fmt::format("{} on a single strand: knots join strands, so with one strand they add no "
                             "redundancy (survival is the single strand's)", report::count_of(c.tether.knots, "knot")),
                 "/tether/knots"});
  if (r.debris) {
    for (const auto& text : r.debris->warnings) w.push_back({"debris_model_outside_fit", text, "/debris/flux"});
    if (m.debris && m.debris->altitude_source == "/debris/altitude_km") {
      const double orbit_km = c.orbit.altitude_m() / 1e3;
      if (std::abs(m.debris->altitude_km - orbit_km) > kDebrisAltitudeToleranceKm)
        w.push_back({"debris_altitude_differs",
                     fmt::format("the debris flux is taken at {} km but the orbit is at {} km", num(m.debris->altitude_km, 4),
                                 num(orbit_km, 4)),
                     "/debris/altitude_km"});
    }
  }
  if (r.lifetime && m.lifetime && m.lifetime->atmosphere.kind == lifetime::AtmosphereKind::nrlmsise00 &&
      m.lifetime->atmosphere.nrlmsise00.unused_raan_deg)
    w.push_back({"raan_not_used",
                 fmt::format("/orbit/raan_deg {}° is not used by the NRLMSISE-00 lifetime: J2 precession sweeps the "
                             "node through every local time every {} days, so the node's local time is averaged "
                             "(give /orbit/ltan_h for a sun-synchronous orbit; MODEL.md §11)",
                             num(*m.lifetime->atmosphere.nrlmsise00.unused_raan_deg),
                             num(m.lifetime->atmosphere.nrlmsise00.node_local_time_cycle_days, 3)),
                 "/orbit/raan_deg"});
  // Every decay date and compliance verdict counts from the epoch: an assumed one is said before the numbers.
  if (r.lifetime && !r.lifetime->epoch_note.empty())
    w.push_back({"epoch_assumed", r.lifetime->epoch_note, "/orbit/epoch_utc"});
  if (r.lifetime) {
    const auto& l = *r.lifetime;
    double mission_days = (l.end_of_mission_unix_s - l.epoch_unix_s) / 86400.0;
    std::string path = "/lifetime";
    if (r.survivability_settings && !r.survivability_settings->until_reentry &&
        r.survivability_settings->mission_days > mission_days) {
      mission_days = r.survivability_settings->mission_days;
      path = "/survivability/mission_days";
    }
    if (mission_days > l.lifetime_days)
      w.push_back({"mission_outlives_orbit",
                   fmt::format("the mission lasts {} days but the orbit decays after {} days ({})", num(mission_days, 4),
                               num(l.lifetime_days, 4), l.basis),
                   path});
  }
  return w;
}

}  // namespace dtes::cli
