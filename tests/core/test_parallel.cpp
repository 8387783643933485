#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

#include "dtes/cancel.hpp"
#include "dtes/error.hpp"
#include "dtes/integers.hpp"
#include "dtes/parallel.hpp"
#include "dtes/run_context.hpp"

TEST(Parallel, ResultsByIndexWhateverTheThreadCount) {
  for (unsigned threads : {1u, 2u, 7u}) {
    std::vector<int> out(100, -1);
    dtes::parallel_for(out.size(), [&](std::size_t i) { out[i] = static_cast<int>(i * i); }, threads);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i], static_cast<int>(i * i));
  }
}

TEST(Parallel, LowestIndexExceptionIsRethrown) {
  try {
    dtes::parallel_for(50, [](std::size_t i) { if (i % 10 == 3) throw std::runtime_error(std::to_string(i)); }, 2);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "3");
  }
}

TEST(Parallel, RunContextSaysTheWorkerCount) {
  // An explicit count is used as given; 0 falls back to the library default (hardware concurrency, at least 1).
  EXPECT_EQ((dtes::RunContext{.threads = 3}).worker_threads(), 3u);
  EXPECT_EQ(dtes::RunContext{}.worker_threads(), dtes::default_threads());
  EXPECT_GE(dtes::RunContext{}.worker_threads(), 1u);
  // parallel_for on the context's count: every index once, whatever the count.
  for (unsigned threads : {1u, 4u}) {
    const dtes::RunContext ctx{.threads = threads};
    std::vector<int> hits(37, 0);
    dtes::parallel_for(hits.size(), [&](std::size_t i) { ++hits[i]; }, ctx.threads);
    EXPECT_EQ(hits, std::vector<int>(37, 1));
  }
}

// The environment variable is the fallback of library users who pass no context (the CLI never sets it).
TEST(Parallel, BadThreadEnvironmentIsAnInputError) {
  setenv("DTES_THREADS", "4abc", 1);
  EXPECT_THROW(dtes::default_threads(), dtes::InputError);
  setenv("DTES_THREADS", "0", 1);
  EXPECT_THROW(dtes::default_threads(), dtes::InputError);
  setenv("DTES_THREADS", "3", 1);
  EXPECT_EQ(dtes::default_threads(), 3u);
  unsetenv("DTES_THREADS");
}

// The one thread rule and the integer rule under it (dtes/integers.hpp, issue #23 item 5): what --threads,
// $DTES_THREADS and dtes optimize --threads accept, and the counts a sweep reads.
TEST(Integers, ThreadCountsAreDigitsInOneTo1024) {
  EXPECT_EQ(dtes::parse_threads("1"), 1u);
  EXPECT_EQ(dtes::parse_threads("1024"), 1024u);
  for (const char* bad : {"", "0", "1025", "-1", "+4", " 4", "4 ", "04", "4.0", "0x10", "99999999999999999999999"})
    EXPECT_FALSE(dtes::parse_threads(bad).has_value()) << '"' << bad << '"';
  std::uint64_t n = 7;
  EXPECT_TRUE(dtes::io::parse_count("18446744073709551615", UINT64_MAX, n));  // 2^64 - 1, the largest count
  EXPECT_EQ(n, UINT64_MAX);
  EXPECT_FALSE(dtes::io::parse_count("18446744073709551616", UINT64_MAX, n));  // one more: out of range
  EXPECT_FALSE(dtes::io::parse_count("11", 10, n));
  EXPECT_EQ(n, UINT64_MAX);  // untouched by a refusal
  EXPECT_TRUE(dtes::io::parse_count("0", 10, n));
  EXPECT_EQ(n, 0u);
}

// A cancel request (Python's Ctrl-C, dtes/cancel.hpp) stops the loop before the next index on every worker, the
// serial path included, and throws dtes::Cancelled; cleared, the loop runs in full again.
TEST(Parallel, CancelStopsBeforeTheNextIndex) {
  for (unsigned threads : {1u, 4u}) {
    std::atomic<int> ran{0};
    auto body = [&](std::size_t i) {
      ran.fetch_add(1);
      if (i == 0) dtes::request_cancel();  // as the signal handler does, from inside the work
      else std::this_thread::sleep_for(std::chrono::milliseconds(1));  // uncancelled, 1 000 indices take 0.25-1 s
    };
    EXPECT_THROW(dtes::parallel_for(1000, body, threads), dtes::Cancelled);
    EXPECT_GE(ran.load(), 1);
    EXPECT_LE(ran.load(), static_cast<int>(2 * threads));  // about one index in flight per worker
    EXPECT_TRUE(dtes::cancel_requested());
    dtes::clear_cancel();
    ran = 0;
    dtes::parallel_for(1000, [&](std::size_t) { ran.fetch_add(1); }, threads);
    EXPECT_EQ(ran.load(), 1000);
  }
}
