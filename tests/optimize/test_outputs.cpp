// `dtes optimize` end to end: the outputs (a runnable best mission with its results, every evaluation as a CSV with
// the sweep's columns, the summary, the report with its figures), and bad input (exit 2, the file and JSON path
// named, nothing written).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

#include "../cli/cli_run.hpp"
#include "dtes_test.hpp"
#include "dtes/cli/mission.hpp"
#include "dtes/cli/sweep.hpp"
#include "dtes/io.hpp"

namespace dtes::cli {
namespace {

std::filesystem::path write_problem(const std::filesystem::path& dir, nlohmann::json doc) {
  const auto file = dir / "opt.json";
  std::ofstream(file) << doc.dump(2);
  return file;
}

nlohmann::json knots_problem(const std::string& solver) {
  nlohmann::json doc = {
      {"schema", "dtes-optimize/1"},
      {"mission", test::kBaselineMission},
      {"set", {"/survivability/monte_carlo/trials=0"}},
      {"analyses", {"survivability"}},
      {"variables", {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 200000}},
                     {{"pointer", "/tether/diameter_m"}, {"kind", "continuous"}, {"min", 5e-5}, {"max", 4e-4},
                      {"scale", "log"}}}},
      {"objectives", {{{"maximize", "survivability.accumulating.mission_survival"}}}},
      {"constraints", {{{"result", "survivability.tether_mass_kg"}, {"at_most", 0.4}}}},
      {"solver", {{"algorithm", solver}, {"max_evaluations", 60}}}};
  if (solver == "nsga2") {
    doc["objectives"].push_back({{"minimize", "survivability.tether_mass_kg"}});
    doc["solver"] = {{"algorithm", "nsga2"}, {"population", 8}, {"generations", 3}};
  }
  return doc;
}

TEST(Outputs, BestMissionRunsAndTheCsvHasTheSweepColumns) {
  const auto dir = test::fresh_temp_dir("optimize", "outputs");
  const auto file = write_problem(dir, knots_problem("LN_COBYLA"));
  const auto run = test::dtes_run({"optimize", file.string(), "-o", (dir / "out").string(), "-q", "--threads", "2"});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json summary = read_json_file((dir / "out/optimization.json").string());
  ASSERT_FALSE(summary["best"].is_null());
  const long long knots = summary["best"]["design"]["/tether/knots"];
  const double diameter = summary["best"]["design"]["/tether/diameter_m"];
  // The best mission file is a mission dtes runs (its flux table found from where it is written), with the design.
  const Mission best = load_mission((dir / "out/best.json").string(), {});
  EXPECT_EQ(best.common.tether.knots, knots);
  EXPECT_DOUBLE_EQ(best.common.tether.diameter_m, diameter);
  const nlohmann::json results = read_json_file((dir / "out/best.results.json").string());
  // Its results are those of the analyses: ρ·A·L·m for the mass, the constraint met.
  const double mass = 1440 * 3.14159265358979 / 4 * diameter * diameter * 20000 * 2;
  EXPECT_NEAR(results["survivability"]["tether_mass_kg"].get<double>(), mass, 1e-9 * mass);
  EXPECT_LE(results["survivability"]["tether_mass_kg"].get<double>(), 0.4);
  // Every evaluation: the sweep's point and input columns, its result columns, then the optimizer's.
  const std::string csv = io::read_file((dir / "out/evaluations.csv").string());
  const std::string header = csv.substr(csv.find("\npoint,") + 1, csv.find('\n', csv.find("\npoint,") + 1) - csv.find("\npoint,") - 1);
  for (const char* column : {"point,/tether/knots,/tether/diameter_m", "survivability.accumulating.mission_survival",
                             "survivability.tether_mass_kg", "optimize.feasible", "optimize.violation"})
    EXPECT_NE(header.find(column), std::string::npos) << column;
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')),
            summary["evaluations"].get<std::size_t>() + 1 /*header*/ + 3 /*comment lines*/);
  // The report: the section and its convergence figure.
  const std::string md = io::read_file((dir / "out/opt.md").string());
  EXPECT_NE(md.find("## Design optimization"), std::string::npos);
  EXPECT_NE(md.find("survivability.tether_mass_kg ≤ 0.4"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/figures/optimize_convergence.svg"));
}

TEST(Outputs, TwoObjectivesWriteTheParetoSetAndFront) {
  const auto dir = test::fresh_temp_dir("optimize", "pareto");
  const auto file = write_problem(dir, knots_problem("nsga2"));
  const auto run = test::dtes_run({"optimize", file.string(), "-o", (dir / "out").string(), "-q"});
  ASSERT_EQ(run.code, 0) << run.err;
  const nlohmann::json summary = read_json_file((dir / "out/optimization.json").string());
  ASSERT_GE(summary["pareto"].size(), 1u);
  for (std::size_t k = 0; k < summary["pareto"].size(); ++k)
    EXPECT_NO_THROW((void)load_mission((dir / fmt::format("out/pareto/design_{}.json", k)).string(), {}));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/figures/optimize_pareto.svg"));
  const nlohmann::json figures = read_json_file((dir / "out/opt.json").string());
  bool front = false;
  for (const auto& f : figures["figures"])
    if (f["id"] == "optimize_pareto")
      for (const auto& s : f["series"]) front = front || s["name"] == "Pareto front";
  EXPECT_TRUE(front);
}

// No design meets the constraints (a tether under 1 g): exit 0, no best.json, and neither stderr nor the report says
// there is one; stdout says there is no feasible design and gives the closest (was a bare "null", and stderr listed a
// best.json it had not written).
TEST(Outputs, NoFeasibleDesignWritesNoBestMissionAndSaysSo) {
  const auto dir = test::fresh_temp_dir("optimize", "infeasible");
  nlohmann::json doc = knots_problem("LN_COBYLA");
  doc["constraints"][0]["at_most"] = 1e-3;
  doc["solver"]["max_evaluations"] = 6;
  const auto run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out/best.json"));
  EXPECT_NE(run.err.find("no best.json: no feasible design"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("(best.json"), std::string::npos) << run.err;
  const nlohmann::json printed = nlohmann::json::parse(run.out);
  EXPECT_TRUE(printed["no_feasible_design"].get<bool>());
  EXPECT_EQ(printed["closest"]["farthest_constraint"].get<std::string>().find("survivability.tether_mass_kg"), 0u)
      << printed.dump();
  const std::string md = io::read_file((dir / "out/opt.md").string());
  EXPECT_NE(md.find("there is no best.json"), std::string::npos);
  EXPECT_EQ(md.find("the answer's mission file is best.json"), std::string::npos);
}

TEST(Outputs, BadInputExitsTwoNamingThePathAndWritesNothing) {
  const auto dir = test::fresh_temp_dir("optimize", "bad");
  nlohmann::json doc = knots_problem("LN_COBYLA");
  doc["variables"][0]["max"] = -5;
  auto run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("opt.json: /variables/0/max"), std::string::npos) << run.err;
  // A bound inside the schema but outside what the mission accepts (negative diameter) names the bound.
  doc = knots_problem("LN_COBYLA");
  doc["variables"][1] = {{"pointer", "/tether/diameter_m"}, {"kind", "continuous"}, {"min", -1e-4}, {"max", 4e-4}};
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("/variables/1/min: the mission with /tether/diameter_m = -0.0001 is not valid"),
            std::string::npos) << run.err;
  // A result the analyses do not give.
  doc = knots_problem("LN_COBYLA");
  doc["objectives"][0] = {{"maximize", "survivability.accumulating.survival"}};
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("/objectives/0/maximize: \"survivability.accumulating.survival\" is not a result"),
            std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // `equals` on a number could never be met: every design infeasible, "no feasible design", exit 0 (an adversarial
  // pass). And a bound on text.
  doc = knots_problem("LN_COBYLA");
  doc["constraints"][0] = {{"result", "survivability.tether_mass_kg"}, {"equals", "PASS"}};
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("/constraints/0/equals: \"survivability.tether_mass_kg\" is a number"), std::string::npos)
      << run.err;
  // A variable whose pointer the mission does not have is blamed on that variable, not on the first bound tried.
  doc = knots_problem("LN_COBYLA");
  doc["variables"][1] = {{"pointer", "/tether/nope"}, {"kind", "continuous"}, {"min", 1}, {"max", 2}};
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("/variables/1/pointer: the mission with /tether/nope = 1.5 is not valid"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}


// A result name that designates no single value: a whole section or table, several values (*), or text for an
// objective. Each made every design infeasible and the run ended "no feasible design; closest: " (empty) with exit 0
// (an adversarial pass); now exit 2 naming the objective or constraint, nothing written.
TEST(Outputs, AResultWithoutASingleValueIsRefusedAtItsPath) {
  const auto dir = test::fresh_temp_dir("optimize", "not_a_value");
  auto refused = [&](const nlohmann::json& doc, const std::string& expected) {
    const auto run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
    EXPECT_EQ(run.code, 2) << expected << ": " << run.err;
    EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << expected;
  };
  nlohmann::json doc = knots_problem("LN_COBYLA");
  doc["objectives"][0] = {{"maximize", "/survivability/accumulating"}};
  refused(doc, "/objectives/0/maximize: \"/survivability/accumulating\" is an object, not a single value");
  doc["objectives"][0] = {{"maximize", "survivability"}};
  refused(doc, "/objectives/0/maximize: \"survivability\" is an object");
  doc["objectives"][0] = {{"minimize", "/survivability/exposure_basis"}};
  refused(doc, "/objectives/0/minimize: \"/survivability/exposure_basis\" is text");
  doc = knots_problem("LN_COBYLA");
  doc["constraints"][0] = {{"result", "/survivability/accumulating"}, {"at_least", 0.1}};
  refused(doc, "/constraints/0/result: \"/survivability/accumulating\" is an object");
  doc["constraints"][0] = {{"result", "/survivability/environment_bands"}, {"at_least", 0.1}};
  refused(doc, "/constraints/0/result: \"/survivability/environment_bands\" is an array");
}

// Every constraint met, but the objective null at every design (the 90 % target out of reach, so no knot count for
// it): the no-feasible message named the met constraint as the one "farthest from being met, short by 0 %", or
// without constraints said "No design could be run" after two designs had run. Now it names the objective.
TEST(Outputs, NoFeasibleDesignBecauseTheObjectiveHasNoValueSaysSo) {
  const auto dir = test::fresh_temp_dir("optimize", "objective_null");
  nlohmann::json doc = knots_problem("LN_COBYLA");
  doc["variables"] = {{{"pointer", "/tether/diameter_m"}, {"kind", "continuous"}, {"min", 1e-4}, {"max", 2e-4}}};
  doc["objectives"][0] = {{"minimize", "survivability.per_period.knots_for_target"}};
  doc["constraints"][0]["at_most"] = 10.0;  // met by every design (0.45–1.8 kg)
  doc["solver"]["max_evaluations"] = 4;
  for (const bool with_constraint : {true, false}) {
    if (!with_constraint) doc.erase("constraints");
    const auto run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string()});
    ASSERT_EQ(run.code, 0) << run.err;
    const nlohmann::json printed = nlohmann::json::parse(run.out);
    ASSERT_TRUE(printed["no_feasible_design"].get<bool>()) << printed.dump();
    EXPECT_EQ(printed["closest"].value("objective_without_value", ""), "survivability.per_period.knots_for_target");
    EXPECT_EQ(printed["closest"]["farthest_constraint"], "") << printed.dump();
    EXPECT_NE(run.err.find("the objective survivability.per_period.knots_for_target has no value (null) at any "
                           "design run"), std::string::npos) << run.err;
    const std::string md = io::read_file((dir / "out/opt.md").string());
    EXPECT_NE(md.find("has no value (null) at any design run"), std::string::npos);
    EXPECT_EQ(md.find("No design could be run"), std::string::npos);
    EXPECT_EQ(md.find("short by 0 %"), std::string::npos);
  }
}

// The run-time rule of every long loop (dtes/progress.hpp), now also for optimize (an adversarial pass: a budget of
// 10⁷ designs showed an ETA of 338 hours and ran): the first designs, timed, against the whole budget, refused with
// exit 2 before the rest runs, nothing written; --max-hours 0 lifts it, a bad value is a usage error.
TEST(Outputs, ABudgetBeyondMaxHoursIsRefusedBeforeItRuns) {
  const auto dir = test::fresh_temp_dir("optimize", "max_hours");
  nlohmann::json doc = knots_problem("LN_COBYLA");
  doc["solver"]["max_evaluations"] = 100000;
  // 10⁵ designs of ≥ 0.1 ms each are ≥ 10 s on any machine; the limit is 3.6 ms.
  auto run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string(),
                             "--max-hours", "1e-6", "--threads", "1"});
  EXPECT_EQ(run.code, 2) << run.err;
  EXPECT_NE(run.err.find("optimize: a budget of 100000 designs, the first 1 took"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("lift it with --max-hours H"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "--max-hours", "nan"});
  EXPECT_EQ(run.code, 2);
  EXPECT_NE(run.err.find("--max-hours"), std::string::npos) << run.err;
  doc["solver"]["max_evaluations"] = 12;
  run = test::dtes_run({"optimize", write_problem(dir, doc).string(), "-o", (dir / "out").string(), "--max-hours",
                        "0", "--quiet"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "optimization.json"));
}

}  // namespace
}  // namespace dtes::cli
