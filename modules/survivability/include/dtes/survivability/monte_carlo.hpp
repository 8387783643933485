#pragma once
// Monte Carlo of the accumulating-cut process (MODEL.md §9): each trial draws, per strand, a Poisson number of
// permanent cuts at uniform positions, finds the segments in which every strand is cut, and the time at which the
// first of them (or a common-cause event) severs the tether. O(cuts) per trial: a hash of the segments strand 1 cut
// (or, for m = 2 and equal spacing, a bitmap cleared through the cut list), probed by the other strands' cuts.
// Deterministic: trials are split into fixed blocks, each with its own generator seeded from (seed, block), run with
// dtes::parallel_for — the result does not depend on the thread count. Each worker reuses one workspace and sums
// its blocks into one integer tally (sums of integers: the grouping cannot change the result), so memory does not
// grow with the trials.
#include <bit>
#include <cstdint>
#include <vector>

namespace dtes::survivability {

struct MonteCarloInput {
  double mu_per_strand = 0;        // expected cuts per strand over the mission
  double common_cause_events = 0;  // expected events that sever all strands at once, over the mission
  int strands = 2;
  long long knots = 0;
  // Interior knot positions as fractions of the length, sorted, in (0, 1); empty = equal spacing L/(n+1).
  std::vector<double> knot_positions;
  // Cut times enter only through g(t) = (cumulative rate up to t)/(cumulative rate over the mission) ∈ [0, 1]
  // (every rate shares one time profile); survival is tallied at these g values (ascending).
  std::vector<double> tally_fractions;
  long long trials = 100000;
  std::uint64_t seed = 12345;
  unsigned threads = 0;  // 0: dtes::default_threads(); results are the same for any value
  // The double tether with equal spacing uses two bitmaps over the segments; this forces the general hash table
  // (same draws, same result — for tests).
  bool force_table = false;
};

struct MonteCarloOutput {
  long long trials = 0;
  long long survivors = 0;            // trials not severed by the end of the mission
  double mission_survival = 0;        // survivors / trials
  double standard_error = 0;          // sqrt(p(1 − p)/trials)
  std::vector<double> survival;       // at each tally fraction
  std::vector<double> standard_errors;
  double mean_cuts_per_strand = 0;    // check on the Poisson draw: → μ
};

// Work bounds (modules/survivability/README.md, "Monte Carlo limits"). Expected random draws ≈ trials·(μ·m + 1): one
// per cut plus the per-trial draws; one trial's bookkeeping holds about 2μ hash slots of 16 + 4m bytes.
inline constexpr double kMaxMonteCarloDraws = 2e9;        // trials·(μ·m + 1): about 5 s on one core
inline constexpr double kMaxMonteCarloCutsPerStrand = 1e6;  // μ: at most ~120 MB of bookkeeping per worker
inline double monte_carlo_expected_draws(long long trials, double mu_per_strand, int strands) {
  return static_cast<double>(trials) * (mu_per_strand * strands + 1.0);
}

// trials = 0: nothing is drawn; trials 0 and NaN survival. Throws std::invalid_argument past the work bounds (the
// module's run() reports them first as InputError naming /survivability/monte_carlo/trials).
MonteCarloOutput simulate(const MonteCarloInput& in);

// One realisation of n knots placed independently and uniformly along the tether (sorted fractions in (0, 1)),
// from its own stream of `seed`. Its exact survival is accumulating_log_survival_layout of segment_fractions().
std::vector<double> random_knot_layout(long long knots, std::uint64_t seed);
// Segment lengths (fractions, summing to 1) between 0, the knots, and 1.
std::vector<double> segment_fractions(const std::vector<double>& knot_positions);

// Poisson(mean) draw used by the trials (inversion below 10, Hörmann's PTRS above), exposed for tests.
struct Xoshiro256 {
  std::uint64_t s[4];
  explicit Xoshiro256(std::uint64_t seed, std::uint64_t stream = 0);
  std::uint64_t next() {  // xoshiro256** (Blackman & Vigna 2018)
    const std::uint64_t result = std::rotl(s[1] * 5, 7) * 9;
    const std::uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = std::rotl(s[3], 45);
    return result;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1), 53 bits
};
long long poisson(Xoshiro256& rng, double mean);

}  // namespace dtes::survivability
