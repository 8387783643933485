// "kind": "nrlmsise00" (atmospheres/nrlmsise00.hpp): its hooks; its keys are parsed in settings_nrlmsise00.cpp.
#include "dtes/lifetime/atmospheres/nrlmsise00.hpp"

#include <fmt/format.h>

#include "../settings_nrlmsise00.hpp"
#include "dtes/lifetime/model.hpp"
#include "dtes/report.hpp"

namespace dtes::lifetime {

Nrlmsise00Spec Nrlmsise00Spec::parse(JsonObject& a, const AtmosphereContext& ctx) {
  Nrlmsise00Spec spec;
  parse_nrlmsise00(a, ctx.common, ctx.epoch_unix_s, spec);
  return spec;
}

std::unique_ptr<Atmosphere> Nrlmsise00Spec::make(const AtmosphereTables&) const {
  return std::make_unique<Nrlmsise00Atmosphere>(*this);
}

std::shared_ptr<const SpaceWeatherTable> Nrlmsise00Spec::space_weather_file() const {
  return source == MsisWeatherSource::file ? table : nullptr;
}

// Driven by the case's cycle (F10.7 = F10.7a = the cycle, Ap 15, phase at the epoch): the same orbit average,
// sampling and time nodes as the mission's own NRLMSISE-00 atmosphere.
Nrlmsise00Spec Nrlmsise00Spec::driven_by(const SolarCycle& c) const {
  Nrlmsise00Spec s = *this;
  s.source = MsisWeatherSource::solar_cycle;
  s.cycle = c;
  s.cycle_given = true;
  s.table.reset();
  return s;
}

// Draw i of the forecast basis: the record cycle after the files from the draw's start phase, and with an MSAFE
// forecast its quantile position z ~ N(0, 1) for the whole forecast.
void Nrlmsise00Spec::forecast_draw(double start_phase, std::uint64_t seed, std::size_t i) {
  SolarCycle c = cycle ? *cycle : record_cycle();
  c.start_phase = start_phase;
  cycle = c;
  if (msafe) msafe_z = forecast_quantile_position(seed, i);
}

std::string Nrlmsise00Spec::forecast_draws_text(const std::string& name, std::size_t draws) const {
  return fmt::format("{} — over {} draws the record cycle's start phase after the files is drawn uniformly{}", name,
                     draws,
                     msafe ? " and the MSAFE forecast's quantile position z ~ N(0, 1) once per draw (its 5 / 50 / "
                             "95 % columns at z = −1.645 / 0 / +1.645, linear in z on each side)"
                           : "");
}

std::vector<AtmosphereWarning> Nrlmsise00Spec::warnings() const {
  if (!unused_raan_deg) return {};
  using report::num;
  return {{"raan_not_used",
           fmt::format("/orbit/raan_deg {}° is not used by the NRLMSISE-00 lifetime: J2 precession sweeps the node "
                       "through every local time every {} days, so the node's local time is averaged (give "
                       "/orbit/ltan_h for a sun-synchronous orbit; MODEL.md §11)",
                       num(*unused_raan_deg), num(node_local_time_cycle_days, 3)),
           "/orbit/raan_deg"}};
}

}  // namespace dtes::lifetime
