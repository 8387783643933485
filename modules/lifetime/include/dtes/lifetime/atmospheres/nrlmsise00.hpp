#pragma once
// "kind": "nrlmsise00": NRLMSISE-00 orbit-averaged on dated space weather (MODEL.md §11; nrlmsise00_atmosphere.hpp).
// Its keys are parsed in src/settings_nrlmsise00.cpp, its hooks in src/atmospheres/nrlmsise00.cpp.
#include "dtes/lifetime/atmosphere_kind.hpp"
#include "dtes/lifetime/nrlmsise00_atmosphere.hpp"

namespace dtes::lifetime {

struct Nrlmsise00Spec : Nrlmsise00Settings {
  static constexpr std::string_view kName = "nrlmsise00";
  static constexpr std::array<std::string_view, 10> kKeys = {
      "f107_sfu", "space_weather_file", "solar_cycle", "f107a_sfu", "ap", "u_samples", "time_node_days",
      "node_time_samples", "msafe_file", "msafe_percentile"};
  // ≈ 100× a tabulated model's decay (the baseline's decays against tests/bench/lifetime_msis_decay.cpp).
  static constexpr double kRelativeDecayCost = 100;
  static constexpr bool kAveragesOrbitLatitudes = true;
  static constexpr std::string_view kWeatherModel = "NRLMSISE-00";
  static constexpr std::string_view kForecastModel = "NRLMSISE-00";

  static Nrlmsise00Spec parse(JsonObject& a, const AtmosphereContext& ctx);
  std::unique_ptr<Atmosphere> make(const AtmosphereTables& tables) const;
  void use_geodetic_heights(bool geodetic) { geodetic_heights = geodetic; }
  std::shared_ptr<const SpaceWeatherTable> space_weather_file() const;
  Nrlmsise00Spec driven_by(const SolarCycle& cycle) const;
  void forecast_draw(double start_phase, std::uint64_t seed, std::size_t i);
  std::string forecast_draws_text(const std::string& name, std::size_t draws) const;
  std::vector<AtmosphereWarning> warnings() const;
};

}  // namespace dtes::lifetime
