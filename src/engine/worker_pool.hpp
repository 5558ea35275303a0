#pragma once
// A fixed set of worker threads for the one engine phase that may run in parallel: stepping flight
// controllers, where each MAV writes only its own state. Work is split into contiguous index ranges;
// the caller's thread takes the first range. Results do not depend on the thread count.
// Workers spin briefly for the next tick's job before sleeping: a tick's work is tens of microseconds,
// so a condition-variable wake-up per tick would cost more than the parallelism gains.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skyweave::engine {

class WorkerPool {
 public:
  /// `threads` counts the caller: 1 means no worker threads at all.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned threads() const { return parts_; }
  /// Calls fn(begin, end) over [0, n) split into threads() ranges; returns when all are done.
  void run(size_t n, const std::function<void(size_t, size_t)>& fn);

 private:
  void worker_loop(unsigned index);

  unsigned parts_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  const std::function<void(size_t, size_t)>* job_ = nullptr;  // published by generation_ (release/acquire)
  size_t n_ = 0;
  std::atomic<unsigned> generation_{0};
  std::atomic<unsigned> pending_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace skyweave::engine
