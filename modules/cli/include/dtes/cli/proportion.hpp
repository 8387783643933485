#pragma once
// k successes in n with the Wilson score 95 % interval: the dispersion's success probabilities (dispersion.hpp) and
// the flight band's places (analyses/flight_band.hpp, which the Mission holds and so cannot include dispersion.hpp).
#include <cstddef>

namespace dtes::cli {

// Wilson score interval (Wilson 1927) for k successes in n, at 95 % (z = 1.959964); dispersion_summary.cpp.
struct Proportion { std::size_t successes = 0, n = 0; double p = 0, low = 0, high = 0; };
Proportion wilson_interval(std::size_t k, std::size_t n);

}  // namespace dtes::cli
