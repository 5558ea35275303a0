// Listeners / Subscription: order, unsubscribing on destruction, and callbacks that change the set while it is
// being notified (a coroutine resumed from a callback subscribes and unsubscribes as it goes).
#include "skyweave/agent/vehicle_events.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace skyweave::agent {
namespace {

TEST(Listeners, CallInSubscriptionOrderUntilTheSubscriptionDies) {
  Listeners<int> l;
  std::vector<std::pair<char, int>> calls;
  Subscription a = l.add([&](int v) { calls.emplace_back('a', v); });
  {
    const Subscription b = l.add([&](int v) { calls.emplace_back('b', v); });
    l.notify(1);
  }
  l.notify(2);
  a.reset();
  l.notify(3);
  EXPECT_EQ(calls, (std::vector<std::pair<char, int>>{{'a', 1}, {'b', 1}, {'a', 2}}));
  EXPECT_TRUE(l.empty());
}

TEST(Listeners, ChangesDuringANotifyTakeEffectSafely) {
  Listeners<> l;
  std::vector<std::string> calls;
  std::optional<Subscription> self, later, victim;
  self = l.add([&] {
    calls.push_back("self");
    self.reset();   // unsubscribes itself while running
    victim.reset();  // and one that has not run yet: it is not called
    later = l.add([&] { calls.push_back("later"); });  // first hears the next notify
  });
  victim = l.add([&] { calls.push_back("victim"); });
  l.notify();
  l.notify();
  EXPECT_EQ(calls, (std::vector<std::string>{"self", "later"}));
}

TEST(Listeners, ASubscriptionOutlivingItsListenersIsHarmless) {
  Subscription s;
  {
    Listeners<> l;
    s = l.add([] {});
  }
  s.reset();  // the listeners are gone: nothing to remove
  EXPECT_FALSE(s.active());
}

}  // namespace
}  // namespace skyweave::agent
