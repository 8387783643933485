#pragma once
// An optimization file (schema "dtes-optimize/1", MODEL.md §17): the mission, the design variables (JSON pointers of
// the mission with bounds or choices), one or two objectives and the constraints, each on a result of the analyses
// (a sweep CSV column such as "survivability.accumulating.mission_survival", or a JSON pointer into the results
// document such as "/lifetime/compliance/*/verdict", where * means every element of an array), and the solver.
// Parsed and validated at the edge; every error names the file and the JSON path.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace dtes::optimize {

inline constexpr const char* kSchema = "dtes-optimize/1";

enum class VariableKind { continuous, integer, choice };

struct Variable {
  std::string pointer;       // the mission field, e.g. /tether/diameter_m
  VariableKind kind = VariableKind::continuous;
  double min = 0, max = 0;   // continuous and integer bounds (inclusive); a choice: 0 and choices.size() − 1
  bool log_scale = false;    // continuous: the solver moves in log(value) (bounds spanning decades)
  std::vector<nlohmann::json> choices;  // a choice among these values (a material name, a law kind, numbers)
  std::optional<double> start;          // first design of the local solvers (default: the mission's own value)
  std::string path;          // "/variables/0": where in the optimization file (messages)
};

enum class Sense { minimize, maximize };
struct Objective {
  std::string result;        // a result name (see the header comment)
  Sense sense = Sense::minimize;
  std::string path;
};

enum class Relation { at_least, at_most, equals };
struct Constraint {
  std::string result;
  Relation relation = Relation::at_least;
  double bound = 0;          // at_least / at_most
  std::string text;          // equals: the string every matching result must be ("PASS", "nominal")
  std::string path;
  std::string describe() const;  // "survivability.per_period.mission_survival ≥ 0.9", "… = \"PASS\""
};

// MOEA/D's neighbourhood: each weight vector's nearest this many (pagmo's T); the population must exceed it.
inline constexpr int kMoeadNeighbours = 20;

// The solver and its settings. One objective: an NLopt algorithm by its NLopt name (LN_COBYLA, LN_BOBYQA, LN_SBPLX,
// LN_NELDERMEAD, GN_ISRES, GN_DIRECT_L, GN_CRS2_LM, GN_ESCH …); two objectives: pagmo's nsga2 or moead.
struct Solver {
  std::string algorithm;
  long long max_evaluations = 0;  // distinct designs run (the budget); NLopt: over all starts
  double xtol_rel = 1e-4;         // NLopt: stop when a step changes every variable by less (unit-cube coordinates)
  double ftol_rel = 1e-6;         // NLopt: stop when the objective changes by less, relatively
  int starts = 1;                 // NLopt: independent starts (the first at the mission's design), best kept
  std::uint64_t seed = 1;         // stochastic solvers and the extra starts
  int population = 40, generations = 50;  // pagmo
  bool multi_objective() const { return algorithm == "nsga2" || algorithm == "moead"; }
};

struct Problem {
  std::string file;                    // the optimization file (messages)
  std::string mission_file;            // resolved against the optimization file's directory
  std::vector<std::string> set;        // --set strings applied to the mission first
  std::vector<std::string> analyses;   // names; empty: every analysis the mission describes, as a sweep runs them
  std::vector<Variable> variables;
  std::vector<Objective> objectives;   // one or two
  std::vector<Constraint> constraints;
  Solver solver;
  std::string description;
};

// InputError naming `file` and the JSON path for anything wrong (unknown keys included).
Problem parse_problem(const nlohmann::json& doc, const std::string& file);
// The algorithms each kind of problem accepts, for messages and help.
const std::vector<std::string>& single_objective_algorithms();
const std::vector<std::string>& multi_objective_algorithms();

}  // namespace dtes::optimize
