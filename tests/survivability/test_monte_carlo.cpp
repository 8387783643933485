// Monte Carlo machinery: Poisson draws, determinism across thread counts, exact limits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "dtes/survivability/closed_forms.hpp"
#include "dtes/survivability/monte_carlo.hpp"

using namespace dtes::survivability;

// xoshiro256** from the state {1, 2, 3, 4}: the first outputs of Blackman & Vigna's reference xoshiro256starstar.c
// (the trials' draws are pinned, not only their statistics).
TEST(Xoshiro256, ReferenceOutputsFromState1234) {
  Xoshiro256 rng(0);
  rng.s[0] = 1, rng.s[1] = 2, rng.s[2] = 3, rng.s[3] = 4;
  const std::uint64_t expected[] = {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL, 1216172134540287360ULL,
                                    607988272756665600ULL, 16172922978634559625ULL, 8476171486693032832ULL};
  for (std::uint64_t e : expected) EXPECT_EQ(rng.next(), e);
}

// The module's seeding: state words are SplitMix64 outputs from seed ^ (0xD1B54A32D192ED03·(stream + 1)); seed
// 12345, stream 0 (the default Monte Carlo seed). Values from an independent Python transcription of both reference
// algorithms; a change here changes every Monte Carlo figure in reports/.
TEST(Xoshiro256, SeedingFromSplitMix64IsPinned) {
  Xoshiro256 rng(12345, 0);
  EXPECT_EQ(rng.s[0], 2321006198813707509ULL);
  EXPECT_EQ(rng.s[1], 4905062732371983264ULL);
  EXPECT_EQ(rng.s[2], 9730726356925339788ULL);
  EXPECT_EQ(rng.s[3], 6718781671970833507ULL);
  EXPECT_EQ(rng.next(), 11196161613300076922ULL);
  EXPECT_EQ(rng.next(), 9878826482109027439ULL);
  EXPECT_EQ(rng.next(), 13555775978543854014ULL);
}

TEST(Poisson, MeanAndVarianceMatch) {
  for (double mean : {0.3, 3.0, 9.9, 10.0, 50.0, 200.0, 1e5}) {
    Xoshiro256 rng(42, 7);
    const int n = 200000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const double k = static_cast<double>(poisson(rng, mean));
      sum += k;
      sum2 += k * k;
    }
    const double m = sum / n, var = sum2 / n - m * m;
    EXPECT_NEAR(m, mean, 4 * std::sqrt(mean / n)) << mean;
    // Var of the sample variance ≈ (2μ² + μ)/n for Poisson.
    EXPECT_NEAR(var, mean, 5 * std::sqrt((2 * mean * mean + mean) / n)) << mean;
  }
}

TEST(Poisson, ZeroProbabilityMatches) {
  Xoshiro256 rng(1, 2);
  const int n = 400000;
  int zeros = 0;
  for (int i = 0; i < n; ++i) zeros += poisson(rng, 1.5) == 0;
  const double p = std::exp(-1.5);
  EXPECT_NEAR(static_cast<double>(zeros) / n, p, 4 * std::sqrt(p * (1 - p) / n));
}

TEST(MonteCarlo, IndependentOfThreadCount) {
  MonteCarloInput in;
  in.mu_per_strand = 40;
  in.common_cause_events = 0.1;
  in.strands = 2;
  in.knots = 999;
  in.tally_fractions = {0.25, 0.5, 1.0};
  in.trials = 30000;  // several blocks, the last one partial
  in.seed = 99;
  in.threads = 1;
  const auto a = simulate(in);
  in.threads = 2;
  const auto b = simulate(in);
  in.threads = 5;
  const auto c = simulate(in);
  EXPECT_EQ(a.survivors, b.survivors);
  EXPECT_EQ(a.survivors, c.survivors);
  EXPECT_EQ(a.survival, b.survival);
  EXPECT_EQ(a.survival, c.survival);
  EXPECT_EQ(a.mean_cuts_per_strand, c.mean_cuts_per_strand);
  EXPECT_EQ(a.trials, 30000);
  // A different seed is a different sample.
  in.seed = 100;
  EXPECT_NE(simulate(in).survivors, a.survivors);
}

TEST(MonteCarlo, NoCutsNoSevering) {
  MonteCarloInput in;
  in.mu_per_strand = 0;
  in.knots = 10;
  in.tally_fractions = {0.5, 1.0};
  in.trials = 5000;
  const auto out = simulate(in);
  EXPECT_EQ(out.survivors, 5000);
  EXPECT_EQ(out.mission_survival, 1.0);
  EXPECT_EQ(out.standard_error, 0.0);
  EXPECT_EQ(out.survival[0], 1.0);
}

TEST(MonteCarlo, SingleStrandSurvivesOnlyWithoutCuts) {
  // m = 1: severed at the first cut, so survival to fraction g is e^(−μ g) exactly in expectation.
  MonteCarloInput in;
  in.mu_per_strand = 1.2;
  in.strands = 1;
  in.knots = 40000;
  in.tally_fractions = {0.3, 1.0};
  in.trials = 200000;
  const auto out = simulate(in);
  EXPECT_NEAR(out.mission_survival, std::exp(-1.2), 3 * out.standard_error);
  EXPECT_NEAR(out.survival[0], std::exp(-0.36), 3 * out.standard_errors[0]);
  EXPECT_NEAR(out.mean_cuts_per_strand, 1.2, 4 * std::sqrt(1.2 / in.trials));
}

TEST(MonteCarlo, CommonCauseAlone) {
  // Strands never cut: only common-cause events, P = e^(−Λ).
  MonteCarloInput in;
  in.mu_per_strand = 0;
  in.common_cause_events = 0.7;
  in.knots = 5;
  in.tally_fractions = {1.0};
  in.trials = 100000;
  const auto out = simulate(in);
  EXPECT_NEAR(out.mission_survival, std::exp(-0.7), 3 * out.standard_error);
}

TEST(RandomLayout, SortedInsideAndReproducible) {
  const auto a = random_knot_layout(1000, 5);
  const auto b = random_knot_layout(1000, 5);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 1000u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_GT(a[i], 0.0);
    EXPECT_LT(a[i], 1.0);
    if (i) {
      EXPECT_GE(a[i], a[i - 1]);
    }
  }
  const auto l = segment_fractions(a);
  double sum = 0;
  for (double x : l) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // Random gaps waste knots: Σℓ² ≈ 2/(n+2) vs 1/(n+1), so ln P ≈ twice the equal-spacing loss for m = 2, μ ≪ n.
  const auto big = segment_fractions(random_knot_layout(10000, 5));
  const double ratio = accumulating_log_survival_layout(10, big, 2) / accumulating_log_survival(10, 10000, 2);
  EXPECT_NEAR(ratio, 2.0, 0.2);  // relative spread of Σℓ² is about sqrt(5/n) = 0.02
}

TEST(MonteCarlo, BitmapAndHashBookkeepingAgreeExactly) {
  // Both bookkeepings consume the same draws: identical tallies, trial by trial in aggregate.
  for (double mu : {0.5, 40.0, 200.0}) {
    MonteCarloInput in;
    in.mu_per_strand = mu;
    in.common_cause_events = 0.05;
    in.strands = 2;
    in.knots = 3000;
    in.tally_fractions = {0.1, 0.5, 0.9, 1.0};
    in.trials = 20000;
    in.seed = 3;
    const auto bitmap = simulate(in);
    in.force_table = true;
    const auto table = simulate(in);
    EXPECT_EQ(bitmap.survivors, table.survivors) << mu;
    EXPECT_EQ(bitmap.survival, table.survival) << mu;
    EXPECT_LT(bitmap.survivors, in.trials);
  }
}

TEST(MonteCarlo, ManyBlocksIndependentOfThreadCount) {
  // Per-worker tallies over a shared block counter: the totals must not depend on which worker ran which block —
  // many more blocks than workers, for each bookkeeping.
  for (int strands : {1, 2, 3}) {
    MonteCarloInput in;
    in.mu_per_strand = 20;
    in.common_cause_events = 0.05;
    in.strands = strands;
    in.knots = 400;
    in.tally_fractions = {0.5, 1.0};
    in.trials = 41 * 4096 + 17;
    in.seed = 7;
    in.threads = 1;
    const auto a = simulate(in);
    in.threads = 3;
    const auto b = simulate(in);
    in.threads = 64;  // more workers than cores
    const auto c = simulate(in);
    EXPECT_EQ(a.survivors, b.survivors) << strands;
    EXPECT_EQ(a.survivors, c.survivors) << strands;
    EXPECT_EQ(a.survival, c.survival) << strands;
    EXPECT_EQ(a.mean_cuts_per_strand, b.mean_cuts_per_strand) << strands;
    EXPECT_EQ(c.trials, in.trials);
  }
}

TEST(MonteCarlo, ZeroTrialsIsNotRun) {
  MonteCarloInput in;
  in.mu_per_strand = 200;
  in.knots = 40000;
  in.tally_fractions = {0.5, 1.0};
  in.trials = 0;
  const auto out = simulate(in);
  EXPECT_EQ(out.trials, 0);
  EXPECT_EQ(out.survivors, 0);
  EXPECT_TRUE(std::isnan(out.mission_survival));
  ASSERT_EQ(out.survival.size(), 2u);
  EXPECT_TRUE(std::isnan(out.survival[1]));
}

TEST(MonteCarlo, WorkBoundsRefusedBeforeAllocating) {
  // μ = 10⁹ in one trial would need ~32 GB of bookkeeping; 10⁵ trials at μ = 10⁶ ~2·10¹¹ draws.
  MonteCarloInput in;
  in.knots = 1'000'000'000LL;
  in.tally_fractions = {1.0};
  in.mu_per_strand = 1e9;
  in.trials = 1;
  EXPECT_THROW(simulate(in), std::invalid_argument);
  in.mu_per_strand = 1e6;
  in.trials = 100000;
  EXPECT_THROW(simulate(in), std::invalid_argument);
  EXPECT_GT(monte_carlo_expected_draws(in.trials, in.mu_per_strand, in.strands), kMaxMonteCarloDraws);
  // At the per-trial limit with few trials it runs (one block).
  in.mu_per_strand = kMaxMonteCarloCutsPerStrand;
  in.trials = 3;
  in.threads = 1;
  const auto out = simulate(in);
  EXPECT_EQ(out.trials, 3);
  EXPECT_NEAR(out.mean_cuts_per_strand, 1e6, 5 * std::sqrt(1e6 / 3));
}
