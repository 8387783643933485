#pragma once
// What every atmosphere kind of /lifetime/atmosphere provides (issue #23 item 3): one struct per kind, its own header
// in atmospheres/ and source in src/atmospheres/, listed once in atmosphere_kinds.hpp (the variant). The shared code
// (atmosphere_spec.cpp) reaches a kind only through std::visit and these members, so a kind and its parameters cannot
// disagree and no kind is special-cased outside its own files.
//
// Required:
//   static constexpr std::string_view kName;                 the JSON "kind"
//   static constexpr std::array<std::string_view, N> kKeys;  the keys it reads besides "kind" (another kind's key is
//                                                            an error naming the kind that takes it)
//   static Spec parse(JsonObject& a, const AtmosphereContext& ctx);   its keys, data read here (run() does no I/O)
//   std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
// Optional (the default in brackets; atmosphere_spec.cpp):
//   static constexpr double kRelativeDecayCost                a decay's CPU cost against a tabulated model's [1]
//   static constexpr bool kAveragesOrbitLatitudes             averages the orbit's latitudes itself at geodetic
//                                                             heights: not wrapped in GeodeticAtmosphere [false]
//   void use_geodetic_heights(bool)                           told /lifetime/height_reference [ignored]
//   static constexpr std::string_view kWeatherModel           a model driven by dated space weather (its name) [none]
//   std::shared_ptr<const SpaceWeatherTable> space_weather_file() const   the dated file it follows [none]
//   Spec driven_by(const SolarCycle&) const                   itself driven by a Monte Carlo case's cycle [the
//                                                             activity table driven by F10.7 (F107Spec)]
//   void forecast_draw(double start_phase, std::uint64_t seed, std::size_t i)  one draw of the forecast basis
//   std::string forecast_draws_text(const std::string& name, std::size_t draws) const  the forecast's words
//   static constexpr std::string_view kForecastModel          the forecast basis's model in its basis text
//   std::optional<SolarCycle> own_solar_cycle() const         a stated cycle the Monte Carlo then follows [none]
//   std::string clamp_note() const                            F10.7 clamped to the activity table [""]
//   std::optional<Spec> long_term() const                     its long-term counterpart for the headline [itself]
//   std::optional<std::string> long_term_basis() const        the headline's basis words [the model's name]
//   std::vector<AtmosphereWarning> warnings() const           orbit inputs it does not use [none]
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dtes/lifetime/atmosphere.hpp"

namespace dtes {
class JsonObject;  // dtes/json_reader.hpp
struct Common;     // dtes/mission_common.hpp
}  // namespace dtes

namespace dtes::lifetime {

// What a kind's parser may read besides its keys: the mission's orbit and bodies, and the lifetime epoch.
struct AtmosphereContext {
  const Common& common;
  double epoch_unix_s = 0;
};

// A mission input the chosen atmosphere does not use, said before the numbers (the CLI's warnings).
struct AtmosphereWarning {
  std::string id, message, json_path;
};

}  // namespace dtes::lifetime
