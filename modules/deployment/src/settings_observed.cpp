// /deployment/observed (flight.hpp, MODEL.md §14 "Flights"): the flight facts, each with the precision its source
// states, the flight's outcome and the verdict criteria that outcome speaks for. Every error names its JSON path.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/deployment/deployment.hpp"
#include "settings_detail.hpp"
#include "settings_doc.hpp"

namespace dtes::deployment::detail {

namespace {

// The object form {"value", "tolerance"} or {"upper_bound"}, with its optional "reading".
ObservedQuantity parse_quantity_object(JsonObject q, const Bound& bound) {
  ObservedQuantity out;
  const std::optional<double> value = q.optional_number("value", bound, doc::observed_value);
  const std::optional<double> tolerance = q.optional_number("tolerance", Bound::positive(), doc::observed_tolerance);
  const std::optional<double> upper = q.optional_number("upper_bound", bound, doc::observed_upper_bound);
  out.reading = q.string_or("reading", "", doc::observed_reading);
  q.finish();
  if (value && upper)
    q.fail("upper_bound", "a flight fact is a figure (\"value\", with an optional \"tolerance\") or a bound "
                          "(\"upper_bound\"), not both");
  if (upper && tolerance)
    q.fail("tolerance", "an upper bound carries no ± tolerance (the source's \"less than\" is the precision)");
  if (!value && !upper)
    q.fail("value", "missing: give \"value\" (the flight's figure, with an optional \"tolerance\") or \"upper_bound\"");
  out.kind = upper ? ObservedQuantity::Kind::upper_bound : ObservedQuantity::Kind::value;
  out.value = upper ? *upper : *value;
  out.tolerance = tolerance.value_or(0.0);
  return out;
}

// /deployment/observed/<key>: absent, a bare number (a figure without stated precision; an upper bound where
// `bare_is_bound`: max_libration_deg and final_speed_m_s meant "less than" before the object forms existed, and an
// old mission keeps its meaning) or the object form.
ObservedQuantity parse_quantity(JsonObject& o, std::string_view key, const Doc& meaning, const Bound& bound,
                                bool bare_is_bound) {
  if (!o.has(key)) return {};
  const std::string bare = bare_is_bound ? "a bare number is an upper bound (\"less than\")"
                                         : "a bare number is the figure, no precision stated";
  const nlohmann::json& v = o.raw(key, Doc{meaning.meaning, "optional (not compared when absent)",
                                           "a number (" + bare + "), {\"value\", \"tolerance\"} or {\"upper_bound\"}"});
  if (v.is_object()) return parse_quantity_object(JsonObject(v, o.path_of(key)), bound);
  if (!v.is_number())
    o.fail(key, fmt::format("expected a number, {{\"value\": v, \"tolerance\": t}} or {{\"upper_bound\": b}}, got {}",
                            describe(v)));
  const double x = v.get<double>();
  if (!std::isfinite(x) || !bound.ok(x)) o.fail(key, fmt::format("expected {}, got {}", bound.expected, x));
  ObservedQuantity out;
  out.kind = bare_is_bound ? ObservedQuantity::Kind::upper_bound : ObservedQuantity::Kind::value;
  out.value = x;
  return out;
}

std::vector<std::string> parse_outcome_informs(JsonObject& o) {
  if (!o.has("outcome_informs")) return {};
  std::vector<std::string> keys = o.string_array("outcome_informs", 1, doc::outcome_informs);
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (std::find(kVerdictCriteria.begin(), kVerdictCriteria.end(), keys[i]) == kVerdictCriteria.end())
      throw InputError::at_pointer(fmt::format("{}/{}", o.path_of("outcome_informs"), i),
                                   fmt::format("\"{}\" is not a verdict criterion (expected one of {})", keys[i],
                                               fmt::join(kVerdictCriteria, ", ")));
  return keys;
}

}  // namespace

ObservedDeployment parse_observed(JsonObject o) {
  ObservedDeployment ob;
  ob.final_length_m = parse_quantity(o, "final_length_m", doc::final_length_m, Bound::positive(), false);
  ob.deployment_time_s = parse_quantity(o, "deployment_time_s", doc::deployment_time_s, Bound::positive(), false);
  ob.max_libration_deg = parse_quantity(o, "max_libration_deg", doc::max_libration_deg, Bound::non_negative(), true);
  ob.final_speed_m_s = parse_quantity(o, "final_speed_m_s", doc::final_speed_m_s, Bound::non_negative(), true);
  ob.swing_deg = parse_quantity(o, "swing_deg", doc::swing_deg, Bound::non_negative(), false);
  ob.source = o.string("source", doc::source);
  ob.outcome = o.choice_or("outcome", {"nominal", "marginal", "fails"}, "", doc::outcome);
  ob.outcome_basis = o.string_or("outcome_basis", "", doc::outcome_basis);
  ob.outcome_informs = parse_outcome_informs(o);
  if (!ob.outcome.empty() && ob.outcome_basis.empty())
    o.fail("outcome_basis", "missing: say why the flight's deployment counts as \"" + ob.outcome + "\"");
  if (ob.outcome.empty() && !ob.outcome_informs.empty())
    o.fail("outcome_informs", "needs \"outcome\": the criteria it names take the flight's outcome");
  // The model's band against these facts: the CLI's flight_band analysis reads it (it reruns whole missions).
  if (o.has("model_band"))
    o.raw("model_band", Doc{"the deployment rerun over a sample of the reconstruction's uncertain inputs (`dtes "
                            "flight-band`)", "optional"});
  o.finish();
  return ob;
}

}  // namespace dtes::deployment::detail
