// What a caller asks of the lifetime analysis (issue #24 item 1): which optional outputs a result name needs, and
// the verdicts' intact lifetimes without the severed configurations.
#include <limits>

#include "dtes/constants.hpp"
#include "dtes/lifetime/lifetime.hpp"
#include "dtes/parallel.hpp"

namespace dtes::lifetime {

Outputs outputs_for(const std::vector<std::string>& members) {
  Outputs o = Outputs::headline();
  // Members every run has (the headline, its basis and the decay history): nothing more to compute.
  static const char* const headline[] = {"atmosphere", "tether_length_m", "lifetime_days", "beyond_horizon", "basis",
                                         "chosen_atmosphere_days", "height_reference", "mean_geodetic_offset_km",
                                         "epoch_utc", "epoch_note", "decay_date", "end_of_mission_utc",
                                         "end_of_mission_source", "flux_note", "monte_carlo", "history_basis",
                                         "history"};
  for (const std::string& m : members) {
    bool known = false;
    for (const char* h : headline) known = known || m == h;
    if (known) continue;
    if (m == "by_length") o.by_length = true;
    else if (m == "bands" || m == "bands_note") o.bands = true;
    else if (m == "worst_case") o.worst_case = true;
    else if (m == "paper_comparison") o.paper_comparison = true;
    else if (m == "compliance" || m == "compliance_monte_carlo") o.compliance = true;
    else if (m == "severed") o.severed = true;
    else if (m == "compliance_matrix" || m == "large_object_collisions" || m == "large_object_basis") o.matrix = true;
    else return Outputs::everything();  // the whole result (""), or a name it does not have: every output
  }
  return o.closed();
}

Outputs column_outputs() {
  // to_json's members with numeric leaves outside arrays (a sweep CSV's columns): the headline's, worst_case,
  // compliance_monte_carlo and severed (draws, disposal reliability). The arrays (by_length, bands, paper_comparison,
  // compliance, compliance_matrix, large_object_collisions) have none.
  return outputs_for({"worst_case", "compliance_monte_carlo", "severed"});
}

SeveredResult intact_draws(const Settings& s, const Common& c, const std::vector<AtmosphereCase>& cases,
                           int draws_per_case, const MonteCarloResult* same_cases, const RunContext& ctx) {
  std::vector<double> days(cases.size());
  if (same_cases && same_cases->lifetime_days.size() == cases.size()) {
    days = same_cases->lifetime_days;  // the same decays: recording a history does not change their steps
  } else {
    parallel_for(cases.size(), [&](std::size_t i) {
      days[i] = lifetime_days(s, c, c.deployed_length_m, cases[i].spec);
    }, ctx.threads);
  }
  SeveredResult out;
  const auto per_case = static_cast<std::size_t>(draws_per_case);
  out.draws.resize(cases.size() * per_case);
  for (std::size_t j = 0; j < out.draws.size(); ++j) {
    out.draws[j].start_phase = cases[j / per_case].start_phase;
    out.draws[j].intact_days = days[j / per_case];
  }
  return out;
}

}  // namespace dtes::lifetime
