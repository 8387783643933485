// Two objectives: pagmo2 (Biscani & Izzo, "A parallel global multiobjective framework for optimization: pagmo",
// JOSS 5(53) 2338, 2020): NSGA-II (Deb et al. 2002) or MOEA/D (Zhang & Li 2007). The decision vector puts the
// continuous variables first (unit cube) and the integer and choice variables last, as pagmo's integer part: NSGA-II
// crosses and mutates those as integers. NSGA-II evaluates each generation's offspring as one batch (pagmo's
// member_bfe → our batch_fitness → the Evaluator on every thread); MOEA/D asks for one design at a time.
// Constraints: NSGA-II and MOEA/D in pagmo take none, so an infeasible design's objectives are both set above every
// feasible value, growing with its violation (feasible designs dominate infeasible ones, and among infeasible ones
// the less violating dominate).
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "dtes/error.hpp"
#include "solvers.hpp"

namespace dtes::optimize::detail {

namespace {

constexpr double kInfeasible = 1e10;  // every feasible objective value must be smaller in magnitude (stated)

struct Shared {
  Session* session = nullptr;
  std::vector<std::size_t> order;  // pagmo component i is variable order[i]
  std::size_t continuous = 0;
  std::size_t batches = 0;         // batch calls so far: the generation of the next one
};

class DesignProblem {
 public:
  DesignProblem() = default;
  explicit DesignProblem(std::shared_ptr<Shared> s) : s_(std::move(s)) {}

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return batch_fitness(x); }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& xs) const {
    const Problem& p = s_->session->problem();
    const std::size_t n = p.variables.size();
    std::vector<std::vector<double>> designs;
    for (std::size_t b = 0; b + n <= xs.size(); b += n) {
      std::vector<double> d(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Variable& v = p.variables[s_->order[i]];
        d[s_->order[i]] = i < s_->continuous ? from_unit(v, xs[b + i]) : xs[b + i];
      }
      designs.push_back(std::move(d));
    }
    const auto index = s_->session->run(designs, s_->batches++);
    pagmo::vector_double f;
    for (std::size_t i : index) {
      const Evaluation& e = s_->session->log()[i];
      for (std::size_t k = 0; k < 2; ++k) {
        if (!e.ran || !std::isfinite(e.objectives[k])) f.push_back(kInfeasible * 1e4);
        else if (!e.feasible) f.push_back(kInfeasible * (2.0 + std::min(e.total_violation(), 1e3)));
        else f.push_back(signed_objective(p, e, k));
      }
    }
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Problem& p = s_->session->problem();
    pagmo::vector_double lo, hi;
    for (std::size_t i = 0; i < s_->order.size(); ++i) {
      const Variable& v = p.variables[s_->order[i]];
      lo.push_back(i < s_->continuous ? 0.0 : v.min);
      hi.push_back(i < s_->continuous ? 1.0 : v.max);
    }
    return {lo, hi};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  pagmo::vector_double::size_type get_nix() const { return s_->order.size() - s_->continuous; }
  std::string get_name() const { return "DTES design problem"; }

 private:
  std::shared_ptr<Shared> s_;
};

}  // namespace

Outcome solve_pagmo(const Problem& p, const std::vector<double>& baseline, const Evaluator& ev,
                    const ProgressFn& progress) {
  const Solver& s = p.solver;
  const auto pop = static_cast<std::size_t>(s.population);
  const std::size_t budget = pop * (static_cast<std::size_t>(s.generations) + 1) + 1;
  Session session(p, ev, budget, progress, budget);
  auto shared = std::make_shared<Shared>();
  shared->session = &session;
  for (std::size_t k = 0; k < p.variables.size(); ++k)
    if (p.variables[k].kind == VariableKind::continuous) shared->order.push_back(k);
  shared->continuous = shared->order.size();
  for (std::size_t k = 0; k < p.variables.size(); ++k)
    if (p.variables[k].kind != VariableKind::continuous) shared->order.push_back(k);
  Outcome o;
  const bool baseline_known = std::all_of(baseline.begin(), baseline.end(), [](double b) { return std::isfinite(b); });
  if (baseline_known) {
    (void)session.run({baseline}, 0);
    shared->batches = 1;
    if (session.log()[0].design == baseline) o.baseline = 0;
  }
  try {
    pagmo::problem prob{DesignProblem(shared)};
    const auto seed = static_cast<unsigned>(s.seed);
    if (s.algorithm == "nsga2") {
      pagmo::population population(prob, pagmo::bfe{pagmo::member_bfe{}}, pop, seed);
      pagmo::nsga2 algo(static_cast<unsigned>(s.generations), 0.95, 10., 1.0 / static_cast<double>(p.variables.size()),
                        50., seed);
      algo.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
      (void)pagmo::algorithm{algo}.evolve(population);
    } else {
      pagmo::population population(prob, pop, seed);
      pagmo::moead algo(static_cast<unsigned>(s.generations), "grid", "tchebycheff", kMoeadNeighbours, 1.0, 0.5, 20.,
                        0.9, 2, true, seed);
      (void)pagmo::algorithm{algo}.evolve(population);
    }
  } catch (const BudgetReached&) {
    o.budget_exhausted = true;
  } catch (const std::invalid_argument& e) {
    // pagmo's own refusals (e.g. a population too small for its weights; MOEA/D takes integer variables, rounded as
    // every design is by Session::snap).
    throw InputError(p.file, "/solver", fmt::format("pagmo refused the problem: {}", e.what()));
  }
  o.evaluations = std::move(session.log());
  o.stop_reason = o.budget_exhausted ? fmt::format("the evaluation budget ({} designs) was used up", budget)
                                     : fmt::format("{} generations done", s.generations);
  o.solver_description = fmt::format(
      "pagmo2 {} ({} individuals × {} generations, seed {}{}); {} integer/choice variable{} in pagmo's integer part; "
      "infeasible designs penalized above every feasible one", s.algorithm == "nsga2" ? "NSGA-II" : "MOEA/D", pop,
      s.generations, s.seed,
      s.algorithm == "nsga2" ? fmt::format(", crossover 0.95 (η_c 10), mutation 1/{} (η_m 50)", p.variables.size())
                             : ", Tchebycheff decomposition, grid weights, 20 neighbours",
      shared->order.size() - shared->continuous, shared->order.size() - shared->continuous == 1 ? "" : "s");
  pick_pareto(p, o);
  report_constraints(p, o);
  fill_history(p, o, true);
  return o;
}

}  // namespace dtes::optimize::detail
