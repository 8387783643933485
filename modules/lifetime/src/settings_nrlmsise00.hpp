#pragma once
// Parsing /lifetime/atmosphere for "kind": "nrlmsise00" (settings_nrlmsise00.cpp); atmospheres/nrlmsise00.cpp calls it.
#include "atmosphere_parsing.hpp"
#include "dtes/lifetime/nrlmsise00_atmosphere.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::lifetime {

// Reads the keys and the space-weather file (once per process per file, re-read if it changes).
void parse_nrlmsise00(JsonObject& a, const Common& common, double epoch_unix_s, Nrlmsise00Settings& out);

}  // namespace dtes::lifetime
