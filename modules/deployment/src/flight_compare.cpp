// Flight facts against the model (flight.hpp, MODEL.md §6.1 "Against a flight" and §14 "Flights"): the rows of the
// "Flight vs model" table with the flight's stated precision, and the verdict compared on what the flight informs.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dtes/constants.hpp"
#include "dtes/deployment/deployment.hpp"

namespace dtes::deployment {

using report::num;

double FlightComparison::outside_by() const {
  if (upper_bound()) return std::max(0.0, model - flight);
  if (tolerance > 0) return std::max(0.0, std::abs(model - flight) - tolerance);
  return 0.0;
}

namespace {

FlightComparison row(const char* quantity, const char* unit, const char* key, const ObservedQuantity& q, double model,
                     std::string basis) {
  FlightComparison x;
  x.quantity = quantity;
  x.unit = unit;
  x.key = key;
  x.flight = q.value;
  x.model = model;
  x.kind = q.kind;
  x.tolerance = q.kind == ObservedQuantity::Kind::value ? q.tolerance : 0.0;
  x.reading = q.reading;
  x.basis = std::move(basis);
  return x;
}

}  // namespace

std::vector<FlightComparison> compare_with_flight(const ObservedDeployment& ob, const Result& r) {
  std::vector<FlightComparison> out;
  const double deg = 180.0 / constants::pi;
  if (ob.final_length_m.given())
    out.push_back(row("final length", "m", "final_length_m", ob.final_length_m, r.final_free_length_m,
                      "free length at the end of the run"));
  if (ob.deployment_time_s.given() && r.t_deployed_s >= 0)
    out.push_back(row("deployment time", "s", "deployment_time_s", ob.deployment_time_s, r.t_deployed_s,
                      "free length within 0.5 % of its final value, or the spool locking"));
  if (ob.max_libration_deg.given())
    out.push_back(row("libration after deployment", "deg", "max_libration_deg", ob.max_libration_deg,
                      r.libration_amplitude_rad * deg,
                      fmt::format("max |θ| after the nominal end of deployment (over the whole run, short-tether "
                                  "phase included: {:.1f} deg)", r.max_libration_rad * deg)));
  if (ob.swing_deg.given())
    out.push_back(row("swing at the end of deployment", "deg", "swing_deg", ob.swing_deg,
                      r.libration_amplitude_rad * deg, "max |θ| after the nominal end of deployment"));
  if (ob.final_speed_m_s.given())
    out.push_back(row("final tether speed", "m/s", "final_speed_m_s", ob.final_speed_m_s,
                      std::abs(r.final_exit_velocity_m_s),
                      fmt::format("|l̇₀|, the tether's speed at the deployer, at the nominal end of deployment (the "
                                  "body distance rate l̇ there, axial oscillation included: {:.4f} m/s)",
                                  r.final_length_rate_m_s)));
  return out;
}

std::string flight_figure_text(const FlightComparison& x) {
  if (x.upper_bound()) return "< " + num(x.flight, 4) + " " + x.unit;
  if (x.tolerance > 0) return fmt::format("~{} {} (±{})", num(x.flight, 4), x.unit, num(x.tolerance, 3));
  return num(x.flight, 4) + " " + x.unit;
}

std::string flight_difference_text(const FlightComparison& x) {
  std::string diff = num(x.difference(), 3) + " " + x.unit;
  if (x.upper_bound())
    return diff + (x.within_bound() ? " (within the flight's bound)"
                                    : fmt::format(" (outside the flight's bound by {} {})", num(x.outside_by(), 3),
                                                  x.unit));
  if (x.flight != 0) {
    // Signed, with a Unicode minus (num's); 2 significant digits: the flights' references are read off plots.
    const double pct = 100.0 * x.difference() / x.flight;
    diff += fmt::format(" ({}{} %)", pct > 0 ? "+" : "", num(pct, 2));
  }
  if (x.tolerance > 0) {
    const std::string stated = fmt::format("the flight's ±{} {}", num(x.tolerance, 3), x.unit);
    diff += x.within_precision() ? ", within " + stated
                                 : fmt::format(", outside {} by {} {}", stated, num(x.outside_by(), 3), x.unit);
  }
  return diff;
}

std::string informed_by_text(const InformedCriterion& c) {
  std::string keys = c.informed_by, out = "`";
  for (std::size_t at; (at = keys.find(", ")) != std::string::npos; keys.erase(0, at + 2)) out += keys.substr(0, at) + "`, `";
  return out + keys + "`";
}

std::vector<InformedCriterion> flight_informed_criteria(const ObservedDeployment& ob) {
  std::vector<InformedCriterion> out;
  auto add = [&](const std::string& criterion, const std::string& by) {
    for (InformedCriterion& c : out)
      if (c.criterion == criterion) {
        c.informed_by += ", " + by;
        return;
      }
    out.push_back({criterion, by});
  };
  // The quantity each criterion measures (verdict.cpp): the libration after the stop, the exit speed when the spool
  // stops. A final length or a deployment time measures none of them.
  if (ob.max_libration_deg.given()) add("final_libration", "max_libration_deg");
  if (ob.swing_deg.given()) add("final_libration", "swing_deg");
  if (ob.final_speed_m_s.given()) add("spool_exhaustion", "final_speed_m_s");
  for (const std::string& c : ob.outcome_informs) add(c, "outcome_informs");
  return out;
}

namespace {

bool lists(const std::vector<InformedCriterion>& informed, const std::string& criterion) {
  return std::any_of(informed.begin(), informed.end(), [&](const auto& x) { return x.criterion == criterion; });
}

}  // namespace

FlightVerdictComparison compare_verdict_with_flight(const ObservedDeployment& ob, const Verdict& v) {
  FlightVerdictComparison c;
  c.flight_outcome = ob.outcome;
  for (const InformedCriterion& i : flight_informed_criteria(ob))
    for (const VerdictReason& check : v.checks)  // an informed criterion the model did not check compares nothing
      if (check.criterion == i.criterion) {
        if (!lists(c.informed, i.criterion)) c.informed.push_back(i);
        c.model_level = std::max(c.model_level.value_or(VerdictLevel::nominal), check.level);
      }
  c.disagree = c.model_level && !ob.outcome.empty() && ob.outcome != verdict_level_name(*c.model_level);
  for (const VerdictReason& r : v.reasons)
    if (!lists(c.informed, r.criterion)) c.not_observed.push_back(r);
  return c;
}

namespace {

std::string reasons_prose(const std::vector<VerdictReason>& rs) {
  std::string s;
  for (std::size_t i = 0; i < rs.size(); ++i)
    s += fmt::format("{}{} ({})", i ? "; " : "", verdict_criterion_prose(rs[i].criterion),
                     verdict_level_name(rs[i].level));
  return s;
}

// "Its observations inform final libration (from swing_deg); on it the model's verdict is nominal, the same."
std::string informed_sentence(const FlightVerdictComparison& c, const Verdict& v) {
  if (c.informed.empty())
    return "Its observations inform none of the verdict's criteria (a length reached or a deployment time measures "
           "none; the table above compares them), so the two verdicts are not compared.";
  std::string list;
  std::vector<VerdictReason> informed_reasons;
  for (std::size_t i = 0; i < c.informed.size(); ++i) {
    list += fmt::format("{}{} (from {})", i ? ", " : "", verdict_criterion_prose(c.informed[i].criterion),
                        informed_by_text(c.informed[i]));
    for (const VerdictReason& r : v.reasons)
      if (r.criterion == c.informed[i].criterion) informed_reasons.push_back(r);
  }
  return fmt::format("Its observations inform {}; on {} the model's verdict is {}{}{}.", list,
                     c.informed.size() == 1 ? "it" : "these", verdict_level_name(*c.model_level),
                     informed_reasons.empty() ? "" : " (" + reasons_prose(informed_reasons) + ")",
                     c.disagree ? " — the model and the flight disagree: see the criteria above" : ", the same");
}

}  // namespace

std::string flight_verdict_text(const ObservedDeployment& ob, const FlightVerdictComparison& c, const Verdict& v) {
  std::string model = fmt::format("Over all its criteria the model's verdict is {}", verdict_summary(v));
  if (!c.not_observed.empty())
    model += c.not_observed.size() == v.reasons.size()
                 ? " — criteria not observed in flight, which the flight neither confirms nor contradicts."
                 : "; not observed in flight: " + reasons_prose(c.not_observed) + ".";
  else
    model += ".";
  return fmt::format("Deployment verdict (MODEL.md §6.1) against the flight: the flight was {} ({}). {} {}",
                     ob.outcome, ob.outcome_basis, informed_sentence(c, v), model);
}

}  // namespace dtes::deployment
