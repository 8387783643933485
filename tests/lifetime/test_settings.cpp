// The /lifetime JSON section, run(), to_json and the report section.
#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <ostream>
#include <string>

#include "baseline_mission.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"

using namespace dtes;
using namespace dtes::lifetime;
using nlohmann::json;

namespace {
using dtes::test::error_of;
std::string parse_error(const json& section, double orbit_radius_m = 7078140, double length_m = 20000) {
  Common c = lt_test::baseline_common(length_m);
  c.orbit.radius_m = orbit_radius_m;
  return error_of([&] { lt_test::settings_from(section, c); });
}
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)
}  // namespace

TEST(Settings, BaselineSection) {
  const Common c = lt_test::baseline_common();
  const json j = {{"atmosphere", {{"kind", "activity_table"}, {"level", "high_short_term"}}},
                  {"drag_coefficient_tether", 2.4},
                  {"reentry_altitude_km", 150},
                  {"lower_body", "sub"},
                  {"tether_lengths_m", {{"from", 10000}, {"to", 100000}, {"count", 10}}},
                  {"monte_carlo", {{"cases", 20}, {"seed", 7}, {"solar_cycle", {{"min_sfu", 75}, {"max_sfu", 180}}}}}};
  const Settings s = lt_test::settings_from(j, c);
  ASSERT_TRUE(std::holds_alternative<ActivityTableSpec>(s.atmosphere.model));
  EXPECT_EQ(std::get<ActivityTableSpec>(s.atmosphere.model).level, ActivityLevel::high_short_term);
  EXPECT_DOUBLE_EQ(s.drag_coefficient_tether, 2.4);
  EXPECT_DOUBLE_EQ(s.reentry_altitude_m, 150e3);
  ASSERT_EQ(s.tether_lengths_m.size(), 10u);
  EXPECT_DOUBLE_EQ(s.tether_lengths_m[1], 20000);
  EXPECT_DOUBLE_EQ(s.tether_lengths_m.back(), 100000);
  EXPECT_EQ(s.monte_carlo.cases, 20);
  EXPECT_EQ(s.monte_carlo.seed, 7u);
  EXPECT_DOUBLE_EQ(s.monte_carlo.cycle.max_sfu, 180);
  // Defaults: the mission's own length only; HP exponent from the inclination.
  const Settings d = lt_test::settings_from({{"atmosphere", {{"kind", "harris_priester"}}}}, c);
  ASSERT_EQ(d.tether_lengths_m.size(), 1u);
  EXPECT_DOUBLE_EQ(d.tether_lengths_m[0], 20000);
  EXPECT_DOUBLE_EQ(d.reentry_altitude_m, 120e3);
  EXPECT_NEAR(std::get<HarrisPriesterSpec>(d.atmosphere.model).exponent, 2 + 4 * 81.82 / 90, 1e-12);
}

// Each bad /lifetime section is its own test case (the baseline level section with one member set), so one failure
// does not hide the rest.
struct BadInput {
  std::string name;
  std::string pointer;  // member of the section to set
  json value;
  std::string message;  // what the InputError must contain
};
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputNamesThePath : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputNamesThePath, AndWhatWasExpected) {
  json j = lt_test::level_section("moderate");
  j[json::json_pointer(GetParam().pointer)] = GetParam().value;
  EXPECT_CONTAINS(parse_error(j), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Settings, BadInputNamesThePath,
    ::testing::Values(
        BadInput{"NegativeTetherCd", "/drag_coefficient_tether", -2.2,
                 "/lifetime/drag_coefficient_tether: expected a number >= 0, got -2.2"},
        BadInput{"UnknownLevel", "/atmosphere/level", "extreme", "/lifetime/atmosphere/level: expected one of"},
        BadInput{"UnknownKind", "/atmosphere/kind", "msis", "/lifetime/atmosphere/kind: expected one of"},
        BadInput{"LevelWithAnotherKind", "/atmosphere", {{"kind", "vallado"}, {"level", "low"}},
                 "/lifetime/atmosphere/level: only used with \"kind\": \"activity_table\""},
        BadInput{"ExponentialKeyWithAnotherKind", "/atmosphere", {{"kind", "vallado"}, {"scale_height_km", 50}},
                 "/lifetime/atmosphere/scale_height_km: only used with \"kind\": \"exponential\""},
        BadInput{"F107AboveTheTable", "/atmosphere", {{"kind", "f107"}, {"f107_sfu", 400}},
                 "/lifetime/atmosphere/f107_sfu: expected"},
        BadInput{"F107WithoutSource", "/atmosphere", {{"kind", "f107"}}, "give exactly one of"},
        BadInput{"UnknownLowerBody", "/lower_body", "tether", "/lifetime/lower_body: expected one of"},
        BadInput{"MisspeltKey", "/reentry_dalt_km", 1, "/lifetime/reentry_dalt_km: unknown key"},
        BadInput{"NegativeLengthInList", "/tether_lengths_m", {20000, -5},
                 "/lifetime/tether_lengths_m/1: expected a number >= 0"},
        BadInput{"RangeBackwards", "/tether_lengths_m", {{"from", 5000}, {"to", 1000}, {"count", 3}},
                 "/lifetime/tether_lengths_m/to: must be ≥ from"},
        BadInput{"NoMonteCarloCases", "/monte_carlo", {{"cases", 0}},
                 "/lifetime/monte_carlo/cases: expected an integer in [2, 1000000]"},
        // One case has no spread: its 5 / 50 / 95 % were that one lifetime.
        BadInput{"OneMonteCarloCase", "/monte_carlo", {{"cases", 1}},
                 "/lifetime/monte_carlo/cases: expected an integer in [2, 1000000], got 1"}),
    [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

TEST(Settings, AltitudesOutsideTheModelsRange) {
  json j = lt_test::level_section("low");
  // 950 km orbit: above the activity table's 900 km.
  EXPECT_CONTAINS(parse_error(j, 6378137 + 950e3),
                  "/tether/length_m: tether length 20000 m: the upper end starts at 956.0 km, above the valid range of");
  // Harris-Priester starts at 100 km: a 90 km re-entry criterion is outside it.
  j = {{"atmosphere", {{"kind", "harris_priester"}}}, {"reentry_altitude_km", 90}};
  EXPECT_CONTAINS(parse_error(j), "/lifetime/reentry_altitude_km: 90 km is below the valid range of Harris-Priester");
  // A tether so long its lower end starts below re-entry (950 km: 608 km below the centre of mass, the strands'
  // 21.5 kg pulling the centre of mass towards the middle).
  j = lt_test::level_section("low");
  j["tether_lengths_m"] = {950000};
  EXPECT_CONTAINS(parse_error(j), "/lifetime/tether_lengths_m/0: tether length 950000 m: the lower end starts at");
  // Vallado ends at 1000 km.
  j = {{"atmosphere", {{"kind", "vallado"}}}, {"tether_lengths_m", {100000}}};
  EXPECT_CONTAINS(parse_error(j, 6378137 + 990e3), "/lifetime/tether_lengths_m/0: tether length 100000 m: the upper "
                                                    "end starts at 1020.9 km, above the valid range of Vallado");
}

TEST(Settings, SpaceWeatherFileErrorsCarryFileAndLine) {
  Common c = lt_test::baseline_common();
  c.mission_dir = DTES_LIFETIME_TEST_DATA;
  json j = {{"atmosphere",
             {{"kind", "f107"}, {"space_weather_file", "sw_malformed.csv"}, {"start_date", "2025-01-01"}}}};
  EXPECT_CONTAINS(error_of([&] { lt_test::settings_from(j, c); }), "sw_malformed.csv:7:");
  j["atmosphere"]["space_weather_file"] = "missing.csv";
  EXPECT_CONTAINS(error_of([&] { lt_test::settings_from(j, c); }), "missing.csv: cannot open");
  j["atmosphere"]["space_weather_file"] = "sw_sample.csv";
  j["atmosphere"]["start_date"] = "2025-02-30";
  EXPECT_CONTAINS(error_of([&] { lt_test::settings_from(j, c); }), "/lifetime/atmosphere/start_date: expected YYYY-MM-DD");
}

TEST(Settings, ClampedFluxIsStated) {
  Common c = lt_test::baseline_common();
  c.mission_dir = DTES_LIFETIME_TEST_DATA;
  // The sample's F10.7_OBS_CENTER81 falls from 200 to ~20 sfu: its values below 65 sfu are clamped.
  json j = {{"atmosphere",
             {{"kind", "f107"}, {"space_weather_file", "sw_sample.csv"}, {"start_date", "2025-01-01"}}}};
  Settings s = lt_test::settings_from(j, c);
  EXPECT_CONTAINS(s.flux_note, "of the 68 F10.7 values in");
  EXPECT_CONTAINS(s.flux_note, "outside the activity table's 65–300 sfu");
  j = {{"atmosphere", {{"kind", "f107"}, {"solar_cycle", {{"min_sfu", 60}, {"max_sfu", 200}}}}}};
  EXPECT_CONTAINS(lt_test::settings_from(j, c).flux_note, "The solar cycle's F10.7 60–200 sfu exceeds");
  j = {{"atmosphere", {{"kind", "f107"}, {"solar_cycle", {{"min_sfu", 70}, {"max_sfu", 200}}}}}};
  EXPECT_EQ(lt_test::settings_from(j, c).flux_note, "");
}

TEST(Run, SpaceWeatherAtConstantFluxEqualsTheModerateLevel) {
  Common c = lt_test::baseline_common(100000);
  c.mission_dir = DTES_LIFETIME_TEST_DATA;
  const json j = {{"atmosphere",
                   {{"kind", "f107"}, {"space_weather_file", "sw_sample.csv"}, {"f107_column", "F10.7_ADJ"},
                    {"start_date", "2025-01-05"}}}};
  const Settings s = lt_test::settings_from(j, c);
  const double from_file = lifetime_days(s, c, 100000);
  const double moderate = lifetime_days(lt_test::settings_from(lt_test::level_section("moderate"), c), c, 100000);
  EXPECT_NEAR(from_file / moderate, 1.0, 1e-6);  // F10.7_ADJ = 140 sfu throughout the sample = moderate
  // The falling F10.7_OBS_CENTER81 (200 → …) gives a lifetime between the constant 140 and 200 sfu ones.
  json k = j;
  k["atmosphere"]["f107_column"] = "F10.7_OBS_CENTER81";
  const double falling = lifetime_days(lt_test::settings_from(k, c), c, 100000);
  const double at200 = lifetime_days(
      lt_test::settings_from({{"atmosphere", {{"kind", "f107"}, {"f107_sfu", 200}}}}, c), c, 100000);
  EXPECT_GT(falling, at200);
  EXPECT_LT(falling, moderate);
}

TEST(Run, ResultBandsMonteCarloAndJson) {
  const Common c = lt_test::baseline_common(20000);
  json j = lt_test::level_section("high_short_term");
  j["tether_lengths_m"] = {20000, 50000, 100000};
  j["monte_carlo"] = {{"cases", 12}, {"seed", 3}};
  const Settings s = lt_test::settings_from(j, c);
  const Result r = run(s, c);  // every output: the JSON and the report section below read them all
  EXPECT_DOUBLE_EQ(r.chosen_atmosphere_days, lifetime_days(s, c, 20000));
  ASSERT_EQ(r.by_length.size(), 3u);
  EXPECT_DOUBLE_EQ(r.by_length[0].lifetime_days, r.chosen_atmosphere_days);
  ASSERT_EQ(r.bands.size(), 4u);
  for (int l = 1; l < 4; ++l) EXPECT_LT(r.bands[l].lifetime_days, r.bands[l - 1].lifetime_days);
  EXPECT_DOUBLE_EQ(r.bands[3].lifetime_days, r.chosen_atmosphere_days);  // the chosen level is one of the bands
  ASSERT_EQ(r.paper.size(), 2u);
  EXPECT_DOUBLE_EQ(r.paper[0].by_level_days[3], r.chosen_atmosphere_days);
  // The headline is the long-term basis: the Monte Carlo median (issue #11 item 1).
  ASSERT_TRUE(r.monte_carlo);
  EXPECT_DOUBLE_EQ(r.lifetime_days, r.monte_carlo->median_days);

  // Monte Carlo: every case lies between the lifetimes at the cycle's constant extremes (lifetime falls with
  // density, density rises with F10.7).
  ASSERT_TRUE(r.monte_carlo);
  const auto& m = *r.monte_carlo;
  const double at_min = lifetime_days(s, c, 20000, cycle_spec(s.atmosphere, {m.cycle.min_sfu, m.cycle.min_sfu, 11, 0, nullptr}));
  const double at_max = lifetime_days(s, c, 20000, cycle_spec(s.atmosphere, {m.cycle.max_sfu, m.cycle.max_sfu, 11, 0, nullptr}));
  for (double t : m.lifetime_days) {
    EXPECT_GT(t, at_max);
    EXPECT_LT(t, at_min);
  }
  EXPECT_LE(m.p05_days, m.median_days);
  EXPECT_LE(m.median_days, m.p95_days);
  EXPECT_GT(m.p95_days / m.p05_days, 1.2);  // the start phase matters

  // Deterministic whatever the thread count (the Monte Carlo is part of the headline: nothing else asked for).
  Settings headline = s;
  headline.outputs = Outputs::headline();
  const Result serial = run(headline, c, dtes::RunContext{.threads = 1});
  EXPECT_EQ(serial.monte_carlo->lifetime_days, m.lifetime_days);

  const json out = to_json(r);
  EXPECT_DOUBLE_EQ(out.at("lifetime_days").get<double>(), r.lifetime_days);
  ASSERT_EQ(out.at("by_length").size(), 3u);
  EXPECT_DOUBLE_EQ(out["by_length"][2].at("length_m").get<double>(), 100000);
  EXPECT_DOUBLE_EQ(out["by_length"][2].at("lifetime_days").get<double>(), r.by_length[2].lifetime_days);
  EXPECT_EQ(out["bands"][0].at("level"), "low");
  EXPECT_DOUBLE_EQ(out["monte_carlo"].at("median_days").get<double>(), m.median_days);

  report::Document doc;
  add_report_section(doc, c, s, r);
  ASSERT_EQ(doc.sections.size(), 1u);
  const std::string md = report::to_markdown(doc);
  EXPECT_CONTAINS(md, "The paper's 450 d (20 km) lies between the high long-term");
  EXPECT_CONTAINS(md, "Compliance: orbital lifetime after the end of the mission");
  EXPECT_CONTAINS(md, "Severed configurations (NASA-STD-8719.14 4.8-1)");
  EXPECT_CONTAINS(md, "Re-entry criterion: the lower end reaches 120 km");
  EXPECT_CONTAINS(md, "high short-term activity");
}

TEST(Settings, ZeroLengthTetherWithoutBodyDragIsAnError) {
  // Bodies without drag area and a zero tether length: nothing feels drag (the decay used to hang on it).
  Common c = lt_test::baseline_common();
  c.main.drag_area_m2 = 0;
  c.sub.drag_area_m2 = 0;
  json j = lt_test::level_section("high_short_term");
  j["tether_lengths_m"] = {20000, 0};
  EXPECT_CONTAINS(error_of([&] { lt_test::settings_from(j, c); }),
                  "/lifetime/tether_lengths_m/1: tether length 0 m: no drag at all");
  j["tether_lengths_m"] = {{"from", 0}, {"to", 20000}, {"count", 3}};
  EXPECT_CONTAINS(error_of([&] { lt_test::settings_from(j, c); }),
                  "/lifetime/tether_lengths_m: tether length 0 m: no drag at all");
  // With length, the tether alone is drag enough; with body drag, so is a zero length.
  j["tether_lengths_m"] = {20000, 100000};
  const Settings s = lt_test::settings_from(j, c);
  EXPECT_GT(lifetime_days(s, c, 100000), 0);
  c.sub.drag_area_m2 = 0.09;
  j["tether_lengths_m"] = {0};
  EXPECT_GT(lifetime_days(lt_test::settings_from(j, c), c, 0), 0);
}

TEST(Settings, TablesAndSpaceWeatherAreReadOncePerFile) {
  Common c = lt_test::baseline_common();
  const auto dir = std::filesystem::temp_directory_path() / ("dtes_lifetime_sw_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(std::filesystem::path(DTES_LIFETIME_TEST_DATA) / "sw_sample.csv", dir / "sw.csv",
                             std::filesystem::copy_options::overwrite_existing);
  c.mission_dir = dir.string();
  const json j = {{"atmosphere", {{"kind", "f107"}, {"space_weather_file", "sw.csv"}, {"start_date", "2025-01-01"}}}};
  const Settings a = lt_test::settings_from(j, c);
  const Settings b = lt_test::settings_from(j, c);
  EXPECT_EQ(a.atmosphere.tables.get(), b.atmosphere.tables.get());
  EXPECT_EQ(std::get<F107Spec>(a.atmosphere.model).series.get(), std::get<F107Spec>(b.atmosphere.model).series.get());
  EXPECT_EQ(a.atmosphere.tables.get(), lt_test::settings_from(lt_test::level_section("low"), c).atmosphere.tables.get());
  // Another start date or column is another series.
  json k = j;
  k["atmosphere"]["start_date"] = "2025-01-03";
  const Settings d = lt_test::settings_from(k, c);
  EXPECT_NE(std::get<F107Spec>(d.atmosphere.model).series.get(), std::get<F107Spec>(a.atmosphere.model).series.get());
  EXPECT_EQ(std::get<F107Spec>(d.atmosphere.model).series->start_date, "2025-01-03");
  // A rewritten file is read again.
  std::string text = io::read_file(dir / "sw.csv");
  {
    std::ofstream out(dir / "sw.csv", std::ios::trunc);
    out << text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // drop the last row
  }
  std::filesystem::last_write_time(dir / "sw.csv", std::filesystem::last_write_time(dir / "sw.csv") +
                                                       std::chrono::seconds(5));
  const Settings e = lt_test::settings_from(j, c);
  EXPECT_NE(std::get<F107Spec>(e.atmosphere.model).series.get(), std::get<F107Spec>(a.atmosphere.model).series.get());
  EXPECT_EQ(std::get<F107Spec>(e.atmosphere.model).series->f107_sfu.size() + 1, std::get<F107Spec>(a.atmosphere.model).series->f107_sfu.size());
  std::filesystem::remove_all(dir);
}
