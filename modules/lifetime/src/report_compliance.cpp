// The report's opening Compliance section (issue #12: "the baseline report opens with the compliance verdicts and
// their basis"): per rule the verdict, the years after the end of the mission, the limit, the margin and the decay
// date, for the intact system and each severed end body, each row with the basis it was computed on.
#include <fmt/format.h>

#include "dtes/lifetime/lifetime.hpp"
#include "report_history.hpp"

namespace dtes::lifetime {

using report::num;

std::string end_of_mission_words(const Result& r) {
  std::string s = r.end_of_mission_source;
  const std::string defaulted = "mission_duration_days default 0";
  if (const auto at = s.find(defaulted); at != std::string::npos)
    s.replace(at, defaulted.size(), "no mission duration given: 0 assumed");
  return s;
}

namespace {

// The atmosphere behind the intact verdicts: the solar-cycle Monte Carlo drives the activity table with a cycle of
// F10.7; without it the verdicts stand on the headline's own atmosphere.
std::string intact_atmosphere(const Result& r) {
  if (!r.compliance_atmosphere.empty()) return r.compliance_atmosphere;
  const MonteCarloResult* mc = r.monte_carlo ? &*r.monte_carlo : r.compliance_monte_carlo ? &*r.compliance_monte_carlo
                                                                                          : nullptr;
  if (!mc) return r.atmosphere_name;
  return fmt::format("activity table driven by an F10.7 solar cycle {}–{} sfu over {} years, random start phase",
                     num(mc->cycle.min_sfu), num(mc->cycle.max_sfu), num(mc->cycle.period_years));
}

std::vector<std::string> row(const std::string& configuration, const ComplianceEntry& e, bool beyond_horizon,
                             const std::string& basis, const std::string& unsettled) {
  // A body down before the end of the mission is said to be, with its date: "0 years after" would read as a limit met
  // at the last moment.
  const std::string date = beyond_horizon ? "after " + format_utc_date(e.decay_unix_s) : format_utc_date(e.decay_unix_s);
  const std::string years = e.down_before_end_of_mission ? "re-enters " + date + ", before the end of mission"
                            : beyond_horizon             ? "≥ " + num(e.lifetime_years, 3)
                                                         : num(e.lifetime_years, 3);
  const std::string margin = e.down_before_end_of_mission ? "—"
                             : beyond_horizon             ? "≤ " + margin_years_text(e)
                                                          : margin_years_text(e);
  return {configuration, std::string(kComplianceRuleNames[static_cast<std::size_t>(e.rule)]), e.pass ? "PASS" : "FAIL",
          years, percentile_interval_text(e), num(e.limit_years), margin, date,
          e.settled() ? basis : basis + unsettled};
}

// Disposal reliability (NASA 4.8-1, ESA, ISO 24113) and the large-object collisions (NASA 4.5-1), with their bases.
void add_reliability_and_collisions(report::Section& sec, const Result& r) {
  report::Table rt;
  rt.caption = fmt::format("Probability of successful disposal over the {} joint draws: P = mean of S·1(intact "
                           "complies) + (1 − S)·1(every piece complies), S = P(no cut before the intact re-entry); "
                           "95 % Wilson interval (MODEL.md §15)", r.severed.draws.size());
  rt.header = {"limit [years]", "P(successful disposal)", "95 % interval", "P(cut before re-entry)", "note"};
  for (int k = 0; k < kComplianceRules; ++k) {
    const DisposalReliability& d = r.severed.reliability[k];
    rt.rows.push_back({num(kComplianceLimitYears[k]), num(d.probability, 3),
                       num(d.ci_low, 3) + "–" + num(d.ci_high, 3), num(d.p_cut_before_reentry, 3),
                       d.p_cut_before_reentry > 0.99
                           ? "the tether is cut long before re-entry: this is the severed pieces' compliance"
                           : ""});
  }
  sec.table(std::move(rt));
  if (r.large_object_collisions.empty()) {
    if (!r.large_object_basis.empty()) sec.paragraph("Large-object collisions (NASA 4.5-1): " + r.large_object_basis + ".");
    return;
  }
  report::Table ct;
  ct.caption = "Collisions with objects ≥ 10 cm over the orbital lifetime (NASA-STD-8719.14C 4.5-1, limit 0.001): " +
               r.large_object_basis;
  ct.header = {"configuration", "cross-section for d → 0 [m²]", "exposure [days]", "expected collisions",
               "probability", "verdict"};
  for (const LargeObjectCollision& x : r.large_object_collisions)
    ct.rows.push_back({x.configuration, num(x.area_m2, 3), num(x.exposure_days, 4), num(x.expected_collisions, 3),
                       num(x.probability, 3), x.pass ? "PASS" : "FAIL"});
  sec.table(std::move(ct));
}

}  // namespace

void add_compliance_section(report::Document& doc, const Result& r) {
  if (r.compliance.empty()) return;
  report::Section& sec = doc.add_section("Compliance");
  sec.paragraph(fmt::format(
      "Orbital lifetime after the end of the mission ({}, {}) against the FCC 5-year rule and the ISO 24113 / "
      "NASA-STD-8719.14 25-year rule: the intact system on a conservative basis, and each end body with its tether "
      "remnant after a cut (NASA-STD-8719.14 4.8-1), every configuration on the same basis: the same atmosphere "
      "draws and percentile, the severed pieces decayed from a cut time drawn from the severing hazard along each "
      "intact decay and a cut position uniform along the tether ({} joint draws). Atmosphere: {}. Cut: {}. Details in "
      "the orbit lifetime section.",
      format_utc_date(r.end_of_mission_unix_s), end_of_mission_words(r), r.severed.draws.size(), intact_atmosphere(r),
      r.severed.cut_basis));
  if (!r.compliance_matrix.empty()) {
    report::Table m;
    m.caption = "Compliance matrix: each requirement, clause and configuration with its value, limit, verdict, basis "
                "and margin";
    m.header = {"requirement", "clause", "configuration", "value", "limit", "verdict", "basis", "margin"};
    for (const MatrixRow& x : r.compliance_matrix)
      m.rows.push_back({x.requirement, x.clause, x.configuration, x.value, x.limit, x.verdict, x.basis, x.margin});
    sec.table(std::move(m));
  }
  report::Table t;
  t.caption = "Orbital lifetime verdicts, each with its basis (percentile, number of draws) and the percentile's "
              "distribution-free 95 % interval from the draws' order statistics (MODEL.md §15)";
  t.header = {"configuration", "rule", "verdict", "years after end of mission", "its 95 % interval",
              "limit [years]", "margin [years]", "decay date", "basis"};
  const std::string unsettled = unsettled_note(r);
  for (const auto& e : r.compliance) t.rows.push_back(row("intact", e, false, e.basis, unsettled));
  for (const auto& b : r.severed.bodies)
    for (const auto& e : b.compliance)
      t.rows.push_back(row("severed: " + b.body + " body + remnant", e, b.beyond_horizon, e.basis, unsettled));
  sec.table(std::move(t));
  add_reliability_and_collisions(sec, r);
}

}  // namespace dtes::lifetime
