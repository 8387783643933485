// Benchmarks (issue 5): 10⁶ Monte Carlo trials of the baseline (μ = 200, n = 40 000, m = 2) within 2 s on this
// machine, and knot sizing in microseconds.
#include <benchmark/benchmark.h>

#include "dtes/survivability/models.hpp"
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
