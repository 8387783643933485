// Closed forms of MODEL.md §9 and knot sizing: limits, precision, edge cases.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes/survivability/closed_forms.hpp"

using namespace dtes::survivability;

namespace {
// Direct evaluation in long double, for moderate arguments where it is accurate enough to check against.
long double paper_direct(long double q, long long n, int m) {
  const long double s = n + 1.0L;
  return std::pow(1.0L - std::pow(q / s, static_cast<long double>(m)), s);
}
long double acc_direct(long double mu, long long n, int m) {
  const long double s = n + 1.0L;
  return std::pow(1.0L - std::pow(1.0L - std::exp(-mu / s), static_cast<long double>(m)), s);
}
}  // namespace

TEST(PaperModel, MatchesDirectEvaluation) {
  for (double q : {0.5, 3.0, 20.0})
    for (long long n : {1LL, 30LL, 1000LL, 40000LL})
      for (int m : {1, 2, 3}) {
        if (!paper_valid(q, n)) continue;
        EXPECT_NEAR(paper_alpha(q, n, m), static_cast<double>(paper_direct(q, n, m)), 1e-12)
            << q << " " << n << " " << m;
      }
}

TEST(PaperModel, OutsideValidityIsAMarkedZeroNotNaN) {
  // n + 1 ≤ q: the paper's own condition (n + 1) > q fails.
  EXPECT_FALSE(paper_valid(20, 19));  // n + 1 = q
  EXPECT_FALSE(paper_valid(20, 5));
  EXPECT_TRUE(paper_valid(20, 20));
  EXPECT_EQ(paper_log_alpha(20, 19), -INFINITY);
  EXPECT_EQ(paper_alpha(20, 19), 0.0);
  EXPECT_EQ(paper_mission_survival(20, 5, 10), 0.0);
  EXPECT_FALSE(std::isnan(paper_mission_survival(20, 5, 0)));
}

TEST(PaperModel, SingleSegmentAndNoCuts) {
  EXPECT_NEAR(paper_alpha(0.3, 0, 2), 1 - 0.09, 1e-15);  // n = 0: 1 − q²
  EXPECT_EQ(paper_alpha(0, 1000, 2), 1.0);
  EXPECT_EQ(paper_mission_survival(0, 0, 10, 2), 1.0);
}

TEST(Accumulating, SingleStrandHasNoRedundancy) {
  // m = 1: any cut severs; P = e^(−μ) whatever the knots.
  for (double mu : {0.01, 1.0, 7.5, 200.0})
    for (long long n : {0LL, 1LL, 99LL, 40000LL, 1000000000LL})
      EXPECT_NEAR(accumulating_log_survival(mu, n, 1), -mu, 1e-9 * mu) << mu << " " << n;
}

TEST(Accumulating, SingleSegment) {
  for (double mu : {0.1, 2.0, 10.0})
    for (int m : {1, 2, 4})
      EXPECT_NEAR(accumulating_survival(mu, 0, m), 1 - std::pow(1 - std::exp(-mu), m), 1e-14);
}

TEST(Accumulating, NoCutsSurvive) {
  EXPECT_EQ(accumulating_survival(0, 0, 2), 1.0);
  EXPECT_EQ(accumulating_survival(0, 40000, 2), 1.0);
  EXPECT_EQ(accumulating_knots_for_target(0, 2, 0.999), 0);
}

TEST(Accumulating, MatchesDirectEvaluation) {
  for (double mu : {0.5, 20.0, 200.0})
    for (long long n : {0LL, 10LL, 4000LL, 40000LL})
      for (int m : {2, 3})
        EXPECT_NEAR(accumulating_survival(mu, n, m), static_cast<double>(acc_direct(mu, n, m)), 1e-12);
}

TEST(Accumulating, WeibullLimitForTwoStrands) {
  // MODEL.md §9: P ≈ exp(−μ²/S) for m = 2, μ ≪ S; the first correction is O(μ³/S²).
  for (double mu : {10.0, 200.0})
    for (long long n : {100000LL, 10000000LL, 1000000000000LL}) {
      const double s = static_cast<double>(n) + 1;
      EXPECT_NEAR(accumulating_log_survival(mu, n, 2), -mu * mu / s, 2 * mu * mu * mu / (s * s)) << mu << " " << n;
    }
  // Deep in the limit the closed form keeps its digits ((1 − tiny)^huge).
  EXPECT_NEAR(accumulating_log_survival(1.0, 999999999999999LL, 2) * 1e15, -1.0, 1e-9);
}

TEST(Accumulating, EqualLayoutMatchesEqualFormula) {
  const long long n = 999;
  std::vector<double> l(n + 1, 1.0 / (n + 1));
  EXPECT_NEAR(accumulating_log_survival_layout(30, l, 2), accumulating_log_survival(30, n, 2), 1e-10);
  // Unequal: one segment of the whole length among empty ones is the single-segment case.
  std::vector<double> one{0.0, 1.0, 0.0};
  EXPECT_NEAR(accumulating_log_survival_layout(3, one, 2), accumulating_log_survival(3, 0, 2), 1e-14);
}

TEST(Accumulating, MoreKnotsNeverHurt) {
  // Sizing's bisection needs survival non-decreasing in n.
  for (int m : {2, 3})
    for (double mu : {1.0, 50.0, 5000.0}) {
      double prev = -INFINITY;
      for (long long n = 0; n < 3000; n += 7) {
        const double v = accumulating_log_survival(mu, n, m);
        EXPECT_GE(v, prev) << m << " " << mu << " " << n;
        prev = v;
      }
    }
}

TEST(KnotSizing, SmallestNMeetsTargetAndNMinusOneDoesNot) {
  struct Case { double mu; int m; double target; };
  for (const Case& c : {Case{200, 2, 0.9}, Case{200, 2, 0.99}, Case{5, 3, 0.999}, Case{1000, 2, 0.5},
                        Case{70, 2, 0.9}}) {
    const auto n = accumulating_knots_for_target(c.mu, c.m, c.target);
    ASSERT_TRUE(n.has_value());
    ASSERT_GT(*n, 0);
    EXPECT_GE(accumulating_survival(c.mu, *n, c.m), c.target);
    EXPECT_LT(accumulating_survival(c.mu, *n - 1, c.m), c.target);
  }
  for (double q : {20.0, 7.0, 0.5}) {
    const auto n = paper_knots_for_target(q, 10, 2, 0.9);
    ASSERT_TRUE(n.has_value());
    EXPECT_GE(paper_mission_survival(q, *n, 10), 0.9);
    if (*n > 0) {
      EXPECT_LT(paper_mission_survival(q, *n - 1, 10), 0.9);
    }
  }
}

TEST(KnotSizing, ScalesAsMuSquaredOverLogTarget) {
  // From the Weibull limit: n + 1 ≈ μ²/(−ln target) for m = 2.
  const auto n = accumulating_knots_for_target(200, 2, 0.9);
  EXPECT_NEAR(static_cast<double>(*n + 1), 200.0 * 200.0 / -std::log(0.9), 0.01 * 200.0 * 200.0 / -std::log(0.9));
}

TEST(KnotSizing, UnreachableTargets) {
  // One strand: knots do not help; reachable only if e^(−μ) already meets the target.
  EXPECT_FALSE(accumulating_knots_for_target(1.0, 1, 0.9).has_value());
  EXPECT_EQ(accumulating_knots_for_target(0.05, 1, 0.9), 0);
  // Common cause alone already below the target.
  EXPECT_FALSE(accumulating_knots_for_target(200, 2, 0.9, 0.2).has_value());
  const auto with_cc = accumulating_knots_for_target(200, 2, 0.9, 0.05);
  ASSERT_TRUE(with_cc.has_value());
  EXPECT_GT(*with_cc, *accumulating_knots_for_target(200, 2, 0.9));
  EXPECT_GE(accumulating_log_survival(200, *with_cc, 2) - 0.05, std::log(0.9));
  // Paper, one strand: α → e^(−q) per period as n → ∞.
  EXPECT_FALSE(paper_knots_for_target(1.0, 10, 1, 0.9).has_value());
}
