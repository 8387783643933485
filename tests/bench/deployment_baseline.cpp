// Full baseline run (AAS 97-406 law, deployment 40 998 s + 20 000 s on station), default tolerances (1e-9), with
// the 10 s time series. Target: <= 10 ms on the project machine.
#include <benchmark/benchmark.h>

#include "../deployment/baseline_mission.hpp"

static void BM_DeploymentBaselineMassless(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline();
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
  }
}
BENCHMARK(BM_DeploymentBaselineMassless)->Unit(benchmark::kMillisecond);

// Baseline with the bead tether, 20 beads, tolerance 1e-7 (meets the bead validation test). Target: <= 5 s.
static void BM_DeploymentBaselineBeads20(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline(
      {"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":20}",
       "/deployment/relative_tolerance=1e-7", "/deployment/absolute_tolerance=1e-7"});
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
  }
}
BENCHMARK(BM_DeploymentBaselineBeads20)->Unit(benchmark::kMillisecond)->Iterations(2);
