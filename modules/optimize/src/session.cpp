// The evaluation log every solver writes through, and what is read off it: the best design, the Pareto set, the
// constraint margins and the convergence history.
#include "session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dtes::optimize::detail {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kBindingFraction = 0.01;  // a met constraint within 1 % of its bound's scale is active
}  // namespace

std::vector<double> Session::snap(std::vector<double> d) const {
  for (std::size_t k = 0; k < d.size() && k < p_.variables.size(); ++k) {
    const Variable& v = p_.variables[k];
    if (v.kind != VariableKind::continuous) d[k] = std::round(d[k]);
    d[k] = std::clamp(d[k], v.min, v.max);
  }
  return d;
}

std::vector<std::size_t> Session::run(const std::vector<std::vector<double>>& designs, std::size_t round) {
  std::vector<std::size_t> index(designs.size());
  std::vector<Evaluation> fresh;
  std::map<std::vector<double>, std::size_t> pending;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    std::vector<double> d = snap(designs[i]);
    if (auto it = seen_.find(d); it != seen_.end()) { index[i] = it->second; continue; }
    if (auto it = pending.find(d); it != pending.end()) { index[i] = it->second; continue; }
    Evaluation e;
    e.index = log_.size() + fresh.size();
    e.round = round;
    e.design = d;
    index[i] = e.index;
    pending.emplace(std::move(d), e.index);
    fresh.push_back(std::move(e));
  }
  if (log_.size() + fresh.size() > budget_) throw BudgetReached{};
  if (fresh.empty()) return index;
  evaluate_(fresh);
  const bool first = log_.empty();
  for (auto& e : fresh) {
    score(p_, e);
    if (first && e.index == 0) check_result_names(p_, e);
  }
  for (auto& [d, i] : pending) seen_.emplace(d, i);
  const std::size_t more = fresh.size();
  for (auto& e : fresh) log_.push_back(std::move(e));
  if (progress_) progress_(more, total_);
  return index;
}

double to_unit(const Variable& v, double value) {
  if (v.log_scale) return std::log(value / v.min) / std::log(v.max / v.min);
  return (value - v.min) / (v.max - v.min);
}

double from_unit(const Variable& v, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (v.log_scale) return v.min * std::pow(v.max / v.min, u);
  return v.min + u * (v.max - v.min);
}

double signed_objective(const Problem& p, const Evaluation& e, std::size_t k) {
  return p.objectives[k].sense == Sense::maximize ? -e.objectives[k] : e.objectives[k];
}

bool dominates(const Problem& p, const Evaluation& a, const Evaluation& b) {
  bool better = false;
  for (std::size_t k = 0; k < p.objectives.size(); ++k) {
    const double fa = signed_objective(p, a, k), fb = signed_objective(p, b, k);
    if (fa > fb) return false;
    better = better || fa < fb;
  }
  return better;
}

void pick_best(const Problem& p, Outcome& o) {
  for (const auto& e : o.evaluations) {
    if (e.feasible && (!o.best || signed_objective(p, e, 0) < signed_objective(p, o.evaluations[*o.best], 0)))
      o.best = e.index;
    if (e.ran && (!o.closest || e.total_violation() < o.evaluations[*o.closest].total_violation())) o.closest = e.index;
  }
  if (o.best || !o.closest) return;
  // No feasible design: the constraint farthest from being met at the least violating one, with its shortfall.
  const Evaluation& c = o.evaluations[*o.closest];
  if (c.total_violation() == 0) {  // infeasible only because an objective has no value (null) at every design
    for (std::size_t k = 0; k < c.objectives.size() && o.objective_without_value.empty(); ++k)
      if (!std::isfinite(c.objectives[k])) o.objective_without_value = p.objectives[k].result;
    return;
  }
  std::size_t worst = 0;
  for (std::size_t k = 1; k < c.violations.size(); ++k)
    if (c.violations[k] > c.violations[worst]) worst = k;
  if (!c.violations.empty()) {
    const Constraint& con = p.constraints[worst];
    o.closest_constraint =
        con.relation == Relation::equals
            ? fmt::format("{} (met by {:.3g} % of its values)", con.describe(), 100 * c.constraint_values[worst])
            : fmt::format("{} (value {:.6g}, short by {:.3g} % of the bound)", con.describe(),
                          c.constraint_values[worst], 100 * c.violations[worst]);
  }
}

void pick_pareto(const Problem& p, Outcome& o) {
  std::vector<std::size_t> feasible;
  for (const auto& e : o.evaluations)
    if (e.feasible) feasible.push_back(e.index);
  for (std::size_t i : feasible) {
    bool dominated = false;
    for (std::size_t j : feasible)
      if (j != i && dominates(p, o.evaluations[j], o.evaluations[i])) { dominated = true; break; }
    if (!dominated) o.pareto.push_back(i);
  }
  std::stable_sort(o.pareto.begin(), o.pareto.end(), [&](std::size_t a, std::size_t b) {
    return o.evaluations[a].objectives[0] < o.evaluations[b].objectives[0];
  });
  if (o.pareto.empty()) {
    pick_best(p, o);  // for the closest design and constraint
    o.best.reset();
    return;
  }
  // The knee: nearest the utopia point with each objective scaled to [0, 1] over the front.
  std::vector<double> lo(p.objectives.size(), INFINITY), hi(p.objectives.size(), -INFINITY);
  for (std::size_t i : o.pareto)
    for (std::size_t k = 0; k < p.objectives.size(); ++k) {
      lo[k] = std::min(lo[k], signed_objective(p, o.evaluations[i], k));
      hi[k] = std::max(hi[k], signed_objective(p, o.evaluations[i], k));
    }
  double best = INFINITY;
  for (std::size_t i : o.pareto) {
    double d2 = 0;
    for (std::size_t k = 0; k < p.objectives.size(); ++k) {
      const double span = hi[k] - lo[k];
      const double u = span > 0 ? (signed_objective(p, o.evaluations[i], k) - lo[k]) / span : 0.0;
      d2 += u * u;
    }
    if (d2 < best) { best = d2; o.chosen = i; }
  }
}

void report_constraints(const Problem& p, Outcome& o) {
  const std::optional<std::size_t> at = o.best ? o.best : o.chosen ? o.chosen : o.closest;
  o.constraints.clear();
  if (!at) return;
  const Evaluation& e = o.evaluations[*at];
  for (std::size_t k = 0; k < p.constraints.size(); ++k) {
    const Constraint& c = p.constraints[k];
    ConstraintReport r;
    r.description = c.describe();
    r.value = e.constraint_values[k];
    r.met = e.violations[k] == 0;
    if (c.relation == Relation::equals) {
      r.margin = r.value - 1.0;
      r.relative_margin = r.margin;
    } else {
      r.margin = c.relation == Relation::at_least ? r.value - c.bound : c.bound - r.value;
      r.relative_margin = r.margin / (c.bound != 0 ? std::abs(c.bound) : 1.0);
      r.binding = r.met && r.relative_margin <= kBindingFraction;
    }
    o.constraints.push_back(r);
  }
}

void fill_history(const Problem& p, Outcome& o, bool by_round) {
  const std::size_t n = p.objectives.size();
  o.history_best.assign(n, {});
  o.history_evaluations.clear();
  std::vector<double> best(n, kNaN);
  for (std::size_t i = 0; i < o.evaluations.size(); ++i) {
    const Evaluation& e = o.evaluations[i];
    if (e.feasible)
      for (std::size_t k = 0; k < n; ++k) {
        const double f = signed_objective(p, e, k);
        const double b = p.objectives[k].sense == Sense::maximize ? -best[k] : best[k];
        if (!std::isfinite(best[k]) || f < b) best[k] = e.objectives[k];
      }
    const bool round_ends = i + 1 == o.evaluations.size() || o.evaluations[i + 1].round != e.round;
    if (!by_round || round_ends) {
      o.history_evaluations.push_back(i + 1);
      for (std::size_t k = 0; k < n; ++k) o.history_best[k].push_back(best[k]);
    }
  }
}

}  // namespace dtes::optimize::detail

namespace dtes::optimize {

std::string no_feasible_design_text(const Outcome& o) {
  if (!o.closest) return "No design could be run.";
  if (!o.objective_without_value.empty())
    return fmt::format("Every constraint is met at evaluation {}, but the objective {} has no value (null) at any "
                       "design run, so none can be ranked.", *o.closest, o.objective_without_value);
  return fmt::format("Closest: evaluation {}, where the constraint farthest from being met is {}.", *o.closest,
                     o.closest_constraint);
}

}  // namespace dtes::optimize
