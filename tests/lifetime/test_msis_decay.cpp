// NRLMSISE-00 in the decay (issue 12): the space-weather table, the orbit average (converged), the atmosphere kind's
// settings and errors, and TiPS at 1 022 km.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

#include "baseline_mission.hpp"
#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/nrlmsise00.hpp"
#include "dtes_test.hpp"

using namespace dtes;
using namespace dtes::lifetime;
using nlohmann::json;

namespace {
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

long long day_of(const std::string& date) {
  long long d = 0;
  EXPECT_TRUE(parse_date(date, d)) << date;
  return d;
}

const SpaceWeatherTable& shipped_table() {
  static const SpaceWeatherTable t = parse_space_weather_table(
      io::read_file(dtes::test::source_path("modules/lifetime/data/space_weather/SW-All.csv").string()), "SW-All.csv");
  return t;
}

Nrlmsise00Settings constant_weather(double inclination_deg, int nu, int nl) {
  Nrlmsise00Settings s;
  s.epoch_day = day_of("2020-03-20");
  s.epoch_text = "2020-03-20";
  s.inclination_deg = inclination_deg;
  s.u_samples = nu;
  s.node_time_samples = nl;
  s.source = MsisWeatherSource::constant;
  s.constant = {150, 150, 15};
  return s;
}

json msis_section(json atmosphere) {
  return {{"atmosphere", std::move(atmosphere)}, {"reentry_altitude_km", 120}, {"lower_body", "sub"}};
}

// The mission's epoch (/orbit/epoch_utc), which the NRLMSISE-00 atmosphere requires.
Common at_epoch(Common c, const char* epoch) {
  c.orbit.epoch_utc = epoch;
  c.orbit.epoch_unix_s = dtes::parse_utc(epoch);
  return c;
}

Common tips_common(nlohmann::json& j) {
  j = read_json_file(dtes::test::source_path("mission_configs/tips.json").string());
  JsonObject root(j, "");
  // parse_common reads only the common part; the analysis sections are left to their parsers.
  for (const char* section : {"debris", "lifetime"}) root.raw(section);
  return parse_common(root);
}
}  // namespace

// The table reads CelesTrak's columns: 1998-07-02 takes F10.7_OBS of 07-01 (126.8), the centred mean of 07-02
// (112.2) and AP_AVG of 07-02 (8); a monthly prediction is linear between its rows; the first day (no previous
// day) and the day after the last row are not covered; blank Ap rows (the monthly predictions) are counted.
TEST(MsisSpaceWeather, ShippedTableColumns) {
  const SpaceWeatherTable& t = shipped_table();
  EXPECT_EQ(t.first_date, "1998-07-01");
  EXPECT_EQ(t.last_date, "2041-10-01");
  MsisSpaceWeather w;
  ASSERT_TRUE(t.lookup(day_of("1998-07-02"), w));
  EXPECT_DOUBLE_EQ(w.f107_previous_day_sfu, 126.8);
  EXPECT_DOUBLE_EQ(w.f107a_sfu, 112.2);
  EXPECT_DOUBLE_EQ(w.ap_daily, 8);
  // 2026-07-01 F10.7_OBS 122.3, 2026-08-01 120.3 (PRM rows): 2026-07-17 takes the 07-16 value, 15/31 of the way.
  ASSERT_TRUE(t.lookup(day_of("2026-07-17"), w));
  EXPECT_NEAR(w.f107_previous_day_sfu, 122.3 + (120.3 - 122.3) * 15.0 / 31.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.ap_daily, kAssumedMeanAp);
  EXPECT_FALSE(t.lookup(day_of("1998-07-01"), w));
  EXPECT_FALSE(t.lookup(day_of("2041-10-02"), w));
  EXPECT_EQ(t.ap_assumed_rows, 184u);
}

// The default 16 × 6 orbit average against a 128 × 48 grid: within 0.3 % from 200 to 1500 km (i = 51.6° and 97°).
TEST(MsisOrbitAverage, DefaultSamplingIsConverged) {
  for (double inc : {51.6, 97.0}) {
    const Nrlmsise00Atmosphere coarse(constant_weather(inc, 16, 6)), fine(constant_weather(inc, 128, 48));
    for (double h_km : {200.0, 400.0, 800.0, 1500.0}) {
      const long long d = coarse.settings().epoch_day;
      const double a = coarse.orbit_average_density_kg_m3(h_km * 1e3, d);
      const double b = fine.orbit_average_density_kg_m3(h_km * 1e3, d);
      EXPECT_NEAR(a / b, 1.0, 3e-3) << "i " << inc << " h " << h_km;
    }
  }
}

// The orbit average straight from the model: Σ Column(inputs).at(h) / N over the sample points as
// nrlmsise00_atmosphere.hpp states them (u_k = 2π(k + ½)/nu, node local time 24(j + ½)/nl h, UT on the golden-ratio
// sequence, longitude from UT and local time), heights over the equatorial radius.
double direct_orbit_average(const Nrlmsise00Settings& s, double h_km, int day_of_year) {
  const double inc = s.inclination_deg * constants::pi / 180, golden = 0.6180339887498949;  // 1/φ
  double sum = 0;
  for (int j = 0; j < s.node_time_samples; ++j) {
    for (int k = 0; k < s.u_samples; ++k) {
      const double u = 2 * constants::pi * (k + 0.5) / s.u_samples;
      nrlmsise00::Inputs in;
      in.day_of_year = day_of_year;
      in.ut_s = 86400.0 * std::fmod((j * s.u_samples + k + 0.5) * golden, 1.0);
      in.latitude_deg = std::asin(std::sin(inc) * std::sin(u)) * 180 / constants::pi;
      double lt = 24.0 * (j + 0.5) / s.node_time_samples +
                  std::atan2(std::cos(inc) * std::sin(u), std::cos(u)) * 12 / constants::pi;
      lt = std::fmod(std::fmod(lt, 24.0) + 24.0, 24.0);
      in.local_solar_time_h = lt;
      const double lon = 15.0 * (lt - in.ut_s / 3600.0);
      in.longitude_deg = std::fmod(std::fmod(lon + 180.0, 360.0) + 360.0, 360.0) - 180.0;
      in.f107_sfu = s.constant.f107_previous_day_sfu;
      in.f107a_sfu = s.constant.f107a_sfu;
      in.ap_daily = s.constant.ap_daily;
      sum += nrlmsise00::Column(in).at(h_km).drag_mass_density_kg_m3;
    }
  }
  return sum / (s.u_samples * s.node_time_samples);
}

// How closely the batch's values above 450 km follow the whole model's: the batch evaluates the closed form with a
// vectorised exponential (glibc's libmvec, within 4 ulp of std::exp; measured ≤ 2), the model with std::exp. A
// density n_lb·exp((1 + α + γ)·ln(TLB/T) + …) then differs by at most (1 + α + γ)·4 ulp through T's exponential and
// 4 ulp through its own; 1 + α + γ ≤ 6 for these species at T∞ ≥ 500 K, so ≈ 30 ulp ≈ 7e-15: 2e-14 relative. (An
// error in the formula, a coefficient or a species' mass would be many orders of magnitude larger.)
constexpr double kVectorExpRelative = 2e-14;

// The orbit average's batches (issue #24: the F10.7-free parts shared by every atmosphere on the same orbit, day of
// year and Ap) give the model's own orbit average — to the last bit at and below 450 km, within the vectorised
// exponential's round-off above (kVectorExpRelative) — also when atmospheres on two orbits and two F10.7
// levels take turns on one day (the shared parts are keyed by the orbit: a mix-up would show here).
TEST(MsisOrbitAverage, SharedPartsGiveTheModelsOwnAverage) {
  Nrlmsise00Settings a = constant_weather(51.6, 16, 6), b = constant_weather(98.0, 16, 6), c = a;
  c.constant = {90, 95, 15};
  const long long day = day_of("2020-03-23");  // day of year 83
  for (const Nrlmsise00Settings* s : {&a, &b, &c, &a}) {
    const Nrlmsise00Atmosphere atm(*s);
    for (const double h_km : {130.0, 400.0, 450.0}) {
      EXPECT_EQ(atm.orbit_average_density_kg_m3(h_km * 1e3, day), direct_orbit_average(*s, h_km, 83))
          << "i = " << s->inclination_deg << "°, F10.7 " << s->constant.f107_previous_day_sfu << ", " << h_km << " km";
    }
    for (const double h_km : {460.0, 700.0, 2000.0}) {
      EXPECT_NEAR(atm.orbit_average_density_kg_m3(h_km * 1e3, day) / direct_orbit_average(*s, h_km, 83), 1.0,
                  kVectorExpRelative)
          << "i = " << s->inclination_deg << "°, F10.7 " << s->constant.f107_previous_day_sfu << ", " << h_km << " km";
    }
  }
}

// The batch's closed form above 450 km (every species diffusive in the Bates profile, evaluated for the points
// together) and the whole model below it: point by point at heights around 450 km up to the model's top, and all
// 40 points in one batch, in a quiet and a storm-time weather. At and below 450 km the batch is the model, bit for
// bit; above, within kVectorExpRelative.
TEST(MsisOrbitAverage, BatchAbove450KmGivesTheColumnsOwnDensities) {
  std::vector<nrlmsise00::Place> places;
  for (int k = 0; k < 40; ++k) {
    nrlmsise00::Inputs in;
    in.ut_s = 2160.0 * k;
    in.latitude_deg = -85.0 + 170.0 * std::fmod(k * 0.618034, 1.0);
    in.longitude_deg = -180.0 + 9.0 * k;
    in.local_solar_time_h = std::fmod(0.6 * k + 3.0, 24.0);
    places.emplace_back(in);
  }
  const double heights[] = {449.99, 450.0, 450.01, 451.0, 600.0, 1000.0, 2500.0, 130.0, 72.5, 50.0, 300.0, 455.0};
  std::vector<double> z;
  for (std::size_t k = 0; k < places.size(); ++k) z.push_back(heights[k % std::size(heights)]);
  const nrlmsise00::Day day(172);
  for (const auto& [f107, f107a, ap] : {std::array<double, 3>{70, 72, 4}, std::array<double, 3>{250, 180, 300}}) {
    const nrlmsise00::Weather weather(f107, f107a, ap);
    double sum = 0;
    for (std::size_t k = 0; k < places.size(); ++k) {
      const double model = nrlmsise00::Column(places[k], day, weather).at(z[k]).drag_mass_density_kg_m3;
      sum += model;
      const std::vector<nrlmsise00::Place> one{places[k]};
      const nrlmsise00::OrbitColumns batch(one, day, weather, nrlmsise00::OrbitParts(one, day, ap));
      const double value = batch.drag_density_sum_kg_m3(nrlmsise00::OrbitLevels(one, {z[k]}));
      if (z[k] > 450.0)
        EXPECT_NEAR(value / model, 1.0, kVectorExpRelative) << z[k] << " km, F10.7 " << f107 << ", Ap " << ap;
      else
        EXPECT_EQ(value, model) << z[k] << " km, F10.7 " << f107 << ", Ap " << ap;
    }
    const nrlmsise00::OrbitColumns batch(places, day, weather, nrlmsise00::OrbitParts(places, day, ap));
    EXPECT_NEAR(batch.drag_density_sum_kg_m3(nrlmsise00::OrbitLevels(places, z)) / sum, 1.0, kVectorExpRelative);
  }
}

// The orbit average at 400 km, F10.7 = F10.7a = 150 sfu, Ap 15, i = 51.6°, lies in 2e-12–5e-12 kg/m³ (the
// model's day/night range at these conditions is about 2e-12 to 5e-12; a loose magnitude check only).
TEST(MsisOrbitAverage, PhysicalMagnitude) {
  const Nrlmsise00Atmosphere atm(constant_weather(51.6, 16, 6));
  const double rho = atm.orbit_average_density_kg_m3(400e3, atm.settings().epoch_day);
  EXPECT_GT(rho, 2e-12);
  EXPECT_LT(rho, 5e-12);
}

// The interpolated density (10 km nodes, linear in time between midnights) reproduces the node values exactly at a
// node and midnight, lies within 1 % of a direct orbit average between nodes above 150 km, and its column over a
// node interval equals the exact integral of the log-linear interpolant (checked by midpoint quadrature).
TEST(MsisOrbitAverage, InterpolationAndColumn) {
  const Nrlmsise00Atmosphere atm(constant_weather(51.6, 16, 6));
  const long long d = atm.settings().epoch_day;
  EXPECT_NEAR(atm.density_kg_m3(400e3, 0) / atm.orbit_average_density_kg_m3(400e3, d), 1.0, 1e-12);
  for (double h : {155e3, 255e3, 405e3, 705e3})
    EXPECT_NEAR(atm.density_kg_m3(h, 0) / atm.orbit_average_density_kg_m3(h, d), 1.0, 1e-2) << h;
  const double a = 396e3, b = 427e3;
  double sum = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) sum += atm.density_kg_m3(a + (b - a) * (k + 0.5) / n, 0) * (b - a) / n;
  EXPECT_NEAR(atm.column_kg_m2(a, b, 0) / sum, 1.0, 1e-6);
}

// Constant space weather, "f107_sfu" alone: F10.7a = F10.7, Ap 15; bad keys and values name their path.
TEST(MsisSettings, KeysAndErrors) {
  const Common c = lt_test::baseline_common();
  const Settings s =
      lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}, {"f107_sfu", 120}}), at_epoch(c, "2020-01-01"));
  EXPECT_EQ(std::get<Nrlmsise00Spec>(s.atmosphere.model).source, MsisWeatherSource::constant);
  EXPECT_DOUBLE_EQ(std::get<Nrlmsise00Spec>(s.atmosphere.model).constant.f107a_sfu, 120);
  EXPECT_DOUBLE_EQ(std::get<Nrlmsise00Spec>(s.atmosphere.model).constant.ap_daily, 15);
  auto error = [&](const json& atm, const Common& cc) {
    return dtes::test::error_of([&] { lt_test::settings_from(msis_section(atm), cc); });
  };
  EXPECT_CONTAINS(error({{"kind", "nrlmsise00"}}, c), "/orbit/epoch_utc: required by the NRLMSISE-00 atmosphere");
  EXPECT_CONTAINS(error({{"kind", "nrlmsise00"}, {"epoch_utc", "2020-01-01"}}, at_epoch(c, "2020-01-01")),
                  "/lifetime/atmosphere/epoch_utc");  // the epoch is the orbit's, not the atmosphere's
  EXPECT_CONTAINS(error({{"kind", "f107"}, {"f107_sfu", 100}, {"ap", 4}}, c), "only used with \"kind\": \"nrlmsise00\"");
  // The shipped file starts 1998-07-01: an earlier epoch without a cycle is an input error naming the field.
  EXPECT_CONTAINS(error({{"kind", "nrlmsise00"}}, at_epoch(c, "1996-06-20")),
                  "/orbit/epoch_utc: 1996-06-20 is before the space-weather file's data");
}

// The decay under NRLMSISE-00 with the shipped file: the baseline at 400 km (a short lifetime, months) ends at
// re-entry with a finite, plausible lifetime, and high activity (the 2024 maximum) shortens it against the 2019
// minimum.
TEST(MsisDecay, SolarMaximumShortensTheLifetime) {
  Common c = lt_test::baseline_common(20000);
  c.orbit.radius_m = 6378137.0 + 400e3;
  auto days = [&](const char* epoch) {
    const Settings s = lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}}), at_epoch(c, epoch));
    return lifetime_days(s, c, 20000);
  };
  const double at_minimum = days("2019-06-01"), at_maximum = days("2024-06-01");
  EXPECT_GT(at_minimum, 1.5 * at_maximum);
  EXPECT_GT(at_maximum, 5);
  EXPECT_LT(at_minimum, 3000);
}

// TiPS (mission_configs/tips.json, 1 022 km, epoch 1996-06-20 with the stated cycle before the file) gets a finite
// lifetime of decades (70 years measured: the 4 km × 2 mm braid is 8 m² of drag area on 48.5 kg), not the months of
// a 400 km orbit; without the cycle the epoch is an input error.
TEST(MsisDecay, TipsGetsALifetime) {
  json j;
  const Common c = tips_common(j);
  JsonObject section(j["lifetime"], "/lifetime");
  const Settings s = parse_settings(section, c);
  const double days = lifetime_days(s, c, c.deployed_length_m);
  EXPECT_GT(days / 365.25, 20);
  EXPECT_LT(days / 365.25, 1000);
  json no_cycle = j["lifetime"];
  no_cycle["atmosphere"].erase("solar_cycle");
  const std::string e = dtes::test::error_of([&] {
    JsonObject o(no_cycle, "/lifetime");
    parse_settings(o, c);
  });
  EXPECT_CONTAINS(e, "/orbit/epoch_utc: 1996-06-20T00:00:00Z is before the space-weather file's data");
}

// The altitude range is NRLMSISE-00's 0–2500 km: an orbit whose upper end starts above it is an input error.
TEST(MsisDecay, AltitudeAboveTheModelIsAnError) {
  Common c = lt_test::baseline_common(20000);
  c.orbit.radius_m = 6378137.0 + 2495e3;
  const std::string e = dtes::test::error_of(
      [&] { lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}}), at_epoch(c, "2020-01-01")); });
  EXPECT_CONTAINS(e, "above the valid range of NRLMSISE-00");
  EXPECT_CONTAINS(e, "0–2500 km");
}

// Time nodes every 10 days (the default; window-mean space weather) against the daily cache: the baseline at 500 km
// with the shipped file, at the 2024 maximum and the 2019 minimum (issue #12: the speed option, its error tested).
TEST(MsisTimeNodes, TenDayNodesAgreeWithTheDailyCache) {
  Common c = lt_test::baseline_common(20000);
  c.orbit.radius_m = 6378137.0 + 500e3;
  for (const char* epoch : {"2024-06-01", "2019-06-01"}) {
    auto days = [&](int node_days) {
      const Settings s = lt_test::settings_from(
          msis_section({{"kind", "nrlmsise00"}, {"time_node_days", node_days}}), at_epoch(c, epoch));
      EXPECT_EQ(std::get<Nrlmsise00Spec>(s.atmosphere.model).time_node_days, node_days);
      return lifetime_days(s, c, 20000);
    };
    const double daily = days(1), ten = days(kDefaultMsisTimeNodeDays);
    EXPECT_NEAR(ten / daily, 1.0, 1.5e-2) << epoch << ": " << ten << " d vs " << daily << " d daily";
  }
  const Settings s = lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}}), at_epoch(c, "2024-06-01"));
  EXPECT_EQ(std::get<Nrlmsise00Spec>(s.atmosphere.model).time_node_days, 10);
}

// The interpolated model's corners (ln ρ linear between 10 km altitude nodes and between 10-day time nodes) are where
// the decay's steps end, instead of steps across them rejected until small enough (issue #24): every time node the
// decay passes and every node height the lower end passes is a point of the history, the lifetime is the converged
// one, and rejected steps are the exception (they were 1.4 per accepted step).
TEST(MsisDecay, StepsEndOnTheInterpolationsCorners) {
  Common c = at_epoch(lt_test::baseline_common(20000), "2019-06-01");  // the solar minimum: years at 500 km
  c.orbit.radius_m = 6378137.0 + 500e3;
  const Settings s = lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}}), c);
  const auto atm = make_orbit_atmosphere(s, s.atmosphere);
  EXPECT_EQ(atm->corner_height_below_m(123456.0), 120000.0);
  EXPECT_EQ(atm->corner_height_below_m(120000.0), 110000.0);
  EXPECT_EQ(atm->corner_time_after_s(0), 10 * 86400.0);  // the epoch is at midnight: nodes every 10 days from it
  EXPECT_EQ(atm->corner_time_after_s(10 * 86400.0), 20 * 86400.0);
  const TetheredSystem sys = make_system(s, c, 20000);
  DecayOptions o = decay_options(s, c);
  o.record_history = true;
  const DecayResult r = decay(sys, *atm, c.orbit.altitude_m(), o);
  ASSERT_GT(r.lifetime_s, 365 * 86400.0);
  for (double corner = 10 * 86400.0; corner < r.lifetime_s; corner += 10 * 86400.0) {
    // Within a minute of it (the landing's estimate is O(ds³) off: 2 s at most here, of steps of days).
    const auto it = std::lower_bound(r.time_s.begin(), r.time_s.end(), corner - 60.0);
    ASSERT_TRUE(it != r.time_s.end() && std::abs(*it - corner) <= 60.0) << "no step ends at the node " << corner << " s";
  }
  for (double corner = atm->corner_height_below_m(r.lower_altitude_m.front()); corner > r.lower_altitude_m.back();
       corner -= 10e3) {
    bool found = false;
    for (double h : r.lower_altitude_m) found = found || std::abs(h - corner) < 1e-3;
    ASSERT_TRUE(found) << "no step ends where the lower end is at the node " << corner << " m";
  }
  EXPECT_LT(r.rejected_steps, r.steps / 3);
  DecayOptions tight = decay_options(s, c);
  tight.relative_tolerance = 1e-12;
  EXPECT_NEAR(r.lifetime_s / decay(sys, *atm, c.orbit.altitude_m(), tight).lifetime_s, 1.0, 1e-8);
}

// An eccentric 300 × 1 500 km orbit under NRLMSISE-00 (0–2500 km): e falls monotonically to re-entry.
TEST(MsisDecay, EccentricOrbitDecaysWithEccentricityFalling) {
  json j = lt_test::baseline_json();
  j["tether"]["length_m"] = 20000;
  j["orbit"] = {{"perigee_altitude_km", 300}, {"apogee_altitude_km", 1500}, {"rate_rad_s", "from_mu"},
                {"inclination_deg", 98}, {"epoch_utc", "2024-01-01"}};
  JsonObject root(j, "");
  const Common c = parse_common(root);
  const Settings s = lt_test::settings_from(
      msis_section({{"kind", "nrlmsise00"}, {"u_samples", 8}, {"node_time_samples", 2}}), c);
  const auto atm = make_orbit_atmosphere(s, s.atmosphere);
  const DecayResult r = decay(make_system(s, c, 20000), *atm, c.orbit.altitude_m(), decay_options(s, c));
  ASSERT_GT(r.eccentricity.size(), 10u);
  EXPECT_NEAR(r.eccentricity.front(), 600e3 / (6378137.0 + 900e3), 1e-9);
  for (std::size_t i = 1; i < r.eccentricity.size(); ++i) ASSERT_LT(r.eccentricity[i], r.eccentricity[i - 1]) << i;
  EXPECT_LT(r.eccentricity.back(), 0.01);
  EXPECT_GT(r.lifetime_s / 86400, 30);
}

// With the NRLMSISE-00 atmosphere the solar-cycle Monte Carlo runs NRLMSISE-00 (driven by each case's cycle), not
// the activity table: a case equals the NRLMSISE-00 decay under that cycle, and differs from the table's.
TEST(MsisMonteCarlo, CasesRunNrlmsise00UnderTheirCycle) {
  const Common c = at_epoch(lt_test::baseline_common(20000), "2026-05-01");
  const Settings s = lt_test::settings_from(msis_section({{"kind", "nrlmsise00"}}), c);
  MonteCarloSettings m = s.monte_carlo;
  m.cases = 2;
  m.seed = 1;
  const MonteCarloResult r = run_monte_carlo(s, c, m);
  for (int i = 0; i < 2; ++i) {
    SolarCycle cyc = m.cycle;
    cyc.start_phase = r.start_phase[i];
    const AtmosphereSpec spec = cycle_spec(s.atmosphere, cyc);
    ASSERT_TRUE(std::holds_alternative<Nrlmsise00Spec>(spec.model));
    EXPECT_EQ(r.lifetime_days[i], lifetime_days(s, c, 20000, spec));
    AtmosphereSpec table = cycle_spec(activity_level_spec(s.atmosphere, ActivityLevel::moderate), cyc);
    ASSERT_TRUE(std::holds_alternative<F107Spec>(table.model));
    EXPECT_NE(r.lifetime_days[i], lifetime_days(s, c, 20000, table));  // (they agree to ≈ 1 %: 0.3 % and 0.8 % here)
  }
}
