// The report's "Design optimization" section: the problem, the solver and why it stopped, the answer against the
// mission's own design, the constraints' margins (binding ones and the optimum's sensitivity to them), the
// convergence history and, for two objectives, the Pareto front.
#include <fmt/format.h>

#include <cmath>

#include "dtes/optimize/optimize.hpp"
#include "session.hpp"

namespace dtes::optimize {

using report::num;

namespace {

std::string value_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return num(v.get<double>(), 5);
  return v.dump();
}

std::string variable_text(const Variable& v) {
  switch (v.kind) {
    case VariableKind::continuous:
      return fmt::format("continuous in [{}, {}]{}", num(v.min), num(v.max), v.log_scale ? " (log scale)" : "");
    case VariableKind::integer: return fmt::format("integer in [{}, {}]", num(v.min, 12), num(v.max, 12));
    case VariableKind::choice: {
      std::string list;
      for (const auto& c : v.choices) list += (list.empty() ? "" : ", ") + value_text(c);
      return "one of " + list;
    }
  }
  return "";
}

std::string sense_text(const Objective& o) { return (o.sense == Sense::minimize ? "minimize " : "maximize ") + o.result; }

void problem_paragraphs(report::Section& s, const Problem& p, const Outcome& o) {
  std::string goals;
  for (const auto& ob : p.objectives) goals += (goals.empty() ? "" : " and ") + sense_text(ob);
  std::string cons;
  for (const auto& c : p.constraints) cons += (cons.empty() ? "" : "; ") + c.describe();
  std::size_t feasible = 0, failed = 0;
  for (const auto& e : o.evaluations) {
    feasible += e.feasible;
    failed += !e.ran;
  }
  s.paragraph(fmt::format("Goal: {}{}. Every design is the mission `{}` with the variables below written in, validated "
                          "and run through the analyses exactly as a sweep point; the objectives and constraints are "
                          "read from the analyses' results.", goals,
                          cons.empty() ? "" : fmt::format(", subject to {}", cons), p.mission_file));
  s.paragraph(fmt::format("Solver: {}. Stopped: {}. {} run ({} feasible{}).", o.solver_description, o.stop_reason,
                          report::count_of(static_cast<long long>(o.evaluations.size()), "design"), feasible,
                          failed ? fmt::format(", {} not runnable", failed) : std::string()));
  if (o.budget_exhausted)
    s.paragraph("**The solver stopped on its evaluation budget**: it had not converged; the answer below is the best "
                "feasible design it found, not a converged optimum.");
}

void answer_table(report::Section& s, const Problem& p, const Outcome& o, std::size_t at, const char* what) {
  const Evaluation& e = o.evaluations[at];
  const Evaluation* base = o.baseline ? &o.evaluations[*o.baseline] : nullptr;
  report::Table t;
  t.caption = fmt::format("{} (evaluation {}) against the mission's own design", what, at);
  t.header = {"quantity", "kind", "mission", what};
  for (std::size_t k = 0; k < p.variables.size(); ++k)
    t.rows.push_back({"`" + p.variables[k].pointer + "`", variable_text(p.variables[k]),
                      base ? value_text(design_value(p.variables[k], base->design[k])) : "outside the bounds",
                      value_text(design_value(p.variables[k], e.design[k]))});
  for (std::size_t k = 0; k < p.objectives.size(); ++k)
    t.rows.push_back({"`" + p.objectives[k].result + "`", "objective",
                      base && std::isfinite(base->objectives[k]) ? num(base->objectives[k], 5) : "—",
                      num(e.objectives[k], 5)});
  s.table(std::move(t));
}

void constraint_table(report::Section& s, const Problem& p, const Outcome& o) {
  if (o.constraints.empty()) return;
  report::Table t;
  t.caption = "Constraints at the answer: margin = how far inside the bound (binding: within 1 % of its scale); "
              "sensitivity = the best objective with the bound relaxed by 1 % (a short re-optimization)";
  t.header = {"constraint", "value", "margin", "binding", "relaxed bound → best objective"};
  for (const auto& c : o.constraints)
    t.rows.push_back({c.description, std::isfinite(c.value) ? num(c.value, 5) : "no value",
                      fmt::format("{} ({} %)", num(c.margin, 3), num(100 * c.relative_margin, 3)),
                      c.met ? (c.binding ? "**yes**" : "no") : "**violated**",
                      std::isfinite(c.relaxed_objective)
                          ? fmt::format("{} → {}", num(c.relaxed_bound, 5), num(c.relaxed_objective, 5))
                          : "—"});
  (void)p;
  s.table(std::move(t));
}

report::Figure convergence_figure(const Problem& p, const Outcome& o) {
  report::Figure f;
  f.id = "optimize_convergence";
  f.title = "Convergence: best feasible objective so far";
  f.x_label = "designs evaluated";
  f.y_label = p.objectives.size() == 1 ? p.objectives[0].result : "best objective (each)";
  for (std::size_t k = 0; k < p.objectives.size(); ++k) {
    report::Series s{sense_text(p.objectives[k]), {}, {}};
    for (std::size_t i = 0; i < o.history_evaluations.size(); ++i) {
      s.x.push_back(static_cast<double>(o.history_evaluations[i]));
      s.y.push_back(o.history_best[k][i]);
    }
    f.series.push_back(std::move(s));
  }
  if (o.baseline && p.objectives.size() == 1 && std::isfinite(o.evaluations[*o.baseline].objectives[0]))
    f.markers.push_back({report::Marker::Axis::y, o.evaluations[*o.baseline].objectives[0], "mission's own design"});
  f.caption = p.objectives.size() == 1
                  ? "The best feasible value after each design (NaN until the first feasible one); flat tails are "
                    "the solver refining or stopping."
                  : "After each generation, the best feasible value of each objective over all designs so far.";
  return f;
}

report::Figure pareto_figure(const Problem& p, const Outcome& o) {
  report::Figure f;
  f.id = "optimize_pareto";
  f.title = "Pareto front";
  f.x_label = p.objectives[0].result;
  f.y_label = p.objectives[1].result;
  report::Series infeasible{"infeasible designs", {}, {}, true, true}, feasible{"feasible designs", {}, {}, true};
  for (const auto& e : o.evaluations) {
    if (!e.ran || !std::isfinite(e.objectives[0]) || !std::isfinite(e.objectives[1])) continue;
    auto& s = e.feasible ? feasible : infeasible;
    s.x.push_back(e.objectives[0]);
    s.y.push_back(e.objectives[1]);
  }
  report::Series front{"Pareto front", {}, {}, false};
  for (std::size_t i : o.pareto) {
    front.x.push_back(o.evaluations[i].objectives[0]);
    front.y.push_back(o.evaluations[i].objectives[1]);
  }
  auto single = [&](const char* name, std::size_t i) {
    return report::Series{name, {o.evaluations[i].objectives[0]}, {o.evaluations[i].objectives[1]}, true};
  };
  if (!infeasible.x.empty()) f.series.push_back(std::move(infeasible));
  f.series.push_back(std::move(feasible));
  f.series.push_back(std::move(front));
  if (o.baseline && o.evaluations[*o.baseline].ran) f.series.push_back(single("mission's own design", *o.baseline));
  if (o.chosen) f.series.push_back(single("chosen design (knee)", *o.chosen));
  f.caption = "Every design run (infeasible ones in grey), the non-dominated feasible designs joined, the mission's "
              "own design and the chosen design (the front's knee: nearest the utopia point with both objectives "
              "scaled to the front's range).";
  return f;
}

}  // namespace

void add_report_section(report::Document& doc, const Problem& p, const Outcome& o) {
  auto& s = doc.add_section("Design optimization");
  problem_paragraphs(s, p, o);
  if (p.objectives.size() == 1 && o.best) {
    answer_table(s, p, o, *o.best, "best design");
  } else if (p.objectives.size() == 2 && o.chosen) {
    s.paragraph(fmt::format("{} on the Pareto front (the CSV marks them, optimize.pareto = 1; the mission files of "
                            "the set are in pareto/).", report::count_of(static_cast<long long>(o.pareto.size()),
                                                                          "design")));
    answer_table(s, p, o, *o.chosen, "chosen design");
  } else {
    s.paragraph(fmt::format("**No feasible design found.** {}", no_feasible_design_text(o)));
  }
  constraint_table(s, p, o);
  s.figure(convergence_figure(p, o));
  if (p.objectives.size() == 2) s.figure(pareto_figure(p, o));
  s.note("Design optimization (MODEL.md §17): a local solver (NLopt LN_*) finds a local optimum near its start; a "
         "global one (GN_*, NSGA-II, MOEA/D) searches the whole box but within its budget gives no guarantee either. "
         "Neither proves the true optimum: rerun with other starts or seeds, or check with a sweep around the answer.");
}

}  // namespace dtes::optimize
