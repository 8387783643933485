#pragma once
// Deterministic parallel loop: f(i) for i in [0, n) on `threads` workers; results are written by index, so the
// output never depends on the thread count or scheduling. Exceptions from f are rethrown (the first by index);
// a cancel request (dtes/cancel.hpp) is looked at before each index and throws dtes::Cancelled.
#include <cstddef>
#include <functional>

namespace dtes {

// Number of workers to use: DTES_THREADS if set (InputError unless an integer in [1, 1024]), else the hardware
// concurrency (at least 1).
unsigned default_threads();
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, unsigned threads = 0);

}  // namespace dtes
