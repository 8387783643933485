// Compliance benchmarks (issue #21): the baseline's full compliance — the lifetime analysis with its joint draws (200
// solar-cycle phases, a cut time from the survivability hazard and a cut position each, both pieces decayed), the
// disposal reliability, the large-object collisions and the matrix (target ≤ 30 s on 2 cores) — and one dispersion
// sample's compliance on the per-sample basis ("nominal": one draw; target ≤ 50 ms). The analysis as the CLI runs it
// (cli::run_analyses, so the hazard and the large-object flux are the CLI's). Run:
// build/tests/bench/bench_cli --benchmark_filter=Compliance
#include <benchmark/benchmark.h>

#include "../../modules/cli/src/analyses/coupled_models.hpp"  // the mission as the coupling layer reads it
#include "dtes/cli/mission.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/constants.hpp"
#include "dtes_test.hpp"

using namespace dtes;

namespace {
cli::Mission baseline(const std::vector<std::string>& overrides) {
  return cli::load_mission(dtes::test::source_path("mission_configs/dtes_baseline.json").string(), overrides);
}
}  // namespace

static void BM_Compliance_BaselineFull(benchmark::State& state) {
  const cli::Mission m = baseline({});
  const RunContext ctx{2};
  for (auto _ : state) {
    const cli::Results r = cli::run_analyses(m, {cli::Analysis::lifetime}, ctx);
    benchmark::DoNotOptimize(r.lifetime->compliance_matrix.size());
  }
}
BENCHMARK(BM_Compliance_BaselineFull)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// One sample of the worked dispersion study (mission_configs/dispersion_baseline.json's settings: no solar-cycle
// Monte Carlo, a constant F10.7, the nominal compliance basis): the whole lifetime analysis of a sample (bands, paper
// rows, the one length, compliance with its one joint draw, collisions and matrix) on one thread.
static void BM_Compliance_DispersionSample(benchmark::State& state) {
  const cli::Mission m = baseline({"/lifetime/monte_carlo=null", "/lifetime/tether_lengths_m=[20000]",
                                   "/lifetime/atmosphere={\"kind\": \"f107\", \"f107_sfu\": 150}",
                                   "/lifetime/compliance={\"basis\": \"nominal\"}"});
  const RunContext ctx{1};
  for (auto _ : state) {
    const cli::Results r = cli::run_analyses(m, {cli::Analysis::lifetime}, ctx);
    benchmark::DoNotOptimize(r.lifetime->compliance_matrix.size());
  }
}
BENCHMARK(BM_Compliance_DispersionSample)->Unit(benchmark::kMillisecond);

// The per-sample compliance alone, as the dispersion sample above runs it: the severing hazard and the large-object
// flux from the mission (cli), then lifetime::run_compliance on the sample's result (one joint draw: the intact decay
// with history, two pieces, the large-object decays of the pieces, the matrix). The target of issue #21 (≤ 50 ms).
static void BM_Compliance_DispersionSampleComplianceOnly(benchmark::State& state) {
  const cli::Mission m = baseline({"/lifetime/monte_carlo=null", "/lifetime/tether_lengths_m=[20000]",
                                   "/lifetime/atmosphere={\"kind\": \"f107\", \"f107_sfu\": 150}",
                                   "/lifetime/compliance={\"basis\": \"nominal\"}"});
  const RunContext ctx{1};
  const cli::Results base = cli::run_analyses(m, {cli::Analysis::lifetime}, ctx);
  const double history_days = base.lifetime->time_days.back();
  for (auto _ : state) {
    lifetime::Result r = *base.lifetime;
    const coupling::MissionModels models = cli::coupled_models(m);
    lifetime::run_compliance(r, *m.lifetime, m.common, true, history_days, coupling::cut_hazard(models),
                             coupling::large_object_flux(models), ctx);
    benchmark::DoNotOptimize(r.compliance_matrix.size());
  }
}
BENCHMARK(BM_Compliance_DispersionSampleComplianceOnly)->Unit(benchmark::kMillisecond);

// The same sample as a dispersion runs it now (issue #24 item 1): the lifetime asked only for what the sweep CSV and
// the compliance success flag read (cli::request_outputs with every column: the headline, the worst case, the
// verdicts and the severed configurations; no bands by length, no paper rows, no collisions, no matrix).
static void BM_Compliance_DispersionSampleAsSwept(benchmark::State& state) {
  cli::Mission m = baseline({"/lifetime/monte_carlo=null", "/lifetime/tether_lengths_m=[20000]",
                             "/lifetime/atmosphere={\"kind\": \"f107\", \"f107_sfu\": 150}",
                             "/lifetime/compliance={\"basis\": \"nominal\"}"});
  cli::request_outputs(m, {{"lifetime.compliance"}, true});
  const RunContext ctx{1};
  for (auto _ : state) {
    const cli::Results r = cli::run_analyses(m, {cli::Analysis::lifetime}, ctx);
    benchmark::DoNotOptimize(r.lifetime->severed.draws.size());
  }
}
BENCHMARK(BM_Compliance_DispersionSampleAsSwept)->Unit(benchmark::kMillisecond);

// One design of `dtes optimize examples/optimize_baseline.json` (issue #26 item 5): the baseline's lifetime at 20 km
// asked for the FCC verdict alone (/lifetime/compliance/0/verdict): the decay history, the chosen short-term level
// and the 200 solar-cycle cases, whose lifetimes the verdicts' percentile reads (no joint draws of their own).
static void BM_Compliance_OptimizerDesignVerdictsOnly(benchmark::State& state) {
  cli::Mission m = baseline({"/deployment=null", "/tether/length_m=20000", "/lifetime/tether_lengths_m=[20000]"});
  cli::request_outputs(m, {{"/lifetime/compliance/0/verdict"}, false});
  const RunContext ctx{1};
  for (auto _ : state) {
    const cli::Results r = cli::run_analyses(m, {cli::Analysis::lifetime}, ctx);
    benchmark::DoNotOptimize(r.lifetime->compliance.size());
  }
}
BENCHMARK(BM_Compliance_OptimizerDesignVerdictsOnly)->Unit(benchmark::kMillisecond);
