#pragma once
// C++20 coroutines for missions: Task<T> (lazy, move-only, awaitable; an exception propagates to whoever awaits
// it) and the Scheduler that resumes suspended missions. There are no threads and no wall clock: a coroutine
// only resumes from one of its agent's callbacks (a timer, a packet, the tick, an MCU command result), in the
// engine's agent phase, so a run with coroutine missions stays as deterministic as one with callback missions.
//
// Ownership: a Task owns its coroutine frame. A suspended frame owns the Task it awaits (the co_await operand
// lives in the frame), so destroying the outermost Task destroys the whole chain. Leaf awaiters park their
// coroutine in the Scheduler and unpark it in their destructor; callbacks reach the Scheduler only through a
// weak_ptr and a wait id, so a callback that fires after its mission (or its awaiter) is gone does nothing.
#include <coroutine>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

namespace skyweave::agent {

template <class T = void>
class Task;

namespace detail {

/// What every Task promise shares: who to resume when it ends, and an escaped exception.
struct PromiseBase {
  std::coroutine_handle<> continuation;
  std::exception_ptr error;

  std::suspend_always initial_suspend() noexcept { return {}; }  // lazy: runs when awaited
  struct FinalAwaiter {
    bool await_ready() noexcept { return false; }
    template <class P>
    std::coroutine_handle<> await_suspend(std::coroutine_handle<P> h) noexcept {
      // symmetric transfer: the awaiter resumes without growing the stack
      auto next = h.promise().continuation;
      return next ? next : std::noop_coroutine();
    }
    void await_resume() noexcept {}
  };
  FinalAwaiter final_suspend() noexcept { return {}; }
  void unhandled_exception() noexcept { error = std::current_exception(); }
  void rethrow_if_failed() const {
    if (error) std::rethrow_exception(error);
  }
};

template <class T>
struct Promise : PromiseBase {
  std::optional<T> value;
  Task<T> get_return_object() noexcept;
  template <class U>
  void return_value(U&& v) {
    value.emplace(std::forward<U>(v));
  }
  T take() {
    rethrow_if_failed();
    return std::move(*value);
  }
};

template <>
struct Promise<void> : PromiseBase {
  Task<void> get_return_object() noexcept;
  void return_void() noexcept {}
  void take() const { rethrow_if_failed(); }
};

}  // namespace detail

template <class T>
class [[nodiscard]] Task {
 public:
  using promise_type = detail::Promise<T>;
  using Handle = std::coroutine_handle<promise_type>;

  Task() = default;
  explicit Task(Handle h) noexcept : handle_(h) {}
  Task(Task&& o) noexcept : handle_(std::exchange(o.handle_, {})) {}
  Task& operator=(Task&& o) noexcept {
    if (this != &o) {
      reset();
      handle_ = std::exchange(o.handle_, {});
    }
    return *this;
  }
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
  ~Task() { reset(); }

  bool valid() const { return static_cast<bool>(handle_); }
  bool done() const { return handle_ && handle_.done(); }

  /// Runs a task nobody awaits (a scheduler's root) up to its first suspension.
  void start() {
    if (handle_ && !handle_.done()) handle_.resume();
  }
  /// The result of a finished root task (rethrows its exception).
  decltype(auto) result() { return handle_.promise().take(); }

  /// co_await task (a named one: co_await std::move(task)): runs it, resumes the awaiter with its result (or
  /// rethrows its exception) when it ends.
  auto operator co_await() && noexcept {
    struct Awaiter {
      Handle h;
      bool await_ready() const noexcept { return !h || h.done(); }
      std::coroutine_handle<> await_suspend(std::coroutine_handle<> awaiting) noexcept {
        h.promise().continuation = awaiting;
        return h;
      }
      decltype(auto) await_resume() { return h.promise().take(); }
    };
    return Awaiter{handle_};
  }

 private:
  void reset() {
    if (handle_) handle_.destroy();
    handle_ = {};
  }
  Handle handle_;
};

namespace detail {
template <class T>
Task<T> Promise<T>::get_return_object() noexcept {
  return Task<T>(std::coroutine_handle<Promise<T>>::from_promise(*this));
}
inline Task<void> Promise<void>::get_return_object() noexcept {
  return Task<void>(std::coroutine_handle<Promise<void>>::from_promise(*this));
}
}  // namespace detail

/// Parked coroutines of one mission. Wakes come from callbacks (by id) or from tick() (by predicate).
class Scheduler : public std::enable_shared_from_this<Scheduler> {
 public:
  using WaitId = uint64_t;

  /// Parks `h` until wake(id). The returned id is never reused.
  WaitId park(std::coroutine_handle<> h) { return park_until(h, {}); }
  /// Parks `h` until a tick() finds `ready` true. Waits parked during a tick are first checked on the next one
  /// (a condition just set up, such as a new position target, is judged on fresh telemetry).
  WaitId park_until(std::coroutine_handle<> h, std::function<bool()> ready) {
    const WaitId id = ++last_id_;
    waits_.emplace(id, Wait{h, std::move(ready)});
    return id;
  }
  /// An awaiter being destroyed (its coroutine cancelled) withdraws its wait.
  void unpark(WaitId id) { waits_.erase(id); }
  bool parked(WaitId id) const { return waits_.count(id) != 0; }
  /// Resumes the coroutine parked under `id`, if it still is (a stale wake does nothing).
  void wake(WaitId id) {
    auto it = waits_.find(id);
    if (it == waits_.end()) return;
    const std::coroutine_handle<> h = it->second.handle;
    waits_.erase(it);
    h.resume();
  }
  /// Checks predicate waits in the order they were parked; resumes those whose predicate holds.
  void tick() {
    std::vector<WaitId> due;
    for (const auto& [id, w] : waits_)
      if (w.ready) due.push_back(id);
    for (const WaitId id : due) {
      auto it = waits_.find(id);  // an earlier resumption may have cancelled it
      if (it != waits_.end() && it->second.ready()) wake(id);
    }
  }
  size_t parked_count() const { return waits_.size(); }

 private:
  struct Wait {
    std::coroutine_handle<> handle;
    std::function<bool()> ready;  // empty: woken by id only
  };
  std::map<WaitId, Wait> waits_;  // ordered by id: deterministic tick order
  WaitId last_id_ = 0;
};

/// Base for leaf awaiters parked in a Scheduler: withdraws the wait when the awaiter dies before its wake.
class ParkedAwaiter {
 public:
  explicit ParkedAwaiter(Scheduler& s) : scheduler_(s.weak_from_this()) {}
  ParkedAwaiter(const ParkedAwaiter&) = delete;
  ParkedAwaiter& operator=(const ParkedAwaiter&) = delete;
  ~ParkedAwaiter() {
    if (auto s = scheduler_.lock(); s && id_) s->unpark(*id_);
  }

 protected:
  std::shared_ptr<Scheduler> scheduler() const { return scheduler_.lock(); }
  std::weak_ptr<Scheduler> weak_scheduler() const { return scheduler_; }
  void parked_as(Scheduler::WaitId id) { id_ = id; }
  std::optional<Scheduler::WaitId> id() const { return id_; }

 private:
  std::weak_ptr<Scheduler> scheduler_;
  std::optional<Scheduler::WaitId> id_;
};

namespace detail {

/// Shared by the members of one when_all / when_any.
struct Group {
  bool any = false;                 // when_any: the first member to end decides
  size_t remaining = 0;
  std::optional<size_t> first_done;
  std::exception_ptr error;
  std::coroutine_handle<> waiter;   // the when_* coroutine, parked until the group is decided
  bool starting = false;            // members are being started by the waiter itself
  bool decided() const { return error || (any ? first_done.has_value() : remaining == 0); }
};

/// Runs one member and reports to its group; its final suspension resumes the waiter once the group is decided.
class Member {
 public:
  struct promise_type {
    std::shared_ptr<Group> group;
    template <class... Args>
    promise_type(Task<void>&, const std::shared_ptr<Group>& g, Args&&...) : group(g) {}
    Member get_return_object() noexcept { return Member(std::coroutine_handle<promise_type>::from_promise(*this)); }
    std::suspend_always initial_suspend() noexcept { return {}; }
    struct FinalAwaiter {
      bool await_ready() noexcept { return false; }
      std::coroutine_handle<> await_suspend(std::coroutine_handle<promise_type> h) noexcept {
        Group& g = *h.promise().group;
        if (g.decided() && !g.starting && g.waiter) return std::exchange(g.waiter, {});
        return std::noop_coroutine();
      }
      void await_resume() noexcept {}
    };
    FinalAwaiter final_suspend() noexcept { return {}; }
    void return_void() noexcept {}
    void unhandled_exception() noexcept { std::terminate(); }  // run_member catches everything
  };
  explicit Member(std::coroutine_handle<promise_type> h) : h_(h) {}
  Member(Member&& o) noexcept : h_(std::exchange(o.h_, {})) {}
  Member& operator=(Member&&) = delete;
  Member(const Member&) = delete;
  Member& operator=(const Member&) = delete;
  ~Member() {
    if (h_) h_.destroy();
  }
  void start() { h_.resume(); }

 private:
  std::coroutine_handle<promise_type> h_;
};

inline Member run_member(Task<void> task, std::shared_ptr<Group> group, size_t index) {
  try {
    co_await std::move(task);
    if (!group->first_done) group->first_done = index;
  } catch (...) {
    if (!group->error) group->error = std::current_exception();
  }
  --group->remaining;
}

/// Starts the members in order (stopping once the group is decided) and parks the when_* coroutine until then.
struct JoinAwaiter {
  Group& group;
  std::vector<Member>& members;
  bool await_ready() const noexcept { return members.empty(); }
  bool await_suspend(std::coroutine_handle<> h) {
    group.waiter = h;
    group.starting = true;
    for (Member& m : members) {
      if (group.decided()) break;
      m.start();
    }
    group.starting = false;
    if (!group.decided()) return true;
    group.waiter = {};
    return false;  // decided while starting: continue at once
  }
  void await_resume() const noexcept {}
};

/// Runs `tasks` together; returns the index of the first to end. Members still running when the group is
/// decided are destroyed (cancelled) before this returns.
inline Task<size_t> join(std::vector<Task<void>> tasks, bool any) {
  auto group = std::make_shared<Group>();
  group->any = any;
  group->remaining = tasks.size();
  std::vector<Member> members;
  members.reserve(tasks.size());
  for (size_t i = 0; i < tasks.size(); ++i) members.push_back(run_member(std::move(tasks[i]), group, i));
  co_await JoinAwaiter{*group, members};
  members.clear();  // cancels the members still parked
  if (group->error) std::rethrow_exception(group->error);
  co_return group->first_done.value_or(0);
}

}  // namespace detail

/// Runs every task at once and completes when all have; the first exception cancels the others and propagates.
inline Task<void> when_all(std::vector<Task<void>> tasks) { co_await detail::join(std::move(tasks), false); }
/// Runs every task at once and completes when the first one does (returning its index); the others are
/// cancelled: their frames are destroyed, which withdraws their waits. An exception from the first propagates.
inline Task<size_t> when_any(std::vector<Task<void>> tasks) { return detail::join(std::move(tasks), true); }

template <class... More>
  requires(std::is_same_v<More, Task<void>> && ...)
Task<void> when_all(Task<void> first, More... more) {
  std::vector<Task<void>> v;
  v.push_back(std::move(first));
  (v.push_back(std::move(more)), ...);
  return when_all(std::move(v));
}
template <class... More>
  requires(std::is_same_v<More, Task<void>> && ...)
Task<size_t> when_any(Task<void> first, More... more) {
  std::vector<Task<void>> v;
  v.push_back(std::move(first));
  (v.push_back(std::move(more)), ...);
  return when_any(std::move(v));
}

}  // namespace skyweave::agent

namespace skyweave {
using agent::Task;
using agent::when_all;
using agent::when_any;
}  // namespace skyweave
