#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "dtes/error.hpp"
#include "dtes/parallel.hpp"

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

TEST(Parallel, BadThreadEnvironmentIsAnInputError) {
  setenv("DTES_THREADS", "4abc", 1);
  EXPECT_THROW(dtes::default_threads(), dtes::InputError);
  setenv("DTES_THREADS", "0", 1);
  EXPECT_THROW(dtes::default_threads(), dtes::InputError);
  setenv("DTES_THREADS", "3", 1);
  EXPECT_EQ(dtes::default_threads(), 3u);
  unsetenv("DTES_THREADS");
}
