// The environment's uncertainty (environment.hpp, MODEL.md §16): the rate factor's quantile function, the flights'
// posterior, the band at 5/50/95 %.
#include "dtes/debris/environment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>

#include "dtes/report.hpp"

namespace dtes::debris {

double RateFactorDistribution::quantile(double p) const {
  if (log_k.empty()) {
    if (log_sigma == 0) return std::exp(log_median);
    return std::exp(log_median + log_sigma * boost::math::quantile(boost::math::normal(), p));
  }
  // cdf is non-decreasing from 0 to 1 over log_k: the first grid interval whose cdf reaches p, linear inside it.
  const auto it = std::lower_bound(cdf.begin(), cdf.end(), p);
  if (it == cdf.begin()) return std::exp(log_k.front());
  if (it == cdf.end()) return std::exp(log_k.back());
  const auto i = static_cast<std::size_t>(it - cdf.begin());
  const double w = (p - cdf[i - 1]) / (cdf[i] - cdf[i - 1]);
  return std::exp(log_k[i - 1] + w * (log_k[i] - log_k[i - 1]));
}

RateFactorDistribution calibration_posterior(const std::vector<FlightOutcome>& flights) {
  const FlightCalibration c = calibrate(flights);
  if (!c.scale_mle || !(*c.scale_mle > 0) || !c.scale_high)
    throw std::invalid_argument("the flights' posterior of k under a 1/k prior needs at least one cut and one survival");
  constexpr int kPoints = 4001;
  const double u0 = std::log(*c.scale_mle) - 25, u1 = std::log(*c.scale_mle) + 6;
  RateFactorDistribution d;
  std::vector<double> log_density(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    d.log_k.push_back(u0 + (u1 - u0) * i / (kPoints - 1));
    // Prior 1/k and the Jacobian dk = k du cancel: the density in u is the likelihood itself.
    log_density[i] = flight_log_likelihood(flights, std::exp(d.log_k.back()));
  }
  const double top = *std::max_element(log_density.begin(), log_density.end());
  d.cdf.assign(kPoints, 0.0);
  for (int i = 1; i < kPoints; ++i)  // trapezoids in u
    d.cdf[i] = d.cdf[i - 1] + 0.5 * (std::exp(log_density[i - 1] - top) + std::exp(log_density[i] - top)) *
                                  (d.log_k[i] - d.log_k[i - 1]);
  const double total = d.cdf.back();
  for (double& x : d.cdf) x /= total;
  return d;
}

const RateFactorDistribution& shipped_calibration_posterior() {
  static const RateFactorDistribution d = calibration_posterior(shipped_flights());
  return d;
}

namespace {
// TiPS's "about 10 years" whole is recalled, not published (FLIGHTS.md [R]), and it is the calibration's only
// survival: the posterior median and the maximum likelihood with 8 and with 12 years, beside the headline's 10.
const std::string& tips_duration_sensitivity() {
  static const std::string text = [] {
    std::string parts;
    for (double years : {8.0, 12.0}) {
      std::vector<FlightOutcome> flights = shipped_flights();
      for (auto& f : flights)
        if (f.flight == "TiPS") f.days = years * 365.25;
      const FlightCalibration c = calibrate(flights);
      parts += fmt::format("{}{} years: median {}, maximum likelihood {}", parts.empty() ? "" : "; ", years,
                           report::num(calibration_posterior(flights).quantile(0.5), 3), report::num(*c.scale_mle, 3));
    }
    return parts;
  }();
  return text;
}
}  // namespace

std::string calibration_description() {
  using report::num;
  const auto& d = shipped_calibration_posterior();
  const FlightCalibration c = calibrate(shipped_flights());
  return fmt::format("flight calibration: k × the model's rate, k from SEDS-2 (cut after 3.7 days) and TiPS (whole after "
                     "10 years, a recalled figure: FLIGHTS.md [R]) under today's model; prior p(k) ∝ 1/k (log-uniform), "
                     "posterior 5/50/95 % = {} / {} / {} (maximum likelihood {}, 95 % likelihood-ratio interval {} – {}; "
                     "with TiPS whole {}; MODEL.md §16)",
                     num(d.quantile(0.05), 3), num(d.quantile(0.5), 3), num(d.quantile(0.95), 3),
                     num(*c.scale_mle, 3), num(*c.scale_low, 2), num(*c.scale_high, 3), tips_duration_sensitivity());
}

EnvironmentBand make_band(EnvironmentBasis basis, std::string description, const RateFactorDistribution& d,
                          double nominal, double nominal_pair, std::optional<double> percentile) {
  EnvironmentBand b;
  b.basis = basis;
  b.description = std::move(description);
  b.distribution = d;
  b.nominal_cuts_per_day = nominal;
  b.nominal_pair_cuts_per_day = nominal_pair;
  for (std::size_t i = 0; i < kBandPercentiles.size(); ++i) {
    b.factor[i] = d.quantile(kBandPercentiles[i] / 100);
    b.cuts_per_day[i] = nominal * b.factor[i];
    b.pair_cuts_per_day[i] = nominal_pair * b.factor[i];
  }
  b.percentile = percentile;
  b.factor_at_percentile = percentile ? d.quantile(*percentile / 100) : 1.0;
  return b;
}

}  // namespace dtes::debris
