// Registry entry for the lifetime module: drag orbit lifetime, and lifetime vs tether length.
#include <fmt/format.h>

#include <cmath>

#include "dtes/cli/registry.hpp"
#include "dtes/constants.hpp"
#include "dtes/cli/schema_help.hpp"
#include "coupled_models.hpp"

namespace dtes::cli {

using report::num;

namespace {
void lifetime_warnings(const Mission& m, const Results& r, std::vector<report::Warning>& w) {
  if (!r.lifetime) return;
  const auto& l = *r.lifetime;
  // Mission inputs the chosen atmosphere does not use (its kind says which: lifetime::atmosphere_warnings).
  if (m.lifetime)
    for (auto& a : lifetime::atmosphere_warnings(m.lifetime->atmosphere)) w.push_back({a.id, a.message, a.json_path});
  // Every decay date and compliance verdict counts from the epoch: an assumed one is said before the numbers.
  if (!l.epoch_note.empty()) w.push_back({"epoch_assumed", l.epoch_note, "/orbit/epoch_utc"});
  double mission_days = (l.end_of_mission_unix_s - l.epoch_unix_s) / 86400.0;
  std::string path = "/lifetime";
  if (r.survivability && !r.survivability->settings.until_reentry &&
      r.survivability->settings.mission_days > mission_days) {
    mission_days = r.survivability->settings.mission_days;
    path = "/survivability/mission_days";
  }
  if (mission_days > l.lifetime_days)
    w.push_back({"mission_outlives_orbit",
                 fmt::format("the mission lasts {} days but the orbit decays after {} days ({})", num(mission_days, 4),
                             num(l.lifetime_days, 4), l.basis),
                 path});
  // A verdict whose limit lies inside its percentile's interval is not decided by the draws (MODEL.md §15); the
  // warning names the field that sets them.
  const char* draws_field = lifetime::compliance_draws_field(l);
  auto unsettled = [&](const std::string& configuration, const lifetime::ComplianceEntry& e) {
    if (e.settled()) return;
    // How many draws would: the interval narrows as 1/√N, so its side toward the limit shrinks to the gap at about
    // N·(side/gap)² (an estimate; an open side gives none).
    const double gap = std::abs(e.lifetime_years - e.limit_years);
    const double side = e.limit_years < e.lifetime_years ? e.lifetime_years - e.interval_low_years
                                                          : e.interval_high_years - e.lifetime_years;
    std::string more = "more draws decide it";
    if (gap > 0 && std::isfinite(side) && e.interval_draws > 0)
      more = fmt::format("more draws decide it: about {} if the percentile stays at {} years (its interval narrows "
                         "as 1/√N; {} draws now)",
                         num(std::ceil(e.interval_draws * (side / gap) * (side / gap)), 2), num(e.lifetime_years, 3),
                         e.interval_draws);
    w.push_back({"verdict_unsettled",
                 fmt::format("the {} verdict of the {} ({}: {} years against {}) is not settled by the draws: the "
                             "percentile's 95 % interval, {}, contains the limit; {}",
                             lifetime::kComplianceRuleNames[static_cast<std::size_t>(e.rule)], configuration,
                             e.pass ? "PASS" : "FAIL", num(e.lifetime_years, 3), num(e.limit_years),
                             lifetime::percentile_interval_text(e), more),
                 draws_field});
  };
  for (const auto& e : l.compliance) unsettled("intact system", e);
  for (const auto& b : l.severed.bodies)
    for (const auto& e : b.compliance) unsettled(b.body + " body with its remnant", e);
  // The probability of successful disposal against 0.9 when its Wilson interval straddles 0.9 (the matrix row says
  // "more draws to decide"); only where the matrix was computed.
  if (!l.compliance_matrix.empty())
    for (int k = 0; k < lifetime::kComplianceRules; ++k) {
      const lifetime::DisposalReliability& d = l.severed.reliability[k];
      if (d.draws > 0 && !d.settled())
        w.push_back({"verdict_unsettled",
                     fmt::format("the probability of successful disposal against the {}-year limit ({}, 95 % "
                                 "interval {}–{} over {}) is not settled against 0.9 by the draws; more draws "
                                 "decide it",
                                 num(lifetime::kComplianceLimitYears[static_cast<std::size_t>(k)]), num(d.probability, 3),
                                 num(d.ci_low, 3), num(d.ci_high, 3), report::count_of(d.draws, "draw")),
                     draws_field});
    }
}
// What a study's lifetime column is (the headline's basis, without one run's 5–95 %) and the disposal limits it is
// judged against, as lifetimes from the epoch like the column (end of mission + 5 and + 25 years, as the mission
// report's lifetime figures draw them).
std::vector<std::pair<std::string, ColumnNotes>> lifetime_column_notes(const Mission& m) {
  if (!m.lifetime) return {};
  const lifetime::Settings& s = *m.lifetime;
  const lifetime::HeadlineBasis basis = lifetime::headline_basis(s);
  ColumnNotes n;
  n.basis = "intact system: " + basis.text;
  n.basis_detail = "atmosphere: " + basis.atmosphere;
  const double eom_days = (s.end_of_mission_unix_s - s.epoch_unix_s) / constants::seconds_per_day;
  for (std::size_t k = 0; k < static_cast<std::size_t>(lifetime::kComplianceRules); ++k) {
    // "5-year limit (FCC 22-74)", "25-year limit (ISO 24113)": the rule's first standard without its edition or its
    // own "(5-year rule)" (the caption names each rule in full): the whole names ran the legend off the page.
    const std::string_view name = lifetime::kComplianceRuleNames[k];
    std::string rule(name.substr(0, name.find_first_of(":(/")));
    while (!rule.empty() && rule.back() == ' ') rule.pop_back();
    n.limits.emplace_back(eom_days + lifetime::kComplianceLimitYears[k] * constants::days_per_year,
                          fmt::format("{}-year limit ({})", num(lifetime::kComplianceLimitYears[k]), rule));
  }
  n.limits_note = fmt::format("the disposal limits of {} and {} as lifetimes from the epoch {}: the end of the "
                              "mission ({}, {}) + {} and + {} years",
                              lifetime::kComplianceRuleNames[0], lifetime::kComplianceRuleNames[1],
                              format_utc_date(s.epoch_unix_s), format_utc_date(s.end_of_mission_unix_s),
                              s.end_of_mission_source, num(lifetime::kComplianceLimitYears[0]),
                              num(lifetime::kComplianceLimitYears[1]));
  return {{"lifetime.lifetime_days", std::move(n)}};
}
}  // namespace

AnalysisDescriptor lifetime_descriptor() {
  AnalysisDescriptor d;
  d.section = "/lifetime";
  d.command = "lifetime";
  d.summary = "Drag orbit lifetime with the deployed tether, for every solar-activity level, and lifetime vs "
              "tether length.";
  d.usage = "[--json]             drag lifetime, and lifetime vs tether length";
  d.column_labels = {{"lifetime.lifetime_days", "orbit lifetime [days]"}};
  d.warnings = lifetime_warnings;
  d.parse = [](Mission& m, JsonObject& root) {
    // The mission's duration where another section states it: the end of the mission the disposal rules count from.
    std::optional<lifetime::MissionDays> days;
    for (const char* key : {"survivability", "debris"}) {
      if (days || !root.has(key)) continue;
      const nlohmann::json& sec = root.raw(key);
      if (sec.is_object() && sec.contains("mission_days") && sec["mission_days"].is_number())
        days = lifetime::MissionDays{sec["mission_days"].get<double>(), fmt::format("/{}/mission_days", key)};
    }
    if (auto s = root.optional_object("lifetime", section_doc("lifetime"))) m.lifetime = lifetime::parse_settings(*s, m.common, days);
  };
  d.present = [](const Mission& m) { return m.lifetime.has_value(); };
  d.needs = [](const Mission&) { return std::vector<Analysis>{}; };
  d.run = [](const Mission& m, const RunContext& ctx, Results& r) {
    require_section(m.lifetime.has_value(), m, "/lifetime");
    // The compliance draws cut the tether with the survivability model's hazard when the mission has one.
    const coupling::MissionModels models = coupled_models(m);
    // The large-object flux (a Kessler integral at every 5 km) is read only by the collisions of the matrix: a sweep
    // or dispersion that asks for no matrix does not compute it.
    const bool collisions = m.lifetime->outputs.closed().matrix;
    r.lifetime = lifetime::run(*m.lifetime, m.common, ctx, coupling::cut_hazard(models),
                               collisions ? coupling::large_object_flux(models) : lifetime::LargeObjectFlux{});
  };
  d.has_result = [](const Results& r) { return r.lifetime.has_value(); };
  // Which lifetime outputs a result name needs is the lifetime module's (lifetime::outputs_for).
  d.request_outputs = [](Mission& m, const std::vector<std::string>& members, bool columns) {
    if (!m.lifetime) return;
    const lifetime::Outputs o = lifetime::outputs_for(members);
    m.lifetime->outputs = columns ? o | lifetime::column_outputs() : o;
  };
  d.to_json = [](const Results& r) { return lifetime::to_json(*r.lifetime); };
  d.report = [](report::Document& doc, const Mission& m, const Results& r) {
    lifetime::add_report_section(doc, m.common, *m.lifetime, *r.lifetime);
  };
  // The compliance verdicts (intact and severed) open the combined report, each with its basis (issue #12).
  d.opening = [](report::Document& doc, const Mission&, const Results& r) {
    lifetime::add_compliance_section(doc, *r.lifetime);
  };
  d.findings = [](report::Table& t, const Mission&, const Results& r) {
    const auto& l = *r.lifetime;
    t.rows.push_back({"orbit lifetime", fmt::format("{} days with {} km of tether (decay {})", num(l.lifetime_days, 3),
                                                    num(l.tether_length_m / 1e3, 4), format_utc_date(l.decay_unix_s)),
                      l.basis});
    if (l.worst_case_days)
      t.rows.push_back({"  lifetime, worst case", num(*l.worst_case_days, 3) + " days", l.worst_case_basis});
    if (l.monte_carlo)
      t.rows.push_back({"  lifetime over the solar cycle",
                        fmt::format("median {} days (5–95 %: {}–{} days)", num(l.monte_carlo->median_days, 3),
                                    num(l.monte_carlo->p05_days, 3), num(l.monte_carlo->p95_days, 3)),
                        fmt::format("{} cases, random start phase in an F10.7 cycle {}–{} sfu", l.monte_carlo->cases,
                                    num(l.monte_carlo->cycle.min_sfu), num(l.monte_carlo->cycle.max_sfu))});
    for (const auto& b : l.bands)
      t.rows.push_back({std::string("  lifetime, ") + lifetime::level_label(b.level) + " activity",
                        num(b.lifetime_days, 3) + " days", "activity table (CIRA-2012-style, provenance unconfirmed)"});
  };
  d.sweep_columns = {"lifetime.lifetime_days"};
  d.column_notes = lifetime_column_notes;
  return d;
}

}  // namespace dtes::cli
