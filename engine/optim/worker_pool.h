#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace isoemp {

// A fixed set of threads that run parallel_for jobs; the calling thread works too. Which
// worker runs which index varies, so a job must write only its own index's slot.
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

 private:
  void work(int worker);
  void drain(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* job_ = nullptr;
  int count_ = 0;
  int next_ = 0;
  int running_ = 0;
  long generation_ = 0;
  bool stop_ = false;
};

}  // namespace isoemp
