#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace isoemp {

// A fixed set of threads that run parallel_for jobs; the calling thread works too. Each
// worker owns a contiguous block of the indices (so that it walks its own workspace over
// neighbouring roll-outs) and, once its block is done, helps with the others' from their
// fronts, so that a worker the machine holds back does not hold up the whole job. Which
// worker runs which index therefore varies: a job must write only its own index's slot.
class WorkerPool {
 public:
  // threads <= 0: one per hardware core.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }
  // Calls job(index, worker) for index in [0, count), worker in [0, size()).
  void parallel_for(int count, const std::function<void(int index, int worker)>& job);
  // Calls f(worker) once on every worker, each on its own thread: to make and free what a
  // worker alone will write, so that it lies in that thread's malloc arena. Made by one
  // thread, two workers' small buffers (an IK solver's vectors) can share cache lines; freed
  // by another, a worker's memory passes through that thread's cache of free chunks to its
  // next allocations. A search on 2 threads ran up to twice as slow in a process that had
  // run others before.
  void on_each_worker(const std::function<void(int worker)>& f);

 private:
  // One worker's block [next, end) as one word (end in the high half, next in the low half,
  // so that taking an index reads both at once, even by a worker that woke late), alone on
  // its cache line: workers taking from their own blocks never write a line another reads.
  struct alignas(64) Block {
    std::atomic<unsigned long long> range{0};
  };

  void work(int worker);
  void drain(int worker);
  void run(int count, const std::function<void(int, int)>& job, bool steal);
  // Waits, spinning first for at most kSpin, until pred() holds (read without the lock).
  template <class Pred>
  static bool spin_until(Pred pred);

  std::vector<std::thread> threads_;
  std::unique_ptr<Block[]> blocks_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // Atomic, as are the blocks: a worker that wakes late may still be draining when the next
  // job is set up.
  std::atomic<const std::function<void(int, int)>*> job_{nullptr};
  std::atomic<bool> steal_{true};  // whether a worker helps with the others' blocks
  // Written under mutex_ (the condition variables' protocol), read by spinning threads
  // without it.
  std::atomic<int> running_{0};
  std::atomic<long> generation_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace isoemp
