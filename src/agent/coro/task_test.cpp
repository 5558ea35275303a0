// Task<T> and the Scheduler without any vehicle: laziness, results, exceptions, cancellation, when_all/when_any.
#include "skyweave/agent/task.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace skyweave::agent {
namespace {

/// Parks until the test wakes it by id (stands in for a timer or an MCU result).
struct Gate : ParkedAwaiter {
  explicit Gate(Scheduler& s, std::vector<Scheduler::WaitId>& ids) : ParkedAwaiter(s), ids_(ids) {}
  bool await_ready() const noexcept { return false; }
  void await_suspend(std::coroutine_handle<> h) {
    parked_as(scheduler()->park(h));
    ids_.push_back(*id());
  }
  void await_resume() const noexcept {}
  std::vector<Scheduler::WaitId>& ids_;
};

struct Fixture : ::testing::Test {
  std::shared_ptr<Scheduler> sched = std::make_shared<Scheduler>();
  std::vector<Scheduler::WaitId> ids;  // parked gates, in order
  std::vector<std::string> trace;

  Task<void> step(std::string name) {
    trace.push_back(name + " parked");
    co_await Gate(*sched, ids);
    trace.push_back(name + " woke");
  }
  Task<int> answer() {
    co_await Gate(*sched, ids);
    co_return 42;
  }
  Task<void> thrower() {
    co_await Gate(*sched, ids);
    throw std::runtime_error("boom");
  }
};

TEST_F(Fixture, TaskIsLazyAndDeliversItsValue) {
  int got = 0;
  auto body = [&]() -> Task<void> { got = co_await answer(); };  // named: a lambda coroutine must outlive its frame
  auto outer = body();
  EXPECT_EQ(sched->parked_count(), 0u);  // nothing ran yet
  outer.start();
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(got, 0);
  sched->wake(ids[0]);
  EXPECT_EQ(got, 42);
  EXPECT_TRUE(outer.done());
}

TEST_F(Fixture, ExceptionPropagatesToTheAwaiter) {
  std::string caught;
  auto body = [&]() -> Task<void> {
    try {
      co_await thrower();
    } catch (const std::runtime_error& e) {
      caught = e.what();
    }
  };  // named: a lambda coroutine must outlive its frame
  auto outer = body();
  outer.start();
  sched->wake(ids.at(0));
  EXPECT_EQ(caught, "boom");
  EXPECT_NO_THROW(outer.result());
}

TEST_F(Fixture, UncaughtExceptionReachesTheRootResult) {
  Task<void> t = thrower();
  t.start();
  sched->wake(ids.at(0));
  ASSERT_TRUE(t.done());
  EXPECT_THROW(t.result(), std::runtime_error);
}

TEST_F(Fixture, DestroyingATaskWithdrawsItsWaitsAndStaleWakesDoNothing) {
  {
    auto body = [&]() -> Task<void> { co_await step("a"); };  // named: a lambda coroutine must outlive its frame
    auto outer = body();
    outer.start();
    EXPECT_EQ(sched->parked_count(), 1u);
  }  // destroys the outer frame and the frame of step("a") it awaits
  EXPECT_EQ(sched->parked_count(), 0u);
  sched->wake(ids.at(0));  // a late callback
  EXPECT_EQ(trace, (std::vector<std::string>{"a parked"}));
}

TEST_F(Fixture, TickResumesPredicateWaitsInOrderAndNotThoseParkedDuringIt) {
  bool open = false;
  struct Until : ParkedAwaiter {
    Until(Scheduler& s, bool& flag) : ParkedAwaiter(s), flag_(flag) {}
    bool await_ready() const noexcept { return false; }
    void await_suspend(std::coroutine_handle<> h) { parked_as(scheduler()->park_until(h, [this] { return flag_; })); }
    void await_resume() const noexcept {}
    bool& flag_;
  };
  auto waiter = [&](std::string name, int rounds) -> Task<void> {
    for (int i = 0; i < rounds; ++i) {
      co_await Until(*sched, open);
      trace.push_back(name + std::to_string(i));
    }
  };
  Task<void> a = waiter("a", 2), b = waiter("b", 1);
  a.start();
  b.start();
  sched->tick();
  EXPECT_TRUE(trace.empty());
  open = true;
  sched->tick();  // a re-parks during this tick: judged on the next one
  EXPECT_EQ(trace, (std::vector<std::string>{"a0", "b0"}));
  sched->tick();
  EXPECT_EQ(trace, (std::vector<std::string>{"a0", "b0", "a1"}));
  EXPECT_TRUE(a.done() && b.done());
}

TEST_F(Fixture, WhenAllCompletesAfterEveryMemberInWakeOrder) {
  bool all_done = false;
  auto body = [&]() -> Task<void> {
    co_await when_all(step("a"), step("b"), step("c"));
    all_done = true;
  };  // named: a lambda coroutine must outlive its frame
  auto outer = body();
  outer.start();
  ASSERT_EQ(ids.size(), 3u);
  sched->wake(ids[2]);
  sched->wake(ids[0]);
  EXPECT_FALSE(all_done);
  sched->wake(ids[1]);
  EXPECT_TRUE(all_done);
  EXPECT_EQ(trace, (std::vector<std::string>{"a parked", "b parked", "c parked", "c woke", "a woke", "b woke"}));
}

TEST_F(Fixture, WhenAnyReturnsTheFirstAndCancelsTheRest) {
  size_t winner = 99;
  auto body = [&]() -> Task<void> { winner = co_await when_any(step("a"), step("b")); };  // named: a lambda coroutine must outlive its frame
  auto outer = body();
  outer.start();
  ASSERT_EQ(ids.size(), 2u);
  sched->wake(ids[1]);
  EXPECT_EQ(winner, 1u);
  EXPECT_EQ(sched->parked_count(), 0u);  // "a" was destroyed, its wait withdrawn
  sched->wake(ids[0]);
  EXPECT_EQ(trace, (std::vector<std::string>{"a parked", "b parked", "b woke"}));
}

TEST_F(Fixture, WhenAllRethrowsTheFirstFailureAndCancelsTheOthers) {
  std::string caught;
  auto body = [&]() -> Task<void> {
    try {
      co_await when_all(step("a"), thrower());
    } catch (const std::runtime_error& e) {
      caught = e.what();
    }
  };  // named: a lambda coroutine must outlive its frame
  auto outer = body();
  outer.start();
  sched->wake(ids.at(1));
  EXPECT_EQ(caught, "boom");
  EXPECT_EQ(sched->parked_count(), 0u);
  EXPECT_TRUE(outer.done());
}

}  // namespace
}  // namespace skyweave::agent
