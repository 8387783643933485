#pragma once
// An atmosphere as the mission gives it (/lifetime/atmosphere): one of the registered kinds (atmosphere_kinds.hpp)
// with its parameters, its data already read (parse time), so building it in run() does no I/O. Every function here
// dispatches with std::visit on the kind's members (atmosphere_kind.hpp); none names a kind but the activity table
// and its F10.7 interpolation, which the bands, the Monte Carlo and the forecast basis use whatever the mission's kind.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/lifetime/atmosphere_kinds.hpp"

namespace dtes::lifetime {

struct AtmosphereSpec {
  AtmosphereModel model;
  std::shared_ptr<const AtmosphereTables> tables;  // the shipped tables (the bands and the Monte Carlo use them too)
};

// /lifetime/atmosphere (or `dtes density`'s options as the same object): "kind" and that kind's keys; a key of
// another kind is an error naming the kind that takes it. Ends with a.finish().
AtmosphereSpec parse_atmosphere(JsonObject& a, const AtmosphereContext& ctx);
// The registered kinds' JSON names, in registration order.
std::vector<std::string> atmosphere_kind_names();
std::string_view kind_name(const AtmosphereSpec& spec);

std::unique_ptr<Atmosphere> make_atmosphere(const AtmosphereSpec& spec);
// The same specification at one activity level of the table (the bands), or driven by a cycle (Monte Carlo): the
// kind's own model when it can be driven by a cycle (driven_by), else the table driven by F10.7.
AtmosphereSpec activity_level_spec(const AtmosphereSpec& base, ActivityLevel level);
AtmosphereSpec cycle_spec(const AtmosphereSpec& base, const SolarCycle& cycle);
// Its long-term counterpart (the headline's decay) and the headline's basis words for it (absent: the model's name).
AtmosphereSpec long_term_counterpart(const AtmosphereSpec& spec);
bool has_long_term_counterpart(const AtmosphereSpec& spec);
std::optional<std::string> long_term_basis(const AtmosphereSpec& spec);

double relative_decay_cost(const AtmosphereSpec& spec);
bool averages_orbit_latitudes(const AtmosphereSpec& spec);
void use_geodetic_heights(AtmosphereSpec& spec, bool geodetic);
// The dated space-weather file the model follows (null: none); the model's name when it reads dated space weather.
std::shared_ptr<const SpaceWeatherTable> space_weather_file(const AtmosphereSpec& spec);
std::optional<std::string_view> weather_model(const AtmosphereSpec& spec);
// The forecast basis (compliance.cpp): draw i's atmosphere, its words and its model's name.
void forecast_draw(AtmosphereSpec& spec, double start_phase, std::uint64_t seed, std::size_t i);
std::string forecast_draws_text(const AtmosphereSpec& spec, const std::string& name, std::size_t draws);
std::string_view forecast_model(const AtmosphereSpec& spec);
std::optional<SolarCycle> own_solar_cycle(const AtmosphereSpec& spec);
std::string clamp_note(const AtmosphereSpec& spec);
std::vector<AtmosphereWarning> atmosphere_warnings(const AtmosphereSpec& spec);

}  // namespace dtes::lifetime
