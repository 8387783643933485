// dtes optimize, the evaluation side: the problem read, its mission checked at every variable's bounds, and each
// design the solver asks for written into the mission and run as a sweep point (run_point) on all cores.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>

#include "dtes/cli/mission.hpp"
#include "dtes/cli/optimize.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/error.hpp"
#include "dtes/input_wording.hpp"
#include "dtes/io.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/parallel.hpp"
#include "dtes/progress.hpp"
#include "sweep_grid.hpp"

namespace dtes::cli {

using optimize::Evaluation;
using optimize::Variable;
using optimize::VariableKind;

namespace {

// The mission with each variable's value written (integers as JSON integers, so integer fields validate). A pointer
// that cannot be written (through a number, into an array past its end) is that variable's error, in the file's
// words: it was blamed on the first variable's bound, as a "--set" the user never typed.
nlohmann::json with_design(const Optimization& o, const std::vector<double>& design) {
  nlohmann::json doc = o.mission;
  for (std::size_t k = 0; k < o.problem.variables.size(); ++k) {
    const Variable& v = o.problem.variables[k];
    try {
      apply_override(doc, v.pointer + "=" + optimize::design_value(v, design[k]).dump());
    } catch (const InputError& e) {
      throw InputError(o.problem.file, v.path + "/pointer", fmt::format("{} cannot be set in the mission: {}",
                                                                        v.pointer, e.message()));
    }
  }
  return doc;
}

// The mission's own value of each variable in solver coordinates (a choice: its index); NaN when the mission has
// no such field or a value that is not one of the choices.
std::vector<double> mission_design(const Optimization& o) {
  std::vector<double> d;
  for (const Variable& v : o.problem.variables) {
    const nlohmann::json::json_pointer ptr(v.pointer);
    double x = NAN;
    if (o.mission.contains(ptr)) {
      const auto& value = o.mission.at(ptr);
      if (v.kind == VariableKind::choice) {
        const auto it = std::find(v.choices.begin(), v.choices.end(), value);
        if (it != v.choices.end()) x = static_cast<double>(it - v.choices.begin());
      } else if (value.is_number()) {
        x = value.get<double>();
      }
    }
    d.push_back(x);
  }
  return d;
}

// Every variable at each of its bounds (a choice: each value), the others at the mission's own values (or the middle
// of their range): a bound that makes the mission invalid is the optimization file's error, found before any run.
void check_bounds(const Optimization& o, const std::vector<double>& own) {
  const auto& vars = o.problem.variables;
  std::vector<double> base(vars.size());
  for (std::size_t k = 0; k < vars.size(); ++k)
    base[k] = std::isfinite(own[k]) ? std::clamp(own[k], vars[k].min, vars[k].max) : 0.5 * (vars[k].min + vars[k].max);
  // The design in the middle first: a mission invalid there is invalid at every bound, and is blamed on the
  // variable whose pointer the error names (an unknown key, a value of the wrong kind), not on the first bound tried.
  const nlohmann::json middle = with_design(o, base);  // a pointer it cannot write is its variable's error
  try {
    (void)parse_mission(middle, o.problem.mission_file, o.mission_dir);
  } catch (const InputError& e) {
    for (std::size_t k = 0; k < vars.size(); ++k)
      if (e.location().rfind(vars[k].pointer, 0) == 0)
        throw InputError(o.problem.file, vars[k].path + "/pointer",
                         fmt::format("the mission with {} = {} is not valid: {}", vars[k].pointer,
                                     optimize::design_value(vars[k], base[k]).dump(), e.what()));
  }
  for (std::size_t k = 0; k < vars.size(); ++k) {
    std::vector<std::pair<double, std::string>> probes;
    if (vars[k].kind == VariableKind::choice)
      for (std::size_t c = 0; c < vars[k].choices.size(); ++c) probes.emplace_back(c, fmt::format("/values/{}", c));
    else
      probes = {{vars[k].min, "/min"}, {vars[k].max, "/max"}};
    for (const auto& [value, key] : probes) {
      std::vector<double> d = base;
      d[k] = vars[k].kind == VariableKind::integer ? std::round(value) : value;
      const nlohmann::json probe = with_design(o, d);
      try {
        (void)parse_mission(probe, o.problem.mission_file, o.mission_dir);
      } catch (const InputError& e) {
        throw InputError(o.problem.file, vars[k].path + key,
                         fmt::format("the mission with {} = {} is not valid: {}", vars[k].pointer,
                                     optimize::design_value(vars[k], d[k]).dump(), e.what()));
      }
    }
  }
}

// A field both in "set" and a variable has two values: the variable would replace the set one at every design.
void check_sets_not_varied(const optimize::Problem& p) {
  for (std::size_t i = 0; i < p.set.size(); ++i) {
    const std::string ptr = p.set[i].substr(0, p.set[i].find('='));
    for (const Variable& v : p.variables)
      if (v.pointer == ptr)
        throw InputError(p.file, fmt::format("/set/{}", i),
                         fmt::format("{} is also a variable ({}), which would replace the set value at every "
                                     "design: give it one way (a variable's start is its \"start\")",
                                     ptr, v.path));
  }
}

// The results the objectives and constraints read: each design computes only those (issue #24 item 1, #26 item 5).
std::vector<std::string> names_read(const optimize::Problem& p) {
  std::vector<std::string> out;
  for (const auto& o : p.objectives) out.push_back(o.result);
  for (const auto& c : p.constraints) out.push_back(c.result);
  return out;
}

// The problem's "analyses", else those its result names belong to (every one when a name belongs to none: the
// first design's results then say it is misspelt).
std::vector<Analysis> analyses_of(const optimize::Problem& p) {
  std::vector<Analysis> out;
  if (p.analyses.empty()) {
    for (const auto& name : names_read(p)) {
      const auto hit = result_member(name);
      if (!hit) return {};
      if (std::find(out.begin(), out.end(), hit->first) == out.end()) out.push_back(hit->first);
    }
    return out;
  }
  for (std::size_t i = 0; i < p.analyses.size(); ++i) {
    const auto a = analysis_from_name(p.analyses[i]);
    if (!a)
      throw InputError(p.file, fmt::format("/analyses/{}", i),
                       fmt::format("unknown analysis \"{}\" (expected {})", p.analyses[i], analysis_names()));
    out.push_back(*a);
  }
  return out;
}

// Whether an analysis besides the lifetime takes the lifetime's result (survival until re-entry): then the lifetime
// runs whole, as that analysis reads it.
bool lifetime_feeds_another(const Mission& m, const std::vector<Analysis>& analyses) {
  for (Analysis a : analyses)
    if (a != Analysis::lifetime)
      for (Analysis n : descriptor(a).needs(m))
        if (n == Analysis::lifetime) return true;
  return false;
}

// The compliance rules whose verdicts are all the problem reads of the lifetime (/lifetime/compliance/K/verdict, K a
// rule index or *): the lifetime's Monte Carlo may then stop its decays a month past the latest of those limits
// (lifetime::Settings::verdict_censoring_rules, issue #26 item 5). 0 when any lifetime result is read otherwise.
int verdict_rules_read(const optimize::Problem& p) {
  const std::string prefix = "/lifetime/compliance/", suffix = "/verdict";
  int rules = 0;
  for (const auto& name : names_read(p)) {
    const auto hit = result_member(name);
    if (!hit || hit->first != Analysis::lifetime) continue;
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      return 0;
    const std::string k = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (k == "*") rules = lifetime::kComplianceRules;
    else if (k.size() == 1 && k[0] >= '0' && k[0] <= '9') rules = std::max(rules, k[0] - '0' + 1);
    else return 0;
  }
  return std::min(rules, lifetime::kComplianceRules);
}

// Lifetime results of the designs run so far, keyed by the mission as the lifetime reads it: it reads the knots only
// through the severed configurations' cut hazard (lifetime::Outputs::severed), so designs that differ in the knots
// alone share one lifetime run, the same result to the bit (issue #26 item 5). Empty key: not shared.
class LifetimeMemo {
 public:
  std::string key(const nlohmann::json& mission, const Mission& m) const {
    if (!m.lifetime || m.lifetime->outputs.severed) return {};
    nlohmann::json doc = mission;
    const nlohmann::json::json_pointer knots("/tether/knots");
    if (doc.contains(knots)) doc.at(knots) = nullptr;
    return doc.dump();
  }
  std::optional<lifetime::Result> find(const std::string& key) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = results_.find(key);
    return it == results_.end() ? std::nullopt : std::optional<lifetime::Result>(it->second);
  }
  void store(const std::string& key, const lifetime::Result& r) {
    const std::lock_guard<std::mutex> lock(mutex_);
    results_.emplace(key, r);
  }

 private:
  std::mutex mutex_;
  std::map<std::string, lifetime::Result> results_;
};

// One design run as a sweep point, the lifetime's result taken from the memo when a design the lifetime cannot tell
// apart from this one has run (the problem varies the knots, and only this design's analyses read the lifetime).
PointResults run_design(const Mission& m, const nlohmann::json& mission, const std::vector<Analysis>& analyses,
                        bool share_lifetime, LifetimeMemo& memo, const RunContext& ctx) {
  const bool has_lifetime = std::find(analyses.begin(), analyses.end(), Analysis::lifetime) != analyses.end();
  const std::string key = share_lifetime && has_lifetime && !lifetime_feeds_another(m, analyses) ? memo.key(mission, m) : "";
  if (key.empty()) return run_point(m, analyses, ctx);
  std::vector<Analysis> others;
  for (Analysis a : analyses)
    if (a != Analysis::lifetime) others.push_back(a);
  Results r = run_analyses(m, others, ctx);
  if (auto known = memo.find(key)) {
    r.lifetime = std::move(*known);
  } else {
    r.lifetime = run_analyses(m, {Analysis::lifetime}, ctx).lifetime;
    memo.store(key, *r.lifetime);
  }
  return point_results(m, r);
}

// The CSV cell of a design value: the number, or a choice's index when the choice is not a number.
std::string design_cell(const Variable& v, double design) {
  const nlohmann::json j = optimize::design_value(v, design);
  return j.is_number() ? detail::swept_cell(j.get<double>()) : detail::swept_cell(std::round(design));
}

}  // namespace

Optimization run_optimization(const nlohmann::json& doc, const std::string& file, const RunContext& ctx,
                              const optimize::ProgressFn& progress, const std::function<void()>& before_designs) {
  Optimization o;
  o.problem = optimize::parse_problem(doc, file);
  const optimize::Problem& p = o.problem;
  check_sets_not_varied(p);
  o.mission = read_mission_document(p.mission_file);
  for (std::size_t i = 0; i < p.set.size(); ++i) try {
      apply_override(o.mission, p.set[i]);
    } catch (const InputError& e) {
      throw InputError(file, fmt::format("/set/{}", i), wording::in_file_entry(e));
    }
  o.mission_dir = std::filesystem::path(p.mission_file).parent_path().string();
  const std::vector<Analysis> analyses = analyses_of(p);
  try {
    o.mission_name = parse_mission(o.mission, p.mission_file, o.mission_dir).common.name;
  } catch (const InputError& e) {
    throw InputError(file, "/mission", fmt::format("the mission (after \"set\") is not valid: {}", e.what()));
  }
  const std::vector<double> own = mission_design(o);
  check_bounds(o, own);
  if (before_designs) before_designs();

  // Each design computes only what the objectives and constraints read (#24 item 1), its lifetime Monte Carlo
  // censored when they read its verdicts alone, its lifetime shared by designs differing in the knots alone (#26).
  const int verdict_rules = analyses.empty() ? 0 : verdict_rules_read(p);
  const bool share_lifetime = std::any_of(p.variables.begin(), p.variables.end(),
                                          [](const Variable& v) { return v.pointer == "/tether/knots"; });
  LifetimeMemo memo;
  const optimize::Evaluator evaluate = [&](std::vector<Evaluation>& batch) {
    parallel_for(
        batch.size(),
        [&](std::size_t i) {
          Evaluation& e = batch[i];
          try {
            const nlohmann::json mission = with_design(o, e.design);
            Mission m = parse_mission(mission, p.mission_file, o.mission_dir);
            request_outputs(m, {names_read(p), false});
            if (m.lifetime && !lifetime_feeds_another(m, analyses)) m.lifetime->verdict_censoring_rules = verdict_rules;
            PointResults r = run_design(m, mission, analyses, share_lifetime, memo, ctx);
            e.results = std::move(r.results);
            e.cells = std::move(r.cells);
            e.ran = true;
          } catch (const InputError& err) {
            // A design inside the bounds that the mission or an analysis refuses (a combination of values): it is
            // infeasible, and the CSV says so, rather than the end of the search.
            e.ran = false;
            e.error = err.what();
          }
        },
        ctx.threads);
  };
  // The run-time rule every long loop follows (dtes/progress.hpp): the first batch the solver runs (the mission's own
  // design, or NLopt's first starts), timed, against the whole budget, refused before the rest runs.
  const auto started = std::chrono::steady_clock::now();
  std::atomic<bool> timed{false};
  const optimize::ProgressFn guarded = [&](std::size_t more, std::size_t budget) {
    if (more > 0 && !timed.exchange(true)) {
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const unsigned threads = ctx.worker_threads();
      const double per_design = took * static_cast<double>(std::min<std::size_t>(threads, more)) /
                                static_cast<double>(more);
      refuse_beyond_run_time(
          fmt::format("optimize: a budget of {} designs, the first {} took {}", budget, more, describe_duration(took)),
          static_cast<double>(budget), per_design, threads, ctx.run_limit_s,
          wording::pick("lift it with --max-hours H (0: no limit)", "lift it with max_hours=H (0: no limit)") +
              ", or lower the budget (/solver/max_evaluations, or /solver/population and /solver/generations)");
    }
    if (progress) progress(more, budget);
  };
  o.outcome = optimize::solve(p, own, evaluate, guarded, ctx.worker_threads());

  std::vector<detail::Row> rows;
  std::vector<std::string> first{"point"};
  for (const Variable& v : p.variables) first.push_back(v.pointer);
  for (const Evaluation& e : o.outcome.evaluations) {
    detail::Row row{{"point", std::to_string(e.index)}};
    for (std::size_t k = 0; k < p.variables.size(); ++k) row.emplace_back(p.variables[k].pointer, design_cell(p.variables[k], e.design[k]));
    row.insert(row.end(), e.cells.begin(), e.cells.end());
    for (auto& c : optimize::optimizer_cells(o.outcome, e)) row.push_back(std::move(c));
    rows.push_back(std::move(row));
  }
  o.table = detail::assemble(rows, first);
  return o;
}

nlohmann::json design_mission(const Optimization& o, std::size_t evaluation, const std::filesystem::path& out_dir) {
  nlohmann::json doc = with_design(o, o.outcome.evaluations[evaluation].design);
  // Relative file references (a flux table, a space-weather file, a law table) resolve against the mission's
  // directory: rewritten so the file runs from where it is written. Shipped tables named bare stay as they are.
  const std::filesystem::path from = std::filesystem::absolute(o.mission_dir.empty() ? "." : o.mission_dir);
  const std::filesystem::path to = std::filesystem::absolute(out_dir);
  std::function<void(nlohmann::json&, const std::string&)> walk = [&](nlohmann::json& j, const std::string& key) {
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) walk(it.value(), it.key());
    } else if (j.is_array()) {
      for (auto& e : j) walk(e, key);
    } else if (j.is_string() && key.size() >= 4 && key.compare(key.size() - 4, 4, "file") == 0) {
      const std::filesystem::path f(j.get<std::string>());
      if (f.is_relative() && io::path_exists(from / f)) j = std::filesystem::relative(from / f, to).string();
    }
  };
  walk(doc, "");
  return doc;
}

std::string to_csv(const Optimization& o) {
  const optimize::Problem& p = o.problem;
  std::string out = fmt::format("# dtes-optimize/1 algorithm={} evaluations={} seed={}\n", p.solver.algorithm,
                                o.outcome.evaluations.size(), p.solver.seed);
  for (const Variable& v : p.variables) {
    std::string choices;
    for (std::size_t c = 0; c < v.choices.size(); ++c) choices += fmt::format("{}{}={}", c ? " " : "", c, v.choices[c].dump());
    out += fmt::format("# variable {} {}\n", v.pointer,
                       v.kind == VariableKind::choice ? "choice (index) " + choices
                                                      : fmt::format("{} [{:.10g}, {:.10g}]", v.kind == VariableKind::integer
                                                                                              ? "integer" : "continuous",
                                                                    v.min, v.max));
  }
  SweepTable t = o.table;
  t.fingerprint.clear();  // no sweep header line: this is not a grid (dtes merge refuses it)
  return out + cli::to_csv(t);
}

}  // namespace dtes::cli
