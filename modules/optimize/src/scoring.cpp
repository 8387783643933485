// Objectives and constraints read from an evaluation's results document (never recomputed here), and the design
// values written into the mission.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/error.hpp"
#include "dtes/optimize/optimize.hpp"
#include "session.hpp"

namespace dtes::optimize {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at; (at = s.find(sep, from)) != std::string::npos; from = at + 1) out.push_back(s.substr(from, at - from));
  out.push_back(s.substr(from));
  return out;
}

// JSON pointer tokens unescaped (~1 → /, ~0 → ~).
std::string unescape(std::string t) {
  for (std::size_t at; (at = t.find("~1")) != std::string::npos;) t.replace(at, 2, "/");
  for (std::size_t at; (at = t.find("~0")) != std::string::npos;) t.replace(at, 2, "~");
  return t;
}

void collect(const nlohmann::json& j, const std::vector<std::string>& tokens, std::size_t k,
             std::vector<const nlohmann::json*>& out) {
  if (k == tokens.size()) { out.push_back(&j); return; }
  const std::string& t = tokens[k];
  if (j.is_array()) {
    if (t == "*") {
      for (const auto& e : j) collect(e, tokens, k + 1, out);
      return;
    }
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) return;
    const std::size_t i = std::stoul(t);
    if (i < j.size()) collect(j[i], tokens, k + 1, out);
  } else if (j.is_object()) {
    if (auto it = j.find(t); it != j.end()) collect(*it, tokens, k + 1, out);
  }
}

}  // namespace

namespace detail {
// Every value a result name designates: a sweep column ("a.b.c": the nested members a, b, c) or a JSON pointer
// ("/a/0/b", "/a/*/b": every element of the array a). Empty when the results have no such member.
std::vector<const nlohmann::json*> result_values(const nlohmann::json& results, const std::string& name) {
  std::vector<std::string> tokens;
  if (!name.empty() && name[0] == '/') {
    for (auto& t : split(name.substr(1), '/')) tokens.push_back(unescape(t));
  } else {
    tokens = split(name, '.');
  }
  std::vector<const nlohmann::json*> out;
  collect(results, tokens, 0, out);
  return out;
}
}  // namespace detail

using detail::result_values;

double Evaluation::total_violation() const {
  double v = 0;
  for (double x : violations) v += x;
  return v;
}

nlohmann::json design_value(const Variable& v, double design) {
  switch (v.kind) {
    case VariableKind::continuous: return design;
    case VariableKind::integer: return static_cast<long long>(std::llround(design));
    case VariableKind::choice: {
      const auto i = static_cast<std::size_t>(std::clamp<long long>(std::llround(design), 0,
                                                                    static_cast<long long>(v.choices.size()) - 1));
      return v.choices[i];
    }
  }
  return nullptr;
}

namespace {

// A numeric result: every value it designates as a number (booleans 1/0); NaN entries for null or text.
std::vector<double> numbers(const nlohmann::json& results, const std::string& name) {
  std::vector<double> out;
  for (const auto* v : result_values(results, name)) {
    if (v->is_boolean()) out.push_back(v->get<bool>() ? 1.0 : 0.0);
    else if (v->is_number()) out.push_back(v->get<double>());
    else out.push_back(kNaN);
  }
  return out;
}

// The constraint's value (the worst over the values it designates) and its violation relative to the bound.
std::pair<double, double> constraint_state(const Constraint& c, const nlohmann::json& results) {
  if (c.relation == Relation::equals) {
    const auto values = result_values(results, c.result);
    if (values.empty()) return {0.0, 1.0};
    std::size_t matching = 0;
    for (const auto* v : values) matching += v->is_string() && v->get<std::string>() == c.text;
    const double fraction = static_cast<double>(matching) / static_cast<double>(values.size());
    return {fraction, 1.0 - fraction};
  }
  const auto values = numbers(results, c.result);
  if (values.empty()) return {kNaN, 1.0};
  double worst = c.relation == Relation::at_least ? INFINITY : -INFINITY;
  for (double v : values) {
    if (!std::isfinite(v)) return {kNaN, 1.0};
    worst = c.relation == Relation::at_least ? std::min(worst, v) : std::max(worst, v);
  }
  // Relative to the bound, so constraints of different units add up; a zero bound is its own unit.
  const double scale = c.bound != 0 ? std::abs(c.bound) : 1.0;
  const double shortfall = c.relation == Relation::at_least ? c.bound - worst : worst - c.bound;
  return {worst, std::max(0.0, shortfall) / scale};
}

}  // namespace

void score(const Problem& p, Evaluation& e) {
  e.objectives.assign(p.objectives.size(), kNaN);
  e.constraint_values.assign(p.constraints.size(), kNaN);
  e.violations.assign(p.constraints.size(), 1.0);
  e.feasible = false;
  if (!e.ran) return;
  bool objectives_known = true;
  for (std::size_t k = 0; k < p.objectives.size(); ++k) {
    const auto v = numbers(e.results, p.objectives[k].result);
    // One number per objective: a result that designates several (a * pointer) has no single value to optimize.
    e.objectives[k] = v.size() == 1 ? v[0] : kNaN;
    objectives_known = objectives_known && std::isfinite(e.objectives[k]);
  }
  for (std::size_t k = 0; k < p.constraints.size(); ++k)
    std::tie(e.constraint_values[k], e.violations[k]) = constraint_state(p.constraints[k], e.results);
  e.feasible = objectives_known && e.total_violation() == 0;
}

namespace detail {
// A result name the mission's analyses do not produce at all: checked once on the first design that ran, so a
// misspelt name fails at once instead of making every design infeasible.
void check_result_names(const Problem& p, const Evaluation& e) {
  if (!e.ran) return;
  auto check = [&](const std::string& name, const std::string& path) {
    if (result_values(e.results, name).empty())
      throw InputError(p.file, path, fmt::format("\"{}\" is not a result of the analyses run (they give the sweep "
                                                 "CSV's columns, e.g. survivability.per_period.mission_survival; run the "
                                                 "mission with --json to see them)", name));
  };
  for (const auto& o : p.objectives) check(o.result, o.path + (o.sense == Sense::minimize ? "/minimize" : "/maximize"));
  for (const auto& c : p.constraints) check(c.result, c.path + "/result");
  // A name that designates a whole object or array (a section, a table), several values for one objective, or text
  // for an objective has no number to compare: every design would be infeasible, and the run would end "no feasible
  // design" with exit 0.
  auto leaf = [&](const std::vector<const nlohmann::json*>& values, const std::string& name, const std::string& path) {
    for (const nlohmann::json* v : values)
      if (v->is_object() || v->is_array())
        throw InputError(p.file, path, fmt::format("\"{}\" is {}, not a single value: name one of its members "
                                                   "(run the mission with --json to see them)", name,
                                                   v->is_object() ? "an object" : "an array"));
  };
  for (const auto& o : p.objectives) {
    const std::string path = o.path + (o.sense == Sense::minimize ? "/minimize" : "/maximize");
    const auto values = result_values(e.results, o.result);
    leaf(values, o.result, path);
    if (values.size() > 1)
      throw InputError(p.file, path, fmt::format("\"{}\" designates {} values, an objective one number: name one "
                                                 "element instead of *", o.result, values.size()));
    if (values[0]->is_string())
      throw InputError(p.file, path, fmt::format("\"{}\" is text ({}), not a number to {}", o.result,
                                                 values[0]->dump(), o.sense == Sense::minimize ? "minimize" : "maximize"));
  }
  for (const auto& c : p.constraints) leaf(result_values(e.results, c.result), c.result, c.path + "/result");
  // `equals` compares text (a verdict), the bounds numbers: a constraint of the other kind could never be met, and
  // would make every design infeasible without saying why.
  for (const auto& c : p.constraints)
    for (const nlohmann::json* v : result_values(e.results, c.result)) {
      if (v->is_null()) continue;  // a value the analysis left out for this design
      const bool text = v->is_string();
      if (c.relation == Relation::equals && !text)
        throw InputError(p.file, c.path + "/equals",
                         fmt::format("\"{}\" is a number ({}), not a verdict: bound it with \"at_least\" or "
                                     "\"at_most\"", c.result, v->dump()));
      if (c.relation != Relation::equals && text)
        throw InputError(p.file, c.path + (c.relation == Relation::at_least ? "/at_least" : "/at_most"),
                         fmt::format("\"{}\" is text ({}), not a number: compare it with \"equals\"", c.result,
                                     v->dump()));
    }
}
}  // namespace detail

}  // namespace dtes::optimize
