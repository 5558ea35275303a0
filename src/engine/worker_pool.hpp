#pragma once
// A fixed set of worker threads for the one engine phase that may run in parallel: stepping flight
// controllers, where each MAV writes only its own state. Work is split into contiguous index ranges;
// the caller's thread takes the first range. Results do not depend on the thread count.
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

  unsigned threads() const { return static_cast<unsigned>(workers_.size()) + 1; }
  /// Calls fn(begin, end) over [0, n) split into threads() ranges; returns when all are done.
  void run(size_t n, const std::function<void(size_t, size_t)>& fn);

 private:
  void worker_loop(unsigned index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(size_t, size_t)>* job_ = nullptr;
  size_t n_ = 0;
  unsigned generation_ = 0;
  unsigned pending_ = 0;
  bool stopping_ = false;
};

}  // namespace skyweave::engine
