// Verdicts from censored decays (issue #26 item 5, MODEL.md §15 "Censored verdicts"). A caller that reads only the
// compliance verdicts (dtes optimize) needs of each solar-cycle case only its lifetime when it re-enters before the
// latest limit date read, and otherwise only that it is still in orbit then: its decay may stop there. The verdicts
// are those of the full analysis; the statistics the censoring hides are NaN (JSON null), never a stopped decay's
// time passed off as a lifetime.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "dtes/constants.hpp"
#include "dtes/lifetime/model.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/parallel.hpp"
#include "dtes/progress.hpp"
#include "headline_basis.hpp"

namespace dtes::lifetime {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The decays stop this long after the latest limit date read: a percentile resting on the stopped cases alone is
// then past the limit by at least this much (a FAIL for certain), not equal to it.
constexpr double kCensoringMarginDays = 30;

// The cases run in blocks of this many (a fixed size: which cases run never depends on the thread count).
constexpr std::size_t kCaseBlock = 20;

// The Monte Carlo's lifetimes as far as the censoring lets them be known.
struct CensoredCases {
  std::size_t n = 0;
  std::size_t run = 0;             // cases decayed (the first `run`; the rest were not needed for the verdicts)
  double at_days = 0;              // the censoring time, from the epoch
  std::vector<double> days;        // per case: its lifetime, NaN when its decay was stopped or not run
  std::vector<double> resolved;    // ascending: the lifetimes ending before the censoring time
  int stopped = 0;                 // cases whose decay was stopped
};

// Every case ending before the censoring time lies below every other (a stopped case, or one ending after it), so
// when every case ran the sorted resolved lifetimes are the lowest order statistics of all n exactly.
std::optional<double> exact_quantile(const CensoredCases& c, double p) {
  if (c.run < c.n) return std::nullopt;  // a case not run could lie anywhere
  const std::vector<double>& v = c.resolved;
  const double x = p * static_cast<double>(c.n - 1);
  const auto i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= c.n) return v.size() == c.n ? std::optional<double>(v.back()) : std::nullopt;
  const double w = x - static_cast<double>(i);
  if (i + 1 < v.size()) return v[i] + w * (v[i + 1] - v[i]);  // as quantile_sorted over all n
  if (i < v.size() && w == 0) return v[i];                    // its v[i] + 0·(v[i+1] − v[i])
  return std::nullopt;
}

double or_nan(const std::optional<double>& x) { return x ? *x : kNaN; }

// The solar-cycle cases as run_monte_carlo draws them (case i's phase from the seed and i alone), each decay stopped
// at `at_s` after the epoch, a block at a time until n − ⌊p(n − 1)⌋ cases are past that time: then the order
// statistics the percentile p reads are past it too, whatever the cases not run, and every verdict read is FAIL.
CensoredCases decay_cases(const Settings& s, const Common& c, double at_s, const RunContext& ctx) {
  CensoredCases out;
  out.n = static_cast<std::size_t>(s.monte_carlo.cases);
  out.at_days = at_s / constants::seconds_per_day;
  out.days.assign(out.n, kNaN);
  std::vector<char> resolved(out.n);
  const auto rank = static_cast<std::size_t>(std::floor(s.compliance_percentile * static_cast<double>(out.n - 1)));
  std::size_t past = 0;  // cases run that are not down before the censoring time
  DecayOptions o = decay_options(s, c);
  o.record_history = false;
  o.horizon_s = at_s;  // the decay checks it after each step: up to there, the steps are the full decay's
  const TetheredSystem sys = make_system(s, c, c.deployed_length_m);
  Progress bar("lifetime Monte Carlo (censored for the verdicts)", out.n);
  while (out.run < out.n && past < out.n - rank) {
    const std::size_t from = out.run, to = std::min(out.n, from + kCaseBlock);
    parallel_for(to - from, [&](std::size_t k) {
      const std::size_t i = from + k;
      SolarCycle cyc = s.monte_carlo.cycle;
      cyc.start_phase = monte_carlo_phase(s.monte_carlo.seed, i);
      const auto atm = make_orbit_atmosphere(s, cycle_spec(s.atmosphere, cyc));
      const DecayResult d = decay(sys, *atm, c.orbit.altitude_m(), o);
      out.days[i] = d.beyond_horizon ? kNaN : d.lifetime_s / constants::seconds_per_day;
      resolved[i] = !d.beyond_horizon && d.lifetime_s < at_s;
      bar.advance();
    }, ctx.threads);
    for (std::size_t i = from; i < to; ++i) {
      if (resolved[i]) out.resolved.push_back(out.days[i]);
      else ++past;
      out.stopped += !resolved[i] && std::isnan(out.days[i]);
    }
    out.run = to;
  }
  std::sort(out.resolved.begin(), out.resolved.end());
  return out;
}

// The headline Monte Carlo: each statistic exact, or NaN when it rests on a case past the censoring time.
MonteCarloResult censored_monte_carlo(const Settings& s, const CensoredCases& cc) {
  MonteCarloResult mc;
  mc.cases = static_cast<int>(cc.n);
  mc.seed = s.monte_carlo.seed;
  mc.cycle = s.monte_carlo.cycle;
  for (std::size_t i = 0; i < cc.n; ++i) mc.start_phase.push_back(monte_carlo_phase(mc.seed, i));
  mc.lifetime_days = cc.days;
  mc.median_days = or_nan(exact_quantile(cc, 0.5));
  mc.p05_days = or_nan(exact_quantile(cc, 0.05));
  mc.p95_days = or_nan(exact_quantile(cc, 0.95));
  const bool all = cc.resolved.size() == cc.n;
  mc.mean_days = all ? std::accumulate(cc.resolved.begin(), cc.resolved.end(), 0.0) / static_cast<double>(cc.n) : kNaN;
  mc.min_days = cc.resolved.empty() || cc.run < cc.n ? kNaN : cc.resolved.front();
  mc.max_days = all ? cc.resolved.back() : kNaN;
  return mc;
}

// headline() in lifetime.cpp on the censored Monte Carlo: the same text when nothing it states was censored.
void censored_headline(Result& r, const Settings& s, const CensoredCases& cc) {
  const MonteCarloResult& m = *r.monte_carlo;
  r.lifetime_days = m.median_days;
  r.basis = detail::monte_carlo_basis(m, cc.at_days);
  if (std::isnan(m.median_days))
    r.basis = fmt::format("{} (median {} days)", r.basis, detail::stated_days(m.median_days, cc.at_days));
  if (r.beyond_horizon) r.basis += detail::horizon_note(s);
  r.decay_unix_s = s.epoch_unix_s + r.lifetime_days * constants::seconds_per_day;  // NaN with the median
}

}  // namespace

bool run_censored_verdicts(Result& r, const Settings& s, const Common& c, bool covered, double history_days,
                           const RunContext& ctx) {
  const int rules = std::min(s.verdict_censoring_rules, kComplianceRules);
  // The plain Monte Carlo basis only: its verdicts read the headline's own cases, one draw each.
  if (rules <= 0 || !covered || s.monte_carlo.cases <= 0 || s.compliance_basis != ComplianceBasis::monte_carlo ||
      s.severed_cut_positions > 0 || s.outputs.severed)
    return false;
  double limit_years = 0;
  for (int k = 0; k < rules; ++k) limit_years = std::max(limit_years, kComplianceLimitYears[static_cast<std::size_t>(k)]);
  const double at_s = s.end_of_mission_unix_s - s.epoch_unix_s + limit_years * constants::seconds_per_year +
                      kCensoringMarginDays * constants::seconds_per_day;
  if (!(at_s < decay_options(s, c).horizon_s)) return false;  // the horizon stops the decays first: nothing to gain

  const CensoredCases cc = decay_cases(s, c, at_s, ctx);
  Result t = r;
  // The verdicts as run_compliance reads them, each stopped case at the censoring time: a percentile that reads only
  // resolved cases is the full analysis's to the bit; one that reads a stopped case is a lower bound.
  MonteCarloResult bound = censored_monte_carlo(s, cc);
  for (double& d : bound.lifetime_days)
    if (std::isnan(d) || d >= cc.at_days) d = cc.at_days;
  t.monte_carlo = bound;
  run_compliance(t, s, c, covered, history_days, {}, {}, ctx);
  t.compliance.resize(static_cast<std::size_t>(rules));
  const bool exact = exact_quantile(cc, s.compliance_percentile).has_value();
  for (ComplianceEntry& e : t.compliance) {
    if (exact) continue;
    if (e.pass) return false;  // a PASS resting on a stopped decay is not known: the full analysis decides
    e.lower_bound = true;
    e.basis += fmt::format("; a lower bound: {} of the {} cases run were past {:.4g} days after the epoch (their "
                           "decays stopped there, a month past the {:g}-year limit date), so the {:g}th percentile is "
                           "past the limit (the verdict is the full analysis's)",
                           cc.run - cc.resolved.size(), cc.run, cc.at_days, limit_years,
                           100 * s.compliance_percentile);
  }
  t.monte_carlo = censored_monte_carlo(s, cc);
  censored_headline(t, s, cc);
  const std::string unrun =
      cc.run < cc.n ? fmt::format("; the other {} cases were not run: {} of those run were past that point, which puts "
                                  "the {:g}th percentile past it whatever the rest, so every statistic is null",
                                  cc.n - cc.run, cc.run - cc.resolved.size(), 100 * s.compliance_percentile)
                    : std::string();
  t.verdict_censoring = Result::VerdictCensoring{
      cc.at_days, cc.stopped, static_cast<int>(cc.run),
      fmt::format("verdicts only (issue #26): the solar-cycle decays were stopped {:.4g} days after the epoch, a "
                  "month past the latest limit date read ({:g} years after the end of the mission); {} of the {} "
                  "cases run had not re-entered by then{}. Statistics past that point are null (only known to exceed "
                  "it); the verdicts of the first {} rule(s) are the full analysis's",
                  cc.at_days, limit_years, cc.stopped, cc.run, unrun, rules)};
  r = std::move(t);
  return true;
}

}  // namespace dtes::lifetime
