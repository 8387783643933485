#include "dtes/survivability/closed_forms.hpp"

#include <cmath>
#include <limits>

namespace dtes::survivability {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// ln[1 − (1 − e^(−x))^m]: one segment survives unless all m strands are cut in it (x = expected cuts per strand
// in the segment). Two branches so that neither a tiny nor a near-one failure probability loses its digits.
double log_segment_survival(double x, int m) {
  if (x <= 0) return 0.0;
  // ln(1 − e^(−x)), each branch exact where the other rounds
  const double log_strand_cut = x > 0.6931471805599453 ? std::log1p(-std::exp(-x)) : std::log(-std::expm1(-x));
  const double log_fail = m * log_strand_cut;                // ln p, p = (1 − e^(−x))^m
  if (log_fail < std::log(0.5)) return std::log1p(-std::exp(log_fail));
  // p ≥ 1/2: 1 − p = −expm1(m·ln(1 − e^(−x))), exact near p → 1.
  const double one_minus_p = -std::expm1(log_fail);
  return one_minus_p > 0 ? std::log(one_minus_p) : kNegInf;
}

// A single strand is severed by any cut, wherever the knots are: knots cannot protect it (they only add lethal hits
// on themselves), so its sizing is n = 0. The per-period formula (1 − q/(n+1))^(n+1) does rise with n, but only
// as its binomial approximation tends to the Poisson e^(−q): an artefact, not a design (independent review).
template <class LogSurvival>
KnotSizing sized(LogSurvival&& log_survival, int strands, double target) {
  if (strands > 1) return size_knots(log_survival, target);
  KnotSizing k;
  k.best_knots = 0;
  k.best_log_survival = log_survival(0LL);
  k.target_reachable = k.best_log_survival >= std::log(target);
  if (k.target_reachable) k.knots_for_target = 0;
  return k;
}

}  // namespace

double paper_log_alpha(double q_per_period, long long knots, int strands) {
  if (!paper_valid(q_per_period, knots)) return kNegInf;
  if (q_per_period <= 0) return 0.0;
  const double segments = static_cast<double>(knots) + 1.0;
  const double x = std::pow(q_per_period / segments, strands);
  return segments * std::log1p(-x);
}

double accumulating_log_survival(double mu_per_strand, long long knots, int strands) {
  if (mu_per_strand <= 0) return 0.0;
  const double segments = static_cast<double>(knots) + 1.0;
  const double per_segment = log_segment_survival(mu_per_strand / segments, strands);
  return per_segment == kNegInf ? kNegInf : segments * per_segment;
}

double accumulating_log_survival_layout(double mu_per_strand, std::span<const double> segment_fractions,
                                        int strands) {
  if (mu_per_strand <= 0) return 0.0;
  double sum = 0.0;
  for (double l : segment_fractions) sum += log_segment_survival(mu_per_strand * l, strands);
  return sum;
}

KnotSizing paper_knot_sizing(double q_per_period, double periods, int strands, double target,
                             double common_cause_events, double knot_events_per_knot) {
  return sized(
      [&](long long n) {
        const double la = paper_log_alpha(q_per_period, n, strands);
        return (periods == 0 ? 0.0 : la * periods) - common_cause_events -
               static_cast<double>(n) * knot_events_per_knot;
      },
      strands, target);
}

KnotSizing accumulating_knot_sizing(double mu_per_strand, int strands, double target, double common_cause_events,
                                    double knot_events_per_knot) {
  return sized(
      [&](long long n) {
        return accumulating_log_survival(mu_per_strand, n, strands) - common_cause_events -
               static_cast<double>(n) * knot_events_per_knot;
      },
      strands, target);
}

}  // namespace dtes::survivability
