#pragma once
// Physical constants (SI). Sources in the comments.
namespace dtes::constants {
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double mu_earth_m3_s2 = 3.986004418e14;  // EGM96 / WGS-84 GM
inline constexpr double earth_radius_m = 6378137.0;        // WGS-84 equatorial radius
inline constexpr double seconds_per_day = 86400.0;
inline constexpr double days_per_year = 365.25;                // Julian year, the flux models' year
inline constexpr double seconds_per_year = days_per_year * seconds_per_day;
}  // namespace dtes::constants
