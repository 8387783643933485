// The dtes command line: exit codes, messages naming the JSON path, and no output on failure.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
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
  expect_input_error(dtes_run({"validate", p}), "/tether/diameter_m: expected a tether strand's diameter in");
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
  // It says on stderr what it wrote: the file and as many time steps as the file has rows after its header.
  long rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_NE(r.err.find("dtes: wrote " + csv + " (" + std::to_string(rows) + " time steps of the deployment)"),
            std::string::npos) << r.err;
  // --quiet: nothing.
  r = dtes_run({"deploy", kBaseline, "--json", "--csv", csv, "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
}

TEST(Cli, SweepSaysWhatItWrote) {
  auto d = temp_dir("sweep_wrote");
  const auto csv = (d / "s.csv").string();
  auto r = dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[1000,2000,3000]", "--analyses", "debris",
                     "--out", csv});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  while (std::getline(in, header) && header.rfind("#", 0) == 0) {}
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  EXPECT_NE(r.err.find(fmt::format("dtes: wrote {} (3 points × {} columns)", csv, columns)), std::string::npos)
      << r.err;
  // The CSV on stdout: no "wrote" line, stdout is the CSV alone.
  r = dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[1000,2000]", "--analyses", "debris"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos);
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

TEST(Cli, MalformedFluxTableNamesFileAndLineExitTwo) {
  const std::string bad = std::string(DTES_SOURCE_DIR) + "/tests/debris/data/bad_number.csv";
  auto r = dtes_run({"debris", kBaseline, "--set", "/debris/flux/0/file=" + bad});
  expect_input_error(r, "bad_number.csv:4:");
  r = dtes_run({"debris", kBaseline, "--set", "/debris/flux/0/geometry=sideways"});
  expect_input_error(r, "/debris/flux/0/geometry");
}

TEST(Cli, DebrisWritesTheGeneratedFluxTables) {
  auto d = temp_dir("flux_out");
  const std::string seds2 = std::string(DTES_SOURCE_DIR) + "/mission_configs/seds2.json";
  auto r = dtes_run({"debris", seds2, "--json", "--flux-out", (d / "tables").string()});
  ASSERT_EQ(r.code, 0) << r.err;
  int tables = 0;
  for (const auto& e : fs::directory_iterator(d / "tables")) {
    ++tables;
    // The written table reads back as a numeric CSV with the importer's default columns.
    auto t = dtes::io::read_csv_table(e.path());
    EXPECT_GT(t.rows.size(), 10u);
    EXPECT_NO_THROW(t.column_index("diameter_m"));
  }
  EXPECT_EQ(tables, 2);  // Kessler debris and Grün meteoroids
  // The baseline reads its (reconstructed) table: nothing generated, so --flux-out is an error and writes nothing.
  expect_input_error(dtes_run({"debris", kBaseline, "--flux-out", (d / "none").string()}), "nothing to write");
  EXPECT_FALSE(fs::exists(d / "none"));
  auto j = nlohmann::json::parse(r.out)["debris"];
  EXPECT_GT(j["cuts_per_day"].get<double>(), 0.0);
}

TEST(Cli, SurvivabilityTakesItsCutRateFromDebrisUnlessGiven) {
  auto from_debris = nlohmann::json::parse(dtes_run({"survive", kBaseline, "--json"}).out)["survivability"];
  auto debris = nlohmann::json::parse(dtes_run({"debris", kBaseline, "--json"}).out)["debris"];
  EXPECT_DOUBLE_EQ(from_debris["inputs"]["cuts_per_strand_per_day"].get<double>(), debris["cuts_per_day"].get<double>());
  EXPECT_NE(from_debris["inputs"]["q_source"].get<std::string>().find("debris module"), std::string::npos);
  // By default knots and large particles are a common cause: the baseline cannot reach 90 %, and says so.
  EXPECT_FALSE(from_debris["accumulating"]["target_reachable"].get<bool>());
  EXPECT_TRUE(from_debris["accumulating"]["best_survival"].is_number());
  EXPECT_GT(from_debris["inputs"]["large_particle_cuts_per_day"].get<double>(), 0.0);
  auto given = nlohmann::json::parse(
      dtes_run({"survive", kBaseline, "--json", "--set", "/survivability/cuts_per_strand_per_day=20", "--set",
                "/tether/knot_length_m=0", "--set", "/survivability/large_particle_cuts_per_day=0"})
          .out)["survivability"];
  EXPECT_EQ(given["inputs"]["cuts_per_strand_per_day"].get<double>(), 20.0);
  // The paper's Table 3 value at q = 20/day, 10 days, 40 000 knots, with the paper's assumption of no common cause.
  EXPECT_NEAR(given["per_period"]["mission_survival"].get<double>(), 0.905, 0.0005);
  // Without /debris and without q, validation names the missing field.
  expect_input_error(dtes_run({"validate", kBaseline, "--set", "/debris=null"}), "/survivability/cuts_per_strand_per_day");
}

TEST(Cli, SweepShardsMergeToTheSingleRunFile) {
  auto d = temp_dir("sweep_cli");
  const std::vector<std::string> grid = {"--vary", "/tether/knots=1000:41000:5", "--analyses", "survivability",
                                         "--set", "/survivability/monte_carlo/trials=2000", "--quiet"};
  auto args = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"sweep", kBaseline};
    a.insert(a.end(), grid.begin(), grid.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(dtes_run(args({"--out", (d / "all.csv").string()})).code, 0);
  ASSERT_EQ(dtes_run(args({"--shard", "1/2", "--out", (d / "s1.csv").string()})).code, 0);
  ASSERT_EQ(dtes_run(args({"--shard", "2/2", "--out", (d / "s2.csv").string()})).code, 0);
  auto m = dtes_run({"merge", (d / "merged.csv").string(), (d / "s2.csv").string(), (d / "s1.csv").string(), "--quiet"});
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(dtes::io::read_file(d / "merged.csv"), dtes::io::read_file(d / "all.csv"));
  expect_input_error(dtes_run(args({"--shard", "3/2"})), "--shard 3/2");
  expect_input_error(dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=-5:5:3", "--quiet"}), "sweep point 0");
}

TEST(Cli, StabilityJsonHasTheMapAndBrakeScan) {
  auto r = dtes_run({"stability", kBaseline, "--json", "--set", "/deployment/stability/swing_rate_range_rad_s=[-0.01,0.01,3]"});
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out)["stability"];
  ASSERT_EQ(j["swing_rate_map"].size(), 3u);
  ASSERT_EQ(j["brake_scan"].size(), 3u);
  // Fig. 4: W = +0.01 rad/s needs a larger exit velocity than W = 0.
  EXPECT_GT(j["swing_rate_map"][2]["min_exit_velocity_m_s"].get<double>(),
            j["swing_rate_map"][1]["min_exit_velocity_m_s"].get<double>());
}
