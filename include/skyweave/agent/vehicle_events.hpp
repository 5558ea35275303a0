#pragma once
// Subscriptions to what a vehicle reports (state changes, MISSION_ITEM_REACHED, MISSION_CURRENT, STATUSTEXT), in
// the shape MAVSDK's subscribe_* calls have: a callback that runs as the frame arrives, for as long as the
// returned Subscription lives. Destroying the Subscription (or the mission that owns it) removes the callback, so
// no callback outlives its mission even when the MCU that feeds it lives on.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <utility>

namespace skyweave::agent {

/// Keeps one callback registered; move-only; unsubscribes when destroyed or reset().
class [[nodiscard]] Subscription {
 public:
  Subscription() = default;
  explicit Subscription(std::function<void()> cancel) : cancel_(std::move(cancel)) {}
  Subscription(Subscription&& o) noexcept : cancel_(std::exchange(o.cancel_, {})) {}
  Subscription& operator=(Subscription&& o) noexcept {
    if (this != &o) {
      reset();
      cancel_ = std::exchange(o.cancel_, {});
    }
    return *this;
  }
  Subscription(const Subscription&) = delete;
  Subscription& operator=(const Subscription&) = delete;
  ~Subscription() { reset(); }
  void reset() {
    if (auto c = std::exchange(cancel_, {})) c();
  }
  bool active() const { return static_cast<bool>(cancel_); }

 private:
  std::function<void()> cancel_;
};

/// Callbacks of one kind, called in the order they subscribed. A callback may subscribe or unsubscribe others
/// (or itself) while it runs: callbacks added during a notify() first hear the next one; removed ones are not
/// called again.
template <class... Args>
class Listeners {
 public:
  using Fn = std::function<void(Args...)>;

  Subscription add(Fn fn) {
    const uint64_t id = ++state_->last_id;
    state_->fns.emplace(id, std::move(fn));
    return Subscription([weak = std::weak_ptr<State>(state_), id] {
      if (auto s = weak.lock()) s->fns.erase(id);
    });
  }

  void notify(Args... args) {
    const std::shared_ptr<State> keep = state_;  // a callback may destroy this Listeners' owner
    const uint64_t last = keep->last_id;
    for (auto it = keep->fns.begin(); it != keep->fns.end() && it->first <= last;) {
      const uint64_t id = it->first;
      const Fn fn = it->second;  // a copy: the callback may unsubscribe itself
      fn(args...);
      it = keep->fns.upper_bound(id);
    }
  }
  bool empty() const { return state_->fns.empty(); }

 private:
  struct State {
    std::map<uint64_t, Fn> fns;
    uint64_t last_id = 0;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

}  // namespace skyweave::agent
