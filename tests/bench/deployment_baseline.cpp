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
