// Fig. 4 map: 41 initial swing rates in [−0.01, 0.01] rad/s, bisection on v0 over a 10 000 s horizon, all cores.
// Target: <= 10 s on the project machine.
#include <benchmark/benchmark.h>

#include "../deployment/baseline_mission.hpp"

static void BM_StabilityMap41(benchmark::State& state) {
  auto m = dtes::deployment::fixture::baseline(
      {"/deployment/stability={\"swing_rate_range_rad_s\":[-0.01,0.01,41],\"horizon_s\":10000,"
       "\"exit_velocity_tolerance_m_s\":0.001,\"brake_lengths_m\":[]}"});
  for (auto _ : state) {
    auto r = dtes::deployment::run_stability(m.settings, m.common);
    benchmark::DoNotOptimize(r.swing_rate_map.data());
  }
}
BENCHMARK(BM_StabilityMap41)->Unit(benchmark::kMillisecond)->Iterations(3);
