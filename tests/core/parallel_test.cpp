#include "core/parallel.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace relievo {

TEST(ParallelFor, VisitsEveryIndexOnceForAnyThreadCount) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    std::vector<int> visits(1000, 0);
    parallel_for(visits.size(), threads, [&](size_t i) { visits[i] += 1; });
    for (int v : visits) ASSERT_EQ(v, 1);
  }
}

TEST(ParallelFor, RethrowsTheWorkersException) {
  EXPECT_THROW(parallel_for(100, 2, [](size_t i) {
                 if (i == 57) throw std::runtime_error("boom");
               }),
               std::runtime_error);
}

}  // namespace relievo
