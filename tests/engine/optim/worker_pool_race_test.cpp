// WorkerPool under load: every index runs exactly once, in any generation, for any size. Run
// under ThreadSanitizer (-DISOEMP_SANITIZE=thread) it also proves the hand-off race-free.
#include "optim/worker_pool.h"

#include <atomic>
#include <vector>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

TEST(WorkerPoolRace, EveryIndexRunsOnceInEveryGeneration) {
  for (int threads : {1, 2, 3, 4}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int generation = 0; generation < 200; ++generation) {
      const int count = generation % 17;
      std::vector<int> hits(count, 0);  // each slot written by one job only
      std::vector<std::atomic<int>> by_worker(pool.size());
      pool.parallel_for(count, [&](int index, int worker) {
        ++hits[index];
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, pool.size());
        by_worker[worker].fetch_add(1, std::memory_order_relaxed);
      });
      int total = 0;
      for (auto& w : by_worker) total += w.load();
      EXPECT_EQ(total, count);
      for (int i = 0; i < count; ++i) ASSERT_EQ(hits[i], 1) << "threads " << threads;
    }
  }
}

}  // namespace
}  // namespace isoemp
