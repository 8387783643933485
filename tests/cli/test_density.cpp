// dtes density (issue 12): an atmosphere at the points of a CSV file. The NRLMSISE-00 official check cases
// (Picone et al. 2002 release, the 15 with daily Ap; tests/lifetime/test_nrlmsise00.cpp has all 17) reproduced
// through the command, a table kind against its own node, and the errors (exit 2 naming file:line:column).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cli_run.hpp"

namespace {

using dtes::test::dtes_run;

struct Case {
  const char* date;    // day of year 172 or 81 and UT of the check case (the model ignores the year)
  const char* inputs;  // altitude_km, latitude_deg, longitude_deg, local_solar_time_h, f107_sfu, f107a_sfu, ap
  double mass_g_cm3, t_inf_K, t_K;  // as printed
};
const Case kCases[15] = {
    {"2001-06-21T08:03:20Z", "400,60,-70,16,150,150,4", 4.074714E-15, 1.250540E+03, 1.241416E+03},
    {"2001-03-22T08:03:20Z", "400,60,-70,16,150,150,4", 5.001846E-15, 1.166754E+03, 1.161710E+03},
    {"2001-06-21T20:50:00Z", "1000,60,-70,16,150,150,4", 2.756772E-18, 1.239892E+03, 1.239891E+03},
    {"2001-06-21T08:03:20Z", "100,60,-70,16,150,150,4", 3.584426E-10, 1.027318E+03, 2.068878E+02},
    {"2001-06-21T08:03:20Z", "400,0,-70,16,150,150,4", 4.809630E-15, 1.212396E+03, 1.208135E+03},
    {"2001-06-21T08:03:20Z", "400,60,0,16,150,150,4", 4.355866E-15, 1.220146E+03, 1.212712E+03},
    {"2001-06-21T08:03:20Z", "400,60,-70,4,150,150,4", 2.470651E-15, 1.116385E+03, 1.112999E+03},
    {"2001-06-21T08:03:20Z", "400,60,-70,16,150,70,4", 1.571889E-15, 1.031247E+03, 1.024848E+03},
    {"2001-06-21T08:03:20Z", "400,60,-70,16,180,150,4", 4.564420E-15, 1.306052E+03, 1.293374E+03},
    {"2001-06-21T08:03:20Z", "400,60,-70,16,150,150,40", 4.974543E-15, 1.361868E+03, 1.347389E+03},
    {"2001-06-21T08:03:20Z", "0,60,-70,16,150,150,4", 1.261066E-03, 1.027318E+03, 2.814648E+02},
    {"2001-06-21T08:03:20Z", "10,60,-70,16,150,150,4", 4.059139E-04, 1.027318E+03, 2.274180E+02},
    {"2001-06-21T08:03:20Z", "30,60,-70,16,150,150,4", 1.950822E-05, 1.027318E+03, 2.374389E+02},
    {"2001-06-21T08:03:20Z", "50,60,-70,16,150,150,4", 1.294709E-06, 1.027318E+03, 2.795551E+02},
    {"2001-06-21T08:03:20Z", "70,60,-70,16,150,150,4", 1.147668E-07, 1.027318E+03, 2.190732E+02},
};

std::string write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string c;
    while (std::getline(l, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// |got − printed| within half a unit of the printed 7th significant digit.
void expect_printed(double got, double printed, const std::string& what) {
  const double half_unit = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(printed))) - 6);
  EXPECT_LE(std::abs(got - printed), half_unit * (1 + 1e-9)) << what << ": " << got << " vs printed " << printed;
}

}  // namespace

TEST(DensityCommand, Nrlmsise00CheckCasesThroughTheCommand) {
  const auto dir = dtes::test::fresh_temp_dir("density", "check");
  std::string csv = "date_utc,altitude_km,latitude_deg,longitude_deg,local_solar_time_h,f107_sfu,f107a_sfu,ap\n";
  for (const Case& c : kCases) csv += std::string(c.date) + "," + c.inputs + "\n";
  const std::string points = write(dir / "points.csv", csv), out = (dir / "density.csv").string();
  const auto r = dtes_run({"density", "--model", "nrlmsise00", "--points", points, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream f(out);
  const auto rows = rows_of(std::string(std::istreambuf_iterator<char>(f), {}));
  ASSERT_EQ(rows.size(), 16u);
  const std::vector<std::string> want_header = {"date_utc", "altitude_km", "latitude_deg", "longitude_deg",
                                                "local_solar_time_h", "f107_sfu", "f107a_sfu", "ap",
                                                "density_kg_m3", "mass_density_kg_m3", "temperature_K",
                                                "exospheric_temperature_K"};
  EXPECT_EQ(rows[0], want_header);
  for (int i = 0; i < 15; ++i) {
    const auto& row = rows[i + 1];
    const std::string name = "case " + std::to_string(i + 1);
    expect_printed(std::stod(row[9]) / 1e3, kCases[i].mass_g_cm3, name + " mass density [g/cm3]");
    expect_printed(std::stod(row[11]), kCases[i].t_inf_K, name + " exospheric temperature");
    expect_printed(std::stod(row[10]), kCases[i].t_K, name + " temperature");
    EXPECT_GE(std::stod(row[8]), std::stod(row[9])) << name << ": the drag density adds anomalous O";
  }
}

// The activity table at a node is the table's own value (modules/lifetime/data/atmosphere_mean_density_by_activity.csv:
// 700 km, moderate 5.60e-14 kg/m³); Vallado Table 8-4 at its band base 700 km: 3.614e-14.
TEST(DensityCommand, TableKindsAtANode) {
  const auto dir = dtes::test::fresh_temp_dir("density", "table");
  const std::string points = write(dir / "p.csv", "name,altitude_km\nnode,700\n");
  auto r = dtes_run({"density", "--model", "activity_table", "--level", "moderate", "--points", points});
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = rows_of(r.out);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"name", "altitude_km", "density_kg_m3"}));
  EXPECT_EQ(rows[1][0], "node");
  EXPECT_NEAR(std::stod(rows[1][2]), 5.60e-14, 5.60e-14 * 1e-9);
  r = dtes_run({"density", "--model", "vallado", "--points", points});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][2]), 3.614e-14, 3.614e-14 * 1e-9);
  r = dtes_run({"density", "--model", "exponential", "--reference-altitude-km", "400", "--reference-density-kg-m3",
                "1e-12", "--scale-height-km", "50", "--points", points});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][2]), 1e-12 * std::exp(-300.0 / 50), 1e-24);
}

// Issue #23 item 3: the options are the mission's /lifetime/atmosphere object, read by the mission's parser: its
// keys' errors and bounds, any key through --set (here the exponential's range: ρ0 e⁻¹ one scale height up, and a
// point above the range refused), and every registered kind offered by --model.
TEST(DensityCommand, OptionsGoThroughTheMissionsAtmosphereParser) {
  const auto dir = dtes::test::fresh_temp_dir("density", "parser");
  const std::string points = write(dir / "p.csv", "altitude_km\n460\n");
  const std::vector<std::string> expo{"density", "--model", "exponential", "--reference-altitude-km", "400",
                                      "--reference-density-kg-m3", "1e-12", "--scale-height-km", "60",
                                      "--points", points};
  auto r = dtes_run(expo);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(rows_of(r.out)[1][1]), 1e-12 / std::exp(1.0), 1e-22);  // ρ0 exp(−60/60)
  auto capped = expo;
  capped.insert(capped.end(), {"--set", "max_altitude_km=450"});
  r = dtes_run(capped);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("p.csv:2:1 (altitude_km)"), std::string::npos) << r.err;
  capped.back() = "min_altitude_km=3000";  // above the default max 2000 km: the parser's own cross-check
  r = dtes_run(capped);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("dtes density: --set max_altitude_km: "), std::string::npos) << r.err;
  r = dtes_run({"density", "--model", "vallado", "--level", "low", "--points", points});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("dtes density: --level: only used with \"kind\": \"activity_table\""), std::string::npos) << r.err;
  r = dtes_run({"density", "--model", "exponential", "--reference-altitude-km", "400", "--scale-height-km", "60",
                "--points", points});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("dtes density: --reference-density-kg-m3: missing required field"), std::string::npos) << r.err;
  r = dtes_run({"density", "--help"});
  for (const char* kind : {"activity_table", "vallado", "harris_priester", "f107", "exponential", "nrlmsise00"})
    EXPECT_NE(r.out.find(kind), std::string::npos) << kind;
}

TEST(DensityCommand, SpaceWeatherFromTheShippedFileWhenTheColumnsAreAbsent) {
  const auto dir = dtes::test::fresh_temp_dir("density", "sw");
  const std::string points = write(dir / "p.csv", "date_utc,altitude_km,latitude_deg,longitude_deg\n"
                                                  "2020-03-01T12:00:00Z,400,10,20\n");
  const auto r = dtes_run({"density", "--model", "nrlmsise00", "--points", points});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = rows_of(r.out);
  ASSERT_EQ(rows[0].size(), 11u);
  EXPECT_EQ(rows[0][4], "f107_sfu");
  EXPECT_EQ(rows[0][6], "ap");
  // 2020-03-01, solar minimum: F10.7 ≈ 70 sfu (CelesTrak).
  EXPECT_NEAR(std::stod(rows[1][5]), 70, 5);
}

TEST(DensityCommand, ErrorsNameFileLineAndColumn) {
  const auto dir = dtes::test::fresh_temp_dir("density", "errors");
  const std::string bad = write(dir / "bad.csv", "altitude_km\n700\nabc\n");
  auto r = dtes_run({"density", "--model", "vallado", "--points", bad});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.csv:3:1 (altitude_km): expected a number, got \"abc\""), std::string::npos) << r.err;
  const std::string high = write(dir / "high.csv", "altitude_km\n950\n");
  r = dtes_run({"density", "--model", "activity_table", "--level", "low", "--points", high});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("high.csv:2:1 (altitude_km)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the model's valid range 100–900 km"), std::string::npos) << r.err;
  const std::string no_lat = write(dir / "nolat.csv", "date_utc,altitude_km,f107_sfu,f107a_sfu,ap\n2020-01-01,400,1,1,1\n");
  r = dtes_run({"density", "--model", "nrlmsise00", "--points", no_lat});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nolat.csv: column latitude_deg missing"), std::string::npos) << r.err;
  const std::string date = write(dir / "date.csv", "date_utc,altitude_km,latitude_deg,longitude_deg\n2020-13-01,400,0,0\n");
  r = dtes_run({"density", "--model", "nrlmsise00", "--points", date});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("date.csv:2:1 (date_utc): expected an ISO 8601"), std::string::npos) << r.err;
  r = dtes_run({"density", "--model", "msis", "--points", bad});
  EXPECT_EQ(r.code, 2);
  r = dtes_run({"density", "--model", "vallado"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--points"), std::string::npos) << r.err;
}

// `--out ""` (a shell variable left unset) printed the CSV to standard output without a word, as if no --out had
// been given (an adversarial pass); it is a name left empty, refused as the other commands refuse it.
TEST(DensityCommand, AnEmptyOutNameIsRefused) {
  const auto dir = dtes::test::fresh_temp_dir("density", "empty_out");
  const std::string points = write(dir / "p.csv", "altitude_km\n700\n");
  const auto r = dtes_run({"density", "--model", "vallado", "--points", points, "--out", ""});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--out: the name is empty (expected a path)"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// A quoted cell of a carried-through column ("Fukuoka, Japan") was split at its comma ("expected 5 cells (as the
// header), got 6"), and one with doubled quotes came out with them undone, unquoted (a CSV no reader reads back).
// Cells are read as RFC 4180 on one line and written quoted again when they need it.
TEST(DensityCommand, QuotedCellsAreReadAndWrittenAsCsv) {
  const auto dir = dtes::test::fresh_temp_dir("density", "quoted");
  const std::string points = write(dir / "q.csv", "\"site, name\",altitude_km,note\r\n"
                                                  "\"Fukuoka, Japan\",700,\"say \"\"hi\"\"\"\r\n"
                                                  "plain, 700 ,\"x\"\r\n");
  auto r = dtes_run({"density", "--model", "vallado", "--points", points});
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream lines(r.out);
  std::string header, first, second;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_EQ(header, "\"site, name\",altitude_km,note,density_kg_m3");
  EXPECT_EQ(first.rfind("\"Fukuoka, Japan\",700,\"say \"\"hi\"\"\",", 0), 0u) << first;
  EXPECT_EQ(second.rfind("plain,700,x,", 0), 0u) << second;
  const std::string open = write(dir / "open.csv", "altitude_km,note\n700,\"not closed\n");
  r = dtes_run({"density", "--model", "vallado", "--points", open});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("open.csv:2: a quoted cell is not closed"), std::string::npos) << r.err;
  const std::string after = write(dir / "after.csv", "altitude_km,note\n700,\"a\"b\n");
  r = dtes_run({"density", "--model", "vallado", "--points", after});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("after.csv:2: text after a quoted cell's closing quote"), std::string::npos) << r.err;
}

// The f107 model's flux is each point's F10.7a: --set f107_sfu=100 was replaced by it without a word (exit 0), and
// --set solar_cycle=true was refused as "--set f107_sfu: give exactly one of ...", an option the user never gave.
TEST(DensityCommand, AFluxSourceSetForTheF107ModelIsRefusedByItsKey) {
  const auto dir = dtes::test::fresh_temp_dir("density", "f107_set");
  const std::string points = write(dir / "p.csv", "altitude_km,f107a_sfu\n400,150\n");
  for (const std::string key : {"f107_sfu=100", "solar_cycle=true", "space_weather_file=\"sw.csv\""}) {
    const auto r = dtes_run({"density", "--model", "f107", "--points", points, "--set", key});
    EXPECT_EQ(r.code, 2) << key;
    const std::string name = key.substr(0, key.find('='));
    EXPECT_NE(r.err.find("dtes density: --set " + name + ": the f107 model takes each point's F10.7a"),
              std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_EQ(dtes_run({"density", "--model", "f107", "--points", points}).code, 0);
}

// A hexadecimal number (0x1p9 = 512) was read in a points cell and in the numeric options (std::stod and CLI11's
// strtold read it), where every other number dtes reads is decimal (an adversarial pass). Refused now in the words
// any other text that is not a number gets: the cell's file:line:column, CLI11's "Could not convert"; nothing written.
TEST(DensityCommand, AHexadecimalNumberIsRefusedAsAnyOtherNonNumber) {
  const auto dir = dtes::test::fresh_temp_dir("density", "hex");
  const std::string hex = write(dir / "hex.csv", "altitude_km\n700\n0x1p9\n");
  const auto out = dir / "out.csv";
  auto r = dtes_run({"density", "--model", "vallado", "--points", hex, "--out", out.string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dtes: error: " + hex + ":3:1 (altitude_km): expected a number, got \"0x1p9\"\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  const std::string points = write(dir / "p.csv", "altitude_km\n400\n");
  const std::vector<std::string> exponential = {"density", "--model", "exponential", "--points", points,
                                                "--reference-density-kg-m3", "1e-12", "--scale-height-km", "60"};
  for (const std::string& value : {"0x1p9", "abc"}) {
    std::vector<std::string> args = exponential;
    args.insert(args.end(), {"--reference-altitude-km", value});
    r = dtes_run(args);
    EXPECT_EQ(r.code, 2) << value;
    EXPECT_EQ(r.err, "dtes density: Could not convert: --reference-altitude-km = " + value +
                         "\n(run dtes density --help for its options)\n");
  }
  std::vector<std::string> args = exponential;
  args.insert(args.end(), {"--reference-altitude-km", "400"});
  EXPECT_EQ(dtes_run(args).code, 0);
  // --max-hours, the other number CLI11 reads, is decimal too.
  r = dtes_run({"sweep", dtes::test::kBaselineMission, "--vary", "/tether/knots=[1000,2000]", "--analyses", "debris",
                "--max-hours", "0x1p3", "--quiet"});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "dtes sweep: Could not convert: --max-hours = 0x1p3\n(run dtes sweep --help for its options)\n");
}
