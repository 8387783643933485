// A file the mission points at that cannot be read, or holds a bad row, is an input error naming both the JSON
// field that points at it and the file's line (issue #25 item 3), with exit code 2 and nothing written: the
// deployment law's `file`, the f107 atmosphere's `space_weather_file`, NRLMSISE-00's `space_weather_file` and
// `msafe_file`. And a report directory that may not be replaced, refused before the run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "dtes/io.hpp"

namespace fs = std::filesystem;

namespace {

using dtes::test::CliRun;
using dtes::test::dtes_run;

// The CelesTrak SW-All.csv header (the columns both space-weather readers look for).
const char* const kSpaceWeatherHeader = "DATE,AP_AVG,F10.7_OBS,F10.7_OBS_CENTER81\n";

struct Case {
  fs::path dir, mission;
};

// The baseline with `edit` applied, written as DIR/m.json beside the files `files` ({name, text}).
Case mission_with(const std::string& name, const std::function<void(nlohmann::json&)>& edit,
                  const std::vector<std::pair<std::string, std::string>>& files) {
  Case c;
  c.dir = dtes::test::fresh_temp_dir("file_errors", name);
  nlohmann::json m = nlohmann::json::parse(dtes::io::read_file(dtes::test::kBaselineMission));
  // The baseline's flux table is a shipped one, found by its bare name from any directory.
  edit(m);
  c.mission = c.dir / "m.json";
  std::ofstream(c.mission) << m.dump(2);
  for (const auto& [file, text] : files) std::ofstream(c.dir / file) << text;
  return c;
}

void table_law(nlohmann::json& m) {
  m["deployment"]["law"] = {{"kind", "table"}, {"initial_length_m", 1}, {"file", "law.csv"}};
}

void f107_weather(nlohmann::json& m) {
  m["lifetime"]["atmosphere"] = {{"kind", "f107"}, {"space_weather_file", "sw.csv"}, {"start_date", "2025-01-01"}};
}

void msis_weather(nlohmann::json& m) {
  m["orbit"]["epoch_utc"] = "2025-01-02";
  m["lifetime"]["atmosphere"] = {{"kind", "nrlmsise00"}, {"space_weather_file", "sw.csv"}};
}

// Exit code 2 and a message holding every one of `needles`.
void expect_named(const CliRun& r, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.code, 2) << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << "no \"" << n << "\" in: " << r.err;
}

}  // namespace

TEST(FileErrors, DeploymentLawFileNamesItsFieldAndLine) {
  const std::string ptr = "/deployment/law/file: \"law.csv\": ";
  {  // missing file
    const Case c = mission_with("law_missing", table_law, {});
    expect_named(dtes_run({"validate", c.mission.string()}), {ptr, "cannot open"});
  }
  {  // a cell that is not a number, on the file's line 3
    const Case c = mission_with("law_cell", table_law, {{"law.csv", "t_s,exit_velocity_m_s\n0,0.5\nten,0.2\n20,0\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}), {ptr, (c.dir / "law.csv").string() + ":3:"});
  }
  {  // times that do not increase (line 4) and a law that does not stop (last row, line 5)
    Case c = mission_with("law_order", table_law, {{"law.csv", "t_s,exit_velocity_m_s\n0,0.5\n100,0.5\n50,0.2\n200,0\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {ptr, (c.dir / "law.csv").string() + ":4: time 50 s is not after the previous row's 100 s"});
    std::ofstream(c.dir / "law.csv") << "t_s,exit_velocity_m_s\n0,0.5\n100,0.5\n200,0.1\n";
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {ptr, (c.dir / "law.csv").string() + ":4: the last exit velocity must be 0"});
  }
  {  // a missing column: the header line
    const Case c = mission_with("law_column", table_law, {{"law.csv", "t_s,v\n0,0.5\n20,0\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {ptr, (c.dir / "law.csv").string() + ":1: no column \"exit_velocity_m_s\""});
  }
  {  // nothing written: a report run stops before any output exists
    const Case c = mission_with("law_report", table_law, {{"law.csv", "t_s,exit_velocity_m_s\n0,0.5\nten,0.2\n"}});
    const fs::path out = c.dir / "rep";
    expect_named(dtes_run({"report", c.mission.string(), "--out", out.string()}), {ptr, ":3:"});
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(FileErrors, F107SpaceWeatherFileNamesItsFieldAndLine) {
  const std::string ptr = "/lifetime/atmosphere/space_weather_file: \"sw.csv\": ";
  {
    const Case c = mission_with("f107_missing", f107_weather, {});
    expect_named(dtes_run({"validate", c.mission.string()}), {ptr, "cannot open"});
  }
  {  // F10.7 not a number on line 3
    const Case c = mission_with("f107_cell", f107_weather,
                                {{"sw.csv", std::string(kSpaceWeatherHeader) + "2025-01-01,10,150,150\n"
                                                                               "2025-01-02,10,150,abc\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {ptr, (c.dir / "sw.csv").string() + ":3: F10.7_OBS_CENTER81: expected a number"});
  }
  {  // not a table at all; nothing written by a report run
    const Case c = mission_with("f107_out", f107_weather, {{"sw.csv", "not a table\n"}});
    const fs::path out = c.dir / "rep";
    expect_named(dtes_run({"report", c.mission.string(), "--out", out.string()}), {ptr, (c.dir / "sw.csv").string()});
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(FileErrors, NrlmsiseSpaceWeatherAndMsafeFilesNameTheirFieldAndLine) {
  const std::string ptr = "/lifetime/atmosphere/space_weather_file: \"sw.csv\": ";
  {
    const Case c = mission_with("msis_missing", msis_weather, {});
    expect_named(dtes_run({"validate", c.mission.string()}), {ptr, "cannot open"});
  }
  {  // Ap out of its range on line 2
    const Case c = mission_with("msis_cell", msis_weather,
                                {{"sw.csv", std::string(kSpaceWeatherHeader) + "2025-01-01,900,150,150\n"
                                                                               "2025-01-02,10,150,150\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {ptr, (c.dir / "sw.csv").string() + ":2: AP_AVG: expected a number in [0, 400]"});
  }
  {  // an MSAFE forecast with text after its first row (line 3), beside the shipped SW-All.csv
    auto msafe = [](nlohmann::json& m) {
      m["orbit"]["epoch_utc"] = "2026-12-10";
      m["lifetime"]["atmosphere"] = {{"kind", "nrlmsise00"}, {"msafe_file", "msafe.txt"}, {"msafe_percentile", 50}};
    };
    const Case c = mission_with("msafe", msafe,
                                {{"msafe.txt", "TABLE 3 (TEST)\n  2027.0000  JAN   138.0  118.0  108.0  21.0  15.0  11.0\n"
                                               "end of table\n"}});
    expect_named(dtes_run({"validate", c.mission.string()}),
                 {"/lifetime/atmosphere/msafe_file: \"msafe.txt\": ", (c.dir / "msafe.txt").string() + ":3: expected a row"});
  }
}

// A file name longer than the system allows (ENAMETOOLONG) is a file that is not there, named by its field;
// before, std::filesystem::exists threw on it and the run ended in an internal error (found by fuzz_mission).
TEST(FileErrors, ANameTooLongIsAFileThatIsNotThere) {
  const std::string name = "flux_" + std::string(300, 'i') + ".csv";
  const Case c = mission_with("name_too_long", [&](nlohmann::json& m) { m["debris"]["flux"][0]["file"] = name; }, {});
  expect_named(dtes_run({"validate", c.mission.string()}), {"/debris/flux/0/file: \"flux_iii", "no such file beside the mission"});
}

// A flux table named "" resolved to the shipped tables' directory ("... is a directory"), and an empty table was
// said at line 0: the name is said empty, as the other file fields say it, and the empty file at its line 1.
TEST(FileErrors, AnEmptyFluxTableNameOrFileIsSaidSo) {
  const nlohmann::json table = {{"kind", "table"},           {"file", ""},         {"format", "csv"},
                                 {"quantity", "cumulative"}, {"source", "debris"}, {"geometry", "cross_section"}};
  const nlohmann::json master = {{"kind", "master"}, {"file", ""}, {"geometry", "cross_section"}};
  for (const nlohmann::json& source : {table, master}) {
    const Case c = mission_with("flux_unnamed_" + source["kind"].get<std::string>(),
                                [&](nlohmann::json& m) { m["debris"]["flux"][0] = source; }, {});
    const CliRun r = dtes_run({"validate", c.mission.string()});
    expect_named(r, {"/debris/flux/0/file: \"\": input file name is empty"});
    EXPECT_EQ(r.err.find("is a directory"), std::string::npos) << r.err;
  }
  const Case c = mission_with("flux_empty", [](nlohmann::json& m) { m["debris"]["flux"][0]["file"] = "empty.csv"; },
                              {{"empty.csv", ""}});
  expect_named(dtes_run({"validate", c.mission.string()}),
               {(c.dir / "empty.csv").string() + ":1: empty file (expected a header line, then rows)"});
}

// A report directory the command may not replace (it holds a file that is no report's) is refused before the run, as
// optimize's is: the deployment set here cannot be integrated, so a refusal after the run would name that instead.
TEST(FileErrors, AReportDirectoryItMayNotReplaceIsRefusedBeforeTheRun) {
  const fs::path dir = dtes::test::fresh_temp_dir("file_errors", "not_a_report");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "notes.txt") << "mine\n";
  const std::vector<std::string> failing = {
      "--set", "/deployment/law/brake_length_m=null", "--set", "/deployment/law/brake_distance_m=500",
      "--set", "/deployment/output_interval_s=1000",  "--set", "/deployment/stability=null",
      "--set", "/survivability/monte_carlo/trials=0", "--set", "/lifetime=null",
      "-q"};
  const std::string refused = "dtes: error: " + (dir / "out").string() +
                              ": exists and holds notes.txt, and no report (no .md file) (a report replaces the "
                              "whole directory); move it away or name another directory\n";
  std::vector<std::string> report = {"report", dtes::test::kBaselineMission, "--only", "deployment", "--set",
                                     "/deployment/law/final_length_m=1e7", "--out", (dir / "out").string()};
  report.insert(report.end(), failing.begin(), failing.end());
  const CliRun r = dtes_run(report);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err, refused);
  std::vector<std::string> sweep = {"sweep", dtes::test::kBaselineMission, "--vary",
                                    "/deployment/law/final_length_m=[1e7]", "--analyses", "deployment",
                                    "--out", (dir / "grid.csv").string(), "--report", (dir / "out").string()};
  sweep.insert(sweep.end(), failing.begin(), failing.end());
  const CliRun s = dtes_run(sweep);
  EXPECT_EQ(s.code, 2) << s.err;
  EXPECT_EQ(s.err, refused);
  EXPECT_EQ(dtes::io::read_file((dir / "out" / "notes.txt").string()), "mine\n");
  EXPECT_FALSE(fs::exists(dir / "grid.csv"));
}
