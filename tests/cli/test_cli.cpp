// The dtes command line: exit codes, messages naming the JSON path, and no output on failure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dtes/cli/app.hpp"
#include "dtes/io.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kBaseline = std::string(DTES_SOURCE_DIR) + "/mission_configs/dtes_baseline.json";

struct Run {
  int code;
  std::string out, err;
};

Run dtes_run(std::vector<std::string> args) {
  std::ostringstream out, err;
  int code = dtes::cli::run_app(args, out, err);
  return {code, out.str(), err.str()};
}

fs::path temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("dtes_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Writes the baseline with `edit` applied as a text replacement, and returns its path.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = dtes::io::read_file(kBaseline);
  auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "baseline does not contain " << from;
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  auto p = temp_dir(name) / "m.json";
  std::ofstream(p) << text;
  return p.string();
}

void expect_input_error(const Run& r, const std::string& needle) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr was: " << r.err;
}

}  // namespace

TEST(Cli, HelpAndVersion) {
  auto h = dtes_run({"--help"});
  EXPECT_EQ(h.code, 0);
  EXPECT_NE(h.out.find("usage: dtes"), std::string::npos);
  auto v = dtes_run({"--version"});
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("dtes-mission/1"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(dtes_run({}).code, 2);
  EXPECT_EQ(dtes_run({"frobnicate", kBaseline}).code, 2);
  EXPECT_EQ(dtes_run({"validate"}).code, 2);
  EXPECT_EQ(dtes_run({"validate", kBaseline, "--bogus"}).code, 2);
  expect_input_error(dtes_run({"validate", "/nonexistent/m.json"}), "/nonexistent/m.json: cannot open");
}

TEST(Cli, BaselineValidates) {
  auto r = dtes_run({"validate", kBaseline});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("valid"), std::string::npos);
}

TEST(Cli, MalformedJsonNamesLineAndColumn) {
  auto p = variant("malformed", "\"orbit\": {", "\"orbit\": {,");
  auto r = dtes_run({"validate", p});
  expect_input_error(r, p + ":4:");
  EXPECT_NE(r.err.find("malformed JSON"), std::string::npos);
}

TEST(Cli, UnknownKeyNamesPath) {
  auto p = variant("unknown", "\"mass_kg\": 35", "\"mass_kg\": 35, \"colour\": \"red\"");
  expect_input_error(dtes_run({"validate", p}), "/bodies/main/colour: unknown key");
}

TEST(Cli, WrongTypeNamesPath) {
  auto p = variant("type", "\"diameter_m\": 1.0e-4", "\"diameter_m\": \"thin\"");
  expect_input_error(dtes_run({"validate", p}), "/tether/diameter_m: expected a number > 0");
}

TEST(Cli, MissingFieldNamesPath) {
  auto p = variant("missing", "\"mass_kg\": 15, ", "");
  expect_input_error(dtes_run({"validate", p}), "/bodies/sub/mass_kg: missing required field");
}

TEST(Cli, NonPhysicalValues) {
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/bodies/main/mass_kg=0"}), "/bodies/main/mass_kg");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/bodies/sub/mass_kg=-15"}), "/bodies/sub/mass_kg");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/tether/diameter_m=0"}), "/tether/diameter_m");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/deployment/law/brake_length_m=20000"}),
                     "/deployment/law/brake_length_m");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/deployment/law/initial_length_m=19500"}),
                     "/deployment/law/initial_length_m");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/deployment/law/exit_velocity_m_s=-0.5"}),
                     "/deployment/law/exit_velocity_m_s");
}

TEST(Cli, SetOverridesAreValidatedAndApplied) {
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/nope/x=1"}), "--set /nope/x");
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/tether/diameter_mm=1"}), "/tether/diameter_mm: unknown key");
  auto r = dtes_run({"deploy", kBaseline, "--json", "--set", "/deployment/law/brake_length_m=19000"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  // t1 = (l1 - l_init)/v0 with l1 = 19 000 m.
  EXPECT_DOUBLE_EQ(j["deployment"]["t_decel_start_s"].get<double>(), (19000.0 - 1.0) / 0.5);
}

TEST(Cli, FailureWritesNothing) {
  auto d = temp_dir("nowrite");
  auto csv = (d / "ts.csv").string();
  auto r = dtes_run({"deploy", kBaseline, "--csv", csv, "--set", "/tether/diameter_m=-1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(csv));
  auto out = d / "report";
  r = dtes_run({"report", kBaseline, "--out", out.string(), "--set", "/bodies/main/mass_kg=-1"});
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(Cli, DeployJsonAndCsv) {
  auto d = temp_dir("deploy");
  auto csv = (d / "ts.csv").string();
  auto r = dtes_run({"deploy", kBaseline, "--json", "--csv", csv});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out)["deployment"];
  for (const char* k : {"t_decel_start_s", "t_deploy_end_s", "max_tension_N", "libration_amplitude_rad",
                        "max_swing_m", "final_length_m", "slack_events", "stable"})
    EXPECT_TRUE(j.contains(k)) << k;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* col : {"t_s", "x1_m", "z1_m", "x2_m", "z2_m", "free_length_m", "length_m", "tension_N", "theta_rad"})
    EXPECT_NE(header.find(col), std::string::npos) << col << " not in " << header;
}

TEST(Cli, ExecutableExitCodes) {
  // The real process: exit status 0 on success, 2 on bad input.
  auto status = [](const std::string& cmd) {
    int s = std::system((cmd + " >/dev/null 2>&1").c_str());
    return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  };
  EXPECT_EQ(status(std::string(DTES_BINARY) + " validate " + kBaseline), 0);
  EXPECT_EQ(status(std::string(DTES_BINARY) + " validate " + kBaseline + " --set /tether/diameter_m=0"), 2);
  EXPECT_EQ(status(std::string(DTES_BINARY) + " --nonsense"), 2);
}
