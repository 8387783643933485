// The optimization file's validation (errors name the file and JSON path) and the scoring of results documents
// (objectives and constraints read from the results, string verdicts over every element of an array).
#include <gtest/gtest.h>

#include <cmath>

#include "dtes_test.hpp"
#include "dtes/optimize/optimize.hpp"

namespace dtes::optimize {
namespace {

using test::error_of;

nlohmann::json minimal() {
  return nlohmann::json::parse(R"({
    "schema": "dtes-optimize/1", "mission": "m.json",
    "variables": [{"pointer": "/tether/knots", "kind": "integer", "min": 1000, "max": 100000}],
    "objectives": [{"maximize": "survivability.accumulating.mission_survival"}],
    "constraints": [{"result": "survivability.per_period.mission_survival", "at_least": 0.9}],
    "solver": {"algorithm": "LN_COBYLA", "max_evaluations": 50}
  })");
}

std::string error_with(const std::string& pointer, const nlohmann::json& value) {
  nlohmann::json doc = minimal();
  const nlohmann::json::json_pointer ptr(pointer);
  if (value.is_null()) doc[ptr.parent_pointer()].erase(ptr.back());
  else doc[ptr] = value;
  return error_of([&] { (void)parse_problem(doc, "dir/opt.json"); });
}

TEST(Problem, ReadsAValidFile) {
  const Problem p = parse_problem(minimal(), "dir/opt.json");
  EXPECT_EQ(p.mission_file, "dir/m.json");
  ASSERT_EQ(p.variables.size(), 1u);
  EXPECT_EQ(p.variables[0].kind, VariableKind::integer);
  EXPECT_EQ(p.variables[0].max, 100000);
  EXPECT_EQ(p.objectives[0].sense, Sense::maximize);
  EXPECT_EQ(p.constraints[0].relation, Relation::at_least);
  EXPECT_EQ(p.solver.max_evaluations, 50);
  EXPECT_FALSE(p.solver.multi_objective());
}

TEST(Problem, ErrorsNameTheFileAndPath) {
  EXPECT_NE(error_with("/schema", "dtes-sweep/1").find("dir/opt.json: /schema"), std::string::npos);
  EXPECT_NE(error_with("/solver/algorithm", "LN_FOO").find("/solver/algorithm"), std::string::npos);
  EXPECT_NE(error_with("/solver/algorithm", "nsga2").find("not a one-objective"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/min", 10.5).find("/variables/0/min"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/max", 10).find("/variables/0/max"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/pointer", "tether").find("/variables/0/pointer"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/pointer", "/tether/k~2").find("/variables/0/pointer"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/kind", "real").find("/variables/0/kind"), std::string::npos);
  EXPECT_NE(error_with("/variables/0/colour", 1).find("/variables/0/colour: unknown key"), std::string::npos);
  EXPECT_NE(error_with("/constraints/0/at_most", 1).find("/constraints/0"), std::string::npos);
  EXPECT_NE(error_with("/objectives", nlohmann::json::array()).find("/objectives"), std::string::npos);
  EXPECT_NE(error_with("/solver/max_evaluations", 0).find("/solver/max_evaluations"), std::string::npos);
  EXPECT_NE(error_with("/solver/max_evaluations", nullptr).find("/solver/max_evaluations"), std::string::npos);
  EXPECT_NE(error_with("/objectives/0/maximize", "a b").find("/objectives/0/maximize"), std::string::npos);
}

// An integer design reaches the mission as a 64-bit integer: max 1e20 was rounded to -2^63, so the bound check
// said "/tether/knots = -9223372036854775808 is not valid" of a bound written 1e20 (an adversarial pass). Bounds
// beyond 2^53 are refused at the bound, with what was written; 2^53 itself is accepted.
TEST(Problem, IntegerBoundsBeyondTwoToThe53AreRefusedAtTheBound) {
  const std::string max = error_with("/variables/0/max", 1e20);
  EXPECT_NE(max.find("dir/opt.json: /variables/0/max: an integer variable's bounds must lie in [-2^53, 2^53] "
                     "(9007199254740992), got 1e+20"), std::string::npos) << max;
  EXPECT_NE(error_with("/variables/0/min", -1e300).find("/variables/0/min: an integer variable's bounds"),
            std::string::npos);
  nlohmann::json doc = minimal();
  doc["variables"][0]["max"] = 9007199254740992.0;
  EXPECT_EQ(parse_problem(doc, "o.json").variables[0].max, 9007199254740992.0);
}

// A start between two whole numbers was rounded without a word (the solver began at another design than written).
TEST(Problem, AnIntegerVariablesStartMustBeWhole) {
  const std::string e = error_with("/variables/0/start", 1000.5);
  EXPECT_NE(e.find("dir/opt.json: /variables/0/start: an integer variable starts at a whole number, got 1000.5"),
            std::string::npos) << e;
  nlohmann::json doc = minimal();
  doc["variables"][0]["start"] = 2000;
  EXPECT_EQ(parse_problem(doc, "o.json").variables[0].start, 2000);
}

// An empty "mission" named the optimization file's directory, refused as "input file name is empty" with neither
// file nor path; an analysis named twice ran (the CLI's --analyses refuses it). Both are said at their path now.
TEST(Problem, AnEmptyMissionAndAnAnalysisNamedTwiceAreSaidAtTheirPath) {
  EXPECT_NE(error_with("/mission", "").find("dir/opt.json: /mission: expected a mission file name, got \"\""),
            std::string::npos);
  const std::string e = error_with("/analyses", {"survivability", "debris", "survivability"});
  EXPECT_NE(e.find("dir/opt.json: /analyses/2: \"survivability\" is also /analyses/0 (each analysis once)"),
            std::string::npos) << e;
}

TEST(Problem, TwoObjectivesNeedPagmoAndAPopulationInFours) {
  nlohmann::json doc = minimal();
  doc["objectives"].push_back({{"minimize", "survivability.tether_mass_kg"}});
  doc["solver"] = {{"algorithm", "nsga2"}, {"population", 40}, {"generations", 50}};
  const Problem p = parse_problem(doc, "o.json");
  EXPECT_TRUE(p.solver.multi_objective());
  EXPECT_EQ(p.solver.max_evaluations, 40 * 51);
  doc["solver"]["population"] = 42;
  EXPECT_NE(error_of([&] { (void)parse_problem(doc, "o.json"); }).find("/solver/population"), std::string::npos);
  doc["solver"] = {{"algorithm", "LN_COBYLA"}, {"max_evaluations", 10}};
  EXPECT_NE(error_of([&] { (void)parse_problem(doc, "o.json"); }).find("two-objective"), std::string::npos);
}

// MOEA/D with a population of 20 or fewer ran the mission's design and the first population, then failed with
// pagmo's own text ("/solver: pagmo refused the problem: function: evolve where: ./src/algorithms/moead.cpp, 141
// ..."). Now refused at /solver/population before any design runs.
TEST(Problem, MoeadNeedsAPopulationAboveItsNeighbourhood) {
  nlohmann::json doc = minimal();
  doc["objectives"].push_back({{"minimize", "survivability.tether_mass_kg"}});
  doc["solver"] = {{"algorithm", "moead"}, {"population", 20}, {"generations", 5}};
  const std::string e = error_of([&] { (void)parse_problem(doc, "o.json"); });
  EXPECT_NE(e.find("o.json: /solver/population: MOEA/D needs a population above its 20 neighbours (at least 21), "
                   "got 20"), std::string::npos) << e;
  doc["solver"]["population"] = 21;
  EXPECT_EQ(parse_problem(doc, "o.json").solver.population, 21);
}

TEST(Problem, ChoicesAreIndexedAndWrittenBack) {
  nlohmann::json doc = minimal();
  doc["variables"].push_back({{"pointer", "/tether/material"}, {"kind", "choice"}, {"values", {"dyneema", "kevlar"}}});
  const Problem p = parse_problem(doc, "o.json");
  const Variable& v = p.variables[1];
  EXPECT_EQ(v.max, 1);
  EXPECT_EQ(design_value(v, 0.4), "dyneema");
  EXPECT_EQ(design_value(v, 0.6), "kevlar");
  EXPECT_EQ(design_value(p.variables[0], 1234.6), 1235);
  EXPECT_TRUE(design_value(p.variables[0], 1234.6).is_number_integer());
  doc["variables"][1]["values"] = {"dyneema", "dyneema"};
  EXPECT_NE(error_of([&] { (void)parse_problem(doc, "o.json"); }).find("/variables/1/values/0: given twice"),
            std::string::npos);
}

// Constraints read from a results document by hand: a numeric bound relative to its scale, and a verdict string
// over every element of an array (the lifetime's compliance rules).
TEST(Scoring, ConstraintsAndVerdictsFromTheResults) {
  nlohmann::json doc = minimal();
  doc["constraints"].push_back({{"result", "/lifetime/compliance/*/verdict"}, {"equals", "PASS"}});
  doc["constraints"].push_back({{"result", "deployment.max_tension_N"}, {"at_most", 2.0}});
  const Problem p = parse_problem(doc, "o.json");
  Evaluation e;
  e.ran = true;
  e.results = nlohmann::json::parse(R"({
    "survivability": {"accumulating": {"mission_survival": 0.3}, "per_period": {"mission_survival": 0.81}},
    "lifetime": {"compliance": [{"verdict": "PASS"}, {"verdict": "FAIL"}, {"verdict": "PASS"}, {"verdict": "PASS"}]},
    "deployment": {"max_tension_N": 1.5}})");
  score(p, e);
  EXPECT_DOUBLE_EQ(e.objectives[0], 0.3);
  EXPECT_DOUBLE_EQ(e.constraint_values[0], 0.81);
  EXPECT_NEAR(e.violations[0], (0.9 - 0.81) / 0.9, 1e-15);  // 10 % short of the bound
  EXPECT_DOUBLE_EQ(e.constraint_values[1], 0.75);           // 3 of 4 rules PASS
  EXPECT_DOUBLE_EQ(e.violations[1], 0.25);
  EXPECT_DOUBLE_EQ(e.violations[2], 0.0);                   // 1.5 N ≤ 2 N
  EXPECT_FALSE(e.feasible);
  e.results["lifetime"]["compliance"][1]["verdict"] = "PASS";
  e.results["survivability"]["per_period"]["mission_survival"] = 0.95;
  score(p, e);
  EXPECT_TRUE(e.feasible);
  EXPECT_DOUBLE_EQ(e.total_violation(), 0.0);
  // A missing result is a violation, never a silent pass.
  e.results["deployment"].erase("max_tension_N");
  score(p, e);
  EXPECT_FALSE(e.feasible);
  EXPECT_TRUE(std::isnan(e.constraint_values[2]));
}

}  // namespace
}  // namespace dtes::optimize
