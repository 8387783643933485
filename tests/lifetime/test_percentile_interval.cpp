// The compliance percentile's distribution-free interval (quantile_interval_sorted, MODEL.md §15): the order
// statistics whose ranks come from binomial(n, p), checked against ranks computed independently (SciPy
// binom.cdf, below) and by Monte Carlo against the exact coverage; and a verdict whose limit lies inside it is
// flagged unsettled (test_compliance.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "dtes/lifetime/model.hpp"

using namespace dtes;
using namespace dtes::lifetime;

namespace {

std::vector<double> ranks(int n) {  // 1, 2, …, n: a value is its own rank
  std::vector<double> v(static_cast<std::size_t>(n));
  std::iota(v.begin(), v.end(), 1.0);
  return v;
}

}  // namespace

// Ranks from SciPy 1.10 (l = max{l : binom.cdf(l − 1, n, p) ≤ 0.025}, u = min{u : binom.cdf(u − 1, n, p) ≥
// 0.975}): n = 200, p = 0.95 → 184, 197 (coverage 0.96715); p = 0.5 → 86, 115; n = 1000, p = 0.95 → 936, 964;
// n = 500, p = 0.99 → 490, 500; n = 100, p = 0.95 → 90, 100; n = 16, p = 0.95 → 13, none above (F(15) < 0.975).
TEST(PercentileInterval, OrderStatisticRanksAsTheBinomialGivesThem) {
  struct Case { int n; double p; double lo, hi; };
  const double inf = std::numeric_limits<double>::infinity();
  for (const Case c : {Case{200, 0.95, 184, 197}, Case{200, 0.5, 86, 115}, Case{1000, 0.95, 936, 964},
                       Case{500, 0.99, 490, 500}, Case{100, 0.95, 90, 100}, Case{16, 0.95, 13, inf}}) {
    const QuantileInterval q = quantile_interval_sorted(ranks(c.n), c.p);
    EXPECT_EQ(q.low, c.lo) << "n " << c.n << " p " << c.p;
    EXPECT_EQ(q.high, c.hi) << "n " << c.n << " p " << c.p;
  }
  // Two draws: the smaller lies below the 95th percentile with probability 1 − 0.05² (F(0) = 0.0025), nothing
  // bounds it above (F(1) = 0.0975 < 0.975); p outside (0, 1) has no interval.
  const QuantileInterval two = quantile_interval_sorted({1.0, 2.0}, 0.95);
  EXPECT_EQ(two.low, 1.0);
  EXPECT_TRUE(std::isinf(two.high) && two.high > 0);
  const QuantileInterval one = quantile_interval_sorted({1.0}, 0.5);  // F(0) = 0.5: neither side
  EXPECT_TRUE(std::isinf(one.low) && one.low < 0);
  EXPECT_TRUE(std::isinf(one.high));
  EXPECT_TRUE(std::isinf(quantile_interval_sorted(ranks(200), 1.0).high));
}

// Monte Carlo: 4 000 samples of 200 uniform draws; the interval holds the true 0.95-quantile (0.95) in a share
// equal to the exact coverage F(196) − F(183) = 0.96715 within 4 standard errors (0.0028 each).
TEST(PercentileInterval, CoverageMatchesTheExactBinomialCoverage) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int trials = 4000;
  int hit = 0;
  std::vector<double> v(200);
  for (int t = 0; t < trials; ++t) {
    for (double& x : v) x = u(rng);
    std::sort(v.begin(), v.end());
    const QuantileInterval q = quantile_interval_sorted(v, 0.95);
    hit += q.low <= 0.95 && 0.95 <= q.high;
  }
  const double share = static_cast<double>(hit) / trials, exact = 0.96715;
  EXPECT_NEAR(share, exact, 4 * std::sqrt(exact * (1 - exact) / trials)) << share;
}

// A verdict's margin is written to the decimals its years are (three significant figures), so that the row adds up
// as read: 35 years against 25 gives "−10", not "−9.98" (the baseline's sub body, MODEL.md §15).
TEST(MarginText, MarginHasTheDecimalsOfTheYearsShown) {
  auto text = [](double years, double limit) {
    ComplianceEntry e;
    e.lifetime_years = years;
    e.limit_years = limit;
    e.margin_years = limit - years;
    return margin_years_text(e);
  };
  EXPECT_EQ(text(34.98, 25), "−10");      // shown "35"
  EXPECT_EQ(text(7.95, 25), "17.05");     // shown "7.95"
  EXPECT_EQ(text(16.66, 5), "−11.7");     // shown "16.7"
  EXPECT_EQ(text(59.04, 5), "−54");       // shown "59"
  EXPECT_EQ(text(25.0004, 25), "0");      // shown "25": no "−0"
  EXPECT_EQ(text(0.1234, 5), "4.877");    // shown "0.123"
}
