// /lifetime/atmosphere with "kind": "nrlmsise00": epoch, orbit-average sampling and space weather (issue 12).
#include "settings_nrlmsise00.hpp"

#include <cmath>
#include <fmt/format.h>


#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "parsed_file_cache.hpp"
#include "settings_doc.hpp"

namespace dtes::lifetime {

namespace {

// The shipped CelesTrak snapshot (data/space_weather/README.md).
const char* const kShippedSpaceWeather = "lifetime/space_weather/SW-All.csv";

// The space-weather table, parsed once per file and shared (parsed_file_cache.hpp).
std::shared_ptr<const SpaceWeatherTable> space_weather_table(const std::string& file) {
  static ParsedFileCache<SpaceWeatherTable> cache(4);
  return cache.get(file, "", [&] { return parse_space_weather_table(io::read_file(file), file); });
}

// msafe_file and msafe_percentile (5, 50 or 95): the forecast's percentile column the decay follows. A file whose
// last month is before the epoch is out of date: an error naming its last row.
void parse_msafe_settings(JsonObject& a, const Common& common, Nrlmsise00Settings& s) {
  a.document("msafe_file", FieldType::string, doc::msafe_file);  // read only when given: documented either way
  a.document("msafe_percentile", FieldType::integer, doc::msafe_percentile);
  if (!a.has("msafe_file")) {
    if (a.has("msafe_percentile")) a.fail("msafe_percentile", "only used with \"msafe_file\"");
    return;
  }
  const std::string name = a.string("msafe_file", doc::msafe_file);
  if (!a.has("msafe_percentile"))
    a.fail("msafe_percentile", "required with \"msafe_file\": 5, 50 or 95 (the 5 % column, low activity, is the "
                               "conservative one for a lifetime limit)");
  s.msafe_percentile = static_cast<int>(a.integer("msafe_percentile", 5, 95, doc::msafe_percentile));
  if (s.msafe_percentile != 5 && s.msafe_percentile != 50 && s.msafe_percentile != 95)
    a.fail("msafe_percentile", fmt::format("expected 5, 50 or 95 (the MSAFE columns), got {}", s.msafe_percentile));
  s.msafe_z = (s.msafe_percentile - 50) / 45.0 * kMsafeZ95;
  const std::string file = common.resolve(name);
  try {  // a file that cannot be read, parsed or is out of date: the field that names it, then the file's line
    s.msafe = std::make_shared<const MsafeTable>(parse_msafe(io::read_file(file), file));
    const auto& last = s.msafe->rows.back();
    if (last.day < s.epoch_day)
      throw_file_error(file, last.line, fmt::format("out of date: its last month {} is before the epoch {} (get the "
                                                    "current table from NASA MSFC, modules/lifetime/README.md)",
                                                    last.month, s.epoch_text));
  } catch (const InputError& e) {
    a.fail("msafe_file", fmt::format("\"{}\": {}", name, e.what()));
  }
}

}  // namespace

std::shared_ptr<const SpaceWeatherTable> shipped_space_weather_table() {
  return space_weather_table(io::data_file(kShippedSpaceWeather).string());
}

void parse_nrlmsise00(JsonObject& a, const Common& common, double epoch_unix_s, Nrlmsise00Settings& s) {
  // The epoch and the node's local time are the orbit's (/orbit/epoch_utc, /orbit/ltan_h), shared with the
  // compliance dates and the bulge geometry; without an epoch the lifetime settings assume one and say so.
  if (!common.orbit.epoch_unix_s)
    throw InputError::at_pointer("/orbit/epoch_utc", "required by the NRLMSISE-00 atmosphere (its space weather is "
                                                    "dated): give the epoch as YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ");
  s.epoch_day = static_cast<long long>(std::floor(epoch_unix_s / 86400.0));
  s.epoch_ut_s = epoch_unix_s - 86400.0 * static_cast<double>(s.epoch_day);
  s.epoch_text = common.orbit.epoch_utc.empty() ? format_utc_date(epoch_unix_s) : common.orbit.epoch_utc;
  s.inclination_deg = common.orbit.inclination_deg;
  s.ltan_h = common.orbit.ltan_h;
  if (common.orbit.raan_deg && !s.ltan_h) {
    // Ω̇ = −(3/2) n J2 (R_E/a)² cos i (Vallado, Fundamentals of Astrodynamics, eq. 9-41, circular orbit), against
    // the mean Sun's 2π per tropical year.
    constexpr double kJ2 = 1.08262668e-3, kEarthRadius_m = 6378137.0, kTropicalYear_s = 365.2422 * 86400.0;
    const double ratio = kEarthRadius_m / common.orbit.radius_m;
    const double node_rate = -1.5 * common.orbit.rate_rad_s * kJ2 * ratio * ratio *
                             std::cos(common.orbit.inclination_deg * constants::pi / 180);
    const double drift = std::abs(node_rate - 2 * constants::pi / kTropicalYear_s);
    s.unused_raan_deg = common.orbit.raan_deg;
    s.node_local_time_cycle_days = drift > 0 ? 2 * constants::pi / drift / 86400.0 : 0.0;
  }
  s.u_samples = static_cast<int>(a.integer_or("u_samples", s.u_samples, 4, 1024, doc::u_samples));
  s.node_time_samples = static_cast<int>(a.integer_or("node_time_samples", s.node_time_samples, 1, 256, doc::node_time_samples));
  if (s.ltan_h && a.has("node_time_samples"))
    a.fail("node_time_samples", "not used with /orbit/ltan_h (the ascending node's local time is fixed)");
  if (s.ltan_h) s.node_time_samples = 1;
  s.time_node_days = static_cast<int>(a.integer_or("time_node_days", s.time_node_days, 1, 60, doc::time_node_days));

  const bool constant = a.has("f107_sfu") || a.has("f107a_sfu") || a.has("ap");
  if (constant && (a.has("space_weather_file") || a.has("solar_cycle")))
    a.fail(a.has("space_weather_file") ? "space_weather_file" : "solar_cycle",
           "give either constant space weather (f107_sfu, f107a_sfu, ap) or a space-weather file and cycle");
  if (constant) {
    s.source = MsisWeatherSource::constant;
    s.constant.f107_previous_day_sfu = a.number("f107_sfu", Bound::in_closed(50, 400), doc::f107_sfu);
    s.constant.f107a_sfu = a.number_or("f107a_sfu", s.constant.f107_previous_day_sfu, Bound::in_closed(50, 400), doc::f107a_sfu);
    s.constant.ap_daily = a.number_or("ap", kAssumedMeanAp, Bound::in_closed(0, 400), doc::ap);
    return;
  }
  s.source = MsisWeatherSource::file;
  if (a.has("space_weather_file")) {
    s.table_name = a.string("space_weather_file", doc::space_weather_file);
    try {  // a file that cannot be read or parsed: the field that names it, then the file's line
      s.table = space_weather_table(common.resolve(s.table_name));
    } catch (const InputError& e) {
      a.fail("space_weather_file", fmt::format("\"{}\": {}", s.table_name, e.what()));
    }
  } else {
    s.table_name = "shipped SW-All.csv (CelesTrak, snapshot 2026-04)";
    s.table = space_weather_table(io::data_file(kShippedSpaceWeather).string());
  }
  if (auto c = a.optional_object("solar_cycle", doc::solar_cycle)) {
    s.cycle = parse_solar_cycle(*c, Bound::in_closed(1, 1000));  // NRLMSISE-00's F10.7 range
    s.cycle_given = true;
  } else {
    s.cycle = record_cycle();  // past the files: the observed-record cycle (MODEL.md §15)
  }
  parse_msafe_settings(a, common, s);
  // Past every file the decay may run on the long-range cycle, but the epoch itself must be in a file.
  const long long last = s.msafe ? std::max(s.table->day.back(), s.msafe->last_day()) : s.table->day.back();
  if (s.epoch_day > last && !s.cycle_given)
    throw InputError::at_pointer(
        "/orbit/epoch_utc",
        fmt::format("{} is after every space-weather file ({} ends on {}{}): give a file that covers the epoch (a "
                    "current CelesTrak SW-All.csv, or NASA MSFC's MSAFE forecast as msafe_file), or \"solar_cycle\" "
                    "for a stated synthetic cycle",
                    s.epoch_text, s.table_name, s.table->last_date,
                    s.msafe ? fmt::format(", {} on {}", s.msafe->file, s.msafe->rows.back().month) : std::string()));
  // The first day needs the previous day's F10.7.
  if (s.epoch_day - 1 < s.table->day.front() && !s.cycle_given)
    throw InputError::at_pointer("/orbit/epoch_utc", fmt::format("{} is before the space-weather file's data ({} starts on {}; the first day needs "
                                    "the previous day's F10.7): give \"solar_cycle\" for the days before the file, or "
                                    "a file that covers the epoch",
                                    s.epoch_text, s.table_name, s.table->first_date));
}

}  // namespace dtes::lifetime
