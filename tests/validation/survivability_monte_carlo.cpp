// Monte Carlo of the accumulating-cut process against its closed form (MODEL.md §9: "A Monte Carlo of the
// accumulating process (random cut counts and positions) must agree with the closed form"). Fixed seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "dtes/survivability/closed_forms.hpp"
#include "dtes/survivability/monte_carlo.hpp"

using namespace dtes::survivability;

struct McCase {
  double mu;
  long long knots;
  int strands;
};
void PrintTo(const McCase& c, std::ostream* os) { *os << "mu=" << c.mu << " n=" << c.knots << " m=" << c.strands; }

class SurvivabilityMonteCarloVsClosedForm : public ::testing::TestWithParam<McCase> {};

TEST_P(SurvivabilityMonteCarloVsClosedForm, WithinThreeStandardErrors) {
  const McCase c = GetParam();
  MonteCarloInput in;
  in.mu_per_strand = c.mu;
  in.knots = c.knots;
  in.strands = c.strands;
  in.tally_fractions = {0.25, 0.5, 0.75, 1.0};
  in.trials = 200000;
  in.seed = 20240601;
  const auto out = simulate(in);
  const double p = accumulating_survival(c.mu, c.knots, c.strands);
  ASSERT_GT(out.standard_error, 0) << "choose cases with 0 < P < 1";
  EXPECT_NEAR(out.mission_survival, p, 3 * out.standard_error) << "closed form " << p;
  // Along the mission: cuts accumulate, μ(g) = μ·g.
  for (std::size_t i = 0; i < in.tally_fractions.size(); ++i) {
    const double pg = accumulating_survival(c.mu * in.tally_fractions[i], c.knots, c.strands);
    EXPECT_NEAR(out.survival[i], pg, std::max(3 * out.standard_errors[i], 1e-12)) << "g = " << in.tally_fractions[i];
  }
  EXPECT_NEAR(out.mean_cuts_per_strand, c.mu, 4 * std::sqrt(c.mu / in.trials));
}

INSTANTIATE_TEST_SUITE_P(SeveralMuKnotsStrands, SurvivabilityMonteCarloVsClosedForm,
                         ::testing::Values(McCase{200, 40000, 2},   // the baseline: μ = 200 over 10 days
                                           McCase{20, 100, 2},      // μ/S ≈ 0.2: far from the Weibull limit
                                           McCase{3, 0, 2},         // n = 0: a single segment
                                           McCase{2, 5, 1},         // m = 1: e^(−μ)
                                           McCase{60, 200, 3},      // three strands
                                           McCase{1000, 1000000, 2},
                                           McCase{2000, 100000000, 2}),  // S > 2^24: hash bookkeeping
                         [](const ::testing::TestParamInfo<McCase>& i) {
                           return "mu" + std::to_string(static_cast<long long>(i.param.mu)) + "_n" +
                                  std::to_string(i.param.knots) + "_m" + std::to_string(i.param.strands);
                         });

TEST(SurvivabilityMonteCarloVsClosedForm, CommonCauseMultipliesSurvival) {
  MonteCarloInput in;
  in.mu_per_strand = 100;
  in.common_cause_events = 0.3;
  in.knots = 20000;
  in.tally_fractions = {0.5, 1.0};
  in.trials = 200000;
  in.seed = 7;
  const auto out = simulate(in);
  const double p = accumulating_survival(100, 20000, 2) * std::exp(-0.3);
  EXPECT_NEAR(out.mission_survival, p, 3 * out.standard_error);
  EXPECT_NEAR(out.survival[0], accumulating_survival(50, 20000, 2) * std::exp(-0.15), 3 * out.standard_errors[0]);
}

TEST(SurvivabilityMonteCarloVsClosedForm, RandomKnotLayoutMatchesItsProductFormula) {
  // Unequal spacing: P = Π_i [1 − (1 − e^(−μℓ_i))²] for the drawn layout, well below equal spacing.
  MonteCarloInput in;
  in.mu_per_strand = 50;
  in.knots = 5000;
  in.knot_positions = random_knot_layout(in.knots, 11);
  in.tally_fractions = {1.0};
  in.trials = 200000;
  in.seed = 11;
  const auto out = simulate(in);
  const double p = std::exp(accumulating_log_survival_layout(50, segment_fractions(in.knot_positions), 2));
  EXPECT_NEAR(out.mission_survival, p, 3 * out.standard_error);
  EXPECT_LT(p, accumulating_survival(50, 5000, 2) - 10 * out.standard_error);
}

// Through the module: a time-varying cut rate (profile) and the survival-vs-time curve. The closed form takes the
// cumulative μ(t) = q∫f; the Monte Carlo draws cut times from the profile.
#include "dtes/survivability/survivability.hpp"

TEST(SurvivabilityMonteCarloVsClosedForm, TimeVaryingCutRateAlongTheMission) {
  Settings s;
  s.strands = 2;
  s.knots = 20000;
  s.length_m = 20000;
  s.mission_days = 10;
  s.cuts_per_strand_per_day = 10;
  s.q_source = "test";
  s.common_cause_per_day = 0.01;
  s.cut_rate_profile = {{0, 4, 10}, {0.2, 3, 1}};
  s.monte_carlo.trials = 200000;
  s.monte_carlo.seed = 5;
  const auto r = run(s, dtes::Common{});
  ASSERT_EQ(r.time_days.size(), r.monte_carlo_vs_time.size());
  for (std::size_t i : {5u, 10u, 20u, 30u, 40u, 50u}) {
    EXPECT_NEAR(r.monte_carlo_vs_time[i], r.accumulating_vs_time[i], 3 * r.monte_carlo_se_vs_time[i])
        << "t = " << r.time_days[i] << " days";
  }
  EXPECT_NEAR(r.monte_carlo.output.mission_survival, r.accumulating.mission_survival,
              3 * r.monte_carlo.output.standard_error);
  EXPECT_LT(std::abs(r.monte_carlo.z_score), 3);
}

TEST(SurvivabilityMonteCarloVsClosedForm, RandomLayoutThroughTheModule) {
  Settings s;
  s.strands = 2;
  s.knots = 40000;
  s.length_m = 20000;
  s.mission_days = 10;
  s.cuts_per_strand_per_day = 20;
  s.monte_carlo.trials = 100000;
  s.monte_carlo.knot_spacing = KnotSpacing::random;
  const auto r = run(s, dtes::Common{});
  // Closed form of the drawn layout, not the equal-spacing one: random knots roughly square the survival.
  EXPECT_NEAR(r.monte_carlo.output.mission_survival, r.monte_carlo.closed_form_mission_survival,
              3 * r.monte_carlo.output.standard_error);
  EXPECT_NEAR(r.monte_carlo.closed_form_mission_survival, r.accumulating.mission_survival *
                                                               r.accumulating.mission_survival, 0.03);
  EXPECT_EQ(r.layout_vs_time.size(), r.time_days.size());
}
