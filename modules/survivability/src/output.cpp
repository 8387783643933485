// JSON output of the survivability result (modules/survivability/README.md "JSON output").
#include "dtes/survivability/survivability.hpp"

namespace dtes::survivability {

namespace {
nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
nlohmann::json opt(const std::optional<long long>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json model_json(const ModelResult& m) {
  return {{"mission_survival", m.mission_survival},
          {"valid", m.valid},
          {"knots_for_target", opt(m.knots_for_target)},
          {"knot_spacing_m", opt(m.knot_spacing_m)},
          {"survival_at_knots_for_target", opt(m.survival_at_knots_for_target)},
          {"survival_at_one_fewer_knot", opt(m.survival_at_one_fewer)},
          {"mean_time_to_severing_days", opt(m.mean_time_to_severing_days)},
          {"time_to_target_days", opt(m.time_to_target_days)},
          {"target_reachable", m.target_reachable},
          {"best_knots", opt(m.best_knots)},
          {"best_survival", m.best_survival}};
}
}  // namespace

nlohmann::json to_json(const Result& r) {
  nlohmann::json j;
  // The mission's length as used (the orbital lifetime with "until_reentry") and how the exposure was obtained.
  j["mission_days"] = r.mission_days;
  j["exposure_basis"] = r.exposure_basis;
  j["tether_mass_kg"] = r.tether_mass_kg;
  j["system_mass_kg"] = r.system_mass_kg;
  j["inputs"] = {{"strands", r.strands},
                 {"knots", r.knots},
                 {"length_m", r.length_m},
                 {"mission_days", r.mission_days},
                 {"period_days", r.period_days},
                 {"periods", r.periods},
                 {"target", r.target},
                 {"cuts_per_strand_per_day", r.cuts_per_strand_per_day},
                 {"q_source", r.q_source},
                 {"cut_rate_profile", r.has_profile},
                 {"cuts_per_strand_mission", r.cuts_per_strand_mission},
                 {"q_per_period", r.q_per_period},
                 {"common_cause_per_day", r.common_cause_per_day},
                 {"knot_length_m", r.knot_length_m},
                 {"knot_hits_per_knot_per_day", r.knot_hits_per_knot_per_day},
                 {"large_particle_cuts_per_day", r.large_particle_cuts_per_day},
                 {"large_particle_source", r.large_particle_source},
                 {"common_cause_total_per_day", r.common_cause_total_per_day},
                 {"common_cause_mission", r.common_cause_mission}};
  for (const NamedModel& m : kSurvivalModels) j[std::string(m.key)] = model_json(r.*m.result);
  j["per_period"]["alpha_per_period"] = r.paper_alpha_per_period;
  const auto& mc = r.monte_carlo;
  auto if_run = [&](double v) { return mc.run ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["monte_carlo"] = {{"run", mc.run},
                      {"mission_survival", if_run(mc.output.mission_survival)},
                      {"standard_error", if_run(mc.output.standard_error)},
                      {"trials", mc.output.trials},
                      {"seed", mc.settings.seed},
                      {"knot_spacing", name_of(mc.settings.knot_spacing)},
                      {"closed_form_mission_survival", if_run(mc.closed_form_mission_survival)},
                      {"z_score", if_run(mc.z_score)},
                      {"mean_cuts_per_strand", if_run(mc.output.mean_cuts_per_strand)}};
  j["survival_vs_knots"] = {
      {"knots", r.curve_knots}, {"per_period", r.paper_vs_knots}, {"accumulating", r.accumulating_vs_knots}};
  j["survival_vs_time"] = {{"time_days", r.time_days},
                           {"per_period", r.paper_vs_time},
                           {"accumulating", r.accumulating_vs_time},
                           {"monte_carlo", mc.run ? nlohmann::json(r.monte_carlo_vs_time) : nlohmann::json(nullptr)},
                           {"monte_carlo_standard_error",
                            mc.run ? nlohmann::json(r.monte_carlo_se_vs_time) : nlohmann::json(nullptr)}};
  if (!r.layout_vs_time.empty()) j["survival_vs_time"]["accumulating_random_layout"] = r.layout_vs_time;
  // The rates' basis and the environment bands (MODEL.md §16): each point's environment percentile, its rates, and
  // both models' answers there (survival at the p % rate is the (100 − p) % survival).
  j["rate_basis"] = r.rate_basis.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.rate_basis);
  auto bands = nlohmann::json::array();
  for (const RateBandResult& b : r.rate_bands) {
    auto cases = nlohmann::json::array();
    for (const RateCase& c : b.cases) {
      nlohmann::json cj = {{"environment_percentile", c.point.percentile},
                           {"survival_percentile", 100 - c.point.percentile},
                           {"cuts_per_strand_per_day", c.point.cuts_per_strand_per_day},
                           {"large_particle_cuts_per_day", c.point.large_particle_cuts_per_day}};
      for (const NamedModel& m : kSurvivalModels) cj[std::string(m.key)] = model_json(c.*m.band_result);
      cases.push_back(cj);
    }
    bands.push_back({{"name", b.name}, {"description", b.description}, {"cases", cases}});
  }
  j["environment_bands"] = bands;
  return j;
}

}  // namespace dtes::survivability
