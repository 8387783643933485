#pragma once
// What the /lifetime fields mean: the doc strings its parsers register where they read each field (JsonObject's
// trailing Doc, dtes/schema_doc.hpp). Kept here so that the parsers stay readable; `dtes help schema`, the README
// tables and schema/dtes-mission.schema.json are generated from them.
#include "dtes/schema_doc.hpp"

namespace dtes::lifetime::doc {

inline const Doc atmosphere{"the atmosphere model and its space weather; a key of another `kind` is an error naming "
                            "the kind it belongs to"};
inline const Doc height_reference{"density heights above WGS-84, averaged over the orbit's latitudes; `equatorial`: "
                                  "above the equatorial radius (the old behaviour)"};
inline const Doc horizon_years{"a decay stops there before re-entry: the lifetime is then \"at least\" this "
                               "(`beyond_horizon`: true in the JSON, \"≥ … (horizon)\" in the report); both rules fail "
                               "long before, and a severed body at 1 000 km would otherwise be followed for millennia"};
inline const Doc mission_duration_days{"end of mission as days after the epoch; the compliance lifetimes are measured "
                                       "from it (the source is stated in `end_of_mission_source`)",
                                       "/survivability/mission_days, else /debris/mission_days, else 0"};
inline const Doc end_of_mission_utc{"end of mission, not before the epoch; not with `mission_duration_days`",
                                    "epoch + `mission_duration_days`", "an ISO 8601 UTC date or date-time"};
inline const Doc drag_coefficient_tether{"Cd of the tether per projected area (strands × diameter; free-molecular thin "
                                         "cylinder 2.2–2.6)"};
inline const Doc reentry_altitude_km{"the lower end's altitude at which the lifetime ends; must lie inside the "
                                     "atmosphere's range"};
inline const Doc lower_body{"which body hangs below"};
inline const Doc corotating_atmosphere{"true: F_D × (1 − ω_E cos i / n)² (the atmosphere turns with the Earth)"};
inline const Doc tether_lengths_m{"lengths of the lifetime-vs-length table: a list, or {from, to, count}; every "
                                  "length's extent must lie inside the atmosphere's range, the lower end must start "
                                  "above re-entry, and a length of 0 needs bodies with drag",
                                  "[the mission's deployed length]", "an array of numbers ≥ 0, or an object"};
inline const Doc lengths_from{"first length of the table"};
inline const Doc lengths_to{"last length of the table (≥ from)"};
inline const Doc lengths_count{"lengths from `from` to `to`, evenly spaced (≥ 2 if to ≠ from)"};
inline const Doc monte_carlo{"the solar-cycle Monte Carlo: a random cycle phase per case; needs the activity table to "
                             "cover the configuration", "none"};
inline const Doc mc_cases{"cases of the Monte Carlo (at least 2: one case has no spread)"};
inline const Doc mc_seed{"seed of the random phases"};
inline const Doc mc_solar_cycle{"the cycle the phases are drawn on",
                                "the atmosphere's cycle if `kind` is `f107` with `solar_cycle`, else the record cycle"};
inline const Doc compliance{"the basis of the disposal-rule verdicts (FCC 5-year, ISO 24113 / NASA-STD-8719.14 "
                            "25-year)", "{cases: 200, percentile: 0.95}"};
inline const Doc compliance_basis{
    "`forecast` (MODEL.md §15): the space weather from the epoch, then the observed-record cycle, a Monte Carlo over "
    "the cycle's start phase (`cases` draws, default 200 or 40 on NRLMSISE-00) at `percentile`; `monte_carlo`: the "
    "random-phase solar-cycle Monte Carlo's `percentile`; `space_weather`: one NRLMSISE-00 decay under the "
    "space-weather file (needs /orbit/epoch_utc inside it; no `percentile`, `cases`); `nominal`: the mission's own "
    "decay; `esa_essb`: the ESA ESSB-ST-U-007 method (Cd 2.2, the start epoch moved through one cycle, `cases` "
    "epochs, the worst case kept; no `percentile`)",
    "`forecast` when /orbit/epoch_utc lies inside the space-weather file, else `monte_carlo`"};
inline const Doc compliance_cases{"draws of the basis (used without `monte_carlo`)",
                                  "24 for esa_essb (at least 4), else the basis's default"};
inline const Doc compliance_percentile{"the lifetime percentile the verdict uses (not with esa_essb, space_weather)"};
inline const Doc cut_positions{"cut draws (time and position) per atmosphere case for the severed configurations",
                               "1 per solar-cycle phase and for nominal; 20 on the one atmosphere of space_weather"};
inline const Doc relative_tolerance{"per step, on the time increment of the decay integration"};

// Solar cycles (/lifetime/atmosphere/solar_cycle, /lifetime/monte_carlo/solar_cycle).
inline const Doc cycle_model{"`record`: the observed-record cycle of MODEL.md §15 (the shipped SW-All.csv's cycles "
                             "23–25, 13-month smoothed: cycle 24's shape and 11.17-year length; F10.7 5/50/95 % = "
                             "69.2 / 96.8 / 183.7 sfu); `sinusoid`: the named alternative",
                             "`record` unless a sinusoid key is given"};
inline const Doc cycle_start_phase{"phase of the cycle at the epoch (0 = solar minimum)"};
inline const Doc cycle_min_sfu{"F10.7 at the sinusoid's minimum (implies `sinusoid`)"};
inline const Doc cycle_max_sfu{"F10.7 at the sinusoid's maximum (≥ min_sfu; implies `sinusoid`)"};
inline const Doc cycle_period_years{"the sinusoid's period (implies `sinusoid`)"};

// The atmosphere kinds.
inline const Doc kind{"activity_table, vallado, harris_priester, f107, exponential or nrlmsise00 (needs "
                      "/orbit/epoch_utc)"};
inline const Doc level{"the activity table's column"};
inline const Doc harris_priester_exponent{"n of cosⁿ(ψ/2)", "2 + 4·min(i, 180−i)/90"};
inline const Doc harris_priester_beta_deg{"the angle from the orbit plane to the bulge apex",
                                          "from /orbit/ltan_h or raan_deg, else the average over orientations"};
inline const Doc f107_sfu{"constant F10.7 (f107: exactly one of `f107_sfu`, `space_weather_file`, `solar_cycle`; "
                          "nrlmsise00: constant space weather instead of a file)"};
inline const Doc solar_cycle{"the solar cycle (f107: the flux; nrlmsise00: the days outside the files, required if "
                             "the epoch precedes them)", "none (nrlmsise00: the record cycle after the files)"};
inline const Doc space_weather_file{"CelesTrak SW-All.csv layout (DATE and the chosen column), relative to the mission "
                                    "file; read once per process; a malformed row is an error FILE:LINE",
                                    "f107: one of three; nrlmsise00: the shipped data/space_weather/SW-All.csv"};
inline const Doc start_date{"t = 0 at 00:00 of this day, inside the file's dates", "required with `space_weather_file`",
                            "a date YYYY-MM-DD"};
inline const Doc f107_column{"any column of the file (e.g. F10.7_OBS, F10.7_ADJ)"};
inline const Doc reference_altitude_km{"h₀ of ρ = ρ₀ exp(−(h − h₀)/H)"};
inline const Doc reference_density_kg_m3{"ρ₀ at h₀"};
inline const Doc scale_height_km{"H"};
inline const Doc min_altitude_km{"lower end of the model's range"};
inline const Doc max_altitude_km{"upper end of the model's range (> min)"};
inline const Doc f107a_sfu{"constant 81-day mean F10.7", "`f107_sfu`"};
inline const Doc ap{"constant daily Ap"};
inline const Doc msafe_file{"NASA MSFC's monthly solar-activity forecast table (MSAFE): from its first month to its "
                            "last it replaces the space-weather file; none ships with DTES", "none"};
inline const Doc msafe_percentile{"the MSAFE column the decay follows (5, 50 or 95; 5 % is the conservative one)",
                                  "required with `msafe_file`"};
inline const Doc u_samples{"orbit-average grid: points in the argument of latitude"};
inline const Doc node_time_samples{"orbit-average grid: node/local-time samples (not with a fixed node)"};
inline const Doc time_node_days{"time-node spacing of the density cache (1: daily, each day's own weather)"};

}  // namespace dtes::lifetime::doc
