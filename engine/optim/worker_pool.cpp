#include "optim/worker_pool.h"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace isoemp {
namespace {

// How long a thread spins before it sleeps: an update's serial part between two jobs takes
// microseconds, while waking a sleeping thread (and the caller once the last index is done)
// took about 40 us each on these virtual machines, 3 % of a golf_lwr4 update on 2 threads.
constexpr std::chrono::microseconds kSpin{200};

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

}  // namespace

template <class Pred>
bool WorkerPool::spin_until(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  for (int i = 1;; ++i) {
    if (pred()) return true;
    cpu_relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() > deadline) return false;
  }
}

WorkerPool::WorkerPool(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  blocks_ = std::make_unique<Block[]>(threads);
  for (int i = 1; i < threads; ++i) threads_.emplace_back([this, i] { work(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
}

void WorkerPool::drain(int worker) {
  const int n = size();
  // Its own block first, then the others' in turn.
  const int blocks = steal_.load() ? n : 1;
  for (int k = 0; k < blocks; ++k) {
    Block& block = blocks_[(worker + k) % n];
    for (;;) {
      const unsigned long long range = block.range.fetch_add(1);
      const unsigned long long index = range & 0xffffffffull;
      if (index >= (range >> 32)) break;
      (*job_.load())(static_cast<int>(index), worker);
    }
  }
}

void WorkerPool::work(int worker) {
  long seen = 0;
  for (;;) {
    spin_until([&] { return stop_.load() || generation_.load() != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++running_;
    }
    drain(worker);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --running_;
    }
    done_.notify_all();
  }
}

void WorkerPool::parallel_for(int count, const std::function<void(int, int)>& job) {
  run(count, job, /*steal=*/true);
}

void WorkerPool::on_each_worker(const std::function<void(int)>& f) {
  // One index per worker, and no worker takes another's.
  const auto each = [&](int, int worker) { f(worker); };
  run(size(), each, /*steal=*/false);
}

void WorkerPool::run(int count, const std::function<void(int, int)>& job, bool steal) {
  const int n = size();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // A worker that woke late for the last job may still be in its drain (finding nothing
    // left); it must not take from the owner-only blocks set up below.
    if (!steal) done_.wait(lock, [&] { return running_ == 0; });
    job_.store(&job);
    steal_.store(steal);
    for (int w = 0; w < n; ++w) {  // contiguous blocks as even as integers allow
      const unsigned long long begin = static_cast<unsigned long long>(count) * w / n;
      const unsigned long long end = static_cast<unsigned long long>(count) * (w + 1) / n;
      blocks_[w].range.store(end << 32 | begin);
    }
    ++generation_;
  }
  wake_.notify_all();
  drain(0);
  // With stealing every index is taken once drain(0) returns; without, each worker's block
  // waits for that worker. Then wait for the ones still running. (Blocks first: a worker
  // counts itself running before it takes from its block.)
  const auto finished = [&] {
    for (int w = 0; !steal && w < n; ++w) {
      const unsigned long long range = blocks_[w].range.load();
      if ((range & 0xffffffffull) < (range >> 32)) return false;
    }
    return running_.load() == 0;
  };
  if (spin_until(finished)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, finished);
}

}  // namespace isoemp
