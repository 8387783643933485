// Benchmarks (issue 5): 10⁶ Monte Carlo trials of the baseline (μ = 200, n = 40 000, m = 2) within 2 s on this
// machine, and knot sizing in microseconds.
#include <benchmark/benchmark.h>

#include "dtes/survivability/closed_forms.hpp"
#include "dtes/survivability/monte_carlo.hpp"

using namespace dtes::survivability;

static void BM_MonteCarloBaseline1e6(benchmark::State& state) {
  MonteCarloInput in;
  in.mu_per_strand = 200;
  in.knots = 40000;
  in.strands = 2;
  for (int i = 0; i <= 50; ++i) in.tally_fractions.push_back(i / 50.0);
  in.trials = 1000000;
  in.seed = 12345;
  in.threads = static_cast<unsigned>(state.range(0));  // 0: all cores
  for (auto _ : state) benchmark::DoNotOptimize(simulate(in).survivors);
}
BENCHMARK(BM_MonteCarloBaseline1e6)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

static void BM_KnotSizingAccumulating(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(accumulating_knots_for_target(200, 2, 0.9));
}
BENCHMARK(BM_KnotSizingAccumulating)->Unit(benchmark::kMicrosecond);

static void BM_KnotSizingPaper(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(paper_knots_for_target(20, 10, 2, 0.9));
}
BENCHMARK(BM_KnotSizingPaper)->Unit(benchmark::kMicrosecond);

static void BM_MonteCarloRandomLayout1e5(benchmark::State& state) {
  MonteCarloInput in;
  in.mu_per_strand = 200;
  in.knots = 40000;
  in.knot_positions = random_knot_layout(in.knots, 1);
  in.tally_fractions = {1.0};
  in.trials = 100000;
  in.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(simulate(in).survivors);
}
BENCHMARK(BM_MonteCarloRandomLayout1e5)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Issue #27: the environment band (3 points, closed forms only) on the baseline's run() — 10⁵ Monte Carlo trials at
// q = 20/day, 40 000 knots, ℓ_k = 1 mm, large particles 0.327/day — must add ≤ 10 %. Arg = number of 3-point bands
// (the CLI adds 2 when the mission states a basis: its own and the flight calibration's, else 1).
#include "dtes/mission_common.hpp"
#include "dtes/survivability/model.hpp"

static void BM_SurviveBaselineWithBands(benchmark::State& state) {
  Settings s;
  s.strands = 2;
  s.knots = 40000;
  s.length_m = 20000;
  s.mission_days = 10;
  s.cuts_per_strand_per_day = 20;
  s.knot_length_m = 1e-3;
  s.large_particle_cuts_per_day = 0.327;
  s.monte_carlo.trials = 100000;
  for (int b = 0; b < state.range(0); ++b)
    s.rate_bands.push_back({"band", "", {{5, 20 / 3.0, 0.1}, {50, 20, 0.327}, {95, 60, 1.0}}, ""});
  const dtes::RunContext ctx{1};
  for (auto _ : state) benchmark::DoNotOptimize(run(s, dtes::Common{}, ctx).accumulating.mission_survival);
}
BENCHMARK(BM_SurviveBaselineWithBands)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
