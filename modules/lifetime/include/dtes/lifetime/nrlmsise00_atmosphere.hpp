#pragma once
// NRLMSISE-00 as a lifetime atmosphere (issue 12, MODEL.md §10–§11): the density the decay sees is the orbit average
// of the model's drag density (with anomalous oxygen) over the orbit at that day, latitude and local solar time
// varying along it, with that day's space weather.
//
// Orbit average. The orbit is circular with inclination i. A sample at argument of latitude u has latitude
// asin(sin i sin u) and local solar time LT_node + atan2(cos i sin u, cos u)·12/π, where LT_node is the ascending
// node's local time: fixed (`ltan_h`, a sun-synchronous orbit) or averaged over 0–24 h (any other orbit: its plane
// precesses against the Sun many times over a lifetime). The Earth's rotation is sampled too: sample k is at UT
// 86400·frac((k + ½)·φ⁻¹) (golden-ratio sequence), its longitude following from UT and local time. The samples are
// a product grid, `u_samples` values of u times `node_time_samples` node local times (1 with `ltan_h`); the
// default 16 × 6 = 96 points agree with a 128 × 48 grid to better than 0.3 % at 200–1500 km (tested).
//
// Cost. Evaluating 96 points at every right-hand-side call would be ~0.3 ms a call. Instead the orbit average is
// computed per day at altitude nodes every 10 km, lazily (only the days and nodes the decay visits), cached, and
// interpolated: log ρ linear in altitude between nodes (the tether's column is then exact, piecewise exponential) and
// linear in time between midnights (so the decay's right-hand side is continuous). Node spacing 10 km: the
// interpolation error is below 1 % at 150 km and 0.05 % at 400 km (the curvature of log ρ, H'/H²·Δh²/8).
// Per time node the sample points are nrlmsise00::Column objects (the model's altitude-independent expansions,
// computed once), so each further altitude node costs only the vertical profiles; exact (bit-identical), not an
// approximation.
//
// Space weather (SpaceWeatherTable): the day's F10.7 of the previous day, 81-day centred mean and daily Ap from the
// file; outside it the synthetic cycle (F10.7 = F10.7a = the sinusoid of SolarCycle, Ap = kAssumedMeanAp); or
// constants. Altitude: above the WGS-84 equatorial radius, as everywhere in the lifetime module (MSIS takes geodetic
// altitude; the difference is up to 21 km at the poles and is neglected here). Range 0–2500 km.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "dtes/lifetime/atmosphere.hpp"
#include "dtes/lifetime/msafe.hpp"
#include "dtes/lifetime/nrlmsise00.hpp"
#include "dtes/lifetime/solar_activity.hpp"

namespace dtes::lifetime {

enum class MsisWeatherSource { file, constant, solar_cycle };

// The default time-node spacing [days]: a 25-year decay then needs ~900 node days instead of ~9 000 (the cost is
// the orbit averages, 96 MSIS calls per node); its lifetime is within 1.5 % of the daily nodes' (measured 1.2 % and
// 0.8 % short at 500 km in 2024 and 2019, 0.004 % at 650 km from 2026; MsisTimeNodes.TenDayNodesAgreeWithTheDailyCache),
// as the 81-day mean F10.7 carries the slow part of the weather and the daily part largely averages out.
inline constexpr int kDefaultMsisTimeNodeDays = 10;

struct Nrlmsise00Settings {
  long long epoch_day = 0;     // days since 1970 of t = 0
  double epoch_ut_s = 0;       // seconds of that day
  std::string epoch_text;      // as given, for names and messages
  double inclination_deg = 0;
  std::optional<double> ltan_h;  // fixed ascending-node local time; absent: averaged
  // /orbit/raan_deg given without ltan_h (issue #22): not used, the node's local time is averaged; the days in which
  // J2 precession against the Sun sweeps it through 24 h, 2π/|Ω̇_J2 − 2π/yr|, say why (description()).
  std::optional<double> unused_raan_deg;
  double node_local_time_cycle_days = 0;
  // /lifetime/height_reference "geodetic": each sample point is evaluated at its height above WGS-84 (the decay's
  // coordinate h = r − a is equatorial), so the orbit average carries the latitude of each point with its height.
  bool geodetic_heights = false;
  int u_samples = 16;
  int node_time_samples = 6;
  // Time nodes every this many days (counted from the epoch's day), log ρ linear in time between them; a node's space
  // weather is the mean of the daily values over the N days around it (clamped at the epoch). 1: every midnight with
  // that day's weather (the old cache).
  int time_node_days = kDefaultMsisTimeNodeDays;
  MsisWeatherSource source = MsisWeatherSource::file;
  MsisSpaceWeather constant;                       // source constant
  std::shared_ptr<const SpaceWeatherTable> table;  // source file
  std::string table_name;                          // for the name: "shipped SW-All.csv (CelesTrak, 2026-04)"
  // A NASA MSFC MSAFE forecast (/lifetime/atmosphere/msafe_file): from its first month to its last it replaces the
  // file's values (F10.7 = F10.7a = its 13-month smoothed value, Ap its Ap) at the quantile position msafe_z (the
  // chosen percentile's: +kMsafeZ95 for 95 %, 0 for 50 %, −kMsafeZ95 for 5 %; a compliance draw moves it).
  std::shared_ptr<const MsafeTable> msafe;
  int msafe_percentile = 50;
  double msafe_z = 0;
  // The long-range cycle: the whole decay with source solar_cycle; with a file, the days outside it (given: from the
  // epoch with its start phase; absent: only after the file and its MSAFE forecast, the observed-record cycle
  // record_cycle() with its start phase at the last covered day — phase 0 is the record's first cycle's minimum).
  std::optional<SolarCycle> cycle;
  bool cycle_given = false;
};

// The per-day inputs a decay at time t [s since the epoch] uses, as the atmosphere resolves them. InputError if the
// day lies before the file and no cycle was given.
MsisSpaceWeather msis_space_weather(const Nrlmsise00Settings& s, long long day_since_1970);

class Nrlmsise00Atmosphere final : public Atmosphere {
 public:
  explicit Nrlmsise00Atmosphere(Nrlmsise00Settings settings);
  std::string name() const override;
  double min_altitude_m() const override { return 0; }
  double max_altitude_m() const override;
  // ln of the orbit-averaged density at a node altitude on a day (the cached quantity), uncached: for tests.
  double orbit_average_density_kg_m3(double altitude_m, long long day_since_1970) const;
  const Nrlmsise00Settings& settings() const { return s_; }
  // The interpolation's corners: the altitude nodes (every 10 km) and the time nodes (every time_node_days).
  double corner_height_below_m(double h) const override;
  double corner_time_after_s(double t) const override;

 private:
  AtmosphereState resolve(double t) const override;
  double density_unchecked(double h, const AtmosphereState& st) const override;
  double column_unchecked(double a, double b, const AtmosphereState& st) const override;
  // The orbit's sample points on a time node as one batch (nrlmsise00::OrbitColumns: the model's
  // altitude-independent part computed, from the F10.7-free parts shared by every atmosphere on the same orbit,
  // day of year and Ap): every altitude node of that day then costs only the vertical profiles.
  using OrbitPoints = nrlmsise00::OrbitColumns;
  void sample_places();  // places_ and latitudes_rad_
  std::shared_ptr<const nrlmsise00::OrbitParts> shared_parts(const nrlmsise00::Day& day, int day_of_year,
                                                             double ap_daily) const;
  std::shared_ptr<const OrbitPoints> orbit_points(long long day) const;
  double average_over(const OrbitPoints& points, double h) const;
  std::shared_ptr<const nrlmsise00::OrbitLevels> point_levels(double h) const;
  // One time node's ln ρ at every altitude node, NaN until computed: the decay reads a few nodes of two rows per
  // density, so a row is found once (under the lock) and its entries are read lock-free.
  static constexpr std::size_t kAltitudeNodes = 251;  // 0–2500 km every 10 km
  using NodeRow = std::array<std::atomic<double>, kAltitudeNodes>;
  NodeRow& node_row(long long day) const;
  double log_node(NodeRow& row, long long day, long long node) const;  // cached in the row
  MsisSpaceWeather node_weather(long long day) const;     // the day's, or the time node's window mean
  // ln ρ (and ρ into *rho if given) at h ≥ 0; `remember`: keep them for the next asks at this state (log_density()).
  double log_density(double h, const AtmosphereState& st, double* rho = nullptr, bool remember = true) const;
  struct RecentReads;  // this thread's last state: its two rows and last few values (nrlmsise00_atmosphere.cpp)
  static RecentReads& recent_reads();
  void start_state(RecentReads& recent, const AtmosphereState& st) const;
  double interpolate(RecentReads& recent, double h, const AtmosphereState& st, double* rho, bool remember) const;
  Nrlmsise00Settings s_;
  double epoch_days_ = 0;  // s_.epoch_ut_s / 86 400 s, resolve()'s first term (once, not per density call)
  std::vector<nrlmsise00::Place> places_;  // the orbit's sample points, the same on every time node
  std::vector<double> latitudes_rad_;       // of places_ (geocentric)
  std::uint64_t instance_;           // unique per atmosphere in the process (node_row's lock-free path)
  mutable std::mutex mutex_;
  mutable std::unordered_map<long long, std::unique_ptr<NodeRow>> cache_;  // key: the time node's day
  mutable std::unordered_map<long long, std::shared_ptr<const OrbitPoints>> points_;  // the last few time nodes
  // Per altitude node [m, rounded]: each sample point's height (point j·nu + k has u_k's latitude) and what of the
  // model there depends on neither day nor weather.
  mutable std::unordered_map<long long, std::shared_ptr<const nrlmsise00::OrbitLevels>> levels_;
};

}  // namespace dtes::lifetime
