#include "worker_pool.hpp"

#include <algorithm>
#include <utility>

#include "skyweave/core/assert.hpp"

namespace skyweave::engine {
namespace {

// range k of `parts` over [0, n)
std::pair<size_t, size_t> slice(size_t n, unsigned parts, unsigned k) { return {n * k / parts, n * (k + 1) / parts}; }

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

constexpr int kSpinsBeforeSleep = 2000;  // ~40 us of pause (AMD EPYC): spinning longer burns the CPU a loaded machine needs
// then a worker yields its core this many times before it sleeps: ~0.5-1 us each on a quiet core, so ~100-200 us
// more awake, which covers the serial phases between two runs of a 1000-MAV tick (~25-50 us, longer than the spin);
// a sleeping worker costs the next run a futex wake-up (measured on a loaded machine, 1000 MAVs, 2 threads: a
// quarter of the wall time went to publishing jobs to sleeping workers, ~0 with the yields). On a loaded machine a
// yield hands the core to whoever needs it.
constexpr int kYieldsBeforeSleep = 200;
constexpr int kIndexBits = 24;            // a ticket: job sequence number above, next index (< 16 M) below
constexpr uint64_t kIndexMask = (uint64_t{1} << kIndexBits) - 1;
constexpr size_t kChunksPerPart = 8;      // small enough to rebalance, large enough to keep claims rare

uint64_t ticket(uint64_t seq, size_t index) { return (seq << kIndexBits) | index; }

}  // namespace

WorkerPool::WorkerPool(unsigned threads)
    : parts_(threads == 0 ? 1 : threads), cursors_(std::make_unique<Cursor[]>(parts_)) {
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

void WorkerPool::take_chunks(uint64_t seq, unsigned first, const Job& fn, size_t n, size_t chunk) {
  for (unsigned k = 0; k < parts_; ++k) {
    const unsigned part = (first + k) % parts_;
    const size_t end = slice(n, parts_, part).second;
    std::atomic<uint64_t>& cursor = cursors_[part].ticket;
    uint64_t t = cursor.load(std::memory_order_acquire);
    while ((t >> kIndexBits) == seq && (t & kIndexMask) < end) {
      const size_t begin = t & kIndexMask, stop = std::min(begin + chunk, end);
      if (!cursor.compare_exchange_weak(t, ticket(seq, stop), std::memory_order_acq_rel)) continue;
      try {
        fn(begin, stop);
      } catch (...) {
        keep_error(begin, std::current_exception());
      }
      done_.fetch_add(stop - begin, std::memory_order_release);
      t = cursor.load(std::memory_order_acquire);
    }
  }
}

void WorkerPool::keep_error(size_t begin, std::exception_ptr error) {
  std::lock_guard<std::mutex> lock(error_mutex_);
  if (!error_ || begin < error_begin_) {
    error_ = std::move(error);
    error_begin_ = begin;
  }
}

void WorkerPool::run(size_t n, const Job& fn) {
  SKYWEAVE_ASSERT(n <= kIndexMask, "WorkerPool::run: more indices than a ticket holds");
  if (parts_ == 1 || n == 0) {
    fn(0, n);
    return;
  }
  const uint64_t seq = seq_.load(std::memory_order_relaxed) + 2;  // even: this job's number
  const size_t chunk = std::max<size_t>(1, n / (parts_ * kChunksPerPart));
  seq_.store(seq - 1, std::memory_order_relaxed);  // odd: writing
  // release stores instead of a release fence (same order; ThreadSanitizer cannot model fences): the odd number
  // is visible before any of the job's fields
  job_.store(&fn, std::memory_order_release);
  n_.store(n, std::memory_order_release);
  chunk_.store(chunk, std::memory_order_release);
  done_.store(0, std::memory_order_relaxed);
  for (unsigned k = 0; k < parts_; ++k)
    cursors_[k].ticket.store(ticket(seq, slice(n, parts_, k).first), std::memory_order_relaxed);
  {
    // under the mutex, so a worker about to sleep cannot miss the new job
    std::lock_guard<std::mutex> lock(mutex_);
    seq_.store(seq, std::memory_order_release);
  }
  start_cv_.notify_all();
  take_chunks(seq, 0, fn, n, chunk);
  // every index is claimed; wait for chunks other threads still run
  for (int spins = 0; done_.load(std::memory_order_acquire) != n; ++spins) {
    if (spins < kSpinsBeforeSleep) {
      cpu_relax();
    } else {
      std::this_thread::yield();
    }
  }
  // every chunk has ended, so no thread writes error_ any more
  if (std::exception_ptr error = std::exchange(error_, nullptr)) std::rethrow_exception(error);
}

void WorkerPool::worker_loop(unsigned index) {
  uint64_t seen = 0;
  auto published = [&] {
    const uint64_t s = seq_.load(std::memory_order_acquire);
    return s % 2 == 0 && s != seen;
  };
  for (;;) {
    for (int spins = 0; !published() && !stopping_.load(std::memory_order_acquire) && spins < kSpinsBeforeSleep; ++spins)
      cpu_relax();
    for (int yields = 0; !published() && !stopping_.load(std::memory_order_acquire) && yields < kYieldsBeforeSleep;
         ++yields)
      std::this_thread::yield();
    if (!published()) {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stopping_.load(std::memory_order_acquire) || published(); });
    }
    if (stopping_.load(std::memory_order_acquire)) return;
    // read the job under the sequence lock: unchanged sequence number = a consistent job
    const uint64_t seq = seq_.load(std::memory_order_acquire);
    // acquire loads instead of an acquire fence (Boehm, "Can seqlocks get along with programming language memory
    // models?", MSPC 2012): the re-read of the sequence number below cannot move before them
    const Job* fn = job_.load(std::memory_order_acquire);
    const size_t n = n_.load(std::memory_order_acquire), chunk = chunk_.load(std::memory_order_acquire);
    if (seq % 2 != 0 || seq_.load(std::memory_order_relaxed) != seq) continue;  // being rewritten: look again
    // a claim succeeds only while job `seq` is unfinished, so `fn` is still alive whenever it is called
    take_chunks(seq, index, *fn, n, chunk);
    seen = seq;
  }
}

}  // namespace skyweave::engine
