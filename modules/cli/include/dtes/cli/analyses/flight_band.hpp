#pragma once
// The model's band against a flight (/deployment/observed/model_band; src/analyses/flight_band.cpp). A flight
// reconstruction rests on inputs the flight did not publish (a deployer's friction, a brake's static tension, an
// ejection speed): one run gives one number where the model's honest answer is a range. The band reruns the
// deployment over a sample of those inputs, as a dispersion does (the same distributions, design and streams), and
// places each flight fact in it: the flight value's percentile among the samples, or for a bound ("< 4°") the
// probability that the model meets it, with its Wilson interval; likewise the flight's outcome among the samples'
// deployment verdicts.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dtes/cli/proportion.hpp"
#include "dtes/deployment/deployment.hpp"

namespace dtes::cli {

// (Plain types: the Mission holds this, and the dispersion's types sit above the Mission in dispersion.hpp.)
struct FlightBandSettings {
  std::vector<std::string> inputs;  // "POINTER=DIST" as `dtes sweep --sample` takes, each checked at load
  std::size_t samples = 64;
  std::uint64_t seed = 1;
  bool latin_hypercube = true;      // else plain Monte Carlo
  std::string basis;                // why these inputs and ranges (the reconstruction's assumptions)
};

// One flight fact against the samples.
struct FlightBandQuantity {
  std::string quantity, unit;
  double flight = 0;
  bool upper_bound = false;  // the flight states "less than"
  double tolerance = 0;      // ± the flight's stated precision (0: none stated)
  std::string flight_text;   // the table's flight figure ("~3400 m (±20)", "< 4 deg")
  double nominal = 0;        // the mission's own run
  double p05 = 0, p50 = 0, p95 = 0, min = 0, max = 0;
  // The fraction of samples at or below the flight's value: the flight's percentile in the model's band (a value), or
  // the probability that the model meets the flight's bound (a bound), with its 95 % Wilson interval.
  Proportion at_or_below;
  // With a stated precision: the fraction of samples within the flight's value ± tolerance (n = 0 without one).
  Proportion within_precision;
};

struct FlightBandResult {
  FlightBandSettings settings;
  std::vector<FlightBandQuantity> quantities;
  std::string flight_outcome;  // the flight's outcome in the verdict's terms ("" not given)
  std::size_t nominal = 0, marginal = 0, fails = 0;  // the samples' deployment verdicts
  // The flight's outcome against each sample's verdict on the criteria the flight informs (MODEL.md §6.1 "Against
  // a flight"): the samples whose level there is the flight's outcome (n = 0: no outcome, or no criterion informed).
  std::string informed_criteria;  // "final_libration (from swing_deg)", ... ("" none)
  Proportion outcome_matched;
};

// One rerun as the band reads it: its flight comparison (deployment::compare_with_flight's list), its verdict and
// that verdict's level on the criteria the flight informs (none: nothing informed).
struct BandSample {
  std::vector<deployment::FlightComparison> facts;
  deployment::VerdictLevel verdict = deployment::VerdictLevel::nominal;
  std::optional<deployment::VerdictLevel> informed_level;
};
// The band over the samples; `nominal` is the mission's own run, `informed` the criteria the flight informs (text).
// Pure: the tests feed it constructed samples.
FlightBandResult flight_band_statistics(const FlightBandSettings& s, const deployment::Result& nominal,
                                        const std::string& flight_outcome, const std::string& informed,
                                        const std::vector<BandSample>& samples);

}  // namespace dtes::cli
