#include "dtes/survivability/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dtes/parallel.hpp"
#include "dtes/cancel.hpp"
#include "dtes/progress.hpp"
#include "dtes/random.hpp"

namespace dtes::survivability {
namespace {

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
    if (++generation == 0) {  // wrapped (the table is reused by a worker's blocks): clear the stale stamps
      std::fill(slots.begin(), slots.end(), Slot{0, 0, 0});
      generation = 1;
    }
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

// Integer sums over the blocks a worker ran: exact and order-free, so any grouping of blocks gives the same totals.
struct Tally {
  long long trials = 0, survivors = 0, strand1_cuts = 0;
  std::vector<long long> severed_in_bin;  // first tally index whose fraction ≥ the severing fraction
};

// Fraction of the mission's cumulative rate at which the first of k uniform events happens: 1 − (1 − u)^(1/k).
double first_of(Xoshiro256& rng, long long k) {
  return -std::expm1(std::log1p(-rng.uniform()) / static_cast<double>(k));
}

// Largest S for the bitmap bookkeeping (2 MB of bits per block); above it, the hash table.
constexpr std::uint64_t kMaxBitmapSegments = 1ULL << 24;

// Per-segment cuts of each strand in the segments every strand cut, in the order strand m first completed them.
struct Severed {
  std::vector<std::uint32_t> cuts;  // cuts[i·m + j]
  std::size_t count = 0;
  void clear() { cuts.clear(), count = 0; }
};

// Unequal knots: bucket b of B = n + 1 equal buckets starts at knot first[b] (knots < b/B), so a cut's segment (the
// number of knots ≤ u) is found by a short forward scan from its bucket — O(1) expected, not O(log n).
struct LayoutIndex {
  std::vector<std::uint32_t> first;
  void build(const std::vector<double>& pos) {
    const std::size_t buckets = pos.size() + 1;
    first.resize(buckets + 1);
    std::size_t k = 0;
    for (std::size_t b = 0; b <= buckets; ++b) {
      const double edge = static_cast<double>(b) / static_cast<double>(buckets);
      while (k < pos.size() && pos[k] < edge) ++k;
      first[b] = static_cast<std::uint32_t>(k);
    }
  }
};

// Scratch reused by one worker across its blocks (its contents never carry over: bitmaps are cleared through the cut
// lists, the table by generation stamps).
struct Workspace {
  SegmentTable table;
  std::vector<std::uint64_t> hit1, done, strand1;  // bitmaps: strand 1 cut it; already listed as severed
  std::vector<std::uint64_t> severed_segments;
  Severed sev;
  std::vector<std::size_t> severed_slots;
};

// One trial's cuts on every strand in the segment table (any strand count, any layout): strand 1's segments, then
// those of strand j only where strands 1..j−1 all cut, into `sev`.
template <class SegmentOfCut>
void table_trial(Xoshiro256& rng, long long k1, double mu, int m, SegmentOfCut&& segment_of_cut, SegmentTable& table,
                 std::vector<std::size_t>& severed_slots, Severed& sev) {
  severed_slots.clear();
  table.start(k1);
  Xoshiro256 g = rng;
  for (long long i = 0; i < k1; ++i) {
    bool inserted;
    const std::size_t s = table.insert(segment_of_cut(g), inserted);
    ++table.cuts[s * m];
    if (inserted && m == 1) severed_slots.push_back(s);
  }
  rng = g;
  // Strand j only matters in segments strands 1..j−1 all cut; stop drawing once no such segment is left.
  long long candidates = k1;
  for (int j = 1; j < m && candidates > 0; ++j) {
    const long long kj = poisson(rng, mu);
    long long next_candidates = 0;
    g = rng;
    for (long long i = 0; i < kj; ++i) {
      const std::size_t s = table.find(segment_of_cut(g));
      if (s == SegmentTable::npos) continue;
      auto& slot = table.slots[s];
      if (slot.strands_hit == static_cast<std::uint32_t>(j)) {
        slot.strands_hit = static_cast<std::uint32_t>(j + 1);
        ++next_candidates;
        if (j + 1 == m) severed_slots.push_back(s);
      }
      if (slot.strands_hit == static_cast<std::uint32_t>(j + 1)) ++table.cuts[s * m + j];
    }
    rng = g;
    candidates = next_candidates;
  }
  for (std::size_t s : severed_slots)
    sev.cuts.insert(sev.cuts.end(), table.cuts.begin() + static_cast<std::ptrdiff_t>(s * m),
                    table.cuts.begin() + static_cast<std::ptrdiff_t>((s + 1) * m));
  sev.count = severed_slots.size();
}

// The trial's severing time (as a fraction of the cumulative rate), counted in its tally bin or as a survivor.
void tally_severing(Xoshiro256& rng, const Severed& sev, int m, const MonteCarloInput& in, Tally& out) {
  // Severing time (as a fraction of the cumulative rate): a segment goes when the last of its strands takes its
  // first cut; the tether goes with the first such segment or the first common-cause event.
  double severed_at = 2.0;  // > 1: not severed within the mission
  for (std::size_t i = 0; i < sev.count; ++i) {
    double seg_at = 0.0;
    for (int j = 0; j < m; ++j) seg_at = std::max(seg_at, first_of(rng, sev.cuts[i * m + j]));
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

void run_block(const MonteCarloInput& in, const LayoutIndex& layout, long long first_trial, long long n_trials,
               Workspace& ws, Tally& out) {
  Xoshiro256 rng(in.seed, static_cast<std::uint64_t>(first_trial / kBlockTrials));
  const int m = in.strands;
  const bool equal = in.knot_positions.empty();
  const std::uint64_t segments = static_cast<std::uint64_t>(in.knots) + 1;
  const auto& pos = in.knot_positions;
  // Hot loops draw from a local copy `g` of the generator (copied back after): stores into the cut lists could
  // otherwise alias the generator state and keep it out of registers.
  auto segment_of_cut = [&](Xoshiro256& g) -> std::uint64_t {
    if (equal)  // floor(u·S) on 64-bit integers: u = r/2^64, so the index is the high word of r·S
      return static_cast<std::uint64_t>((static_cast<u128>(g.next()) * segments) >> 64);
    const double u = g.uniform();
    const auto b = std::min<std::size_t>(static_cast<std::size_t>(u * static_cast<double>(segments)),
                                         static_cast<std::size_t>(segments) - 1);
    std::size_t k = layout.first[b];
    while (k < pos.size() && pos[k] <= u) ++k;
    return k;
  };
  // Double tether, few expected severed segments: two bitmaps over the segments instead of the table. Draws are
  // consumed in the same order, so both give the same result for a seed.
  const double mu = in.mu_per_strand;
  const bool bitmap = !in.force_table && m == 2 && segments <= kMaxBitmapSegments &&
                      mu * mu <= 64.0 * static_cast<double>(segments);

  SegmentTable& table = ws.table;
  table.m = m;
  auto& hit1 = ws.hit1;
  auto& done = ws.done;
  auto& strand1 = ws.strand1;
  auto& severed_segments = ws.severed_segments;
  if (bitmap && hit1.empty()) {
    hit1.assign((segments + 63) / 64, 0);
    done.assign((segments + 63) / 64, 0);
  }
  auto test = [](const std::vector<std::uint64_t>& b, std::uint64_t i) { return (b[i >> 6] >> (i & 63)) & 1; };
  auto set = [](std::vector<std::uint64_t>& b, std::uint64_t i) { b[i >> 6] |= 1ULL << (i & 63); };
  auto index_of = [&](std::uint64_t seg) {
    return static_cast<std::size_t>(std::find(severed_segments.begin(), severed_segments.end(), seg) -
                                    severed_segments.begin());
  };

  Severed& sev = ws.sev;
  auto& severed_slots = ws.severed_slots;
  for (long long t = 0; t < n_trials; ++t) {
    sev.clear();
    const long long k1 = poisson(rng, mu);
    out.strand1_cuts += k1;
    if (bitmap) {
      Xoshiro256 g = rng;
      strand1.resize(static_cast<std::size_t>(k1));
      std::uint64_t* cuts1 = strand1.data();
      std::uint64_t* bits1 = hit1.data();
      for (long long i = 0; i < k1; ++i) {
        const std::uint64_t seg = segment_of_cut(g);
        cuts1[i] = seg;
        bits1[seg >> 6] |= 1ULL << (seg & 63);
      }
      rng = g;
      if (k1 > 0) {
        severed_segments.clear();
        const long long k2 = poisson(rng, mu);
        g = rng;
        for (long long i = 0; i < k2; ++i) {
          const std::uint64_t seg = segment_of_cut(g);
          if (!((bits1[seg >> 6] >> (seg & 63)) & 1)) continue;
          if (!test(done, seg)) {
            set(done, seg);
            severed_segments.push_back(seg);
            sev.cuts.insert(sev.cuts.end(), {0u, 1u});
          } else {
            ++sev.cuts[index_of(seg) * 2 + 1];
          }
        }
        rng = g;
        sev.count = severed_segments.size();
        if (sev.count > 0)
          for (std::uint64_t seg : strand1)
            if (test(done, seg)) ++sev.cuts[index_of(seg) * 2];
        for (long long i = 0; i < k1; ++i) bits1[cuts1[i] >> 6] = 0;  // every set bit belongs to a listed cut
        for (std::uint64_t seg : severed_segments) done[seg >> 6] = 0;
      }
    } else {
      table_trial(rng, k1, mu, m, segment_of_cut, table, severed_slots, sev);
    }
    tally_severing(rng, sev, m, in, out);
  }
  out.trials += n_trials;
}

}  // namespace

Xoshiro256::Xoshiro256(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed ^ (0xD1B54A32D192ED03ULL * (stream + 1));
  for (auto& w : s) w = dtes::splitmix64_next(x);
}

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
  MonteCarloOutput out;
  const std::size_t nt = in.tally_fractions.size();
  if (in.trials <= 0) {  // not run
    const double nan = std::numeric_limits<double>::quiet_NaN();
    out.mission_survival = out.standard_error = out.mean_cuts_per_strand = nan;
    out.survival.assign(nt, nan);
    out.standard_errors.assign(nt, nan);
    return out;
  }
  if (!(in.mu_per_strand <= kMaxMonteCarloCutsPerStrand) ||
      !(monte_carlo_expected_draws(in.trials, in.mu_per_strand, in.strands) <= kMaxMonteCarloDraws))
    throw std::invalid_argument("survivability Monte Carlo: above kMaxMonteCarloCutsPerStrand or kMaxMonteCarloDraws");

  const long long blocks = (in.trials + kBlockTrials - 1) / kBlockTrials;
  LayoutIndex layout;
  if (!in.knot_positions.empty()) layout.build(in.knot_positions);
  // One tally and workspace per worker; workers take the next block from a shared counter. Each block's draws depend
  // only on (seed, block), and the tallies are integer sums, so the totals are the same for any thread count or
  // schedule — and memory is O(threads), not O(trials).
  const unsigned threads = in.threads ? in.threads : default_threads();
  const auto workers = static_cast<std::size_t>(std::min<long long>(threads, blocks));
  std::vector<Tally> tallies(workers);
  std::atomic<long long> next_block{0};
  Progress progress("survivability Monte Carlo (trials)", static_cast<std::size_t>(in.trials));
  parallel_for(
      workers,
      [&](std::size_t w) {
        Workspace ws;
        Tally& t = tallies[w];
        t.severed_in_bin.assign(nt + 1, 0);
        for (long long b; (b = next_block.fetch_add(1)) < blocks;) {
          throw_if_cancelled();  // Python's Ctrl-C: stop within a block
          const long long first = b * kBlockTrials;
          const long long count = std::min(kBlockTrials, in.trials - first);
          run_block(in, layout, first, count, ws, t);
          progress.advance(static_cast<std::size_t>(count));
        }
      },
      threads);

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
