// The compliance matrix (issue #21 item 7, MODEL.md §13 and §15): one row per requirement, clause and configuration,
// with the value, the limit, the verdict, the basis in one short phrase and the margin. It opens the report and the
// JSON (lifetime.compliance_matrix). A requirement the toolkit does not assess is a row saying so and why.
#include <fmt/format.h>

#include <cmath>

#include "dtes/lifetime/model.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/report.hpp"

namespace dtes::lifetime {

using report::num;

std::string percentile_interval_text(const ComplianceEntry& e) {
  if (std::isnan(e.interval_low_years)) return "—";
  const bool lo = !std::isinf(e.interval_low_years), hi = !std::isinf(e.interval_high_years);
  if (lo && hi) return fmt::format("{}–{} years", num(e.interval_low_years, 3), num(e.interval_high_years, 3));
  if (lo) return fmt::format("above {} years (too few draws for an upper end)", num(e.interval_low_years, 3));
  if (hi) return fmt::format("below {} years (too few draws for a lower end)", num(e.interval_high_years, 3));
  return "none (too few draws)";
}

std::string margin_years_text(const ComplianceEntry& e) {
  const std::string shown = num(e.lifetime_years, 3);
  if (shown.find("×") != std::string::npos) return num(e.margin_years, 3);  // scientific: m × 10ⁿ
  const auto dot = shown.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(shown.size() - dot - 1);
  const std::string digits = fmt::format("{:.{}f}", std::abs(e.margin_years), decimals);
  const bool zero = digits.find_first_not_of("0.") == std::string::npos;
  return (e.margin_years < 0 && !zero ? "−" : "") + digits;
}

namespace {
// The verdicts stand on the mission's own Monte Carlo cases. compliance_monte_carlo is kept when their cases are not
// the mission's (run_compliance); the ESA method sweeps /lifetime/compliance/cases start epochs.
bool verdicts_on_the_missions_cases(const Result& r) {
  return r.monte_carlo && !r.compliance_monte_carlo && !r.esa_method;
}
}  // namespace

const char* compliance_draws_field(const Result& r) {
  return verdicts_on_the_missions_cases(r) ? "/lifetime/monte_carlo/cases" : "/lifetime/compliance/cases";
}

std::string unsettled_note(const Result& r) {
  return std::string(kUnsettledNote) + (verdicts_on_the_missions_cases(r)
                                            ? " (/lifetime/monte_carlo/cases, or /lifetime/compliance/cases without it)"
                                            : " (/lifetime/compliance/cases)");
}

namespace {

constexpr const char* kFcc = "FCC 22-74";
constexpr const char* kEsa = "ESA ESSB-ST-U-007 (2023)";
constexpr const char* kIso = "ISO 24113:2023";
constexpr const char* kNasa = "NASA-STD-8719.14C";

struct Config {
  std::string name;
  const std::vector<ComplianceEntry>* entries;
  bool beyond_horizon;
  std::string unsettled_note;  // unsettled_note(r), the same for every configuration: what an unsettled verdict adds
};

std::vector<Config> configurations(const Result& r) {
  const std::string unsettled = unsettled_note(r);
  std::vector<Config> out = {{"intact", &r.compliance, r.beyond_horizon && r.compliance.empty(), unsettled}};
  for (const auto& b : r.severed.bodies)
    out.push_back({"severed: " + b.body + " body + remnant", &b.compliance, b.beyond_horizon, unsettled});
  return out;
}

// The row's basis is its configuration's own entry's: every configuration stands on the same basis, but the intact
// entry's phrase ends with its own percentile's days from the epoch, which are not a severed piece's (`note` is
// appended, e.g. that the ESA rows are not on the ESA method).
MatrixRow lifetime_row(const char* requirement, const std::string& clause, const Config& c, int rule,
                       const std::string& note = "") {
  const ComplianceEntry& e = (*c.entries)[static_cast<std::size_t>(rule)];
  MatrixRow m;
  m.requirement = requirement;
  m.clause = clause;
  m.configuration = c.name;
  const std::string date = format_utc_date(e.decay_unix_s);
  if (e.down_before_end_of_mission) {
    m.value = "re-enters " + date + ", before the end of mission";
    m.margin = "—";
  } else {
    m.value = fmt::format("{}{} years after the end of mission (decay {}{})", c.beyond_horizon ? "≥ " : "",
                          num(e.lifetime_years, 3), date,
                          std::isnan(e.interval_low_years) ? "" : "; 95 % interval " + percentile_interval_text(e));
    m.margin = fmt::format("{}{} years", c.beyond_horizon ? "≤ " : "", margin_years_text(e));
    m.value_number = e.lifetime_years;
    m.margin_number = e.margin_years;
  }
  m.limit = fmt::format("≤ {} years", num(e.limit_years));
  m.limit_number = e.limit_years;
  m.verdict = e.pass ? "PASS" : "FAIL";
  m.basis = e.basis + note;
  if (!e.settled()) m.basis += c.unsettled_note;
  return m;
}

// P(successful disposal) against 0.9 (strictly above for ESA and NASA, at least for ISO).
MatrixRow reliability_row(const char* requirement, const std::string& clause, const Result& r, int rule,
                          bool strict) {
  const DisposalReliability& d = r.severed.reliability[rule];
  MatrixRow m;
  m.requirement = requirement;
  m.clause = clause;
  m.configuration = "tether system (intact, or cut before it is down)";
  m.value = fmt::format("{} (95 % interval {}–{}, {} draws)", num(d.probability, 3), num(d.ci_low, 3),
                        num(d.ci_high, 3), d.draws);
  m.value_number = d.probability;
  m.limit = strict ? "> 0.9" : "≥ 0.9";
  m.limit_number = 0.9;
  const bool pass = strict ? d.probability > 0.9 : d.probability >= 0.9;
  m.verdict = pass ? "PASS" : "FAIL";
  m.margin = num(d.probability - 0.9, 3);
  m.margin_number = d.probability - 0.9;
  m.basis = fmt::format("{}-year limit; P(cut before re-entry) {}", num(kComplianceLimitYears[rule]),
                        num(d.p_cut_before_reentry, 3));
  if (d.p_cut_before_reentry > 0.99) m.basis += ": this is the severed pieces' compliance";
  if (!d.settled()) m.basis += "; the interval straddles 0.9: more draws to decide";
  return m;
}

MatrixRow not_assessed(const char* requirement, const std::string& clause, const std::string& why) {
  MatrixRow m;
  m.requirement = requirement;
  m.clause = clause;
  m.configuration = "all";
  m.value = "—";
  m.limit = "—";
  m.verdict = "not assessed here";
  m.basis = why;
  m.margin = "—";
  return m;
}

}  // namespace

std::vector<MatrixRow> compliance_matrix(const Result& r) {
  std::vector<MatrixRow> out;
  if (r.compliance.empty() || r.severed.bodies.empty()) return out;
  const std::vector<Config> configs = configurations(r);
  // The basis phrase every configuration shares, without any one configuration's number (the severed entries carry
  // it as it is; the intact entry adds its own days from the epoch): the rows spanning configurations use it.
  const std::string shared_basis = r.severed.bodies.front().compliance[0].basis;
  const int fcc = static_cast<int>(ComplianceRule::fcc_5_year), iso = static_cast<int>(ComplianceRule::iso_25_year);
  for (const Config& c : configs)
    out.push_back(lifetime_row(kFcc, "5-year rule: LEO disposal within 5 years of the end of the mission", c, fcc));
  for (const Config& c : configs)
    out.push_back(lifetime_row(kEsa, "LEO disposal: orbital lifetime ≤ 5 years after the end of the mission", c, fcc,
                               r.esa_method ? ""
                                            : " (not the ESA method: /lifetime/compliance/basis \"esa_essb\" runs it)"));
  out.push_back(reliability_row(kEsa, "probability of successful disposal > 0.9", r, fcc, true));
  for (const Config& c : configs)
    out.push_back(lifetime_row(kIso, "LEO orbital lifetime ≤ 25 years after the end of the mission", c, iso));
  out.push_back(reliability_row(kIso, "probability of successful disposal ≥ 0.9", r, iso, false));
  const std::string collision_clause = "4.5-1: probability of collision with objects ≥ 10 cm over the orbital "
                                       "lifetime < 0.001";
  if (r.large_object_collisions.empty())
    out.push_back(not_assessed(kNasa, collision_clause,
                               r.large_object_basis.empty()
                                   ? "no large-object flux: the mission has no /debris section to take it from"
                                   : r.large_object_basis));
  for (const LargeObjectCollision& x : r.large_object_collisions) {
    MatrixRow m;
    m.requirement = kNasa;
    m.clause = collision_clause;
    m.configuration = x.configuration;
    m.value = fmt::format("{} ({} expected collisions over {} days)", num(x.probability, 3),
                          num(x.expected_collisions, 3), num(x.exposure_days, 4));
    m.value_number = x.probability;
    m.limit = "< 0.001";
    m.limit_number = 0.001;
    m.verdict = x.pass ? "PASS" : "FAIL";
    m.margin = num(0.001 - x.probability, 3);
    m.margin_number = 0.001 - x.probability;
    m.basis = "large-object flux along the decay at the verdicts' percentile (the collision table below)";
    out.push_back(m);
  }
  for (const Config& c : configs)
    out.push_back(lifetime_row(kNasa, "4.6-1: disposal by atmospheric re-entry within 25 years after the end of the "
                               "mission", c, iso));
  {
    // 4.8-1: the 4.6 verdicts intact and severed together, then the reliability counting the cut.
    MatrixRow m;
    m.requirement = kNasa;
    m.clause = "4.8-1: tether meets 4.5 and 4.6 intact and severed";
    m.configuration = "intact and each severed piece";
    bool all = true;
    for (std::size_t k = 0; k < configs.size(); ++k) {
      bool pass = (*configs[k].entries)[static_cast<std::size_t>(iso)].pass;
      if (k < r.large_object_collisions.size()) pass = pass && r.large_object_collisions[k].pass;
      all = all && pass;
      m.value += (m.value.empty() ? "" : "; ") + configs[k].name + (pass ? " PASS" : " FAIL");
    }
    m.value += r.large_object_collisions.empty() ? " (4.6-1; 4.5-1 not assessed)" : " (4.5-1 and 4.6-1)";
    m.limit = "every configuration PASS";
    m.verdict = all ? "PASS" : "FAIL";
    m.basis = shared_basis;
    m.margin = "—";
    out.push_back(m);
  }
  out.push_back(reliability_row(kNasa, "4.8-1: disposal succeeds with probability > 0.9, counting a cut before "
                                "disposal", r, iso, true));
  out.push_back(not_assessed(kNasa, "4.7-1: re-entry human casualty risk < 1:10 000",
                             "needs a demise analysis of each end body's hardware (e.g. NASA DAS or ORSAT); the "
                             "toolkit models no survival of hardware through re-entry"));
  return out;
}

}  // namespace dtes::lifetime
