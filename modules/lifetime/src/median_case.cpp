// The Monte Carlo's median case re-run with its decay history (median_case.hpp).
#include "dtes/lifetime/median_case.hpp"

#include <algorithm>
#include <numeric>

#include "dtes/constants.hpp"
#include <stdexcept>

namespace dtes::lifetime {

std::size_t median_case_index(const MonteCarloResult& mc) {
  if (mc.lifetime_days.empty()) throw std::logic_error("median_case_index: a Monte Carlo without cases");
  std::vector<std::size_t> order(mc.lifetime_days.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return mc.lifetime_days[a] < mc.lifetime_days[b]; });
  return order[order.size() / 2];
}

CaseHistory median_case_history(const Settings& s, const Common& common, const MonteCarloResult& mc) {
  CaseHistory h;
  h.case_index = median_case_index(mc);
  SolarCycle cycle = mc.cycle;
  cycle.start_phase = mc.start_phase[h.case_index];
  h.start_phase = cycle.start_phase;
  const auto atm = make_orbit_atmosphere(s, cycle_spec(s.atmosphere, cycle));
  const DecayResult d = decay(make_system(s, common, common.deployed_length_m), *atm, common.orbit.altitude_m(),
                              decay_options(s, common));
  h.beyond_horizon = d.beyond_horizon;
  h.time_days.reserve(d.time_s.size());
  h.cm_altitude_km.reserve(d.time_s.size());
  for (std::size_t i = 0; i < d.time_s.size(); ++i) {
    h.time_days.push_back(d.time_s[i] / constants::seconds_per_day);
    h.cm_altitude_km.push_back(d.cm_altitude_m[i] / 1e3);
  }
  h.lifetime_days = d.lifetime_s / constants::seconds_per_day;
  return h;
}

}  // namespace dtes::lifetime
