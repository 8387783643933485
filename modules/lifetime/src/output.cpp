// JSON output of the lifetime result (modules/lifetime/README.md "JSON output").
#include "dtes/lifetime/lifetime.hpp"

#include <cmath>

#include "dtes/constants.hpp"

namespace dtes::lifetime {

namespace {

// The joint draws (MODEL.md §15) and what each configuration's verdicts and the disposal reliability make of them.
template <class Verdicts>
nlohmann::json severed_json(const SeveredResult& sv, const Verdicts& verdicts) {
  using nlohmann::json;
  json sev = {{"basis", sv.basis}, {"cut_basis", sv.cut_basis}, {"draws", sv.draws.size()}};
  json rel;
  for (int k = 0; k < kComplianceRules; ++k) {
    const DisposalReliability& d = sv.reliability[k];
    rel[std::string(kComplianceRuleKeys[k])] = {{"rule", kComplianceRuleNames[k]},
                                                {"probability", d.probability},
                                                 {"ci95", {d.ci_low, d.ci_high}},
                                                 {"p_cut_before_reentry", d.p_cut_before_reentry},
                                                 {"draws", d.draws}};
  }
  sev["disposal_reliability"] = rel;
  json cut_day = json::array(), cut_at = json::array(), no_cut = json::array(), intact = json::array(),
       main = json::array(), sub = json::array();
  for (const JointDraw& w : sv.draws) {
    cut_day.push_back(w.cut_day);
    cut_at.push_back(w.cut_fraction_from_main);
    no_cut.push_back(w.p_no_cut);
    intact.push_back(w.intact_days);
    main.push_back(w.piece_days[0]);
    sub.push_back(w.piece_days[1]);
  }
  sev["joint_draws"] = {{"cut_day", cut_day}, {"cut_fraction_from_main", cut_at}, {"p_no_cut", no_cut},
                        {"intact_days", intact}, {"main_days", main}, {"sub_days", sub}};
  sev["bodies"] = json::array();
  for (const auto& b : sv.bodies) {
    json pf;
    for (int k = 0; k < kComplianceRules; ++k) pf[std::string(kComplianceRuleKeys[k])] = b.pass_fraction[k];
    sev["bodies"].push_back({{"body", b.body},
                             {"remnant_length_m", b.remnant_length_m},
                             {"mass_kg", b.mass_kg},
                             {"cd_area_m2", b.cd_area_m2},
                             {"lifetime_days", b.lifetime_days},
                             {"beyond_horizon", b.beyond_horizon},
                             {"decay_date", format_utc_date(b.decay_unix_s)},
                             {"compliance", verdicts(b.compliance)},
                             {"over_draws",
                              {{"p05_days", b.p05_days},
                               {"median_days", b.median_days},
                               {"p95_days", b.p95_days},
                               {"pass_fraction", pf}}}});
  }
  return sev;
}

}  // namespace

namespace {

nlohmann::json verdicts_json(const std::vector<ComplianceEntry>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : v) {
    a.push_back({{"rule", kComplianceRuleNames[static_cast<std::size_t>(e.rule)]},
                 {"limit_years", e.limit_years},
                 {"lifetime_years", e.lifetime_years},
                 {"basis", e.basis},
                 {"percentile", e.percentile},
                 {"decay_date", format_utc_date(e.decay_unix_s)},
                 {"verdict", e.pass ? "PASS" : "FAIL"},
                 {"margin_years", e.margin_years},
                 {"down_before_end_of_mission", e.down_before_end_of_mission}});
    if (e.lower_bound) a.back()["lower_bound"] = true;  // censored for the verdicts (verdict_censoring.cpp)
    if (!std::isnan(e.interval_low_years)) {  // a percentile of draws: its 95 % interval (null: open side)
      auto side = [](double y) { return std::isinf(y) ? nlohmann::json(nullptr) : nlohmann::json(y); };
      a.back()["percentile_interval_years"] = {side(e.interval_low_years), side(e.interval_high_years)};
      a.back()["settled"] = e.settled();
    }
  }
  return a;
}

// The verdicts, the matrix, the severed configurations and the large-object collisions, as far as computed.
void compliance_json(nlohmann::json& j, const Result& r) {
  using nlohmann::json;
  if (r.computed.compliance) j["compliance"] = verdicts_json(r.compliance);
  if (r.computed.matrix) {
    j["compliance_matrix"] = json::array();
    for (const MatrixRow& m : r.compliance_matrix) {
      auto number = [](const std::optional<double>& x) { return x ? json(*x) : json(nullptr); };
      j["compliance_matrix"].push_back({{"requirement", m.requirement}, {"clause", m.clause},
                                        {"configuration", m.configuration}, {"value", m.value},
                                        {"value_number", number(m.value_number)}, {"limit", m.limit},
                                        {"limit_number", number(m.limit_number)}, {"verdict", m.verdict},
                                        {"basis", m.basis}, {"margin", m.margin},
                                        {"margin_number", number(m.margin_number)}});
    }
  }
  if (r.computed.severed) j["severed"] = severed_json(r.severed, verdicts_json);
  if (r.computed.matrix) {
    j["large_object_collisions"] = json::array();
    for (const LargeObjectCollision& x : r.large_object_collisions)
      j["large_object_collisions"].push_back({{"configuration", x.configuration},
                                              {"expected_collisions", x.expected_collisions},
                                              {"probability", x.probability},
                                              {"exposure_days", x.exposure_days},
                                              {"area_m2", x.area_m2},
                                              {"verdict", x.pass ? "PASS" : "FAIL"}});
    j["large_object_basis"] = r.large_object_basis;
  }
}

nlohmann::json lengths_json(const std::vector<LengthLifetime>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& x : v) a.push_back({{"length_m", x.length_m}, {"lifetime_days", x.lifetime_days}});
  return a;
}

// By length, the activity bands and the paper comparison, as far as computed.
void tables_json(nlohmann::json& j, const Result& r) {
  using nlohmann::json;
  if (r.computed.by_length) j["by_length"] = lengths_json(r.by_length);
  if (r.computed.bands) {
    j["bands"] = json::array();
    for (const auto& b : r.bands)
      j["bands"].push_back({{"level", level_name(b.level)},
                            {"f107_sfu", level_f107_sfu(b.level)},
                            {"lifetime_days", b.lifetime_days},
                            {"by_length", lengths_json(b.by_length)}});
  }
  if (!r.bands_note.empty()) j["bands_note"] = r.bands_note;
  if (!r.flux_note.empty()) j["flux_note"] = r.flux_note;
  if (!r.computed.paper_comparison) return;
  j["paper_comparison"] = json::array();
  for (const auto& p : r.paper) {
    json lv;
    for (int l = 0; l < kActivityLevels; ++l) lv[level_name(static_cast<ActivityLevel>(l))] = p.by_level_days[l];
    json one;
    for (int l = 0; l < kActivityLevels; ++l) one[level_name(static_cast<ActivityLevel>(l))] = p.one_strand_by_level_days[l];
    j["paper_comparison"].push_back({{"length_m", p.length_m},
                                     {"paper_days", p.paper_days},
                                     {"by_level_days", lv},
                                     {"one_strand_by_level_days", one}});
  }
}

// The solar-cycle Monte Carlo (null without one), the compliance basis's own, and the decay history.
void monte_carlo_and_history_json(nlohmann::json& j, const Result& r) {
  if (r.monte_carlo) {
    const auto& m = *r.monte_carlo;
    // NaN only where the verdicts' censoring hides a value (verdict_censoring.cpp): null, not a number.
    auto known = [](double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); };
    nlohmann::json days = nlohmann::json::array();
    for (double d : m.lifetime_days) days.push_back(known(d));
    j["monte_carlo"] = {{"cases", m.cases},
                        {"seed", m.seed},
                        {"cycle", {{"min_sfu", m.cycle.min_sfu}, {"max_sfu", m.cycle.max_sfu},
                                   {"period_years", m.cycle.period_years}}},
                        {"median_days", known(m.median_days)},
                        {"p05_days", known(m.p05_days)},
                        {"p95_days", known(m.p95_days)},
                        {"mean_days", known(m.mean_days)},
                        {"min_days", known(m.min_days)},
                        {"max_days", known(m.max_days)},
                        {"start_phase", m.start_phase},
                        {"lifetime_days", days}};
  } else {
    j["monte_carlo"] = nullptr;
  }
  if (r.compliance_monte_carlo) {
    const auto& m = *r.compliance_monte_carlo;
    j["compliance_monte_carlo"] = {{"cases", m.cases}, {"seed", m.seed}, {"median_days", m.median_days},
                                   {"p05_days", m.p05_days}, {"p95_days", m.p95_days}};
  }
  j["history_basis"] = r.history_basis;
  j["history"] = {{"time_days", r.time_days}, {"cm_altitude_km", r.cm_altitude_km},
                  {"lower_altitude_km", r.lower_altitude_km}};
  if (!r.eccentricity.empty()) {
    j["history"]["eccentricity"] = r.eccentricity;
    j["history"]["cm_perigee_altitude_km"] = r.cm_perigee_altitude_km;
    j["history"]["cm_apogee_altitude_km"] = r.cm_apogee_altitude_km;
  }
}

}  // namespace

nlohmann::json to_json(const Result& r) {
  nlohmann::json j;
  j["atmosphere"] = r.atmosphere_name;
  j["tether_length_m"] = r.tether_length_m;
  j["lifetime_days"] = std::isnan(r.lifetime_days) ? nlohmann::json() : nlohmann::json(r.lifetime_days);
  j["beyond_horizon"] = r.beyond_horizon;
  j["basis"] = r.basis;
  j["chosen_atmosphere_days"] = r.chosen_atmosphere_days;
  if (r.worst_case_days)
    j["worst_case"] = {{"lifetime_days", *r.worst_case_days}, {"basis", r.worst_case_basis},
                       {"decay_date", format_utc_date(r.epoch_unix_s + *r.worst_case_days * constants::seconds_per_day)}};
  j["height_reference"] = r.height_reference;
  j["mean_geodetic_offset_km"] = r.mean_height_offset_m / 1e3;
  j["epoch_utc"] = format_utc_date(r.epoch_unix_s);
  if (!r.epoch_note.empty()) j["epoch_note"] = r.epoch_note;
  // NaN only when the verdicts' censoring hides the median (verdict_censoring.cpp): no date, not a wrong one.
  j["decay_date"] = std::isfinite(r.decay_unix_s) ? nlohmann::json(format_utc_date(r.decay_unix_s)) : nlohmann::json();
  if (r.verdict_censoring)
    j["verdict_censoring"] = {{"after_days", r.verdict_censoring->after_days},
                              {"censored_cases", r.verdict_censoring->censored_cases},
                              {"cases_run", r.verdict_censoring->cases_run},
                              {"note", r.verdict_censoring->note}};
  j["end_of_mission_utc"] = format_utc_date(r.end_of_mission_unix_s);
  j["end_of_mission_source"] = r.end_of_mission_source;
  compliance_json(j, r);
  tables_json(j, r);
  monte_carlo_and_history_json(j, r);
  return j;
}

}  // namespace dtes::lifetime
