// The per-period survival model's results are survivability.per_period.* (issue #25 item 6: they were
// survivability.paper.*, named after the paper instead of the model). The old name is no alias: given as input (a
// --columns name, a dispersion's survival_model, an optimization's result) it is an error naming the new one.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using dtes::test::CliRun;
using dtes::test::dtes_run;
const std::string& kBaseline = dtes::test::kBaselineMission;

void expect_renamed(const CliRun& r, const std::string& old_name, const std::string& new_name) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(old_name), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean " + new_name), std::string::npos) << r.err;
}

}  // namespace

TEST(RenamedResults, TheJsonAndTheSweepColumnsSayPerPeriod) {
  const CliRun r = dtes_run({"survive", kBaseline, "--json", "--set", "/survivability/monte_carlo/trials=0", "--set",
                             "/survivability/cuts_per_strand_per_day=20", "--set", "/tether/knot_length_m=0", "--set",
                             "/survivability/large_particle_cuts_per_day=0"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(r.out)["survivability"];
  ASSERT_TRUE(s.contains("per_period"));
  EXPECT_FALSE(s.contains("paper"));
  // AAS 97-406 Table 3: 90.5 % with 40 000 knots over 10 days at q = 20 cuts per strand per day, no common cause.
  EXPECT_NEAR(s["per_period"]["mission_survival"].get<double>(), 0.905, 0.0005);
  EXPECT_TRUE(s["survival_vs_knots"].contains("per_period"));
  EXPECT_TRUE(s["survival_vs_time"].contains("per_period"));
  const CliRun csv = dtes_run({"sweep", kBaseline, "--vary", "/tether/knots=[40000]", "--analyses", "survivability",
                               "--set", "/survivability/monte_carlo/trials=0"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_NE(csv.out.find("survivability.per_period.mission_survival"), std::string::npos);
  EXPECT_EQ(csv.out.find("survivability.paper."), std::string::npos);
}

TEST(RenamedResults, TheOldColumnNameIsAnErrorNamingTheNewOne) {
  const std::string old_name = "survivability.paper.mission_survival";
  const std::string new_name = "survivability.per_period.mission_survival";
  for (const bool with_analyses : {false, true}) {
    std::vector<std::string> args = {"sweep", kBaseline, "--vary", "/tether/knots=[1000,40000]", "--columns", old_name,
                                     "--set", "/survivability/monte_carlo/trials=0"};
    if (with_analyses) args.insert(args.end(), {"--analyses", "survivability"});
    expect_renamed(dtes_run(args), "--columns " + old_name, new_name);
  }
}

TEST(RenamedResults, TheOldSurvivalModelAndOptimizationResultAreErrors) {
  const fs::path dir = dtes::test::fresh_temp_dir("renamed", "inputs");
  const nlohmann::json trade = {{"schema", "dtes-sweep/1"},
                                {"mission", kBaseline},
                                {"sample", {"/tether/diameter_m=normal:1e-4:5e-6"}},
                                {"samples", 4},
                                {"success", {{"survival_model", "paper"}}}};
  std::ofstream(dir / "trade.json") << trade.dump();
  const CliRun d = dtes_run({"sweep", (dir / "trade.json").string()});
  expect_renamed(d, "/success/survival_model", "\"per_period\"");
  EXPECT_NE(d.err.find("trade.json"), std::string::npos) << d.err;

  const nlohmann::json problem = {
      {"schema", "dtes-optimize/1"},
      {"mission", kBaseline},
      {"analyses", {"survivability"}},
      {"variables", {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 100000}}}},
      {"objectives", {{{"minimize", "survivability.tether_mass_kg"}}}},
      {"constraints", {{{"result", "/survivability/paper/mission_survival"}, {"at_least", 0.9}}}},
      {"solver", {{"algorithm", "nsga2"}, {"population", 8}, {"generations", 2}, {"seed", 1}}}};
  std::ofstream(dir / "opt.json") << problem.dump();
  const CliRun o = dtes_run({"optimize", (dir / "opt.json").string(), "--out", (dir / "out").string()});
  expect_renamed(o, "/constraints/0/result", "/survivability/per_period/mission_survival");
  EXPECT_FALSE(fs::exists(dir / "out"));
}
