#pragma once
// A fixed set of worker threads for the engine phases that run in parallel: the agents reading their frames and
// the flight controllers stepping, where each MAV writes only its own state (phase 2's shared effects wait their
// turn, simulation.cpp), so results do not depend on the thread count.
// Each thread owns a contiguous range of indices (cache locality: the same MAVs on the same core tick after tick)
// and takes it in small chunks; a thread that runs out of its own takes chunks from the others' ranges. So when
// the machine is busy and a worker is not scheduled, the caller does the work itself instead of waiting a time
// slice for it (a static split made 2 threads ~9x slower than 1 on a loaded 2-core machine).
// Workers spin, then yield, for the next tick's job before sleeping: a tick's work is tens of microseconds,
// so a condition-variable wake-up per tick would cost more than the parallelism gains.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace skyweave::engine {

class WorkerPool {
 public:
  using Job = std::function<void(size_t, size_t)>;
  /// `threads` counts the caller: 1 means no worker threads at all.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned threads() const { return parts_; }
  /// Calls fn(begin, end) over disjoint ranges covering [0, n) exactly once; returns when all are done. An exception
  /// fn throws on any thread (a tlog or CSV write that failed) is rethrown here, on the caller's thread, once every
  /// range has ended: the one of the lowest range when several threw. On a worker thread it would end the process
  /// without the run's message and exit code.
  void run(size_t n, const Job& fn);

 private:
  // next unclaimed index of one thread's range, tagged with the job's sequence number so that a worker that wakes
  // late for an earlier job can never claim indices of a later one
  struct alignas(64) Cursor {
    std::atomic<uint64_t> ticket{0};
  };
  void worker_loop(unsigned index);
  /// Claims and runs chunks of job `seq`, range `first` first, until no range of that job has any left.
  void take_chunks(uint64_t seq, unsigned first, const Job& fn, size_t n, size_t chunk);
  /// Keeps the exception of the lowest range of the current job.
  void keep_error(size_t begin, std::exception_ptr error);

  unsigned parts_;
  std::vector<std::thread> workers_;
  std::unique_ptr<Cursor[]> cursors_;
  // the published job, guarded by seq_ as a sequence lock: odd while the caller writes, even once published
  std::atomic<uint64_t> seq_{0};
  std::atomic<const Job*> job_{nullptr};
  std::atomic<size_t> n_{0};
  std::atomic<size_t> chunk_{1};
  alignas(64) std::atomic<size_t> done_{0};  // indices finished in the current job
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::mutex error_mutex_;
  std::exception_ptr error_;  // of the current job; guarded by error_mutex_
  size_t error_begin_ = 0;
  std::atomic<bool> stopping_{false};
};

}  // namespace skyweave::engine
