// Solar activity providers: the 11-year cycle and CelesTrak SW-All.csv files.
#include <gtest/gtest.h>

#include "dtes_test.hpp"

#include <cmath>
#include <functional>

#include "dtes/constants.hpp"
#include "dtes/error.hpp"
#include "dtes/io.hpp"
#include "dtes/lifetime/solar_activity.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {
std::string data(const std::string& name) { return std::string(DTES_LIFETIME_TEST_DATA) + "/" + name; }
FluxSeries read(const std::string& name, const std::string& column, const std::string& start) {
  return parse_space_weather(io::read_file(data(name)), name, column, start);
}
using dtes::test::error_of;
}  // namespace

TEST(Dates, DaysSince1970) {
  long long d;
  ASSERT_TRUE(parse_date("1970-01-01", d));
  EXPECT_EQ(d, 0);
  ASSERT_TRUE(parse_date("2000-03-01", d));
  EXPECT_EQ(d, 11017);
  ASSERT_TRUE(parse_date("2024-02-29", d));
  EXPECT_EQ(d, 19782);
  ASSERT_TRUE(parse_date("1969-12-31", d));  // before the epoch: negative
  EXPECT_EQ(d, -1);
  EXPECT_TRUE(parse_date("2000-02-29", d));   // divisible by 400: leap
  EXPECT_FALSE(parse_date("1900-02-29", d));  // divisible by 100 only: not leap
  EXPECT_FALSE(parse_date("2023-04-31", d));
  EXPECT_FALSE(parse_date("2023-02-29", d));
  EXPECT_FALSE(parse_date("2023-13-01", d));
  EXPECT_FALSE(parse_date("2023-1-01", d));
}

TEST(SolarCycle, MinimumAtPhaseZeroMaximumHalfACycleLater) {
  SolarCycle c{70, 200, 11, 0, nullptr};
  CycleFlux f(c);
  const double year = constants::seconds_per_year;
  EXPECT_NEAR(f.f107_sfu(0), 70, 1e-9);
  EXPECT_NEAR(f.f107_sfu(5.5 * year), 200, 1e-9);
  EXPECT_NEAR(f.f107_sfu(11 * year), 70, 1e-9);
  EXPECT_NEAR(f.f107_sfu(2.75 * year), 135, 1e-9);
  c.start_phase = 0.5;
  EXPECT_NEAR(CycleFlux(c).f107_sfu(0), 200, 1e-9);
}

TEST(SpaceWeather, ReadsTheSwAllLayout) {
  const FluxSeries s = read("sw_sample.csv", "F10.7_OBS_CENTER81", "2025-01-04");
  EXPECT_EQ(s.first_date, "2025-01-01");
  EXPECT_EQ(s.last_date, "2029-12-01");
  // 10 daily rows + 59 monthly rows, minus 2026-06-01 whose F10.7_OBS_CENTER81 is blank.
  EXPECT_EQ(s.time_s.size(), 10u + 59u - 1u);
  SeriesFlux f(std::make_shared<const FluxSeries>(s));
  const double day = constants::seconds_per_day;
  EXPECT_NEAR(f.f107_sfu(0), 199.7, 1e-9);             // 2025-01-04
  EXPECT_NEAR(f.f107_sfu(0.5 * day), 199.65, 1e-9);    // halfway to the next day
  // The series is linear in the file (200 − days/10), so interpolation across monthly rows stays on it, also
  // across the skipped blank month.
  EXPECT_NEAR(f.f107_sfu(520 * day), 200 - 523 / 10.0, 1e-9);
}

TEST(SpaceWeather, DecayBeyondTheFileIsAnError) {
  const auto s = std::make_shared<const FluxSeries>(read("sw_sample.csv", "F10.7_ADJ", "2025-01-01"));
  SeriesFlux f(s);
  EXPECT_NEAR(f.f107_sfu(100 * constants::seconds_per_day), 140, 1e-12);
  const std::string e = error_of([&] { f.f107_sfu(2000 * constants::seconds_per_day); });
  EXPECT_NE(e.find("outlives the space-weather data (last date 2029-12-01"), std::string::npos) << e;
}

TEST(SpaceWeather, MalformedFilesNameFileAndLine) {
  std::string e = error_of([] { read("sw_malformed.csv", "F10.7_OBS_CENTER81", "2025-01-01"); });
  EXPECT_NE(e.find("sw_malformed.csv:7: F10.7_OBS_CENTER81: expected a number, got \"12x.5\""), std::string::npos)
      << e;
  e = error_of([] { read("sw_short_row.csv", "F10.7_OBS_CENTER81", "2025-01-01"); });
  EXPECT_NE(e.find("sw_short_row.csv:6: expected 31 columns, found 29"), std::string::npos) << e;
  e = error_of([] { read("sw_sample.csv", "F10.7_NOPE", "2025-01-01"); });
  EXPECT_NE(e.find("sw_sample.csv:4: header has no column \"F10.7_NOPE\""), std::string::npos) << e;
  e = error_of([] {
    parse_space_weather("DATE,F10.7_OBS\n2025-01-02,70\n2025-01-01,71\n", "x.csv", "F10.7_OBS", "2025-01-01");
  });
  EXPECT_NE(e.find("x.csv:3: DATE 2025-01-01 does not follow"), std::string::npos) << e;
  e = error_of([] { parse_space_weather("DATE,F10.7_OBS\n2025-1-02,70\n", "y.csv", "F10.7_OBS", "2025-01-01"); });
  EXPECT_NE(e.find("y.csv:2: DATE: expected YYYY-MM-DD"), std::string::npos) << e;
  e = error_of([] { read("sw_sample.csv", "F10.7_OBS", "2031-01-01"); });
  EXPECT_NE(e.find("outside the file's dates 2025-01-01 to 2029-12-01"), std::string::npos) << e;
}
