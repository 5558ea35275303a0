#pragma once
// Deterministic event queue: events run in (time, insertion sequence) order, so ties are broken by the
// order they were scheduled, never by pointer values.
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "skyweave/core/time.hpp"

namespace skyweave {

class EventQueue {
 public:
  using Handler = std::function<void()>;
  using EventId = uint64_t;

  /// Schedules `fn` at absolute time `at`; returns an id usable with cancel().
  EventId schedule(SimTime at, Handler fn);
  /// Cancelled events are skipped when they come due.
  void cancel(EventId id);
  bool empty() const { return heap_.empty(); }
  SimTime next_time() const { return heap_.empty() ? SimTime::max() : heap_.top().time; }
  /// Runs every event with time <= until, in order; `now` is set to each event's time before it runs.
  /// Events scheduled by handlers at or before `until` also run. Returns the number run.
  size_t run_until(SimTime until, SimTime& now);
  size_t size() const { return heap_.size(); }

 private:
  struct Entry {
    SimTime time;
    uint64_t seq;
    Handler fn;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.time != b.time ? a.time > b.time : a.seq > b.seq;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
  std::vector<EventId> cancelled_;  // sorted
  uint64_t next_seq_ = 0;
};

}  // namespace skyweave
