#include "dtes/parallel.hpp"

#include "dtes/cancel.hpp"
#include "dtes/error.hpp"
#include "dtes/integers.hpp"

#include <atomic>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace dtes {

unsigned default_threads() {
  if (const char* env = std::getenv("DTES_THREADS"); env && *env) {
    // Same rule as --threads; anything else is an input error, not silently ignored.
    if (const auto n = parse_threads(env)) return *n;
    throw InputError(std::string("DTES_THREADS=") + env + ": expected an integer in [1, 1024]");
  }
  unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : hw;
}

namespace {
// A loop nested inside a parallel loop runs serially on its worker: the outer loop already uses every core, and
// oversubscribing would only add contention (sweeps call analyses that have parallel Monte Carlo inside).
thread_local bool inside_parallel_region = false;
struct RegionGuard {
  bool saved = inside_parallel_region;
  RegionGuard() { inside_parallel_region = true; }
  ~RegionGuard() { inside_parallel_region = saved; }
};
}  // namespace

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& f, unsigned threads) {
  if (threads == 0) threads = default_threads();
  if (threads == 1 || n <= 1 || inside_parallel_region) {
    for (std::size_t i = 0; i < n; ++i) {
      throw_if_cancelled();
      f(i);
    }
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::size_t error_index = n;
  std::exception_ptr error;
  auto worker = [&] {
    RegionGuard guard;
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        throw_if_cancelled();  // a cancelled run stops within one index on each worker
        f(i);
      } catch (...) {
        std::lock_guard lock(m);
        if (i < error_index) { error_index = i; error = std::current_exception(); }
      }
    }
  };
  // jthread joins on destruction, so a failure to start a thread cannot leave joinable threads behind.
  std::vector<std::jthread> pool;
  const unsigned nthreads = static_cast<unsigned>(std::min<std::size_t>(threads, n));
  try {
    for (unsigned t = 1; t < nthreads; ++t) pool.emplace_back(worker);
  } catch (const std::system_error&) {
    // Fewer threads than asked: the running workers and this one finish the loop.
  }
  worker();
  pool.clear();
  if (error) std::rethrow_exception(error);
}

}  // namespace dtes
