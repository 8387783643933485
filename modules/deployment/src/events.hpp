#pragma once
// The one event locator of both tether models (massless slack switches and reel events in simulate.cpp; bead
// insertion and reel events in beads.cpp): a sign change of an event function g inside an accepted step is located
// on the step's dense output by the Illinois variant of regula falsi (superlinear, and unlike plain regula falsi it
// never leaves one end of the bracket fixed), to 1e-12 relative in time.
#include <algorithm>
#include <cmath>
#include <limits>

namespace dtes::deployment::detail {

// g(a) = ga and g(b) = gb lie on the two sides of the classification "g < 0" (gb may be 0). Returns the first time
// found on b's side of the root ((g < 0) == (gb < 0)), so that restarting there is consistent with the new mode and
// the caller, which classifies the same way, does not see the same crossing again. A point where g is exactly 0 is
// on the non-negative side: when b's side is negative it is the a end of the bracket, not the answer (returning it
// made the restart re-detect the crossing at zero length, forever: a reel's tension-floor event on the baseline's
// closed-loop comparison).
template <class EventFunction>
double locate_sign_change(EventFunction&& g, double a, double ga, double b, double gb) {
  int side = 0;
  for (int it = 0; it < 200 && (b - a) > 1e-12 * std::max(1.0, std::abs(b)); ++it) {
    // Regula falsi, or bisection when an end value is exactly 0 (the secant would return that end again).
    const double c = ga == 0 || gb == 0 ? 0.5 * (a + b) : (ga * b - gb * a) / (ga - gb);
    const double gc = g(c);
    if ((gc < 0) == (gb < 0)) {
      b = c;
      gb = gc;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == +1) gb *= 0.5;
      side = +1;
    }
    if (gc == 0 && !(gb < 0)) break;  // exactly on the root, and that is b's side: b == c
  }
  return b;
}

// The time of a local maximum of f inside a step, from three points a < b < c with f(b) >= f(a), f(c) (an interior
// peak between the step's observations): successive parabolic interpolation on the dense output, to 1e-9 of the
// bracket. The run's maxima (tension, libration, swing) are then the peaks' values, not whichever observation
// fell nearest: sampling a peak of curvature f'' at spacing Δ misses it by up to f''Δ²/8, which grows with the
// step (1.6e-6 rad of libration at 20 s steps).
// The vertex of the parabola through (a, fa), (b, fb), (c, fc) if it is a maximum (concave), else NaN.
inline double parabola_vertex(double a, double fa, double b, double fb, double c, double fc) {
  const double p = (b - a) * (fb - fc), q = (b - c) * (fb - fa);
  const double curvature = (fc - fb) / (c - b) - (fb - fa) / (b - a);
  if (!(curvature < 0) || p == q) return std::numeric_limits<double>::quiet_NaN();
  return b - ((b - a) * p - (b - c) * q) / (2.0 * (p - q));
}

template <class Function>
double refine_maximum(Function&& f, double a, double fa, double b, double fb, double c, double fc) {
  for (int it = 0; it < 8 && c - a > 1e-9 * std::max(1.0, std::abs(b)); ++it) {
    const double p = (b - a) * (fb - fc), q = (b - c) * (fb - fa);
    const double den = 2.0 * (p - q);
    if (den == 0) break;
    double u = b - ((b - a) * p - (b - c) * q) / den;
    u = std::clamp(u, a + 0.01 * (c - a), c - 0.01 * (c - a));  // stay inside, off the ends
    if (std::abs(u - b) < 1e-9 * (c - a)) break;
    const double fu = f(u);
    if (fu >= fb) {
      (u < b ? c : a) = b;
      (u < b ? fc : fa) = fb;
      b = u;
      fb = fu;
    } else {
      (u < b ? a : c) = u;
      (u < b ? fa : fc) = fu;
    }
  }
  return b;
}

}  // namespace dtes::deployment::detail
