#include "worker_pool.hpp"

namespace skyweave::engine {
namespace {

// range k of `parts` over [0, n)
std::pair<size_t, size_t> slice(size_t n, unsigned parts, unsigned k) { return {n * k / parts, n * (k + 1) / parts}; }

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

constexpr int kSpinsBeforeSleep = 20000;  // ~0.1 ms: longer than the serial phases between two ticks

}  // namespace

WorkerPool::WorkerPool(unsigned threads) : parts_(threads == 0 ? 1 : threads) {
  for (unsigned i = 1; i < parts_; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_.store(true, std::memory_order_release);
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

void WorkerPool::run(size_t n, const std::function<void(size_t, size_t)>& fn) {
  if (parts_ == 1) {
    fn(0, n);
    return;
  }
  job_ = &fn;
  n_ = n;
  pending_.store(parts_ - 1, std::memory_order_relaxed);
  {
    // under the mutex, so a worker about to sleep cannot miss the new generation
    std::lock_guard<std::mutex> lock(mutex_);
    generation_.fetch_add(1, std::memory_order_release);
  }
  start_cv_.notify_all();
  const auto [b, e] = slice(n, parts_, 0);
  fn(b, e);
  for (int spins = 0; pending_.load(std::memory_order_acquire) != 0; ++spins) {
    if (spins < kSpinsBeforeSleep) {
      cpu_relax();
    } else {
      std::this_thread::yield();
    }
  }
}

void WorkerPool::worker_loop(unsigned index) {
  unsigned seen = 0;
  for (;;) {
    int spins = 0;
    while (generation_.load(std::memory_order_acquire) == seen && !stopping_.load(std::memory_order_acquire) &&
           spins < kSpinsBeforeSleep) {
      cpu_relax();
      ++spins;
    }
    if (generation_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] {
        return stopping_.load(std::memory_order_acquire) || generation_.load(std::memory_order_acquire) != seen;
      });
    }
    if (stopping_.load(std::memory_order_acquire)) return;
    seen = generation_.load(std::memory_order_acquire);
    const auto [b, e] = slice(n_, parts_, index);
    (*job_)(b, e);
    pending_.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace skyweave::engine
