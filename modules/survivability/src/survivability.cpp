#include "dtes/survivability/survivability.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>

namespace dtes::survivability {
namespace {

constexpr long long kMaxRandomLayoutKnots = 10'000'000;  // random layouts are stored: 8 bytes per knot
constexpr int kTimePoints = 51;
constexpr int kKnotPoints = 81;
constexpr double kHorizonDays = 1e15;  // beyond this, "never"

// Cumulative rate factor ∫₀ᵗ f, t in days (f = 1 without a profile).
double rate_integral(const CutRateProfile& p, double t_days) { return p.empty() ? t_days : p.integral(t_days); }

// Time at which a non-increasing survival(t) (survival(0) ≥ target) falls to `target`; nullopt if not by the horizon.
template <class F>
std::optional<double> time_to_reach(F&& survival, double target, double start_days) {
  double lo = 0, hi = std::max(start_days, 1e-9);
  while (survival(hi) >= target) {
    lo = hi;
    hi *= 2;
    if (hi > kHorizonDays) return std::nullopt;
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (survival(mid) >= target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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
    sum += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(survival, a, b, 15, 1e-11);
  }
  return sum;
}

// Bounds on the Monte Carlo's work (README "Monte Carlo limits"). μ is known at parse time only when the cut rate is
// given in the section (the CLI may fill it from the debris module), so run() checks again.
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

double CutRateProfile::factor_at(double t) const {
  if (empty()) return 1.0;
  if (t >= time_days.back()) return factor.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(time_days.begin(), time_days.end(), t) -
                                          time_days.begin()) - 1;
  const double w = (t - time_days[i]) / (time_days[i + 1] - time_days[i]);
  return factor[i] + w * (factor[i + 1] - factor[i]);
}

double CutRateProfile::integral(double t) const {
  if (empty()) return t;
  double sum = 0;
  for (std::size_t i = 0; i + 1 < time_days.size() && time_days[i] < t; ++i) {
    const double b = std::min(t, time_days[i + 1]);
    sum += (b - time_days[i]) * 0.5 * (factor[i] + factor_at(b));  // trapezoid: f is linear on the piece
  }
  if (t > time_days.back()) sum += (t - time_days.back()) * factor.back();
  return sum;
}

Settings parse_settings(JsonObject& section, const Common& common) {
  Settings s;
  s.strands = common.tether.strands;
  s.knots = common.tether.knots;
  s.length_m = common.deployed_length_m;
  s.mission_days = section.number("mission_days", Bound::positive());
  s.period_days = section.number_or("period_days", 1.0, Bound::positive());
  s.target = section.number_or("target", 0.9,
                               Bound{[](double v) { return v > 0 && v < 1; }, "a number in (0, 1) (open interval)"});
  if (auto q = section.optional_number("cuts_per_strand_per_day", Bound::non_negative())) {
    s.cuts_per_strand_per_day = *q;
    s.q_source = section.path_of("cuts_per_strand_per_day");
  }
  s.common_cause_per_day = section.number_or("common_cause_per_day", 0.0, Bound::non_negative());

  if (auto p = section.optional_object("cut_rate_profile")) {
    s.cut_rate_profile.time_days = p->number_array("time_days", Bound::non_negative(), 1);
    s.cut_rate_profile.factor = p->number_array("factor", Bound::non_negative(), 1);
    const auto& t = s.cut_rate_profile.time_days;
    if (s.cut_rate_profile.factor.size() != t.size())
      p->fail("factor", fmt::format("expected {} numbers (one per /time_days entry), got {}", t.size(),
                                    s.cut_rate_profile.factor.size()));
    // fail() escapes '/' in keys, so array elements get their pointer here.
    if (t.front() != 0.0)
      throw InputError(fmt::format("{}/0: the profile must start at 0 days", p->path_of("time_days")));
    for (std::size_t i = 1; i < t.size(); ++i)
      if (!(t[i] > t[i - 1]))
        throw InputError(fmt::format("{}/{}: times must be strictly increasing", p->path_of("time_days"), i));
    p->finish();
  }

  if (auto mc = section.optional_object("monte_carlo")) {
    s.monte_carlo.trials = mc->integer_or("trials", s.monte_carlo.trials, 0, 10'000'000'000LL);
    s.monte_carlo.trials_path = mc->path_of("trials");
    s.monte_carlo.seed = static_cast<std::uint64_t>(
        mc->integer_or("seed", static_cast<long long>(s.monte_carlo.seed), 0, std::numeric_limits<long long>::max()));
    const std::string spacing = mc->choice_or("knot_spacing", {"equal", "random"}, "equal");
    s.monte_carlo.knot_spacing = spacing == "random" ? KnotSpacing::random : KnotSpacing::equal;
    if (s.monte_carlo.knot_spacing == KnotSpacing::random && s.knots > kMaxRandomLayoutKnots)
      mc->fail("knot_spacing", fmt::format("\"random\" stores every knot position; /tether/knots = {} exceeds {}",
                                           s.knots, kMaxRandomLayoutKnots));
    mc->finish();
  } else {
    s.monte_carlo.trials_path = section.path_of("monte_carlo") + "/trials";
  }
  // μ ≥ 0, so without a cut rate yet this still bounds the trials; run() checks again with the rate it is given.
  const double mu =
      s.cuts_per_strand_per_day ? *s.cuts_per_strand_per_day * rate_integral(s.cut_rate_profile, s.mission_days) : 0.0;
  check_monte_carlo_work(s.monte_carlo.trials, mu, s.strands, s.monte_carlo.trials_path);
  section.finish();
  return s;
}

Result run(const Settings& s, const Common& /*common*/) {
  if (!s.cuts_per_strand_per_day)
    throw InputError(
        "/survivability/cuts_per_strand_per_day: no cut rate — give cuts per strand per day here, or add a /debris "
        "section so that `dtes survive` takes it from the debris module");
  Result r;
  r.strands = s.strands;
  r.knots = s.knots;
  r.length_m = s.length_m;
  r.mission_days = s.mission_days;
  r.period_days = s.period_days;
  r.periods = s.mission_days / s.period_days;
  r.target = s.target;
  r.cuts_per_strand_per_day = *s.cuts_per_strand_per_day;
  r.q_source = s.q_source.empty() ? "Settings::cuts_per_strand_per_day" : s.q_source;
  r.common_cause_per_day = s.common_cause_per_day;
  r.has_profile = !s.cut_rate_profile.empty();

  const auto& prof = s.cut_rate_profile;
  const int m = s.strands;
  const long long n = s.knots;
  const double q_day = *s.cuts_per_strand_per_day, cc_day = s.common_cause_per_day;
  auto mu_at = [&](double t) { return q_day * rate_integral(prof, t); };
  auto cc_at = [&](double t) { return cc_day * rate_integral(prof, t); };
  r.cuts_per_strand_mission = mu_at(s.mission_days);
  r.common_cause_mission = cc_at(s.mission_days);
  check_monte_carlo_work(s.monte_carlo.trials, r.cuts_per_strand_mission, m, s.monte_carlo.trials_path);
  r.q_per_period = r.cuts_per_strand_mission * s.period_days / s.mission_days;
  std::vector<double> breaks;
  for (double t : prof.time_days) breaks.push_back(t);

  // ---- Paper: α(q, n)^(t/τ), q the mission-mean cuts per period ----
  {
    ModelResult& p = r.paper;
    const double la = paper_log_alpha(r.q_per_period, n, m);
    r.paper_alpha_per_period = std::exp(la);
    p.valid = paper_valid(r.q_per_period, n);
    p.mission_survival = paper_mission_survival(r.q_per_period, n, r.periods, m);
    p.knots_for_target = paper_knots_for_target(r.q_per_period, r.periods, m, s.target);
    if (p.knots_for_target) {
      const long long k = *p.knots_for_target;
      p.knot_spacing_m = s.length_m / (static_cast<double>(k) + 1);
      p.survival_at_knots_for_target = paper_mission_survival(r.q_per_period, k, r.periods, m);
      if (k > 0) p.survival_at_one_fewer = paper_mission_survival(r.q_per_period, k - 1, r.periods, m);
    }
    if (p.valid && la < 0) {
      p.mean_time_to_severing_days = s.period_days / -la;  // ∫ α^(t/τ) dt
      p.time_to_target_days = s.period_days * std::log(s.target) / la;
    }
  }

  // ---- Accumulating: [1 − (1 − e^(−μ(t)/S))^m]^S · e^(−Λ(t)) ----
  auto acc_log = [&](double mu, double cc, long long knots) { return accumulating_log_survival(mu, knots, m) - cc; };
  auto acc_at_time = [&](double t) { return std::exp(acc_log(mu_at(t), cc_at(t), n)); };
  {
    ModelResult& a = r.accumulating;
    const double mu = r.cuts_per_strand_mission, cc = r.common_cause_mission;
    a.mission_survival = std::exp(acc_log(mu, cc, n));
    a.knots_for_target = accumulating_knots_for_target(mu, m, s.target, cc);
    if (a.knots_for_target) {
      const long long k = *a.knots_for_target;
      a.knot_spacing_m = s.length_m / (static_cast<double>(k) + 1);
      a.survival_at_knots_for_target = std::exp(acc_log(mu, cc, k));
      if (k > 0) a.survival_at_one_fewer = std::exp(acc_log(mu, cc, k - 1));
    }
    const double start = std::max(s.mission_days, breaks.empty() ? 0.0 : breaks.back());
    a.mean_time_to_severing_days = mean_time(acc_at_time, start, breaks);
    a.time_to_target_days = time_to_reach(acc_at_time, s.target, start);
  }

  // ---- Curves ----
  for (int i = 0; i < kTimePoints; ++i) {
    const double t = s.mission_days * i / (kTimePoints - 1);
    r.time_days.push_back(t);
    r.paper_vs_time.push_back(paper_mission_survival(r.q_per_period, n, t / s.period_days, m));
    r.accumulating_vs_time.push_back(acc_at_time(t));
  }
  {
    long long hi = std::max<long long>(100, 10 * std::max(n, 1LL));
    for (const auto& k : {r.paper.knots_for_target, r.accumulating.knots_for_target})
      if (k) hi = std::max(hi, std::min(kMaxKnots, 10 * std::max(*k, 1LL)));
    r.curve_knots = log_grid(1, hi, kKnotPoints);
    for (double kd : r.curve_knots) {
      const auto k = static_cast<long long>(kd);
      r.paper_vs_knots.push_back(paper_mission_survival(r.q_per_period, k, r.periods, m));
      r.accumulating_vs_knots.push_back(std::exp(acc_log(r.cuts_per_strand_mission, r.common_cause_mission, k)));
    }
  }

  // ---- Monte Carlo of the accumulating process (not run with trials = 0) ----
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
    in.strands = m;
    in.knots = n;
    if (s.monte_carlo.knot_spacing == KnotSpacing::random) in.knot_positions = random_knot_layout(n, s.monte_carlo.seed);
    const double total = rate_integral(prof, s.mission_days);
    for (double t : r.time_days) in.tally_fractions.push_back(total > 0 ? rate_integral(prof, t) / total : 1.0);
    in.tally_fractions.back() = 1.0;  // exactly the mission end
    in.trials = s.monte_carlo.trials;
    in.seed = s.monte_carlo.seed;
    in.threads = s.threads;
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
          std::exp(accumulating_log_survival_layout(in.mu_per_strand, l, m) - in.common_cause_events);
      for (double t : r.time_days)
        r.layout_vs_time.push_back(std::exp(accumulating_log_survival_layout(mu_at(t), l, m) - cc_at(t)));
    }
    const double se = mc.output.standard_error;
    mc.z_score = se > 0 ? (mc.output.mission_survival - mc.closed_form_mission_survival) / se : 0.0;
  }
  return r;
}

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
          {"time_to_target_days", opt(m.time_to_target_days)}};
}
}  // namespace

nlohmann::json to_json(const Result& r) {
  nlohmann::json j;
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
                 {"common_cause_mission", r.common_cause_mission}};
  j["paper"] = model_json(r.paper);
  j["paper"]["alpha_per_period"] = r.paper_alpha_per_period;
  j["accumulating"] = model_json(r.accumulating);
  const auto& mc = r.monte_carlo;
  auto if_run = [&](double v) { return mc.run ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["monte_carlo"] = {{"run", mc.run},
                      {"mission_survival", if_run(mc.output.mission_survival)},
                      {"standard_error", if_run(mc.output.standard_error)},
                      {"trials", mc.output.trials},
                      {"seed", mc.settings.seed},
                      {"knot_spacing", mc.settings.knot_spacing == KnotSpacing::random ? "random" : "equal"},
                      {"closed_form_mission_survival", if_run(mc.closed_form_mission_survival)},
                      {"z_score", if_run(mc.z_score)},
                      {"mean_cuts_per_strand", if_run(mc.output.mean_cuts_per_strand)}};
  j["survival_vs_knots"] = {
      {"knots", r.curve_knots}, {"paper", r.paper_vs_knots}, {"accumulating", r.accumulating_vs_knots}};
  j["survival_vs_time"] = {{"time_days", r.time_days},
                           {"paper", r.paper_vs_time},
                           {"accumulating", r.accumulating_vs_time},
                           {"monte_carlo", mc.run ? nlohmann::json(r.monte_carlo_vs_time) : nlohmann::json(nullptr)},
                           {"monte_carlo_standard_error",
                            mc.run ? nlohmann::json(r.monte_carlo_se_vs_time) : nlohmann::json(nullptr)}};
  if (!r.layout_vs_time.empty()) j["survival_vs_time"]["accumulating_random_layout"] = r.layout_vs_time;
  return j;
}

}  // namespace dtes::survivability
