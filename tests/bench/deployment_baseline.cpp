// Full baseline run (AAS 97-406 law, deployment 40 998 s + 20 000 s on station), the module's tolerance 1e-8, with
// the 10 s time series. Target: <= 10 ms on the project machine.
#include <benchmark/benchmark.h>

#include <string>

#include "../deployment/baseline_mission.hpp"

// Counters: the run's accepted steps and right-hand-side evaluations (the figures BENCHMARKS.md records).
static void BM_DeploymentBaselineMassless(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline();
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
    state.counters["steps"] = static_cast<double>(r.steps);
    state.counters["rhs"] = static_cast<double>(r.rhs_evaluations);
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

// Baseline with 100 beads (issue #13), the module's default tolerance 1e-8 and 10 s samples. Target: <= 5 s
// (before the Rosenbrock chain stepper: > 60 s; Dormand–Prince at 1e-9 took 123 s).
static void BM_DeploymentBaselineBeads100(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline(
      {"/deployment/tether_model=\"beads\"", "/deployment/beads={\"count\":100}"});
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
    state.counters["steps"] = static_cast<double>(r.steps);
  }
}
BENCHMARK(BM_DeploymentBaselineBeads100)->Unit(benchmark::kMillisecond)->Iterations(2);

// Baseline with N beads (issue #24 item 4): the module's tolerance 1e-8, deployment + 20 000 s on station (to
// 60 998 s), 10 s samples, as `dtes deploy mission_configs/dtes_baseline.json` with the bead model. Target: 2 000
// beads <= 60 s on the project machine, cost ∝ N: the step count flat in N (counters), the time per step ∝ N (the
// O(N) block-tridiagonal solve); Complexity() fits the time against N.
static void BM_DeploymentBaselineBeadsN(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline(
      {"/deployment/tether_model=\"beads\"",
       "/deployment/beads={\"count\":" + std::to_string(state.range(0)) + "}"});
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
    state.counters["steps"] = static_cast<double>(r.steps);
    state.counters["rhs_evaluations"] = static_cast<double>(r.rhs_evaluations);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DeploymentBaselineBeadsN)
    ->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)
    ->Unit(benchmark::kMillisecond)->Iterations(1)->Complexity();

// Closed-loop baseline (issue #13): the paper's law as the reference of reference_tracking, Rupp feedback a = 4,
// b = 2 on an ideal tension actuator, deployment + 20 000 s, tolerance 1e-8, 10 s samples. Target: <= 10 ms.
static void BM_DeploymentBaselineClosedLoop(benchmark::State& state) {
  const auto m = dtes::deployment::fixture::baseline(
      {R"(/deployment/law={"kind":"reference_tracking","initial_length_m":1,"gain_length":4,"gain_rate":2,
          "reference":{"kind":"constant_then_brake","initial_length_m":1,"exit_velocity_m_s":0.5,
                       "brake_length_m":19500,"final_length_m":20000}})"});
  for (auto _ : state) {
    auto r = dtes::deployment::run(m.settings, m.common);
    benchmark::DoNotOptimize(r.max_tension_N);
  }
}
BENCHMARK(BM_DeploymentBaselineClosedLoop)->Unit(benchmark::kMillisecond);
