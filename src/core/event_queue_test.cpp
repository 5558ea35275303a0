#include "skyweave/core/event_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace skyweave {

TEST(EventQueue, OrdersByTimeThenInsertion) {
  EventQueue q;
  std::vector<int> order;
  q.schedule(SimTime::from_seconds(2), [&] { order.push_back(3); });
  q.schedule(SimTime::from_seconds(1), [&] { order.push_back(1); });
  q.schedule(SimTime::from_seconds(1), [&] { order.push_back(2); });
  SimTime now;
  EXPECT_EQ(q.run_until(SimTime::from_seconds(5), now), 3u);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(now, SimTime::from_seconds(2));
}

TEST(EventQueue, StopsAtBoundaryAndRunsChainedEvents) {
  EventQueue q;
  SimTime now;
  int ran = 0;
  q.schedule(SimTime::from_seconds(1), [&] {
    ++ran;
    q.schedule(now, [&] { ++ran; });                          // same time: runs now
    q.schedule(now + Duration::s(5), [&] { ++ran; });          // later: stays
  });
  q.run_until(SimTime::from_seconds(1), now);
  EXPECT_EQ(ran, 2);
  EXPECT_EQ(q.size(), 1u);
  EXPECT_EQ(q.next_time(), SimTime::from_seconds(6));
}

TEST(EventQueue, CancelledEventsDoNotRun) {
  EventQueue q;
  SimTime now;
  bool ran = false;
  auto id = q.schedule(SimTime::from_seconds(1), [&] { ran = true; });
  q.cancel(id);
  q.run_until(SimTime::from_seconds(2), now);
  EXPECT_FALSE(ran);
}

}  // namespace skyweave
