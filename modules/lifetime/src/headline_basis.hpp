#pragma once
// The headline's basis text, shared by headline() (lifetime.cpp) and the censored verdicts (verdict_censoring.cpp):
// one wording, whether a statistic is known or only known to lie past the censoring time.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "dtes/lifetime/model.hpp"

namespace dtes::lifetime::detail {

// A Monte Carlo statistic as the basis states it: its value, or "> T" when it is NaN (past the censoring time T).
inline std::string stated_days(double days, double censored_at_days) {
  return std::isnan(days) ? fmt::format("> {:.4g}", censored_at_days) : fmt::format("{:.4g}", days);
}

// The Monte Carlo's median as a basis, before one run's statistics: what every run of these cases stands on (a trade
// study's lifetime column, headline_basis()).
inline std::string monte_carlo_median_basis(int cases, const SolarCycle& cycle) {
  return fmt::format("solar-cycle Monte Carlo median ({} cases, F10.7 {:g}–{:g} sfu over {:g} years)", cases,
                     cycle.min_sfu, cycle.max_sfu, cycle.period_years);
}

inline std::string monte_carlo_basis(const MonteCarloResult& m,
                                     double censored_at_days = std::numeric_limits<double>::quiet_NaN()) {
  return fmt::format("{}, 5–95 %: {}–{} days", monte_carlo_median_basis(m.cases, m.cycle),
                     stated_days(m.p05_days, censored_at_days), stated_days(m.p95_days, censored_at_days));
}

// Appended when the decay was stopped at /lifetime/horizon_years before re-entry.
inline std::string horizon_note(const Settings& s) {
  return fmt::format("; the decay was stopped at the {:g}-year horizon (/lifetime/horizon_years) before re-entry: "
                     "the lifetime is at least that", s.horizon_years);
}

}  // namespace dtes::lifetime::detail
