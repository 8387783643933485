// solve(): the problem's solver run through the evaluation log; the JSON summary and the CSV's optimizer columns.
#include "dtes/optimize/optimize.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/error.hpp"
#include "solvers.hpp"

namespace dtes::optimize {

namespace {

// Sensitivity of the optimum to each binding constraint: the bound relaxed by 1 % of its scale and the problem
// re-solved from the optimum by a short local search (a fifth of the budget, at least 10 designs); these designs are
// not part of the optimization's log.
void relax_binding(const Problem& p, Outcome& o, const Evaluator& evaluate) {
  const Evaluation& best = o.evaluations[*o.best];
  for (std::size_t k = 0; k < o.constraints.size(); ++k) {
    if (!o.constraints[k].binding) continue;
    Problem q = p;
    Constraint& c = q.constraints[k];
    const double step = 0.01 * (c.bound != 0 ? std::abs(c.bound) : 1.0);
    c.bound += c.relation == Relation::at_least ? -step : step;
    q.solver.algorithm = "LN_COBYLA";
    q.solver.starts = 1;
    q.solver.max_evaluations = std::max<long long>(10, p.solver.max_evaluations / 5);
    for (std::size_t i = 0; i < q.variables.size(); ++i) q.variables[i].start = best.design[i];
    const Outcome r = detail::solve_nlopt(q, best.design, evaluate, {}, 1);
    o.constraints[k].relaxed_bound = c.bound;
    if (r.best) o.constraints[k].relaxed_objective = r.evaluations[*r.best].objectives[0];
  }
}

}  // namespace

Outcome solve(const Problem& p, const std::vector<double>& baseline, const Evaluator& evaluate,
              const ProgressFn& progress, unsigned threads) {
  if (baseline.size() != p.variables.size()) throw std::logic_error("optimize::solve: one baseline value per variable");
  Outcome o = p.solver.multi_objective() ? detail::solve_pagmo(p, baseline, evaluate, progress)
                                         : detail::solve_nlopt(p, baseline, evaluate, progress, threads);
  if (p.solver.multi_objective() && o.pareto.empty()) o.best.reset();
  if (!p.solver.multi_objective() && o.best) relax_binding(p, o, evaluate);
  return o;
}

namespace {

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json design_json(const Problem& p, const Evaluation& e) {
  nlohmann::json d = nlohmann::json::object();
  for (std::size_t k = 0; k < p.variables.size(); ++k) d[p.variables[k].pointer] = design_value(p.variables[k], e.design[k]);
  return d;
}

nlohmann::json evaluation_json(const Problem& p, const Evaluation& e) {
  nlohmann::json obj = nlohmann::json::object(), con = nlohmann::json::array();
  for (std::size_t k = 0; k < p.objectives.size(); ++k) obj[p.objectives[k].result] = number_or_null(e.objectives[k]);
  for (std::size_t k = 0; k < p.constraints.size(); ++k)
    con.push_back({{"constraint", p.constraints[k].describe()}, {"value", number_or_null(e.constraint_values[k])},
                   {"met", e.violations[k] == 0}});
  nlohmann::json j = {{"evaluation", e.index}, {"design", design_json(p, e)}, {"objectives", obj},
                      {"constraints", con}, {"feasible", e.feasible}};
  if (!e.ran) j["error"] = e.error;
  return j;
}

}  // namespace

nlohmann::json to_json(const Problem& p, const Outcome& o) {
  std::size_t feasible = 0, failed = 0;
  for (const auto& e : o.evaluations) {
    feasible += e.feasible;
    failed += !e.ran;
  }
  nlohmann::json objectives = nlohmann::json::array();
  for (const auto& ob : p.objectives)
    objectives.push_back({{"result", ob.result}, {"sense", ob.sense == Sense::minimize ? "minimize" : "maximize"}});
  nlohmann::json j = {{"schema", "dtes-optimize-result/1"},
                      {"solver", o.solver_description},
                      {"algorithm", p.solver.algorithm},
                      {"stop_reason", o.stop_reason},
                      {"budget_exhausted", o.budget_exhausted},
                      {"evaluations", o.evaluations.size()},
                      {"feasible_evaluations", feasible},
                      {"failed_evaluations", failed},
                      {"objectives", objectives}};
  const std::optional<std::size_t> answer = o.best ? o.best : o.chosen;
  j["best"] = answer ? evaluation_json(p, o.evaluations[*answer]) : nlohmann::json(nullptr);
  j["no_feasible_design"] = !answer;
  if (!answer && o.closest) {
    j["closest"] = evaluation_json(p, o.evaluations[*o.closest]);
    j["closest"]["farthest_constraint"] = o.closest_constraint;
    if (!o.objective_without_value.empty()) j["closest"]["objective_without_value"] = o.objective_without_value;
  }
  nlohmann::json cons = nlohmann::json::array();
  for (const auto& c : o.constraints)
    cons.push_back({{"constraint", c.description}, {"value", number_or_null(c.value)},
                    {"margin", number_or_null(c.margin)}, {"relative_margin", number_or_null(c.relative_margin)},
                    {"met", c.met}, {"binding", c.binding},
                    {"relaxed_bound", number_or_null(c.relaxed_bound)},
                    {"relaxed_objective", number_or_null(c.relaxed_objective)}});
  j["constraints"] = cons;
  if (p.objectives.size() == 2) {
    nlohmann::json front = nlohmann::json::array();
    for (std::size_t i : o.pareto) front.push_back(evaluation_json(p, o.evaluations[i]));
    j["pareto"] = front;
    j["chosen"] = o.chosen ? nlohmann::json(*o.chosen) : nlohmann::json(nullptr);
  }
  j["baseline"] = o.baseline ? evaluation_json(p, o.evaluations[*o.baseline]) : nlohmann::json(nullptr);
  return j;
}

std::vector<std::pair<std::string, std::string>> optimizer_cells(const Outcome& o, const Evaluation& e) {
  const bool on_front = std::find(o.pareto.begin(), o.pareto.end(), e.index) != o.pareto.end();
  return {{"optimize.round", std::to_string(e.round)},
          {"optimize.ran", e.ran ? "1" : "0"},
          {"optimize.feasible", e.feasible ? "1" : "0"},
          {"optimize.violation", fmt::format("{:.10g}", e.total_violation())},
          {"optimize.pareto", on_front ? "1" : "0"}};
}

}  // namespace dtes::optimize
