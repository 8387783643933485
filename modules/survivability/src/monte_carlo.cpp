#include "dtes/survivability/monte_carlo.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "dtes/parallel.hpp"

namespace dtes::survivability {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

__extension__ typedef unsigned __int128 u128;  // for the 64×64 → 128-bit product of floor(u·S)

// Trials per block: fixed, so the block → trials map (and so every draw) is independent of the thread count.
constexpr long long kBlockTrials = 4096;

// Open-addressing table of the segments strand 1 hit in one trial; generation stamps avoid clearing it.
struct SegmentTable {
  struct Slot {
    std::uint64_t segment;
    std::uint32_t generation;
    std::uint32_t strands_hit;  // strands 1..strands_hit all cut this segment (hit in strand order)
  };
  std::vector<Slot> slots;
  std::vector<std::uint32_t> cuts;  // cuts[slot·m + j]: cuts of strand j in the slot's segment
  std::uint32_t generation = 0;
  int shift = 64;
  int m = 2;

  void start(long long expected_cuts) {
    std::size_t want = std::bit_ceil(static_cast<std::size_t>(2 * expected_cuts + 16));
    if (want > slots.size()) {
      slots.assign(want, Slot{0, 0, 0});
      cuts.assign(want * m, 0);
      generation = 0;
      shift = 64 - std::countr_zero(want);
    }
    ++generation;
  }
  std::size_t home(std::uint64_t segment) const {
    return static_cast<std::size_t>((segment * 0x9E3779B97F4A7C15ULL) >> shift);
  }
  // Slot index of `segment`, inserting it if absent; `inserted` says which.
  std::size_t insert(std::uint64_t segment, bool& inserted) {
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = home(segment);; i = (i + 1) & mask) {
      Slot& s = slots[i];
      if (s.generation != generation) {
        s = Slot{segment, generation, 1};
        std::fill_n(cuts.begin() + static_cast<std::ptrdiff_t>(i * m), m, 0u);
        inserted = true;
        return i;
      }
      if (s.segment == segment) {
        inserted = false;
        return i;
      }
    }
  }
  // Slot index of `segment`, or npos.
  std::size_t find(std::uint64_t segment) const {
    const std::size_t mask = slots.size() - 1;
    for (std::size_t i = home(segment);; i = (i + 1) & mask) {
      const Slot& s = slots[i];
      if (s.generation != generation) return npos;
      if (s.segment == segment) return i;
    }
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
};

struct BlockTally {
  long long trials = 0, survivors = 0, strand1_cuts = 0;
  std::vector<long long> severed_in_bin;  // first tally index whose fraction ≥ the severing fraction
};

// Fraction of the mission's cumulative rate at which the first of k uniform events happens: 1 − (1 − u)^(1/k).
double first_of(Xoshiro256& rng, long long k) {
  return -std::expm1(std::log1p(-rng.uniform()) / static_cast<double>(k));
}

void run_block(const MonteCarloInput& in, long long first_trial, long long n_trials, BlockTally& out) {
  Xoshiro256 rng(in.seed, static_cast<std::uint64_t>(first_trial / kBlockTrials));
  const int m = in.strands;
  const bool equal = in.knot_positions.empty();
  const std::uint64_t segments = static_cast<std::uint64_t>(in.knots) + 1;
  const auto& pos = in.knot_positions;
  auto segment_of_cut = [&]() -> std::uint64_t {
    if (equal)  // floor(u·S) on 64-bit integers: u = r/2^64, so the index is the high word of r·S
      return static_cast<std::uint64_t>((static_cast<u128>(rng.next()) * segments) >> 64);
    const double u = rng.uniform();
    return static_cast<std::uint64_t>(std::upper_bound(pos.begin(), pos.end(), u) - pos.begin());
  };

  SegmentTable table;
  table.m = m;
  std::vector<std::size_t> severed;  // slots whose segment every strand cut
  out.severed_in_bin.assign(in.tally_fractions.size() + 1, 0);
  for (long long t = 0; t < n_trials; ++t) {
    severed.clear();
    const long long k1 = poisson(rng, in.mu_per_strand);
    out.strand1_cuts += k1;
    table.start(k1);
    for (long long i = 0; i < k1; ++i) {
      bool inserted;
      const std::size_t s = table.insert(segment_of_cut(), inserted);
      ++table.cuts[s * m];
      if (inserted && m == 1) severed.push_back(s);
    }
    // Strand j only matters in segments strands 1..j−1 all cut; stop drawing once no such segment is left.
    long long candidates = k1;
    for (int j = 1; j < m && candidates > 0; ++j) {
      const long long kj = poisson(rng, in.mu_per_strand);
      long long next_candidates = 0;
      for (long long i = 0; i < kj; ++i) {
        const std::size_t s = table.find(segment_of_cut());
        if (s == SegmentTable::npos) continue;
        auto& slot = table.slots[s];
        if (slot.strands_hit == static_cast<std::uint32_t>(j)) {
          slot.strands_hit = static_cast<std::uint32_t>(j + 1);
          ++next_candidates;
          if (j + 1 == m) severed.push_back(s);
        }
        if (slot.strands_hit == static_cast<std::uint32_t>(j + 1)) ++table.cuts[s * m + j];
      }
      candidates = next_candidates;
    }
    // Severing time (as a fraction of the cumulative rate): a segment goes when the last of its strands takes its
    // first cut; the tether goes with the first such segment or the first common-cause event.
    double severed_at = 2.0;  // > 1: not severed within the mission
    for (std::size_t s : severed) {
      double seg_at = 0.0;
      for (int j = 0; j < m; ++j) seg_at = std::max(seg_at, first_of(rng, table.cuts[s * m + j]));
      severed_at = std::min(severed_at, seg_at);
    }
    if (in.common_cause_events > 0) {
      const long long kc = poisson(rng, in.common_cause_events);
      if (kc > 0) severed_at = std::min(severed_at, first_of(rng, kc));
    }
    if (severed_at > 1.0) {
      ++out.survivors;
    } else {
      const auto bin = std::lower_bound(in.tally_fractions.begin(), in.tally_fractions.end(), severed_at) -
                       in.tally_fractions.begin();
      ++out.severed_in_bin[static_cast<std::size_t>(bin)];
    }
  }
  out.trials = n_trials;
}

}  // namespace

Xoshiro256::Xoshiro256(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed ^ (0xD1B54A32D192ED03ULL * (stream + 1));
  for (auto& w : s) w = splitmix64(x);
}

std::uint64_t Xoshiro256::next() {  // xoshiro256** (Blackman & Vigna 2018)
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

double Xoshiro256::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

long long poisson(Xoshiro256& rng, double mean) {
  if (mean <= 0) return 0;
  if (mean < 10) {  // inversion by multiplication
    const double limit = std::exp(-mean);
    long long k = 0;
    for (double prod = rng.uniform(); prod > limit; prod *= rng.uniform()) ++k;
    return k;
  }
  // PTRS: Hörmann, "The transformed rejection method for generating Poisson random variables", 1993.
  const double slam = std::sqrt(mean), loglam = std::log(mean);
  const double b = 0.931 + 2.53 * slam;
  const double a = -0.059 + 0.02483 * b;
  const double inv_alpha = 1.1239 + 1.1328 / (b - 3.4);
  const double vr = 0.9277 - 3.6224 / (b - 2);
  for (;;) {
    const double u = rng.uniform() - 0.5;
    const double v = rng.uniform();
    const double us = 0.5 - std::abs(u);
    const double k = std::floor((2 * a / us + b) * u + mean + 0.43);
    if (us >= 0.07 && v <= vr) return static_cast<long long>(k);
    if (k < 0 || (us < 0.013 && v > us)) continue;
    if (std::log(v) + std::log(inv_alpha) - std::log(a / (us * us) + b) <= -mean + k * loglam - std::lgamma(k + 1))
      return static_cast<long long>(k);
  }
}

std::vector<double> random_knot_layout(long long knots, std::uint64_t seed) {
  Xoshiro256 rng(seed, 0xC0FFEE0000000000ULL);  // a stream no trial block uses
  std::vector<double> pos(static_cast<std::size_t>(knots));
  for (auto& p : pos) {
    do p = rng.uniform(); while (p == 0.0);
  }
  std::sort(pos.begin(), pos.end());
  return pos;
}

std::vector<double> segment_fractions(const std::vector<double>& knot_positions) {
  std::vector<double> l;
  l.reserve(knot_positions.size() + 1);
  double prev = 0.0;
  for (double p : knot_positions) {
    l.push_back(p - prev);
    prev = p;
  }
  l.push_back(1.0 - prev);
  return l;
}

MonteCarloOutput simulate(const MonteCarloInput& in) {
  const long long blocks = (in.trials + kBlockTrials - 1) / kBlockTrials;
  std::vector<BlockTally> tallies(static_cast<std::size_t>(blocks));
  parallel_for(
      static_cast<std::size_t>(blocks),
      [&](std::size_t b) {
        const long long first = static_cast<long long>(b) * kBlockTrials;
        run_block(in, first, std::min(kBlockTrials, in.trials - first), tallies[b]);
      },
      in.threads);

  MonteCarloOutput out;
  const std::size_t nt = in.tally_fractions.size();
  std::vector<long long> severed_in_bin(nt + 1, 0);
  long long cuts = 0;
  for (const auto& t : tallies) {
    out.trials += t.trials;
    out.survivors += t.survivors;
    cuts += t.strand1_cuts;
    for (std::size_t i = 0; i <= nt; ++i) severed_in_bin[i] += t.severed_in_bin[i];
  }
  const double n = static_cast<double>(out.trials);
  auto se = [n](double p) { return std::sqrt(std::max(0.0, p * (1 - p)) / n); };
  out.mission_survival = static_cast<double>(out.survivors) / n;
  out.standard_error = se(out.mission_survival);
  out.mean_cuts_per_strand = static_cast<double>(cuts) / n;
  long long severed_so_far = 0;
  for (std::size_t i = 0; i < nt; ++i) {
    severed_so_far += severed_in_bin[i];
    const double p = 1.0 - static_cast<double>(severed_so_far) / n;
    out.survival.push_back(p);
    out.standard_errors.push_back(se(p));
  }
  return out;
}

}  // namespace dtes::survivability
