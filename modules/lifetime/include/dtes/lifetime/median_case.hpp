#pragma once
// The decay history of the solar-cycle Monte Carlo's median case (MODEL.md §10): what a caller following "the
// lifetime" in time needs when the headline is the Monte Carlo's median (the re-entry exposure of #12, whose Λ =
// ∫λ(h(t))dt runs along this history). The Monte Carlo keeps only each case's lifetime, not its history (1 000 cases
// × thousands of steps); one case is re-run here from its recorded start phase, which reproduces it exactly.
#include <cstddef>
#include <vector>

#include "dtes/lifetime/model.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::lifetime {

struct CaseHistory {
  std::size_t case_index = 0;  // in the Monte Carlo's case order
  double start_phase = 0;
  std::vector<double> time_days, cm_altitude_km;  // from the epoch to re-entry (or the horizon)
  double lifetime_days = 0;
  bool beyond_horizon = false;  // the decay was stopped at /lifetime/horizon_years
};

// The median case: the upper of the two middle cases for an even count (the longer exposure, the conservative side),
// ties kept in case order. `mc` must have at least one case.
std::size_t median_case_index(const MonteCarloResult& mc);
CaseHistory median_case_history(const Settings& s, const Common& common, const MonteCarloResult& mc);

}  // namespace dtes::lifetime
