#pragma once
// "kind": "f107": the activity table interpolated in F10.7, the flux constant, from a space-weather file or from a
// solar cycle (MODEL.md §10, §15). Also the Monte Carlo's and the forecast basis's model (atmosphere_spec.cpp).
#include "dtes/lifetime/atmosphere_kind.hpp"

namespace dtes::lifetime {

enum class FluxSource { constant, space_weather_file, solar_cycle, forecast };  // forecast: file, then cycle

struct F107Spec {
  static constexpr std::string_view kName = "f107";
  static constexpr std::array<std::string_view, 5> kKeys = {"f107_sfu", "space_weather_file", "start_date",
                                                            "f107_column", "solar_cycle"};
  static constexpr std::string_view kForecastModel = "activity table";
  FluxSource source = FluxSource::constant;
  double f107_sfu = 140;
  SolarCycle cycle;
  std::shared_ptr<const FluxSeries> series;

  static F107Spec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
  // The table driven by a cycle of F10.7 (the Monte Carlo's cases).
  static F107Spec on_cycle(const SolarCycle& cycle);
  void forecast_draw(double start_phase, std::uint64_t seed, std::size_t i);
  std::string forecast_draws_text(const std::string& name, std::size_t draws) const;
  std::optional<SolarCycle> own_solar_cycle() const;
  std::string clamp_note() const;
};

// "{what} F10.7 a–b sfu exceeds the activity table's …; clamped" when the cycle leaves the table's levels, else "".
std::string cycle_clamp_note(const SolarCycle& c, const char* what);

}  // namespace dtes::lifetime
