#pragma once
// Closed forms of MODEL.md §9 (multi-strand tether knotted at n points: S = n + 1 segments; the tether is severed
// when all m strands of one segment are cut) and knot sizing. Pure functions, no state.
#include <cmath>
#include <limits>
#include <optional>
#include <span>

namespace dtes::survivability {

// Largest knot count the sizing searches (about 1.1e15: S stays exact in a double).
inline constexpr long long kMaxKnots = 1LL << 50;

// ---- The paper's model, AAS 97-406 eq. (8) as reconstructed in MODEL.md §9 [R] ----------------------------------
//   α(q, n) = [1 − (q/(n+1))^m]^(n+1),  valid for n + 1 > q;  mission survival α^(periods)
// q: cuts on one strand in one period. The paper has m = 2; other m is the same counting, marked as ours.

// n + 1 > q: the paper's own validity condition.
inline bool paper_valid(double q_per_period, long long knots) {
  return static_cast<double>(knots) + 1.0 > q_per_period;
}
// ln α; −∞ (a clearly marked zero survival, never NaN) when n + 1 ≤ q.
double paper_log_alpha(double q_per_period, long long knots, int strands = 2);
inline double paper_alpha(double q_per_period, long long knots, int strands = 2) {
  return std::exp(paper_log_alpha(q_per_period, knots, strands));
}
// α^(periods); periods may be fractional (α^(t/τ) for a time t inside the mission).
inline double paper_mission_survival(double q_per_period, long long knots, double periods, int strands = 2) {
  const double la = paper_log_alpha(q_per_period, knots, strands);
  return periods == 0 ? 1.0 : std::exp(la * periods);
}

// ---- Accumulating-cut model, MODEL.md §9 [L] ---------------------------------------------------------------------
// Cuts permanent, Poisson in number (mean μ per strand over the time considered), uniform along the length:
//   P = [1 − (1 − e^(−μ/S))^m]^S,   S = n + 1 equal segments;  P ≈ exp(−μ²/S) for m = 2, μ ≪ S.
// Evaluated as S·log1p(−(−expm1(−μ/S))^m) so (1 − tiny)^huge keeps its digits.
double accumulating_log_survival(double mu_per_strand, long long knots, int strands);
inline double accumulating_survival(double mu_per_strand, long long knots, int strands) {
  return std::exp(accumulating_log_survival(mu_per_strand, knots, strands));
}
// Unequal segments: P = Π_i [1 − (1 − e^(−μ ℓ_i))^m], ℓ_i the segment lengths as fractions of the tether (Σ ℓ_i = 1).
double accumulating_log_survival_layout(double mu_per_strand, std::span<const double> segment_fractions, int strands);

// ---- Knot sizing --------------------------------------------------------------------------------------------------
// Smallest n in [0, hi] with log_survival(n) ≥ ln(target), for log_survival non-decreasing on [0, hi];
// nullopt when even hi does not reach the target. O(log n) evaluations (doubling, then bisection).
// Integer bisection on purpose, not Boost.Math's toms748_solve: n is an integer and the answer must be the exact
// smallest n meeting the target (n − 1 is reported below it), which a real root rounded to an integer does not
// guarantee where log_survival is flat; and the paper's model is defined only at integer n. At most 2^50 knots:
// ~100 evaluations (doubling, then halving).
template <class LogSurvival>
std::optional<long long> smallest_knots(LogSurvival&& log_survival, double target, long long hi = kMaxKnots) {
  const double goal = std::log(target);
  if (log_survival(0LL) >= goal) return 0LL;
  long long bad = 0, good = 1;
  while (!(log_survival(good) >= goal)) {
    if (good >= hi) return std::nullopt;
    bad = good;
    good = good * 2 > hi ? hi : good * 2;
  }
  while (good - bad > 1) {  // invariant: bad fails, good meets the target
    const long long mid = bad + (good - bad) / 2;
    (log_survival(mid) >= goal ? good : bad) = mid;
  }
  return good;
}

// Knots are a common cause (MODEL.md §9): every knot adds a rate of lethal hits on itself, so survival is
//   ln P(n) = g(n) − Λ₀ − n·λ_k
// with g the model's log survival without common cause (concave in n: n + 1 times a concave function of q/(n+1),
// its perspective), Λ₀ the n-independent common cause over the mission and λ_k the knot hits per knot. ln P is then
// concave, with one maximum over n (at infinity when λ_k = 0).
struct KnotSizing {
  std::optional<long long> knots_for_target;  // smallest n reaching the target; nullopt: not reachable
  std::optional<long long> best_knots;        // argmax over n; nullopt: survival still rising at kMaxKnots
  double best_log_survival = 0;               // at best_knots (at kMaxKnots when that is nullopt)
  bool target_reachable = false;
};

// The maximum of a log survival that is unimodal in n (−∞ allowed on a prefix, the paper's n + 1 ≤ q): doubling
// until it falls, then an integer ternary search on the last bracket and a check of the survivors. Then the smallest
// n reaching the target, searched on [0, best] where log_survival rises.
template <class LogSurvival>
KnotSizing size_knots(LogSurvival&& log_survival, double target) {
  const double neg_inf = -std::numeric_limits<double>::infinity();
  KnotSizing k;
  long long prev = 0, cur = 0, next = 1;
  double f_cur = log_survival(0LL);
  const double f0 = f_cur;
  for (;;) {
    const double f_next = log_survival(next);
    if (f_next < f_cur) break;  // past the maximum: it lies in [prev, next]
    prev = cur, cur = next, f_cur = f_next;
    if (cur >= kMaxKnots) break;
    next = cur * 2 > kMaxKnots ? kMaxKnots : cur * 2;
  }
  if (cur >= kMaxKnots && !(log_survival(kMaxKnots) < f_cur)) {  // still rising: no maximum within the range
    k.best_log_survival = f_cur;
    if (f_cur == f0) k.best_knots = 0;  // flat (no cuts): knots change nothing, none are needed
  } else {
    long long lo = prev, hi = next;
    while (hi - lo > 2) {
      const long long m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
      const double f1 = log_survival(m1), f2 = log_survival(m2);
      if (f1 == neg_inf || f1 < f2) lo = m1;  // −∞ only on a prefix: the maximum is to the right
      else hi = m2;                           // concave: f1 ≥ f2 puts the maximum left of m2
    }
    long long best = lo;
    for (long long n = lo + 1; n <= hi; ++n)
      if (log_survival(n) > log_survival(best)) best = n;
    k.best_knots = best;
    k.best_log_survival = log_survival(best);
  }
  k.target_reachable = k.best_log_survival >= std::log(target);
  if (k.target_reachable) k.knots_for_target = smallest_knots(log_survival, target, k.best_knots.value_or(kMaxKnots));
  return k;
}

// Paper model with the common cause (ours: the paper has none): ln P = periods·ln α(q, n) − Λ₀ − n·λ_k.
KnotSizing paper_knot_sizing(double q_per_period, double periods, int strands, double target,
                             double common_cause_events = 0, double knot_events_per_knot = 0);
// Accumulating model: ln P = ln P_acc(μ, n, m) − Λ₀ − n·λ_k.
KnotSizing accumulating_knot_sizing(double mu_per_strand, int strands, double target, double common_cause_events = 0,
                                    double knot_events_per_knot = 0);
// Their knots_for_target.
inline std::optional<long long> paper_knots_for_target(double q_per_period, double periods, int strands,
                                                       double target) {
  return paper_knot_sizing(q_per_period, periods, strands, target).knots_for_target;
}
inline std::optional<long long> accumulating_knots_for_target(double mu_per_strand, int strands, double target,
                                                              double common_cause_events = 0) {
  return accumulating_knot_sizing(mu_per_strand, strands, target, common_cause_events).knots_for_target;
}

}  // namespace dtes::survivability
