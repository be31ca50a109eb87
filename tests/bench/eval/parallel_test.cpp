// Running tasks on threads (bench/eval/parallel.cpp): every task once whatever the thread
// count, progress after each, and the first failure rethrown with no new task started after it.
#include "bench/eval/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace diffloc {
namespace {

TEST(Parallel, EveryTaskOnceAndProgressAfterEach) {
  for (const int jobs : {1, 2, 8}) {
    std::vector<int> ran(50, 0);
    std::vector<std::size_t> reported;
    ParallelFor(
        ran.size(), jobs, [&](std::size_t i) { ++ran[i]; },
        [&](std::size_t done, std::size_t total) {
          EXPECT_EQ(total, 50u);
          reported.push_back(done);
        });
    EXPECT_EQ(ran, std::vector<int>(50, 1)) << jobs;
    ASSERT_EQ(reported.size(), 50u);
    for (std::size_t k = 0; k < reported.size(); ++k) EXPECT_EQ(reported[k], k + 1);
  }
  ParallelFor(0, 2, [](std::size_t) { FAIL() << "no task for n = 0"; });
}

TEST(Parallel, TheFirstFailureIsRethrownAndStopsTheRest) {
  std::atomic<int> started{0};
  EXPECT_THROW(ParallelFor(1000, 1,
                           [&](std::size_t i) {
                             ++started;
                             if (i == 3) throw std::runtime_error("task 3");
                           }),
               std::runtime_error);
  EXPECT_EQ(started, 4);  // one thread: tasks 0–3, none after the failure
  // Two threads: whichever tasks started, every one of them has finished when the error
  // arrives (how many started depends on the scheduler).
  started = 0;
  std::atomic<int> finished{0};
  EXPECT_THROW(ParallelFor(1000, 2,
                           [&](std::size_t i) {
                             ++started;
                             if (i == 0) throw std::invalid_argument("task 0");
                             ++finished;
                           }),
               std::invalid_argument);
  EXPECT_EQ(finished + 1, started);
}

}  // namespace
}  // namespace diffloc
