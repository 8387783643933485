#pragma once
// Parsing /lifetime/atmosphere for "kind": "nrlmsise00" (settings_nrlmsise00.cpp); settings.cpp calls it.
#include <string_view>

#include "dtes/json_reader.hpp"
#include "dtes/lifetime/nrlmsise00_atmosphere.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::lifetime {

// Keys nrlmsise00 shares with the f107 kind (f107_sfu, space_weather_file, solar_cycle).
bool nrlmsise00_takes(std::string_view key);
// A "solar_cycle" object {min_sfu, max_sfu, period_years, start_phase}, F10.7 bounds `sfu` (settings.cpp).
SolarCycle parse_solar_cycle(JsonObject o, Bound sfu);
// Reads the keys and the space-weather file (once per process per file, re-read if it changes).
// The shipped CelesTrak SW-All.csv (read once per process).
std::shared_ptr<const SpaceWeatherTable> shipped_space_weather_table();
void parse_nrlmsise00(JsonObject& a, const Common& common, double epoch_unix_s, Nrlmsise00Settings& out);

}  // namespace dtes::lifetime
