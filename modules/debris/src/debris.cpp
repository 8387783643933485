// The debris physics: cut rates per source, run() (totals, decades, trades). Parsing is in settings.cpp, JSON and
// CSV output in output.cpp.
#include "dtes/debris/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "dtes/error.hpp"
#include "dtes/mission_common.hpp"

namespace dtes::debris {

std::string to_string(CollisionWidth w) { return std::string(kCollisionWidthNames[static_cast<std::size_t>(w)]); }

double Rates::mean_days_between_cuts() const {
  return cuts_per_day > 0 ? 1.0 / cuts_per_day : std::numeric_limits<double>::infinity();
}

namespace {

struct Limits { double lower, upper; };

Limits limits_for(const FluxSource& src, const CutRule& rule, double D) {
  const double lower = std::max(rule.lethal_ratio * D, rule.min_diameter_m);
  const double upper = rule.max_diameter_m ? *rule.max_diameter_m : src.table.max_diameter_m();
  return {lower, upper};
}

// Cuts per year on one strand from particles in [a, b]: L · k_geom · ∫ W f dd   (MODEL.md §8), W = w0 + w1·d:
// D + d (w0 = D, w1 = 1), D (w1 = 0), or D + d − 2 d_c (w0 = D − 2 d_c, w1 = 1; W ≥ 0 from d = 2 d_c − D up).
double rate_between(const FluxSource& src, const CutRule& rule, double D, double L, double a, double b) {
  double w0 = D, w1 = 1.0;
  if (rule.width == CollisionWidth::diameter) w1 = 0.0;
  if (rule.width == CollisionWidth::lethal_overlap) {
    const double dc = rule.lethal_ratio * D;
    w0 = D - 2 * dc;
    a = std::max(a, 2 * dc - D);  // below this size even a central hit overlaps by less than d_c (k_c > 1)
    if (!(b > a)) return 0.0;
  }
  return L * src.geometry_factor * src.table.width_weighted_integral(a, b, w0, w1);
}

}  // namespace

SourceCutRate source_cut_rate(const FluxSource& src, const CutRule& rule, double D, double L) {
  const Limits lim = limits_for(src, rule, D);
  SourceCutRate r;
  r.lower_m = lim.lower;
  r.upper_m = lim.upper;
  if (!(lim.upper > lim.lower)) return r;  // no particle both lethal and within the size limit
  r.extrapolated = !src.table.covers(lim.lower, lim.upper);
  if (r.extrapolated && !rule.allow_extrapolation) {
    const auto& t = src.table;
    const bool low = lim.lower < t.min_diameter_m() * (1 - 1e-12);
    throw InputError(fmt::format(
        "{}: the size range [{:.4g}, {:.4g}] m needed for a tether of diameter {:.4g} m reaches {} the table \"{}\" "
        "([{:.4g}, {:.4g}] m); extend the table, change min/max_diameter_m, or set /debris/allow_extrapolation to "
        "true to extend the end power laws",
        src.json_path, lim.lower, lim.upper, D, low ? "below" : "above", src.label, t.min_diameter_m(),
        t.max_diameter_m()));
  }
  r.cuts_per_year = rate_between(src, rule, D, L, lim.lower, lim.upper);
  return r;
}

double cuts_per_strand_per_day(const std::vector<FluxSource>& sources, const CutRule& rule, double D, double L) {
  double sum = 0;
  for (const auto& s : sources) sum += source_cut_rate(s, rule, D, L).cuts_per_day();
  return sum;
}

bool covered(const std::vector<FluxSource>& sources, const CutRule& rule, double D) {
  for (const auto& s : sources) {
    const Limits lim = limits_for(s, rule, D);
    if (lim.upper > lim.lower && !s.table.covers(lim.lower, lim.upper)) return false;
  }
  return true;
}

namespace {

// Contributions by size decade [10^k, 10^(k+1)) over the sizes [lo, hi] the sources' rates cover.
std::vector<DecadeRow> size_decades(const Settings& s, const std::vector<SourceResult>& rates, double D, double L,
                                    double lo, double hi) {
  std::vector<DecadeRow> out;
  const int k0 = static_cast<int>(std::floor(std::log10(lo) + 1e-12));
  const int k1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-12));
  for (int k = k0; k < k1; ++k) {
    DecadeRow row;
    row.from_m = std::pow(10.0, k);
    row.to_m = std::pow(10.0, k + 1);
    for (std::size_t i = 0; i < s.sources.size(); ++i) {
      const auto& sr = rates[i];
      const double a = std::max(row.from_m, sr.rate.lower_m), b = std::min(row.to_m, sr.rate.upper_m);
      const double c = rate_between(s.sources[i], s.rule, D, L, a, b) / kDaysPerYear;
      (sr.population == Population::debris ? row.debris_cuts_per_day : row.meteoroid_cuts_per_day) += c;
    }
    out.push_back(row);
  }
  return out;
}

// The flux tables a source generated from a model (the report shows what was used).
std::vector<GeneratedTable> generated_tables(const std::vector<FluxSource>& sources) {
  std::vector<GeneratedTable> out;
  for (const auto& src : sources) {
    if (!is_analytic(src)) continue;
    GeneratedTable g;
    g.label = src.label;
    g.model = src.origin;
    g.geometry = to_string(src.geometry);
    g.diameter_m = src.table.diameter_m();
    g.cumulative_flux_m2_yr = src.table.flux_m2_yr();
    g.notes = src.notes;
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace

Result run(const Settings& s, const Common& common) {
  Result r;
  const double D = common.tether.diameter_m, L = common.deployed_length_m;
  r.tether_diameter_m = D;
  r.length_m = L;
  r.length_source = common.deployed_length_source;
  r.lethal_diameter_m = s.rule.lethal_ratio * D;

  double lo_all = std::numeric_limits<double>::infinity(), hi_all = 0;
  for (const auto& src : s.sources) {
    SourceResult sr;
    sr.label = src.label;
    sr.kind = std::string(kind_name(src));
    sr.population = src.population;
    sr.geometry = src.geometry;
    sr.geometry_factor = src.geometry_factor;
    sr.geometry_basis = src.geometry_basis;
    sr.rate = source_cut_rate(src, s.rule, D, L);
    r.extrapolated = r.extrapolated || sr.rate.extrapolated;
    if (src.population == Population::debris) {
      r.has_debris = true;
      r.debris.cuts_per_day += sr.rate.cuts_per_day();
    } else {
      r.has_meteoroid = true;
      r.meteoroid.cuts_per_day += sr.rate.cuts_per_day();
    }
    if (sr.rate.upper_m > sr.rate.lower_m) {
      lo_all = std::min(lo_all, sr.rate.lower_m);
      hi_all = std::max(hi_all, sr.rate.upper_m);
    }
    r.sources.push_back(sr);
  }
  r.total.cuts_per_day = r.debris.cuts_per_day + r.meteoroid.cuts_per_day;
  r.cuts_per_strand_per_day = r.total.cuts_per_day;
  // The same sources under every collision-width rule, so the report shows the spread beside the chosen one.
  for (std::size_t w = 0; w < kCollisionWidthNames.size(); ++w) {
    CutRule rule = s.rule;
    rule.width = static_cast<CollisionWidth>(w);
    rule.allow_extrapolation = true;  // same limits as the chosen rule, which was already checked
    r.cuts_per_day_by_width[w] = cuts_per_strand_per_day(s.sources, rule, D, L);
  }
  r.warnings = s.warnings;
  r.band_low_cuts_per_day = r.total.cuts_per_day / s.uncertainty_factor;
  r.band_high_cuts_per_day = r.total.cuts_per_day * s.uncertainty_factor;
  if (s.mission_days) {
    r.mission_days = s.mission_days;
    r.single_strand_survival = std::exp(-r.total.cuts_per_day * *s.mission_days);
  }

  if (hi_all > lo_all) r.decades = size_decades(s, r.sources, D, L, lo_all, hi_all);

  // Trades: cut rate vs tether diameter (mission length) and vs length (mission diameter).
  auto point = [&](double d, double len) {
    TradePoint p;
    p.tether_diameter_m = d;
    p.length_m = len;
    p.lethal_diameter_m = s.rule.lethal_ratio * d;
    p.computed = s.rule.allow_extrapolation || covered(s.sources, s.rule, d);
    if (!p.computed) return p;
    for (const auto& src : s.sources) {
      const double c = source_cut_rate(src, s.rule, d, len).cuts_per_day();
      (src.population == Population::debris ? p.debris_cuts_per_day : p.meteoroid_cuts_per_day) += c;
    }
    return p;
  };
  for (double d : s.trade_diameters_m) r.vs_diameter.push_back(point(d, L));
  for (double len : s.trade_lengths_m) r.vs_length.push_back(point(D, len));

  r.generated_tables = generated_tables(s.sources);

  if (s.observed) {
    r.observed = s.observed;
    const double N = r.total.cuts_per_day * s.observed->days;
    r.observed_probability = s.observed->outcome == "cut" ? -std::expm1(-N) : std::exp(-N);
    // Joint figure: the shipped flights, with this mission standing in for the one it names (or added to them).
    std::vector<FlightOutcome> flights = shipped_flights();
    const FlightOutcome mine{s.observed->flight.empty() ? common.name : s.observed->flight, s.observed->outcome,
                             s.observed->days, r.total.cuts_per_day, "this mission"};
    auto same = std::find_if(flights.begin(), flights.end(), [&](const auto& f) { return f.flight == mine.flight; });
    if (same != flights.end()) *same = mine;
    else flights.push_back(mine);
    r.flight_calibration = calibrate(flights);
  }
  r.strand_separation_m = common.tether.strand_separation_m;
  r.pair_cuts_per_day = tether_pair_cuts_per_day(s.sources, s.rule, common);

  // The environment's band (MODEL.md §16) on the sources as given (K = 1: the percentile's scale taken out).
  const double nominal = r.total.cuts_per_day / s.environment_scale;
  const double nominal_pair = r.pair_cuts_per_day / s.environment_scale;
  if (s.environment)
    r.environment = make_band(s.environment->basis, s.environment->description, s.environment->distribution, nominal,
                              nominal_pair, s.environment->percentile);
  r.calibrated = make_band(EnvironmentBasis::flight_calibration, calibration_description(),
                           shipped_calibration_posterior(), nominal, nominal_pair, std::nullopt);
  return r;
}

// ---- Both strands at once (survivability's size-driven common cause) -------------------------------------------

double pair_cuts_per_day(const std::vector<FluxSource>& sources, const CutRule& rule, double D, double sep, double L) {
  double per_year = 0;
  for (const auto& src : sources) {
    const Limits lim = limits_for(src, rule, D);
    double lower = std::max(lim.lower, sep);
    if (rule.width == CollisionWidth::lethal_overlap) lower = std::max(lower, sep + 2 * rule.lethal_ratio * D - D);
    if (!(lim.upper > lower)) continue;  // no particle in range is both lethal and as large as the separation
    // [lower, upper] lies inside the single-strand range, which source_cut_rate has checked against the table.
    // The band of particles that hit both strands is the overlap of the two single-strand bands, centres s apart:
    // D + d − s (geometric), D + d − 2 d_c − s (lethal overlap); the "diameter" rule keeps W = D (its convention).
    double w0 = D, w1 = 0.0;
    if (rule.width == CollisionWidth::diameter_plus_particle) { w0 = D - sep; w1 = 1.0; }
    if (rule.width == CollisionWidth::lethal_overlap) { w0 = D - 2 * rule.lethal_ratio * D - sep; w1 = 1.0; }
    // The same per-source geometry factor as the single-strand rate (meteoroids isotropic, debris horizontal).
    per_year += L * src.geometry_factor * src.table.width_weighted_integral(lower, lim.upper, w0, w1);
  }
  return per_year / kDaysPerYear;
}

double tether_pair_cuts_per_day(const std::vector<FluxSource>& sources, const CutRule& rule, const Common& common) {
  if (common.tether.strands < 2) return 0.0;
  return pair_cuts_per_day(sources, rule, common.tether.diameter_m, common.tether.strand_separation_m,
                           common.deployed_length_m);
}

}  // namespace dtes::debris
