// Lifetime benchmarks (issue 6): a 100-point tether-length sweep at one activity level (target ≤ 1 s) and 1 000
// solar-cycle Monte Carlo cases (target ≤ 10 s). Run: build-*/tests/bench/bench_lifetime
#include <benchmark/benchmark.h>

#include "../lifetime/baseline_mission.hpp"

using namespace dtes;
using namespace dtes::lifetime;

static void BM_LengthSweep100_HighShortTerm(benchmark::State& state) {
  const Common c = lt_test::baseline_common();
  const Settings s = lt_test::settings_from(lt_test::level_section("high_short_term"), c);
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < 100; ++i) sum += lifetime_days(s, c, 1000.0 * (i + 1));  // 1–100 km, serial
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_LengthSweep100_HighShortTerm)->Unit(benchmark::kMillisecond);

static void BM_MonteCarlo1000_SolarCycle(benchmark::State& state) {
  const Common c = lt_test::baseline_common();
  nlohmann::json j = lt_test::level_section("moderate");
  j["monte_carlo"] = {{"cases", 1000}, {"seed", 1}};
  const Settings s = lt_test::settings_from(j, c);
  for (auto _ : state) {
    const Result r = run(s, c);  // parallel over cases (dtes::parallel_for), plus the 4 bands and paper rows
    benchmark::DoNotOptimize(r.monte_carlo->median_days);
  }
}
BENCHMARK(BM_MonteCarlo1000_SolarCycle)->Unit(benchmark::kMillisecond)->UseRealTime();
