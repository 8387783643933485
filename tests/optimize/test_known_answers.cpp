// Problems whose answers are known independently of the optimizer (issue #26 item 4), run through the CLI's
// evaluation (every design a sweep point of the baseline mission, survivability only, no Monte Carlo: each test a
// few seconds):
//  * the knot count maximizing survival (knots are a common cause): the model's own optimum 63 045 knots, 28.28 %,
//    and the closed form n* ≈ √(qTL/ℓ_k) (MODEL.md §9);
//  * the fewest knots meeting a survival target under the per-period model, derived in the test from eq. (8);
//  * two objectives (fewest knots, highest survival): the front is exactly the rising branch n ≤ n* of the
//    survival curve (a knot more beyond n* costs survival), each point on the closed-form curve.
#include <gtest/gtest.h>

#include <cmath>

#include "dtes_test.hpp"
#include "dtes/cli/optimize.hpp"

namespace dtes::cli {
namespace {

using optimize::Evaluation;

nlohmann::json problem(nlohmann::json variables, nlohmann::json objectives, nlohmann::json solver,
                       nlohmann::json constraints = nlohmann::json::array(),
                       std::vector<std::string> set = {"/survivability/monte_carlo/trials=0"}) {
  return {{"schema", "dtes-optimize/1"},
          {"mission", test::source_path("mission_configs/dtes_baseline.json").string()},
          {"set", set},
          {"analyses", {"survivability"}},
          {"variables", variables},
          {"objectives", objectives},
          {"constraints", constraints},
          {"solver", solver}};
}

const nlohmann::json kKnots = {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 300000}}};

Optimization run(const nlohmann::json& doc, unsigned threads = 2) {
  RunContext ctx;
  ctx.threads = threads;
  ctx.quiet = true;
  return run_optimization(doc, "known_answer.json", ctx);
}

double knots_of(const Optimization& o, std::size_t i) { return o.outcome.evaluations[i].design[0]; }

TEST(KnownAnswer, KnotCountMaximizingSurvival) {
  // Knots as the common cause (no large-particle term, as the figures).
  const Optimization o = run(problem(kKnots, {{{"maximize", "survivability.accumulating.mission_survival"}}},
                                     {{"algorithm", "LN_SBPLX"}, {"max_evaluations", 200}, {"xtol_rel", 1e-7},
                                      {"ftol_rel", 1e-12}},
                                     nlohmann::json::array(),
                                     {"/survivability/monte_carlo/trials=0", "/survivability/large_particle_cuts_per_day=0"}));
  ASSERT_TRUE(o.outcome.best);
  const Evaluation& best = o.outcome.evaluations[*o.outcome.best];
  // The model's own optimum (issue #26: 63 045 knots, 28.28 %), within 1 %.
  EXPECT_NEAR(knots_of(o, *o.outcome.best), 63045, 0.01 * 63045);
  EXPECT_NEAR(best.objectives[0], 0.2828, 0.01 * 0.2828);
  // The survivability module's own integer search over n (best_knots) agrees to the knot.
  EXPECT_NEAR(knots_of(o, *o.outcome.best), best.results["survivability"]["accumulating"]["best_knots"].get<double>(), 2);
  // And the closed form of MODEL.md §9 for m = 2: ln P ≈ −μ²/S − n·λ_k·T is largest at S = √(qTL/ℓ_k).
  const auto& in = best.results["survivability"]["inputs"];
  const double q = in["cuts_per_strand_per_day"], T = in["mission_days"], L = in["length_m"], lk = in["knot_length_m"];
  const double closed_form = std::sqrt(q * T * L / lk);
  EXPECT_NEAR(closed_form, 63246, 0.001 * 63246);  // the figure (q = 20/day there, 19.997 from the flux)
  EXPECT_NEAR(knots_of(o, *o.outcome.best), closed_form, 0.01 * closed_form);
  EXPECT_FALSE(o.outcome.budget_exhausted) << o.outcome.stop_reason;
  ASSERT_TRUE(o.outcome.baseline);
  EXPECT_EQ(knots_of(o, *o.outcome.baseline), 40000);  // the mission's own design, evaluated first
}

// Per-period model, eq. (8): α(q, n) = [1 − (q/(n+1))²]^(n+1) per period, survival α^periods. With q = 20 cuts per
// strand per day given, no common cause (ℓ_k = 0, no large particles) and 10 one-day periods, the smallest n with
// survival ≥ 0.9 is found here by bisection on that formula.
long long smallest_knots_per_period(double q, double periods, double target) {
  auto survival = [&](long long n) {
    const double S = static_cast<double>(n + 1);
    return std::exp(periods * S * std::log1p(-(q / S) * (q / S)));
  };
  long long lo = 20, hi = 1'000'000;  // survival(lo) < target ≤ survival(hi)
  while (hi - lo > 1) {
    const long long mid = (lo + hi) / 2;
    (survival(mid) >= target ? hi : lo) = mid;
  }
  return hi;
}

TEST(KnownAnswer, FewestKnotsMeetingASurvivalTarget) {
  const long long expected = smallest_knots_per_period(20, 10, 0.9);
  EXPECT_NEAR(expected, 37965, 2);  // hand estimate: n + 1 ≈ 10·q²/(−ln 0.9) = 37 962, plus the log1p correction
  const Optimization o = run(problem(
      {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 100000}}},
      {{{"minimize", "survivability.inputs.knots"}}},
      {{"algorithm", "LN_COBYLA"}, {"max_evaluations", 300}, {"xtol_rel", 1e-8}, {"ftol_rel", 1e-12}},
      {{{"result", "survivability.per_period.mission_survival"}, {"at_least", 0.9}}},
      {"/survivability/monte_carlo/trials=0", "/survivability/cuts_per_strand_per_day=20",
       "/survivability/large_particle_cuts_per_day=0", "/tether/knot_length_m=0"}));
  ASSERT_TRUE(o.outcome.best) << o.outcome.closest_constraint;
  const double found = knots_of(o, *o.outcome.best);
  EXPECT_GE(found, expected);                    // feasible: never below the true minimum
  EXPECT_LE(found, expected * 1.01);             // and within 1 % of it
  ASSERT_EQ(o.outcome.constraints.size(), 1u);
  EXPECT_TRUE(o.outcome.constraints[0].met);
  EXPECT_TRUE(o.outcome.constraints[0].binding);  // the target is what limits the knots
  EXPECT_GE(o.outcome.constraints[0].margin, 0.0);
  EXPECT_LT(o.outcome.constraints[0].margin, 0.01 * 0.9);
  // Sensitivity: the target relaxed by 1 % (0.891) gives the fewest knots for that target, derived the same way.
  const auto& c = o.outcome.constraints[0];
  EXPECT_DOUBLE_EQ(c.relaxed_bound, 0.9 - 0.009);
  const double relaxed = static_cast<double>(smallest_knots_per_period(20, 10, 0.891));
  EXPECT_GE(c.relaxed_objective, relaxed);
  EXPECT_LE(c.relaxed_objective, relaxed * 1.01);
  EXPECT_LT(c.relaxed_objective, found);
}

TEST(KnownAnswer, FrontOfFewestKnotsAgainstSurvival) {
  const Optimization o = run(problem(
      {{{"pointer", "/tether/knots"}, {"kind", "integer"}, {"min", 1000}, {"max", 200000}}},
      {{{"minimize", "survivability.inputs.knots"}}, {{"maximize", "survivability.accumulating.mission_survival"}}},
      {{"algorithm", "nsga2"}, {"population", 24}, {"generations", 25}, {"seed", 3}}));
  const auto& r = o.outcome;
  ASSERT_GE(r.pareto.size(), 10u);
  const auto& in = r.evaluations[r.pareto[0]].results["survivability"]["inputs"];
  const double q = in["cuts_per_strand_per_day"], T = in["mission_days"], L = in["length_m"], lk = in["knot_length_m"];
  const double mu = q * T, lambda_k = lk * q / L, large = in["large_particle_cuts_per_day"];
  // Closed form of the accumulating model with the common cause (MODEL.md §9), m = 2.
  auto survival = [&](double n) {
    const double S = n + 1, s = std::exp(-mu / S);
    return std::pow(1 - (1 - s) * (1 - s), S) * std::exp(-(n * lambda_k + large) * T);
  };
  const double n_star = std::sqrt(q * T * L / lk);
  double largest = 0;
  for (std::size_t i : r.pareto) {
    const double n = knots_of(o, i);
    EXPECT_LE(n, n_star * 1.01) << "a design past the optimum is dominated (fewer knots survive better)";
    EXPECT_NEAR(r.evaluations[i].objectives[1], survival(n), 1e-9 * survival(n) + 1e-12);
    largest = std::max(largest, n);
  }
  EXPECT_NEAR(largest, n_star, 0.03 * n_star);  // the front reaches the optimum
  EXPECT_LE(knots_of(o, r.pareto.front()), 1000 + 0.01 * 199000);  // and starts near the fewest knots allowed
  ASSERT_TRUE(r.chosen);
}

// modules/optimize/README.md said MOEA/D refuses integer variables; it runs them, every design rounded to a whole
// count before it runs (the README now says so; a documentation fix, pinned here).
TEST(KnownAnswer, MoeadRunsIntegerVariablesRounded) {
  const Optimization o = run(problem(
      kKnots, {{{"minimize", "survivability.inputs.knots"}}, {{"maximize", "survivability.accumulating.mission_survival"}}},
      {{"algorithm", "moead"}, {"population", 24}, {"generations", 3}, {"seed", 1}}));
  ASSERT_GT(o.outcome.evaluations.size(), 24u);
  for (const Evaluation& e : o.outcome.evaluations) {
    EXPECT_EQ(knots_of(o, e.index), std::round(knots_of(o, e.index))) << e.index;
    EXPECT_EQ(e.results["survivability"]["inputs"]["knots"].get<double>(), knots_of(o, e.index)) << e.index;
  }
  ASSERT_FALSE(o.outcome.pareto.empty());
  EXPECT_NE(o.outcome.solver_description.find("MOEA/D"), std::string::npos) << o.outcome.solver_description;
  EXPECT_NE(o.outcome.solver_description.find("1 integer/choice variable in pagmo's integer part"), std::string::npos)
      << o.outcome.solver_description;
}

TEST(KnownAnswer, SameSeedSameResultForAnyThreadCount) {
  const nlohmann::json doc = problem(
      kKnots, {{{"minimize", "survivability.inputs.knots"}}, {{"maximize", "survivability.accumulating.mission_survival"}}},
      {{"algorithm", "nsga2"}, {"population", 8}, {"generations", 4}, {"seed", 9}});
  const Optimization one = run(doc, 1), two = run(doc, 2);
  ASSERT_EQ(one.outcome.evaluations.size(), two.outcome.evaluations.size());
  for (std::size_t i = 0; i < one.outcome.evaluations.size(); ++i)
    EXPECT_EQ(one.outcome.evaluations[i].design, two.outcome.evaluations[i].design) << i;
  EXPECT_EQ(one.outcome.pareto, two.outcome.pareto);
  EXPECT_EQ(to_csv(one), to_csv(two));
  // NLopt's parallel starts too.
  const nlohmann::json starts = problem(kKnots, {{{"maximize", "survivability.accumulating.mission_survival"}}},
                                        {{"algorithm", "LN_COBYLA"}, {"max_evaluations", 40}, {"starts", 3}});
  EXPECT_EQ(to_csv(run(starts, 1)), to_csv(run(starts, 2)));
}

TEST(KnownAnswer, BudgetStopAndNoFeasibleDesign) {
  // 99 % survival is out of reach on the baseline (28 % at best): no feasible design, and the closest is named.
  const Optimization o = run(problem(kKnots, {{{"minimize", "survivability.inputs.knots"}}},
                                     {{"algorithm", "GN_DIRECT_L"}, {"max_evaluations", 8}},
                                     {{{"result", "survivability.accumulating.mission_survival"}, {"at_least", 0.99}}}));
  EXPECT_TRUE(o.outcome.budget_exhausted);
  EXPECT_NE(o.outcome.stop_reason.find("budget (8 designs)"), std::string::npos) << o.outcome.stop_reason;
  EXPECT_EQ(o.outcome.evaluations.size(), 8u);
  EXPECT_FALSE(o.outcome.best);
  ASSERT_TRUE(o.outcome.closest);
  EXPECT_NE(o.outcome.closest_constraint.find("survivability.accumulating.mission_survival ≥ 0.99"), std::string::npos)
      << o.outcome.closest_constraint;
  EXPECT_TRUE(optimize::to_json(o.problem, o.outcome)["no_feasible_design"].get<bool>());
}

}  // namespace
}  // namespace dtes::cli
