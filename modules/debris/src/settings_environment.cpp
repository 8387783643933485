// The /debris/environment object (MODEL.md §16): which basis the environment's uncertainty rests on, its
// distribution of the cut-rate factor K, and the percentile the mission's rates are taken at.
#include <fmt/format.h>

#include <cmath>

#include <boost/math/distributions/normal.hpp>

#include "dtes/error.hpp"
#include "settings_detail.hpp"

namespace dtes::debris::detail {

using report::num;

void parse_environment(JsonObject& env, const Common& common, Settings& s) {
  EnvironmentSettings e;
  e.json_path = env.path();
  e.basis = choose<EnvironmentBasis>(env, "basis", kEnvironmentBasisNames,
                                     Doc{"where the factor K on every cut rate comes from. `master_sigma` needs a "
                                         "`master` source read with `\"uncertainty\": true` (σ_lnK² = ln(1 + r²), r = "
                                         "R⁺/R − 1 at flux + 1σ); `flight_calibration`: K from the shipped flights' "
                                         "posterior (prior ∝ 1/k): 5/50/95 % = 0.0155 / 0.210 / 0.906"});
  switch (e.basis) {
    case EnvironmentBasis::lognormal_factor:
      e.factor = env.number("factor", Bound::at_least(1), Doc{"geometric standard deviation: K = factor^Z, Z standard normal"});
      break;
    case EnvironmentBasis::spread:
      s.alternative_sources = parse_flux_sources(env, "alternative", common, s);
      e.coverage = env.number_or("coverage", 0.9, Bound::in_open(0, 1, "a number in (0, 1)"),
                               Doc{"the two environments are the (1 − c)/2 and (1 + c)/2 points of a log-normal"});
      e.alternative_label = env.string_or("label", "the alternative environment",
                                          Doc{"what the alternative is, for the report"});
      break;
    case EnvironmentBasis::master_sigma:
    case EnvironmentBasis::flight_calibration:
      break;
  }
  // The calibration is a basis for the mission's numbers: they are taken at the posterior's median unless told.
  const std::optional<double> fallback =
      e.basis == EnvironmentBasis::flight_calibration ? std::optional<double>(50) : std::nullopt;
  e.percentile = env.optional_number("percentile",
                                     Bound::in_open(0, 100, "a percentile in (0, 100)"),
                                     Doc{"take every rate of the mission at the environment's p % point: each source "
                                         "× K(p). Sample it to draw the environment in a dispersion: `--sample "
                                         "/debris/environment/percentile=uniform:0:100`",
                                         "none (50 with `flight_calibration`)"});
  if (!e.percentile) e.percentile = fallback;
  env.finish();
  s.environment = std::move(e);
}

namespace {

double rate_of(const std::vector<FluxSource>& sources, const CutRule& rule, const Common& c) {
  return cuts_per_strand_per_day(sources, rule, c.tether.diameter_m, c.deployed_length_m);
}

// The 1-σ high rate: every source with a .sigm at flux + σ, the others as they are (σ fully correlated over size
// and sources: one environment too high everywhere, the conservative reading of per-value errors).
void master_sigma_distribution(EnvironmentSettings& e, const Common& c, const Settings& s, double nominal) {
  std::vector<FluxSource> high = s.sources;
  bool any = false;
  for (auto& src : high)
    if (src.sigma_high) src.table = *src.sigma_high, any = true;
  if (!any)
    throw InputError::at_pointer(e.json_path + "/basis", "\"master_sigma\" needs a \"kind\": \"master\" source read with "
                                                         "\"uncertainty\": true (its .sigm file)");
  const double r = rate_of(high, s.rule, c) / nominal - 1;  // relative 1σ of the cut rate
  // A log-normal about the nominal (its median) with the same coefficient of variation r.
  e.distribution.log_sigma = std::sqrt(std::log1p(r * r));
  e.description = fmt::format("MASTER 1-σ files: the 1-σ high flux gives {} × the cut rate (σ/rate = {}, correlated over "
                              "size and sources); log-normal about the nominal with that coefficient of variation, "
                              "σ(ln K) = {}", num(1 + r, 4), num(r, 3), num(e.distribution.log_sigma, 3));
}

void spread_distribution(EnvironmentSettings& e, const Common& c, const Settings& s, double nominal) {
  const double other = rate_of(s.alternative_sources, s.rule, c);
  if (!(other > 0))
    throw InputError::at_pointer(e.json_path + "/alternative", "the alternative environment gives no cuts on this "
                                                               "tether: no spread can be formed");
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + e.coverage / 2);
  const double ratio = other / nominal;
  e.distribution.log_median = 0.5 * std::log(ratio);  // the geometric mean of the two
  e.distribution.log_sigma = std::abs(std::log(ratio)) / (2 * z);
  e.description = fmt::format("spread between two environments: the mission's sources ({} cuts/day) and {} ({} "
                              "cuts/day, {} ×) taken as the {} % and {} % points of a log-normal (median their "
                              "geometric mean, σ(ln K) = {})", num(nominal, 4), e.alternative_label, num(other, 4),
                              num(ratio, 3), num(50 - 50 * e.coverage, 3), num(50 + 50 * e.coverage, 3),
                              num(e.distribution.log_sigma, 3));
}

}  // namespace

void finish_environment(const Common& c, Settings& s) {
  EnvironmentSettings& e = *s.environment;
  const double nominal = rate_of(s.sources, s.rule, c);
  if (!(nominal > 0) && e.basis != EnvironmentBasis::lognormal_factor && e.basis != EnvironmentBasis::flight_calibration)
    throw InputError::at_pointer(e.json_path, "the mission's sources give no cuts on this tether: there is no rate to "
                                              "put an uncertainty on");
  switch (e.basis) {
    case EnvironmentBasis::lognormal_factor:
      e.distribution.log_sigma = std::log(e.factor);
      e.description = fmt::format("stated log-normal factor: K = {}^Z, Z standard normal (the rate is within ÷/× {} with "
                                  "68 % probability)", num(e.factor, 4), num(e.factor, 4));
      break;
    case EnvironmentBasis::master_sigma: master_sigma_distribution(e, c, s, nominal); break;
    case EnvironmentBasis::spread: spread_distribution(e, c, s, nominal); break;
    case EnvironmentBasis::flight_calibration:
      e.distribution = shipped_calibration_posterior();
      e.description = calibration_description();
      break;
  }
  if (e.percentile) {
    s.environment_scale = e.distribution.quantile(*e.percentile / 100);
    for (auto& src : s.sources) scale_flux(src, s.environment_scale);
  }
}

}  // namespace dtes::debris::detail
