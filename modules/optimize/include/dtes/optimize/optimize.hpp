#pragma once
// The optimize module (MODEL.md §17): searches the design variables of a Problem with a well-kept solver — NLopt for
// one objective, pagmo2's NSGA-II or MOEA/D for two — through an Evaluator the caller supplies (the CLI runs each
// design exactly as a sweep runs a point: dtes/cli/optimize.hpp). The module never recomputes a physical quantity:
// objectives and constraints are read from the results document the analyses produced.
//
// Determinism: the solvers are seeded from Solver::seed and ask for designs in an order that does not depend on
// the threads; the Evaluator runs a batch on any number of threads and returns it in order. Same seed, same result.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dtes/optimize/problem.hpp"
#include "dtes/report.hpp"

namespace dtes::optimize {

// One design and what the analyses made of it.
struct Evaluation {
  std::size_t index = 0;      // 0-based, in the order the solver asked for designs (the CSV's "point")
  std::size_t round = 0;      // NLopt: the start; pagmo: the generation (0: the initial population)
  std::vector<double> design; // one value per variable: the value (integers whole), a choice's index
  // Filled by the Evaluator:
  bool ran = false;           // false: the design is not a valid mission or an analysis refused it (`error`)
  std::string error;
  nlohmann::json results;     // the results document (dtes-results/1)
  std::vector<std::pair<std::string, std::string>> cells;  // the sweep's CSV cells of this point, in order
  // Filled by score():
  std::vector<double> objectives;        // as named (maximize: not negated); NaN when missing
  std::vector<double> constraint_values; // the result's value; equals: the fraction of elements matching
  std::vector<double> violations;        // ≥ 0, relative to the bound's scale; 0: met
  bool feasible = false;
  double total_violation() const;
};

// Runs every design of the batch (in any order, on any threads) and fills ran/error/results/cells of each. An
// InputError it throws ends the optimization; a design it cannot run is `ran = false`, not an exception.
using Evaluator = std::function<void(std::vector<Evaluation>& batch)>;
// Called after each batch: how many more designs were run, and the whole budget (pagmo: population ×
// (generations + 1) + the mission's design, an upper bound since repeats are not run). Parallel NLopt starts call it
// from their threads at once: it must be thread-safe.
using ProgressFn = std::function<void(std::size_t more, std::size_t budget)>;

// The mission value of each variable → solver design (the choice's index; NaN when not among the choices or not a
// number), and back: the JSON value a design writes into the mission (integers as JSON integers).
nlohmann::json design_value(const Variable& v, double design);
// Objectives, constraint values, violations and feasibility from e.results.
void score(const Problem& p, Evaluation& e);

struct ConstraintReport {
  std::string description;
  double value = std::numeric_limits<double>::quiet_NaN();
  double margin = 0;       // value − bound (at_least), bound − value (at_most); equals: fraction matching − 1
  double relative_margin = 0;
  bool met = false, binding = false;  // binding: met within 1 % of the bound's scale (an active constraint)
  // Sensitivity of the optimum to an active constraint: the best objective when the bound is relaxed by 1 % of its
  // scale (a short re-optimization from the optimum); NaN when not computed.
  double relaxed_objective = std::numeric_limits<double>::quiet_NaN();
  double relaxed_bound = std::numeric_limits<double>::quiet_NaN();
};

struct Outcome {
  std::string solver_description;  // the algorithm and every setting that decides the answer
  std::string stop_reason;         // why the solver stopped, in words ("evaluation budget (200) reached", …)
  bool budget_exhausted = false;
  std::vector<Evaluation> evaluations;  // every design run, by index
  // One objective: the best feasible evaluation (none: no feasible design; `closest` is the least violating).
  std::optional<std::size_t> best;
  std::optional<std::size_t> closest;
  std::string closest_constraint;  // the constraint farthest from being met at `closest`, with the shortfall
  // Every constraint met at `closest`, but no design gave the objective a value (null for every design: a target
  // that is never reached, say): that objective's result name. Empty otherwise.
  std::string objective_without_value;
  std::vector<ConstraintReport> constraints;  // at the best (or the closest) design
  // Two objectives: the feasible evaluations no other feasible one dominates, by objective 1.
  std::vector<std::size_t> pareto;
  std::optional<std::size_t> chosen;  // the knee of the front (nearest the utopia point, objectives normalized)
  // Convergence: after each round (NLopt: every evaluation; pagmo: each generation), the best feasible value of each
  // objective so far (NaN: none yet).
  std::vector<std::size_t> history_evaluations;
  std::vector<std::vector<double>> history_best;  // [objective][point]
  std::optional<std::size_t> baseline;  // the evaluation of the mission's own design, when it was run
};

// Runs the problem's solver. `baseline` is the mission's own design (solver coordinates), evaluated first.
// `threads` only says how many designs the solver may hand the evaluator at once (NLopt's parallel starts);
// the outcome does not depend on it.
Outcome solve(const Problem& p, const std::vector<double>& baseline, const Evaluator& evaluate,
              const ProgressFn& progress = {}, unsigned threads = 1);

// Why no design is feasible, as a sentence: the constraint farthest from being met at the closest design, or the
// objective that had no value at any design, or that no design could be run.
std::string no_feasible_design_text(const Outcome& o);

// The summary: solver, stop reason, best (or Pareto set) with designs, objectives and constraint margins.
nlohmann::json to_json(const Problem& p, const Outcome& o);
// "Design optimization": the solver and why it stopped, the answer, binding constraints, convergence history and
// (two objectives) the Pareto front with the baseline and the chosen design marked and infeasible designs greyed.
void add_report_section(report::Document& doc, const Problem& p, const Outcome& o);
// The CSV columns the module adds after the sweep's (per evaluation): optimize.round, optimize.ran,
// optimize.feasible, optimize.violation, optimize.pareto.
std::vector<std::pair<std::string, std::string>> optimizer_cells(const Outcome& o, const Evaluation& e);

}  // namespace dtes::optimize
