#include "optim/worker_pool.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace isoemp {
namespace {

// Every index runs exactly once, on a worker in range, for counts below, at and above the
// number of workers, many jobs in a row (late-waking workers must not run a stale index).
TEST(WorkerPool, RunsEveryIndexOnceOnValidWorkers) {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    ASSERT_EQ(pool.size(), threads);
    for (int round = 0; round < 200; ++round) {
      const int count = round % 37;
      std::vector<std::atomic<int>> runs(count);
      std::atomic<int> bad_worker{0};
      pool.parallel_for(count, [&](int i, int worker) {
        runs[i].fetch_add(1);
        if (worker < 0 || worker >= threads) bad_worker.fetch_add(1);
      });
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(runs[i].load(), 1) << threads << " threads, count " << count << ", index " << i;
      }
      EXPECT_EQ(bad_worker.load(), 0);
    }
  }
}

// on_each_worker calls each worker once, each on its own thread (worker 0 on the caller's),
// also between parallel jobs and with workers that slept or are still spinning.
TEST(WorkerPool, OnEachWorkerRunsOncePerWorkerOnItsOwnThread) {
  for (int threads : {1, 2, 3, 5}) {
    WorkerPool pool(threads);
    for (int round = 0; round < 50; ++round) {
      std::vector<std::thread::id> ids(threads);
      std::vector<std::atomic<int>> calls(threads);
      pool.on_each_worker([&](int worker) {
        ASSERT_GE(worker, 0);
        ASSERT_LT(worker, threads);
        calls[worker].fetch_add(1);
        ids[worker] = std::this_thread::get_id();
        if (worker == threads - 1) std::this_thread::sleep_for(std::chrono::microseconds(300));
      });
      for (int w = 0; w < threads; ++w) ASSERT_EQ(calls[w].load(), 1) << threads << " " << w;
      EXPECT_EQ(ids[0], std::this_thread::get_id());
      for (int a = 0; a < threads; ++a) {
        for (int b = a + 1; b < threads; ++b) EXPECT_NE(ids[a], ids[b]);
      }
      std::atomic<int> runs{0};
      pool.parallel_for(round % 7, [&](int, int) { runs.fetch_add(1); });
      EXPECT_EQ(runs.load(), round % 7);
      if (round % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // asleep
    }
  }
}

// A worker starts on its own contiguous block: on one thread the indices come in order.
TEST(WorkerPool, OneThreadRunsTheIndicesInOrder) {
  WorkerPool pool(1);
  std::vector<int> order;
  pool.parallel_for(10, [&](int i, int worker) {
    EXPECT_EQ(worker, 0);
    order.push_back(i);
  });
  ASSERT_EQ(order.size(), 10u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(order[i], i);
}

}  // namespace
}  // namespace isoemp
