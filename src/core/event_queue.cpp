#include "skyweave/core/event_queue.hpp"

#include <algorithm>

namespace skyweave {

EventQueue::EventId EventQueue::schedule(SimTime at, Handler fn) {
  const uint64_t seq = next_seq_++;
  heap_.push(Entry{at, seq, std::move(fn)});
  return seq;
}

void EventQueue::cancel(EventId id) {
  auto it = std::lower_bound(cancelled_.begin(), cancelled_.end(), id);
  if (it == cancelled_.end() || *it != id) cancelled_.insert(it, id);
}

size_t EventQueue::run_until(SimTime until, SimTime& now) {
  size_t ran = 0;
  while (!heap_.empty() && heap_.top().time <= until) {
    // move out before popping: the handler may schedule more events
    Entry e = std::move(const_cast<Entry&>(heap_.top()));
    heap_.pop();
    auto it = std::lower_bound(cancelled_.begin(), cancelled_.end(), e.seq);
    if (it != cancelled_.end() && *it == e.seq) {
      cancelled_.erase(it);
      continue;
    }
    now = e.time;
    e.fn();
    ++ran;
  }
  return ran;
}

}  // namespace skyweave
