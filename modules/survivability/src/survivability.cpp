// The survivability physics: both models' mission survival, knot sizing, times, curves and the Monte Carlo run.
// Parsing is in settings.cpp, JSON output in output.cpp.
#include "dtes/survivability/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <limits>

#include "dtes/error.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::survivability {
namespace {

constexpr int kTimePoints = 51;
constexpr int kKnotPoints = 81;
constexpr double kHorizonDays = 1e15;  // beyond this, "never"


// Time at which a non-increasing survival(t) (survival(0) ≥ target) falls to `target`; nullopt if not by the horizon.
// The bracket doubles from start_days (as boost::math::bracket_and_solve_root would, but with the horizon as "never").
template <class F>
std::optional<double> time_to_reach(F&& survival, double target, double start_days) {
  double lo = 0, hi = std::max(start_days, 1e-9);
  while (survival(hi) >= target) {
    lo = hi;
    hi *= 2;
    if (hi > kHorizonDays) return std::nullopt;
  }
  // survival is smooth on the bracket (the profile is piecewise linear, the rate integral continuous): TOMS 748
  // converges superlinearly where bisection needs ~45 halvings for the same 1e-13 relative width.
  if (survival(lo) == target) return lo;
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve([&](double t) { return survival(t) - target; }, lo, hi,
                                                        [](double x, double y) { return y - x <= 1e-13 * y; },
                                                        iterations);
  return 0.5 * (a + b);
}

// ∫₀^∞ survival dt, split at `breaks` (profile kinks); nullopt when survival does not fall below 1e-12.
template <class F>
std::optional<double> mean_time(F&& survival, double start_days, std::vector<double> breaks) {
  double hi = std::max(start_days, 1e-9);
  while (survival(hi) > 1e-12) {
    hi *= 2;
    if (hi > kHorizonDays) return std::nullopt;
  }
  breaks.push_back(0.0);
  breaks.push_back(hi);
  std::sort(breaks.begin(), breaks.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = std::min(breaks[i + 1], hi);
    if (b <= a) continue;
    // Survival is non-increasing, so what is left is at most survival(a)·(hi − a): stop when that cannot change the
    // sum (a decay history has hundreds of pieces where survival has already fallen to nothing, and a relative
    // tolerance on a piece of denormal values never converges).
    if (sum > 0 && survival(a) * (hi - a) <= 1e-15 * sum) break;
    // Between kinks the survival is smooth and a 31-point rule is exact to round-off; with hundreds of pieces (a decay
    // history) the adaptive depth is capped so that round-off in the error estimate cannot drive it to 2^15 levels.
    sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(survival, a, b, breaks.size() > 64 ? 3 : 15,
                                                                         1e-11);
  }
  return sum;
}

std::vector<double> log_grid(long long lo, long long hi, int points) {
  std::vector<double> g;
  for (int i = 0; i < points; ++i) {
    const double v = std::round(std::exp(std::log(static_cast<double>(lo)) +
                                         (std::log(static_cast<double>(hi)) - std::log(static_cast<double>(lo))) *
                                             i / (points - 1)));
    if (g.empty() || v > g.back()) g.push_back(v);
  }
  return g;
}

}  // namespace

void check_monte_carlo_work(long long trials, double mu, int strands, const std::string& path) {
  if (trials <= 0) return;
  if (!(mu <= kMaxMonteCarloCutsPerStrand))
    throw InputError(fmt::format(
        "{}: the Monte Carlo holds every cut of a trial, and μ = {:.4g} expected cuts per strand over the mission "
        "exceeds its limit of {:.0e} (memory per trial grows with μ); set trials to 0 to skip the Monte Carlo (the "
        "closed forms do not need it)",
        path, mu, kMaxMonteCarloCutsPerStrand));
  const double draws = monte_carlo_expected_draws(trials, mu, strands);
  if (!(draws <= kMaxMonteCarloDraws)) {
    const auto most = static_cast<long long>(kMaxMonteCarloDraws / (mu * strands + 1.0));
    throw InputError(fmt::format(
        "{}: {} trials would draw about {:.3g} random numbers (trials × (μ·m + 1), μ = {:.4g} expected cuts per "
        "strand, m = {}), above the Monte Carlo's limit of {:.0e}; use fewer trials (at most {} here), or 0 to skip "
        "the Monte Carlo",
        path, trials, draws, mu, strands, kMaxMonteCarloDraws, most));
  }
}


double CutRateProfile::factor_at(double t) const {
  if (empty()) return 1.0;
  if (t >= time_days.back()) return factor.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(time_days.begin(), time_days.end(), t) -
                                          time_days.begin()) - 1;
  const double w = (t - time_days[i]) / (time_days[i + 1] - time_days[i]);
  return factor[i] + w * (factor[i + 1] - factor[i]);
}

double CutRateProfile::integral(double t) const { return CutRateIntegral(*this)(t); }

CutRateIntegral::CutRateIntegral(const CutRateProfile& p) : p_(p) {
  if (p.empty()) return;
  cumulative_.push_back(0.0);
  for (std::size_t i = 0; i + 1 < p.time_days.size(); ++i)  // trapezoids: f is linear on each piece
    cumulative_.push_back(cumulative_.back() +
                          (p.time_days[i + 1] - p.time_days[i]) * 0.5 * (p.factor[i] + p.factor[i + 1]));
}

double CutRateIntegral::operator()(double t) const {
  if (p_.empty()) return t;
  const auto& T = p_.time_days;
  if (!(t > T.front())) return 0.0;
  if (t > T.back()) return cumulative_.back() + (t - T.back()) * p_.factor.back();  // f held at its last value
  const auto i = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  if (i + 1 >= T.size()) return cumulative_.back();  // t == the last point
  return cumulative_[i] + (t - T[i]) * 0.5 * (p_.factor[i] + p_.factor_at(t));
}

namespace {
// Every band point: the closed forms at its rates (no Monte Carlo), on the mission's knot grid (MODEL.md §16).
std::vector<RateBandResult> run_rate_bands(const Settings& s, const Common& common, const RunContext& ctx,
                                           const Result& mission) {
  std::vector<RateBandResult> out;
  for (const RateBand& band : s.rate_bands) {
    RateBandResult br{band.name, band.description, band.short_name.empty() ? band.name : band.short_name, {}};
    for (const RatePoint& p : band.points) {
      Settings at = s;
      at.rate_bands.clear();
      at.monte_carlo.trials = 0;
      at.cuts_per_strand_per_day = p.cuts_per_strand_per_day;
      at.large_particle_cuts_per_day = p.large_particle_cuts_per_day;
      at.curve_knots = mission.curve_knots;
      Result x = run(at, common, ctx);
      br.cases.push_back({p, x.paper, x.accumulating, std::move(x.paper_vs_knots), std::move(x.accumulating_vs_knots),
                          std::move(x.paper_vs_time), std::move(x.accumulating_vs_time)});
    }
    out.push_back(std::move(br));
  }
  return out;
}
// The run's inputs as the result states them (checked: a rate to work with), before any model runs.
Result stated_inputs(const Settings& s, const Common& common) {
  if (s.until_reentry && !(s.mission_days > 0))
    throw InputError(fmt::format("/survivability/mission_days: \"{}\" needs the orbital lifetime (the CLI fills it "
                                 "from the lifetime analysis)", kUntilReentry));
  if (!s.cuts_per_strand_per_day)
    throw InputError(
        "/survivability/cuts_per_strand_per_day: no cut rate — give cuts per strand per day here, or add a /debris "
        "section so that `dtes survive` takes it from the debris module");
  Result r;
  r.strands = s.strands;
  r.knots = s.knots;
  r.length_m = s.length_m;
  // The mass this tether costs (MODEL.md §9 "Tether mass"): m strands of ρ·A over the deployed length, and the system
  // with both end bodies; the optimizer's mass objective reads these (a design trade of survival against mass).
  r.tether_mass_kg = common.tether.density_kg_m3 * common.tether.area_m2() * s.length_m * s.strands;
  r.system_mass_kg = common.total_mass_kg() + r.tether_mass_kg;
  r.mission_days = s.mission_days;
  r.period_days = s.period_days;
  r.periods = s.mission_days / s.period_days;
  r.target = s.target;
  r.cuts_per_strand_per_day = *s.cuts_per_strand_per_day;
  r.q_source = s.q_source.empty() ? "Settings::cuts_per_strand_per_day" : s.q_source;
  r.common_cause_per_day = s.common_cause_per_day;
  r.has_profile = !s.cut_rate_profile.empty();
  r.until_reentry = s.until_reentry;
  r.exposure_basis = !s.exposure_basis.empty() ? s.exposure_basis
                     : r.has_profile ? "given cut-rate profile over the mission (/survivability/cut_rate_profile)"
                                     : "constant rates over the given mission (/survivability/mission_days)";
  r.knot_length_m = s.knot_length_m;
  r.knot_hits_per_knot_per_day = s.knot_length_m * *s.cuts_per_strand_per_day / s.length_m;
  r.large_particle_cuts_per_day = s.large_particle_cuts_per_day.value_or(0.0);
  r.large_particle_source = s.large_particle_cuts_per_day
                                ? (s.large_particle_source.empty() ? "Settings::large_particle_cuts_per_day"
                                                                   : s.large_particle_source)
                                : "not given (no /debris section and no /survivability/large_particle_cuts_per_day):"
                                  " 0 assumed";
  return r;
}

// The Monte Carlo of the accumulating process (not run with trials = 0), against its closed form: the mission's
// (uniform knots) or the drawn layout's; q_day and cc_per_day the rates the profile f(t) scales.
void run_accumulating_monte_carlo(Result& r, const Settings& s, const RunContext& ctx,
                                  const CutRateIntegral& rate_integral, double q_day, double cc_per_day) {
  if (s.monte_carlo.trials <= 0) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    MonteCarloResult& mc = r.monte_carlo;
    mc.settings = s.monte_carlo;
    mc.run = false;
    MonteCarloInput none;
    none.trials = 0;
    mc.output = simulate(none);
    mc.closed_form_mission_survival = mc.z_score = nan;
  } else {
    MonteCarloInput in;
    in.mu_per_strand = r.cuts_per_strand_mission;
    in.common_cause_events = r.common_cause_mission;
    in.strands = s.strands;
    in.knots = s.knots;
    if (s.monte_carlo.knot_spacing == KnotSpacing::random) in.knot_positions = random_knot_layout(s.knots, s.monte_carlo.seed);
    const double total = rate_integral(s.mission_days);
    for (double t : r.time_days) in.tally_fractions.push_back(total > 0 ? rate_integral(t) / total : 1.0);
    in.tally_fractions.back() = 1.0;  // exactly the mission end
    in.trials = s.monte_carlo.trials;
    in.seed = s.monte_carlo.seed;
    in.threads = ctx.threads;
    MonteCarloResult& mc = r.monte_carlo;
    mc.settings = s.monte_carlo;
    mc.run = true;
    mc.output = simulate(in);
    r.monte_carlo_vs_time = mc.output.survival;
    r.monte_carlo_se_vs_time = mc.output.standard_errors;
    if (in.knot_positions.empty()) {
      mc.closed_form_mission_survival = r.accumulating.mission_survival;
    } else {
      const auto l = segment_fractions(in.knot_positions);
      mc.closed_form_mission_survival =
          std::exp(accumulating_log_survival_layout(in.mu_per_strand, l, s.strands) - in.common_cause_events);
      for (double t : r.time_days)
        r.layout_vs_time.push_back(std::exp(accumulating_log_survival_layout(q_day * rate_integral(t), l, s.strands) -
                                                  cc_per_day * rate_integral(t)));
    }
    const double se = mc.output.standard_error;
    mc.z_score = se > 0 ? (mc.output.mission_survival - mc.closed_form_mission_survival) / se : 0.0;
  }
}

// The knot axis of the survival-vs-knots curves, kKnotPoints log-spaced from 1: to 10 × the design, the sizings and
// the optima, and at least to the knots table's largest listed count (table_knot_counts), so that every row the
// table lists is on the curve too.
std::vector<double> knot_curve(const Result& r, long long n, bool paper_case) {
  long long hi = std::max(table_knot_counts(paper_case).back(), 10 * std::max(n, 1LL));
  for (const auto& k : {r.paper.knots_for_target, r.accumulating.knots_for_target, r.paper.best_knots,
                        r.accumulating.best_knots})
    if (k) hi = std::max(hi, std::min(kMaxKnots, 10 * std::max(*k, 1LL)));
  return log_grid(1, hi, kKnotPoints);
}

}  // namespace

Result run(const Settings& s, const Common& common, const RunContext& ctx) {
  Result r = stated_inputs(s, common);

  const auto& prof = s.cut_rate_profile;
  const int m = s.strands;
  const long long n = s.knots;
  const double q_day = *s.cuts_per_strand_per_day;
  // Common cause λ_c(n) = n·λ_k + λ₀ per day (MODEL.md §9): knot hits grow with n, the rest does not.
  const double lambda0_day = s.common_cause_per_day + r.large_particle_cuts_per_day;
  const double lambdak_day = r.knot_hits_per_knot_per_day;
  auto cc_rate = [&](long long knots) { return lambda0_day + static_cast<double>(knots) * lambdak_day; };
  const CutRateIntegral rate_integral(prof);
  auto mu_at = [&](double t) { return q_day * rate_integral(t); };
  auto cc_at = [&](double t) { return cc_rate(n) * rate_integral(t); };
  r.cuts_per_strand_mission = mu_at(s.mission_days);
  r.common_cause_total_per_day = cc_rate(n);
  r.common_cause_mission = cc_at(s.mission_days);
  const double f_mission = rate_integral(s.mission_days);  // ∫f over the mission
  r.rate_factor_mission_days = f_mission;
  auto cc_mission = [&](long long knots) { return cc_rate(knots) * f_mission; };
  check_monte_carlo_work(s.monte_carlo.trials, r.cuts_per_strand_mission, m, s.monte_carlo.trials_path);
  r.q_per_period = r.cuts_per_strand_mission * s.period_days / s.mission_days;
  std::vector<double> breaks;
  for (double t : prof.time_days) breaks.push_back(t);

  // ---- Paper: α(q, n)^(t/τ)·e^(−λ̄_c(n)·t), q and λ̄_c the mission-mean rates (the common cause is ours) ----
  const double mean_factor = s.mission_days > 0 ? f_mission / s.mission_days : 1.0;
  auto paper_at = [&](long long knots, double t) {
    return paper_mission_survival(r.q_per_period, knots, t / s.period_days, m) *
           std::exp(-cc_rate(knots) * mean_factor * t);
  };
  {
    ModelResult& p = r.paper;
    const double la = paper_log_alpha(r.q_per_period, n, m);
    r.paper_alpha_per_period = std::exp(la);
    p.valid = paper_valid(r.q_per_period, n);
    p.mission_survival = paper_at(n, s.mission_days);
    const KnotSizing ks =
        paper_knot_sizing(r.q_per_period, r.periods, m, s.target, lambda0_day * f_mission, lambdak_day * f_mission);
    p.knots_for_target = ks.knots_for_target;
    p.best_knots = ks.best_knots;
    p.best_survival = std::exp(ks.best_log_survival);
    p.target_reachable = ks.target_reachable;
    if (p.knots_for_target) {
      const long long k = *p.knots_for_target;
      p.knot_spacing_m = s.length_m / (static_cast<double>(k) + 1);
      p.survival_at_knots_for_target = paper_at(k, s.mission_days);
      if (k > 0) p.survival_at_one_fewer = paper_at(k - 1, s.mission_days);
    }
    const double loss_per_day = -la / s.period_days + cc_rate(n) * mean_factor;  // −d ln P/dt
    if (p.valid && loss_per_day > 0) {
      p.mean_time_to_severing_days = 1.0 / loss_per_day;  // ∫ e^(−loss·t) dt
      p.time_to_target_days = -std::log(s.target) / loss_per_day;
    }
  }

  // ---- Accumulating: [1 − (1 − e^(−μ(t)/S))^m]^S · e^(−Λ(t)) ----
  auto acc_log = [&](double mu, double cc, long long knots) { return accumulating_log_survival(mu, knots, m) - cc; };
  auto acc_at_time = [&](double t) { return std::exp(acc_log(mu_at(t), cc_at(t), n)); };
  {
    ModelResult& a = r.accumulating;
    const double mu = r.cuts_per_strand_mission;
    a.mission_survival = std::exp(acc_log(mu, cc_mission(n), n));
    const KnotSizing ks = accumulating_knot_sizing(mu, m, s.target, lambda0_day * f_mission, lambdak_day * f_mission);
    a.knots_for_target = ks.knots_for_target;
    a.best_knots = ks.best_knots;
    a.best_survival = std::exp(ks.best_log_survival);
    a.target_reachable = ks.target_reachable;
    if (a.knots_for_target) {
      const long long k = *a.knots_for_target;
      a.knot_spacing_m = s.length_m / (static_cast<double>(k) + 1);
      a.survival_at_knots_for_target = std::exp(acc_log(mu, cc_mission(k), k));
      if (k > 0) a.survival_at_one_fewer = std::exp(acc_log(mu, cc_mission(k - 1), k - 1));
    }
    const double start = std::max(s.mission_days, breaks.empty() ? 0.0 : breaks.back());
    a.mean_time_to_severing_days = mean_time(acc_at_time, start, breaks);
    a.time_to_target_days = time_to_reach(acc_at_time, s.target, start);
  }

  // ---- Curves ----
  for (int i = 0; i < kTimePoints; ++i) {
    const double t = s.mission_days * i / (kTimePoints - 1);
    r.time_days.push_back(t);
    r.paper_vs_time.push_back(paper_at(n, t));
    r.accumulating_vs_time.push_back(acc_at_time(t));
  }
  {
    r.curve_knots = s.curve_knots.empty() ? knot_curve(r, n, common.is_paper_case()) : s.curve_knots;
    for (double kd : r.curve_knots) {
      const auto k = static_cast<long long>(kd);
      r.paper_vs_knots.push_back(paper_at(k, s.mission_days));
      r.accumulating_vs_knots.push_back(std::exp(acc_log(r.cuts_per_strand_mission, cc_mission(k), k)));
    }
  }

  run_accumulating_monte_carlo(r, s, ctx, rate_integral, q_day, cc_rate(n));
  r.rate_basis = s.rate_basis;
  r.rate_bands = run_rate_bands(s, common, ctx, r);
  return r;
}

}  // namespace dtes::survivability
