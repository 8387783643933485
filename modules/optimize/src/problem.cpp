// Reading an optimization file (dtes-optimize/1): every field checked, errors naming the file and JSON path.
#include "dtes/optimize/problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/renamed_results.hpp"
#include "dtes/study_mission.hpp"

namespace dtes::optimize {

namespace {

constexpr long long kMaxEvaluations = 10'000'000;
constexpr double kMaxWhole = 9007199254740992.0;  // 2^53: every whole number up to it is a double

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

// A result name: a sweep column ("survivability.per_period.mission_survival") or a JSON pointer into the results.
std::string result_name(JsonObject& o, const char* key, const Doc& doc) {
  const std::string r = o.string(key, doc);
  if (r.empty() || r.find_first_of(" ,\"\n") != std::string::npos)
    throw InputError::at_pointer(o.path_of(key),
                                 fmt::format("\"{}\" is not a result name (a sweep column such as "
                                             "survivability.per_period.mission_survival, or a JSON pointer into the "
                                             "results such as /lifetime/compliance/*/verdict)",
                                             r));
  if (const auto renamed = renamed_result(r))
    throw InputError::at_pointer(o.path_of(key), renamed_result_message(r, *renamed));
  return r;
}

Variable parse_variable(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw InputError::at_pointer(path, "expected an object {\"pointer\", \"kind\", …}");
  JsonObject o(j, path);
  Variable v;
  v.path = path;
  v.pointer = o.string("pointer", Doc{"the mission field the variable sets (a JSON pointer: \"/tether/knots\")"});
  if (v.pointer.empty() || !is_json_pointer(v.pointer))
    throw InputError::at_pointer(o.path_of("pointer"), "expected a JSON pointer into the mission (\"/tether/knots\")");
  const std::string kind = o.choice("kind", {"continuous", "integer", "choice"},
                                     Doc{"integers: strands, knots; choice: a material name, a law kind, a list of "
                                         "numbers"});
  if (kind == "choice") {
    v.kind = VariableKind::choice;
    const nlohmann::json& values = o.raw("values", Doc{"a choice's values", "", "an array of ≥ 2 distinct strings or numbers"});
    if (!values.is_array() || values.size() < 2)
      throw InputError::at_pointer(o.path_of("values"), "expected an array of at least 2 values to choose among");
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i].is_string() && !values[i].is_number())
        throw InputError::at_pointer(fmt::format("{}/{}", o.path_of("values"), i), "expected a string or a number");
      if (std::count(values.begin(), values.end(), values[i]) > 1)
        throw InputError::at_pointer(fmt::format("{}/{}", o.path_of("values"), i), "given twice");
      v.choices.push_back(values[i]);
    }
    v.min = 0;
    v.max = static_cast<double>(v.choices.size() - 1);
  } else {
    v.kind = kind == "integer" ? VariableKind::integer : VariableKind::continuous;
    v.min = o.number("min", Doc{"inclusive lower bound (whole for an integer)"});
    v.max = o.number("max", Bound::greater_than(v.min), Doc{"inclusive upper bound (whole for an integer)"});
    if (v.kind == VariableKind::integer && (v.min != std::floor(v.min) || v.max != std::floor(v.max)))
      throw InputError::at_pointer(o.path_of(v.min != std::floor(v.min) ? "min" : "max"),
                                   "an integer variable needs whole bounds");
    // An integer design is written into the mission as a 64-bit integer: beyond 2^53 the solver's doubles no longer
    // hold every whole number, and beyond 2^63 the conversion has no value (1e20 reached the mission as -2^63).
    if (v.kind == VariableKind::integer)
      for (const auto& [key, b] : {std::pair{"min", v.min}, std::pair{"max", v.max}})
        if (std::abs(b) > kMaxWhole)
          throw InputError::at_pointer(o.path_of(key), fmt::format("an integer variable's bounds must lie in [-2^53, "
                                                                 "2^53] ({:.0f}), got {:g}", kMaxWhole, b));
    const std::string scale = o.choice_or("scale", {"linear", "log"}, "linear",
                                            Doc{"continuous only: `log`: the solver moves in log(value) (bounds "
                                                "spanning decades)"});
    v.log_scale = scale == "log";
    if (v.log_scale && (v.kind != VariableKind::continuous || v.min <= 0))
      throw InputError::at_pointer(o.path_of("scale"), "log scale needs a continuous variable with min > 0");
    if (o.has("start")) v.start = o.number("start", Bound::in_closed(v.min, v.max),
                                                   Doc{"the first design of the (first) local start", "the mission's own value"});
    if (v.start && v.kind == VariableKind::integer && *v.start != std::floor(*v.start))  // it was rounded unsaid
      throw InputError::at_pointer(o.path_of("start"), fmt::format("an integer variable starts at a whole number, "
                                                                   "got {}", *v.start));
  }
  o.finish();
  return v;
}

Objective parse_objective(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw InputError::at_pointer(path, "expected {\"minimize\": RESULT} or {\"maximize\": RESULT}");
  JsonObject o(j, path);
  Objective ob;
  ob.path = path;
  if (o.has("minimize") == o.has("maximize"))
    throw InputError::at_pointer(path, "give exactly one of \"minimize\" or \"maximize\" (a result name)");
  ob.sense = o.has("minimize") ? Sense::minimize : Sense::maximize;
  o.document("minimize", FieldType::string, Doc{"a result name with a single number: a sweep column or a JSON pointer "
                                                "into the results (`*` every element of an array)", "this or `maximize`"});
  o.document("maximize", FieldType::string, Doc{"the result to maximize", "this or `minimize`"});
  ob.result = result_name(o, ob.sense == Sense::minimize ? "minimize" : "maximize", {});
  o.finish();
  return ob;
}

Constraint parse_constraint(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw InputError::at_pointer(path, "expected {\"result\": R, \"at_least\"|\"at_most\"|\"equals\": V}");
  JsonObject o(j, path);
  Constraint c;
  c.path = path;
  c.result = result_name(o, "result", Doc{"a result name: numeric bounds take the worst value when it designates "
                                         "several; `equals` a verdict every designated value must equal"});
  o.document("at_least", FieldType::number, Doc{"the result must be at least this", "one of at_least/at_most/equals"});
  o.document("at_most", FieldType::number, Doc{"the result must be at most this", "one of at_least/at_most/equals"});
  o.document("equals", FieldType::string, Doc{"the result must equal this text (\"PASS\")",
                                              "one of at_least/at_most/equals"});
  const int given = o.has("at_least") + o.has("at_most") + o.has("equals");
  if (given != 1) throw InputError::at_pointer(path, "give exactly one of \"at_least\", \"at_most\" (a number) or "
                                                     "\"equals\" (a string such as \"PASS\")");
  if (o.has("equals")) {
    c.relation = Relation::equals;
    c.text = o.string("equals", Doc{"the result must equal this text (\"PASS\")"});
  } else {
    c.relation = o.has("at_least") ? Relation::at_least : Relation::at_most;
    c.bound = o.number(c.relation == Relation::at_least ? "at_least" : "at_most");
  }
  o.finish();
  return c;
}

Solver parse_solver(JsonObject& s, std::size_t objectives) {
  Solver v;
  const auto& names = objectives == 1 ? single_objective_algorithms() : multi_objective_algorithms();
  v.algorithm = s.string("algorithm", Doc{"one objective (NLopt): " + join(single_objective_algorithms()) +
                                          "; two (pagmo): " + join(multi_objective_algorithms())});
  if (std::find(names.begin(), names.end(), v.algorithm) == names.end())
    throw InputError::at_pointer(s.path_of("algorithm"),
                                 fmt::format("\"{}\" is not a {} solver (expected one of {})", v.algorithm,
                                             objectives == 1 ? "one-objective (NLopt)" : "two-objective (pagmo)",
                                             join(names)));
  v.seed = static_cast<std::uint64_t>(s.integer_or("seed", 1, 0, 4'294'967'295LL, Doc{"stochastic solvers and the extra starts (32 bits)"}));  // pagmo and NLopt take 32 bits
  if (!v.multi_objective()) {
    v.max_evaluations = s.integer("max_evaluations", 1, kMaxEvaluations,
                                  Doc{"the budget: distinct designs run, over all starts",
                                      "required with one objective"});
    v.xtol_rel = s.number_or("xtol_rel", 1e-4, Bound::non_negative(), Doc{"stop when a step moves every variable (unit-cube coordinates) by "
                                                                  "less, relatively"});
    v.ftol_rel = s.number_or("ftol_rel", 1e-6, Bound::non_negative(), Doc{"stop when a step moves the objective by less, "
                                                                  "relatively"});
    v.starts = static_cast<int>(s.integer_or("starts", 1, 1, 1000, Doc{"independent starts, the first at the mission's design, the "
                                                          "others uniform in the bounds; the budget is shared"}));
    if (v.starts > v.max_evaluations)
      throw InputError::at_pointer(s.path_of("starts"), "more starts than evaluations in the budget");
  } else {
    // NSGA-II's tournament selection takes the population in fours (pagmo refuses other sizes).
    v.population = static_cast<int>(s.integer("population", 8, 100'000,
                                                 Doc{"NSGA-II needs a multiple of 4, MOEA/D more than 20; budget population × (generations + "
                                                     "1)",
                                                     "required with two objectives"}));
    if (v.algorithm == "nsga2" && v.population % 4 != 0)
      throw InputError::at_pointer(s.path_of("population"), "NSGA-II needs a population that is a multiple of 4");
    // MOEA/D's weight vectors each take their kMoeadNeighbours nearest as the neighbourhood: pagmo refused a smaller
    // population only after the first designs ran, in its own words ("function: evolve where: ./src/...").
    if (v.algorithm == "moead" && v.population <= kMoeadNeighbours)
      throw InputError::at_pointer(s.path_of("population"),
                                   fmt::format("MOEA/D needs a population above its {} neighbours (at least {}), got {}",
                                               kMoeadNeighbours, kMoeadNeighbours + 1, v.population));
    v.generations = static_cast<int>(s.integer("generations", 1, 1'000'000,
                                                  Doc{"generations (two objectives)", "required with two objectives"}));
    v.max_evaluations = static_cast<long long>(v.population) * (v.generations + 1);
    if (v.max_evaluations > kMaxEvaluations)
      throw InputError::at_pointer(s.path_of("generations"),
                                   fmt::format("population × (generations + 1) exceeds {} evaluations", kMaxEvaluations));
  }
  s.finish();
  return v;
}

template <class T, class F>
std::vector<T> parse_list(JsonObject& o, const char* key, std::size_t lo, std::size_t hi, F parse_one,
                          const Doc& doc) {
  const nlohmann::json& a = o.raw(key, doc);
  if (!a.is_array() || a.size() < lo || a.size() > hi)
    throw InputError::at_pointer(o.path_of(key), lo == hi ? fmt::format("expected an array of {}", lo)
                                                          : fmt::format("expected an array of {} to {} entries", lo, hi));
  std::vector<T> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(parse_one(a[i], fmt::format("{}/{}", o.path_of(key), i)));
  return out;
}

}  // namespace

std::string Constraint::describe() const {
  if (relation == Relation::equals) return fmt::format("{} = \"{}\"", result, text);
  return fmt::format("{} {} {:.6g}", result, relation == Relation::at_least ? "≥" : "≤", bound);
}

const std::vector<std::string>& single_objective_algorithms() {
  // Derivative-free only (the analyses give no gradients). LN_*: local; GN_*: global (bounded box).
  static const std::vector<std::string> names = {"LN_COBYLA", "LN_BOBYQA", "LN_SBPLX", "LN_NELDERMEAD",
                                                 "GN_ISRES", "GN_DIRECT_L", "GN_ORIG_DIRECT_L", "GN_CRS2_LM",
                                                 "GN_ESCH"};
  return names;
}

const std::vector<std::string>& multi_objective_algorithms() {
  static const std::vector<std::string> names = {"nsga2", "moead"};
  return names;
}

Problem parse_problem(const nlohmann::json& doc, const std::string& file) {
  try {
    if (!doc.is_object()) throw InputError::at_pointer("", "expected an object (an optimization file)");
    JsonObject t(doc, "");
    Problem p;
    p.file = file;
    if (t.string("schema", Doc{"the file's format: \"dtes-optimize/1\""}) != kSchema)
      throw InputError::at_pointer("/schema", fmt::format("expected \"{}\"", kSchema));
    p.mission_file = study_mission_file(t, file);
    p.description = t.string_or("description", "", Doc{"free text"});
    if (t.has("set")) p.set = t.string_array("set", 0, Doc{"overrides applied to the mission first (as `--set`; `null` removes a "
                                                          "field)"});
    if (t.has("analyses")) p.analyses = t.string_array("analyses", Doc{"the analyses each design runs (name only what the "
                                                                     "objectives and constraints need: it is the cost of "
                                                                     "every evaluation)", "every analysis the mission "
                                                                     "describes"});
    for (std::size_t a = 0; a < p.analyses.size(); ++a)  // as --analyses refuses "debris,debris"
      for (std::size_t b = 0; b < a; ++b)
        if (p.analyses[a] == p.analyses[b])
          throw InputError::at_pointer(fmt::format("/analyses/{}", a),
                                       fmt::format("\"{}\" is also /analyses/{} (each analysis once)", p.analyses[a], b));
    p.variables = parse_list<Variable>(t, "variables", 1, 50, parse_variable,
                                       Doc{"the design variables (1 to 50)", "", "an array of objects"});
    for (std::size_t a = 0; a < p.variables.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (p.variables[a].pointer == p.variables[b].pointer)
          throw InputError::at_pointer(p.variables[a].path + "/pointer", "the same field as " + p.variables[b].path);
    p.objectives = parse_list<Objective>(t, "objectives", 1, 2, parse_objective,
                                         Doc{"one objective (NLopt) or two (a pagmo Pareto front)", "",
                                             "an array of 1 or 2 objects"});
    if (t.has("constraints"))
      p.constraints = parse_list<Constraint>(t, "constraints", 0, 100, parse_constraint,
                                             Doc{"constraints on results (up to 100)", "", "an array of objects"});
    JsonObject s = t.object("solver", Doc{"the solver and its budget"});
    p.solver = parse_solver(s, p.objectives.size());
    t.finish();
    return p;
  } catch (const InputError& e) {
    throw e.in_source(file);
  }
}

}  // namespace dtes::optimize
