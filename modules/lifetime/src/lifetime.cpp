// The lifetime physics: the atmosphere factory, the system for a tether length, and run() (bands, paper
// comparison, Monte Carlo). Parsing is in settings.cpp, JSON output in output.cpp.
#include <boost/math/distributions/binomial.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "dtes/constants.hpp"
#include "dtes/progress.hpp"
#include "dtes/lifetime/geodetic_atmosphere.hpp"
#include "dtes/lifetime/model.hpp"
#include "dtes/mission_common.hpp"
#include "dtes/parallel.hpp"
#include "dtes/random.hpp"
#include "headline_basis.hpp"

namespace dtes::lifetime {

namespace {

constexpr double kEarthRotation_rad_s = 7.2921159e-5;  // IERS mean angular velocity

}  // namespace

std::unique_ptr<Atmosphere> make_orbit_atmosphere(const Settings& s, const AtmosphereSpec& spec) {
  auto atm = make_atmosphere(spec);
  // A kind that averages over the orbit's latitudes itself (NRLMSISE-00), each point at its own geodetic height (the
  // flag set by the settings): wrapping it would average twice and lose the pairing of a point's latitude with its
  // height.
  if (s.height_offsets_m.empty() || averages_orbit_latitudes(spec)) return atm;
  return std::make_unique<GeodeticAtmosphere>(std::move(atm), s.height_offsets_m);
}

AtmosphereSpec long_term_spec(const Settings& s) { return long_term_counterpart(s.atmosphere); }

HeadlineBasis headline_basis(const Settings& s) {
  if (s.monte_carlo.cases > 0)
    return {detail::monte_carlo_median_basis(s.monte_carlo.cases, s.monte_carlo.cycle),
            make_atmosphere(cycle_spec(s.atmosphere, s.monte_carlo.cycle))->name()};
  const AtmosphereSpec long_term = long_term_spec(s);
  const std::string model = make_atmosphere(long_term)->name();
  if (auto basis = long_term_basis(long_term)) return {*basis, model};
  return {make_atmosphere(s.atmosphere)->name() + " (the model's own long-term value)", model};
}

TetheredSystem make_system(const Settings& s, const Common& c, double L) {
  const Body& low = s.lower_body == LowerBody::sub ? c.sub : c.main;
  const Body& up = s.lower_body == LowerBody::sub ? c.main : c.sub;
  TetheredSystem sys;
  sys.upper_mass_kg = up.mass_kg;
  sys.lower_mass_kg = low.mass_kg;
  sys.upper_cd_area_m2 = up.drag_coefficient * up.drag_area_m2;
  sys.lower_cd_area_m2 = low.drag_coefficient * low.drag_area_m2;
  sys.tether_length_m = L;
  sys.tether_cd_width_m = s.drag_coefficient_tether * c.tether.diameter_m * c.tether.strands;
  // The strands' mass is inertia the drag must decelerate (0.9 % of the baseline, 4.5 % of its lifetime at 100 km),
  // as a severed piece's remnant is (compliance_draws.cpp): intact and severed rows stand on the same basis.
  sys.tether_mass_kg = c.tether.mass_per_metre_kg_m() * L;
  return sys;
}

DecayOptions decay_options(const Settings& s, const Common& c) {
  DecayOptions o;
  o.reentry_altitude_m = s.reentry_altitude_m;
  o.mu_m3_s2 = constants::mu_earth_m3_s2;
  o.earth_radius_m = constants::earth_radius_m;
  o.relative_tolerance = s.relative_tolerance;
  o.horizon_s = s.horizon_years * 365.25 * constants::seconds_per_day;
  o.initial_eccentricity = c.orbit.eccentricity;  // > 0: the eccentric decay (decay_eccentric)
  // The lifetime ends when the lower end's orbit-averaged geodetic height reaches the re-entry altitude: in the
  // decay's coordinate (height above the equatorial radius) that is the mean offset lower.
  o.reentry_altitude_m = s.reentry_altitude_m - s.mean_height_offset_m;
  if (s.corotating_atmosphere) {
    // Relative speed v − ω_E r cos i along the track (orbit-averaged to first order): F_D scales by its square.
    const double n = std::sqrt(constants::mu_earth_m3_s2 / std::pow(c.orbit.radius_m, 3));
    const double k = 1 - kEarthRotation_rad_s * std::cos(c.orbit.inclination_deg * constants::pi / 180) / n;
    o.drag_factor_scale = k * k;
  }
  return o;
}

double lifetime_days(const Settings& s, const Common& c, double L, const AtmosphereSpec& spec) {
  auto atm = make_orbit_atmosphere(s, spec);
  DecayOptions o = decay_options(s, c);
  o.record_history = false;
  return decay(make_system(s, c, L), *atm, c.orbit.altitude_m(), o).lifetime_s / constants::seconds_per_day;
}

double lifetime_days(const Settings& s, const Common& c, double L) { return lifetime_days(s, c, L, s.atmosphere); }

double quantile_sorted(const std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const double x = p * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

QuantileInterval quantile_interval_sorted(const std::vector<double>& v, double p, double confidence) {
  // B = #draws below the true p-quantile ~ binomial(n, p); P(x₍ₗ₎ ≤ ξ_p) = P(B ≥ l), P(x₍ᵤ₎ ≥ ξ_p) = P(B ≤ u − 1).
  // l: the largest rank with F(l − 1) ≤ α/2, u: the smallest with F(u − 1) ≥ 1 − α/2 (1-based ranks).
  QuantileInterval out;
  const auto n = static_cast<long>(v.size());
  out.draws = static_cast<int>(n);
  if (n == 0 || !(p > 0 && p < 1)) return out;
  const double tail = 0.5 * (1 - confidence);
  const boost::math::binomial_distribution<double> b(static_cast<double>(n), p);
  const auto F = [&](long k) { return boost::math::cdf(b, static_cast<double>(k)); };  // F(k), non-decreasing
  // Bisections over the monotone conditions (n can be a million cases).
  long lo = 0, top = n;  // lo: the largest l in [1, n] with F(l − 1) ≤ tail (0: none)
  while (lo < top) {
    const long mid = (lo + top + 1) / 2;
    if (F(mid - 1) <= tail) lo = mid;
    else top = mid - 1;
  }
  long hi = n + 1, bottom = 1;  // hi: the smallest u in [1, n] with F(u − 1) ≥ 1 − tail (n + 1: none)
  while (bottom < hi) {
    const long mid = (bottom + hi) / 2;
    if (F(mid - 1) >= 1 - tail) hi = mid;
    else bottom = mid + 1;
  }
  if (lo >= 1) out.low = v[static_cast<std::size_t>(lo - 1)];
  if (hi <= n) out.high = v[static_cast<std::size_t>(hi - 1)];
  return out;
}

double monte_carlo_phase(std::uint64_t seed, std::size_t i) {
  // Case i's phase depends on (seed, i) only: any case reruns alone, whatever the thread count.
  const std::uint64_t z = dtes::splitmix64(seed ^ dtes::splitmix64(static_cast<std::uint64_t>(i)));
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

void summarise_monte_carlo(MonteCarloResult& mc) {
  std::vector<double> sorted = mc.lifetime_days;
  std::sort(sorted.begin(), sorted.end());
  mc.median_days = quantile_sorted(sorted, 0.5);
  mc.p05_days = quantile_sorted(sorted, 0.05);
  mc.p95_days = quantile_sorted(sorted, 0.95);
  mc.mean_days = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
  mc.min_days = sorted.front();
  mc.max_days = sorted.back();
}

MonteCarloResult run_monte_carlo(const Settings& s, const Common& c, const MonteCarloSettings& settings,
                                 const RunContext& ctx) {
  const double L = c.deployed_length_m;
  MonteCarloResult mc;
  mc.cases = settings.cases;
  mc.seed = settings.seed;
  mc.cycle = settings.cycle;
  const std::size_t m = static_cast<std::size_t>(mc.cases);
  mc.start_phase.resize(m);
  mc.lifetime_days.resize(m);
  Progress bar("lifetime Monte Carlo", m);  // a decay per case: 10^5 cases run for minutes (issue #28)
  parallel_for(m, [&](std::size_t i) {
    SolarCycle cyc = mc.cycle;
    cyc.start_phase = monte_carlo_phase(mc.seed, i);
    mc.start_phase[i] = cyc.start_phase;
    mc.lifetime_days[i] = lifetime_days(s, c, L, cycle_spec(s.atmosphere, cyc));
    bar.advance();
  }, ctx.threads);
  summarise_monte_carlo(mc);
  return mc;
}

namespace {

// What run() states beside the numbers: the atmosphere, how heights are measured, the epoch and the mission's end.
void describe_frame(Result& r, const Settings& s) {
  r.flux_note = s.flux_note;
  r.atmosphere_name = make_atmosphere(s.atmosphere)->name();
  r.mean_height_offset_m = s.mean_height_offset_m;
  r.height_reference =
      s.height_reference == HeightReference::geodetic
          ? fmt::format("height above the WGS-84 ellipsoid, averaged over the orbit's latitudes ({} points in u; "
                        "{:.2f} km above the height over the equatorial radius on average)",
                        s.height_offsets_m.size() * 4, s.mean_height_offset_m / 1e3)
          : std::string("height above the WGS-84 equatorial radius (no latitude correction)");
  r.epoch_unix_s = s.epoch_unix_s;
  r.epoch_note = s.epoch_note;
  r.end_of_mission_unix_s = s.end_of_mission_unix_s;
  r.end_of_mission_source = s.end_of_mission_source;
}

// The decay history under the headline's deterministic long-term atmosphere, kept in r; the decay itself.
DecayResult decay_history(Result& r, const Settings& s, const Common& c, const AtmosphereSpec& long_term) {
  auto atm = make_orbit_atmosphere(s, long_term);
  r.history_basis = atm->name();
  const DecayResult d = decay(make_system(s, c, r.tether_length_m), *atm, c.orbit.altitude_m(), decay_options(s, c));
  r.beyond_horizon = d.beyond_horizon;
  for (std::size_t i = 0; i < d.time_s.size(); ++i) {
    r.time_days.push_back(d.time_s[i] / constants::seconds_per_day);
    r.cm_altitude_km.push_back(d.cm_altitude_m[i] / 1e3);
    r.lower_altitude_km.push_back(d.lower_altitude_m[i] / 1e3);
  }
  for (std::size_t i = 0; i < d.eccentricity.size(); ++i) {
    r.eccentricity.push_back(d.eccentricity[i]);
    r.cm_perigee_altitude_km.push_back(d.cm_perigee_altitude_m[i] / 1e3);
    r.cm_apogee_altitude_km.push_back(d.cm_apogee_altitude_m[i] / 1e3);
  }
  return d;
}

// Whether the activity table covers the system with a tether of `length`: the upper end at apogee below its top,
// the re-entry altitude above its bottom, the lower end at perigee above the re-entry altitude. The bands and the
// paper comparison need it for every configuration they decay.
struct TableCoverage {
  const Settings& s;
  const Common& c;
  std::unique_ptr<Atmosphere> table = make_orbit_atmosphere(s, activity_level_spec(s.atmosphere, ActivityLevel::low));
  double reentry_m = decay_options(s, c).reentry_altitude_m;
  bool operator()(double length) const {
    const TetheredSystem sys = make_system(s, c, length);
    return c.orbit.apogee_altitude_m() + sys.upper_offset_m() <= table->max_altitude_m() &&
           reentry_m >= table->min_altitude_m() && c.orbit.perigee_altitude_m() - sys.lower_offset_m() > reentry_m;
  }
};

void lifetimes_by_length(Result& r, const Settings& s, const Common& c, const RunContext& ctx) {
  const std::size_t n = s.tether_lengths_m.size();
  r.by_length.resize(n);
  Progress length_bar("lifetime by tether length", n);
  parallel_for(n, [&](std::size_t i) {
    r.by_length[i] = {s.tether_lengths_m[i], lifetime_days(s, c, s.tether_lengths_m[i])};
    length_bar.advance();
  }, ctx.threads);
}

// Every activity level at the mission's length and every tether length (Outputs::bands), or the high short-term
// level at the mission's length alone (Outputs::worst_case); the worst case with its basis either way.
void activity_bands(Result& r, const Settings& s, const Common& c, const RunContext& ctx) {
  const std::size_t n = s.tether_lengths_m.size();
  const double L = r.tether_length_m;
  const auto worst = static_cast<int>(ActivityLevel::high_short_term);
  if (s.outputs.bands) {
    r.bands.resize(kActivityLevels);
    for (int l = 0; l < kActivityLevels; ++l) {
      r.bands[l].level = static_cast<ActivityLevel>(l);
      r.bands[l].by_length.resize(n);
    }
    const std::size_t per = n + 1;
    parallel_for(kActivityLevels * per, [&](std::size_t k) {
      const int l = static_cast<int>(k / per);
      const std::size_t j = k % per;
      const AtmosphereSpec spec = activity_level_spec(s.atmosphere, static_cast<ActivityLevel>(l));
      if (j == n)
        r.bands[l].lifetime_days = lifetime_days(s, c, L, spec);
      else
        r.bands[l].by_length[j] = {s.tether_lengths_m[j], lifetime_days(s, c, s.tether_lengths_m[j], spec)};
    }, ctx.threads);
    r.worst_case_days = r.bands[worst].lifetime_days;
  } else {
    r.worst_case_days = lifetime_days(s, c, L, activity_level_spec(s.atmosphere, ActivityLevel::high_short_term));
  }
  r.worst_case_basis = "high short-term activity (F10.7 ≈ 300 sfu; ECSS-E-ST-10-04C keeps short-term values for "
                       "analyses of a week or less)";
}

// The paper's "450 days with a 20 km tether, 60 days with 100 km" beside each activity level, for the mission's
// bodies with its strands and with one strand.
void paper_comparison(Result& r, const Settings& s, const Common& c, const RunContext& ctx) {
  static const double paper_length_m[] = {20000, 100000}, paper_days[] = {450, 60};
  r.paper.resize(2);
  Common one = c;
  one.tether.strands = 1;
  for (std::size_t i = 0; i < 2; ++i) {
    r.paper[i].length_m = paper_length_m[i];
    r.paper[i].paper_days = paper_days[i];
  }
  // Each task writes only its own (length, strands, level) slot.
  parallel_for(4 * kActivityLevels, [&](std::size_t k) {
    const std::size_t i = (k / kActivityLevels) % 2;
    const bool single = k >= 2 * kActivityLevels;
    const int l = static_cast<int>(k % kActivityLevels);
    const AtmosphereSpec spec = activity_level_spec(s.atmosphere, static_cast<ActivityLevel>(l));
    if (single)
      r.paper[i].one_strand_by_level_days[l] = lifetime_days(s, one, paper_length_m[i], spec);
    else
      r.paper[i].by_level_days[l] = lifetime_days(s, c, paper_length_m[i], spec);
  }, ctx.threads);
}

// The headline on a long-term basis (issue #11 item 1): the solar-cycle Monte Carlo's median, else the long-term
// decay history's end.
void headline(Result& r, const Settings& s, const Common& c, double history_days, const RunContext& ctx) {
  if (s.monte_carlo.cases > 0) {
    r.monte_carlo = run_monte_carlo(s, c, s.monte_carlo, ctx);  // the compliance draws rerun its cases with history
    const auto& m = *r.monte_carlo;
    r.lifetime_days = m.median_days;
    r.basis = detail::monte_carlo_basis(m);
  } else {
    r.lifetime_days = history_days;
    r.basis = headline_basis(s).text;
  }
  if (r.beyond_horizon) r.basis += detail::horizon_note(s);
  r.decay_unix_s = s.epoch_unix_s + r.lifetime_days * constants::seconds_per_day;
}

}  // namespace

Outputs Outputs::closed() const {
  Outputs o = *this;
  o.severed = o.severed || o.matrix;
  o.compliance = o.compliance || o.severed;
  o.worst_case = o.worst_case || o.bands;
  return o;
}

Result run(const Settings& given, const Common& c, const RunContext& ctx, const CutHazard& hazard,
           const LargeObjectFlux& large) {
  if (given.outputs != given.outputs.closed()) {
    Settings closed = given;
    closed.outputs = given.outputs.closed();
    return run(closed, c, ctx, hazard, large);
  }
  const Settings& s = given;
  const Outputs& want = s.outputs;
  Result r;
  r.computed = want;
  r.computed.paper_comparison = want.paper_comparison && c.is_paper_case();
  describe_frame(r, s);
  const double L = c.deployed_length_m;
  r.tether_length_m = L;
  const AtmosphereSpec long_term = long_term_spec(s);
  const DecayResult history = decay_history(r, s, c, long_term);
  const double history_days = history.lifetime_s / constants::seconds_per_day;
  // The chosen atmosphere is the long-term one unless it is the short-term activity level: then its decay is the
  // history's (the same decay; recording the history does not change its steps).
  const bool chosen_is_long_term = !has_long_term_counterpart(s.atmosphere);
  r.chosen_atmosphere_days = chosen_is_long_term ? history_days : lifetime_days(s, c, L);
  if (want.by_length) lifetimes_by_length(r, s, c, ctx);

  const TableCoverage covered{s, c};
  bool bands_ok = covered(L);
  for (double x : s.tether_lengths_m) bands_ok = bands_ok && covered(x);
  if (!bands_ok) {
    const ExponentialBands& tab = s.atmosphere.tables->activity[0];
    r.bands_note = fmt::format(
        "activity bands not computed: the orbit ({:.0f} km), tether extent or re-entry altitude lies outside the "
        "activity table's {:g}–{:g} km",
        c.orbit.altitude_m() / 1e3, tab.min_altitude_m() / 1e3, tab.max_altitude_m / 1e3);
  } else if (want.worst_case) {
    activity_bands(r, s, c, ctx);
  }
  if (r.computed.paper_comparison && covered(20000) && covered(100000)) paper_comparison(r, s, c, ctx);
  // A caller reading only the verdicts may have the Monte Carlo's decays censored (verdict_censoring.cpp).
  if (want.compliance && run_censored_verdicts(r, s, c, covered(L), history_days, ctx)) return r;
  headline(r, s, c, history_days, ctx);
  // Every compliance verdict, intact and severed, on one basis (compliance.cpp), as far as asked for.
  if (want.compliance) run_compliance(r, s, c, covered(L), history_days, hazard, large, ctx, &history);
  return r;
}

}  // namespace dtes::lifetime
