#pragma once
// Parsing helpers the atmosphere kinds share (src/atmospheres/*.cpp, settings.cpp; defined in settings.cpp and
// settings_nrlmsise00.cpp).
#include <memory>
#include <string>

#include "dtes/json_reader.hpp"
#include "dtes/lifetime/solar_activity.hpp"

namespace dtes::lifetime {

// A "solar_cycle" object {model, min_sfu, max_sfu, period_years, start_phase}, F10.7 bounds `sfu`.
SolarCycle parse_solar_cycle(JsonObject o, Bound sfu);
// A space-weather series, parsed once per (file, column, start date) and shared (parsed_file_cache.hpp).
std::shared_ptr<const FluxSeries> space_weather_series(const std::string& file, const std::string& column,
                                                       const std::string& start);
// The shipped CelesTrak SW-All.csv (read once per process).
std::shared_ptr<const SpaceWeatherTable> shipped_space_weather_table();

}  // namespace dtes::lifetime
