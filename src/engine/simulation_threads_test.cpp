// The autopilot phase on several threads gives byte-identical outputs to one thread.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <vector>

#include "run_test_support.hpp"
#include "skyweave/engine/simulation.hpp"
#include "worker_pool.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace skyweave::engine {
namespace {

using testing_support::slurp;

constexpr int kMavs = 50;

std::string run(unsigned threads) {
  const testing_support::BuiltinRegistries reg;
  const auto sc = parse_scenario(
      "name: t\nseed: 3\nduration_s: 20\nnetwork: {model: range, range_m: 30}\nvehicles:\n"
      "  - count: " + std::to_string(kMavs) +
          "\n    spacing_north_m: 6\n    spacing_east_m: 6\n    columns: 10\n    mission: takeoff-loiter-land\n"
      "    params: {altitude_m: 4, east_m: 3, loiter_s: 5}\n",
      "t.yaml");
  RunOptions o;
  o.out_dir = ::testing::TempDir() + "/sw-threads-" + std::to_string(getpid()) + "-" + std::to_string(threads);
  std::filesystem::remove_all(o.out_dir);
  o.threads = threads;
  Simulation sim(sc, reg.missions, reg.networks, o);
  while (sim.step()) {
  }
  sim.finish(0.0);
  EXPECT_GT(sim.progress().packets_sent, 0u);
  return o.out_dir;
}

// 50 MAVs, every output file (each MAV's tlog among them) compared
TEST(SimulationThreads, TwoThreadsGiveTheSameBytesAsOne) {
  const std::string one = run(1), two = run(2), three = run(3);
  std::vector<std::string> files = {"events.csv", "telemetry.csv", "packets.csv", "traffic.csv", "summary.json"};
  for (int id = 1; id <= kMavs; ++id) files.push_back("mav-" + std::to_string(id) + ".tlog");
  size_t compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(one)) compared += entry.is_regular_file();
  EXPECT_EQ(compared, files.size()) << "a new output file: add it to the comparison";
  for (const std::string& f : files) {
    const std::string a = slurp(one + "/" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, slurp(two + "/" + f)) << f;
    EXPECT_EQ(a, slurp(three + "/" + f)) << f;
  }
}

// The stop-when-done check keeps a cursor over finished missions and reads the vehicles' armed flags from phase 3's
// copy: it must still end the run at the first tick after which every mission is finished and every MAV disarmed,
// here with missions finishing out of id order (MAV 1 loiters longest) beside a MAV without a mission.
TEST(SimulationThreads, StopsAtTheFirstTickAllMissionsAreDoneAndAllDisarmed) {
  const testing_support::BuiltinRegistries reg;
  const auto sc = parse_scenario(
      "name: t\nseed: 3\nduration_s: 120\nnetwork: {model: range, range_m: 30}\nvehicles:\n"
      "  - id: 1\n    mission: takeoff-loiter-land\n    params: {altitude_m: 3, east_m: 0, loiter_s: 6}\n"
      "  - id: 2\n    north_m: 6\n    mission: takeoff-loiter-land\n    params: {altitude_m: 3, east_m: 0, loiter_s: 1}\n"
      "  - id: 3\n    north_m: 12\n",
      "t.yaml");
  RunOptions o;
  o.out_dir = ::testing::TempDir() + "/sw-stop-" + std::to_string(getpid());
  std::filesystem::remove_all(o.out_dir);
  Simulation sim(sc, reg.missions, reg.networks, o);
  int ticks = 0;
  for (;;) {
    const Progress p = sim.progress();  // reads every host and flight controller afresh
    const bool done = p.agents_total == 2 && p.agents_finished == 2 && p.armed == 0;
    const bool stepped = sim.step();
    ASSERT_EQ(stepped, !done) << "at " << p.now.seconds() << " s";
    if (!stepped) break;
    ++ticks;
  }
  sim.finish(0.0);
  EXPECT_LT(sim.progress().now.seconds(), 100.0);  // ended by the missions, not the duration
  EXPECT_GT(ticks, 0);
}

TEST(WorkerPool, CoversEveryIndexExactlyOnce) {
  for (unsigned threads : {1u, 2u, 4u}) {
    WorkerPool pool(threads);
    for (size_t n : {0u, 1u, 3u, 100u}) {
      std::vector<int> hits(n, 0);
      for (int rep = 0; rep < 50; ++rep)
        pool.run(n, [&](size_t b, size_t e) {
          for (size_t i = b; i < e; ++i) ++hits[i];
        });
      for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i], 50) << "threads " << threads << " n " << n << " i " << i;
    }
  }
}

// back-to-back jobs of different sizes: a worker that wakes late must never run indices of a later job
TEST(WorkerPool, ManyJobsOfChangingSizeStayExact) {
  for (unsigned threads : {2u, 3u}) {
    WorkerPool pool(threads);
    std::vector<std::atomic<int>> hits(257);
    for (int rep = 0; rep < 3000; ++rep) {
      const size_t n = static_cast<size_t>(rep * 37 % 257);
      for (auto& h : hits) h.store(0);
      pool.run(n, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) hits[i].fetch_add(1);
      });
      for (size_t i = 0; i < hits.size(); ++i) ASSERT_EQ(hits[i].load(), i < n ? 1 : 0) << "rep " << rep << " i " << i;
    }
  }
}

// a worker that is not running (here: stuck in its first chunk) does not hold the caller up: the caller takes the
// rest of the worker's range
TEST(WorkerPool, CallerTakesTheRangeOfAStalledWorker) {
  WorkerPool pool(2);
  const auto caller = std::this_thread::get_id();
  std::vector<std::thread::id> by(400);
  std::atomic<bool> stalled{false};
  pool.run(by.size(), [&](size_t b, size_t e) {
    if (std::this_thread::get_id() != caller && !stalled.exchange(true))
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    for (size_t i = b; i < e; ++i) {
      by[i] = std::this_thread::get_id();
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // a job long enough for the worker to wake
    }
  });
  const auto mine = std::count(by.begin(), by.end(), caller);
  if (!stalled.load()) GTEST_SKIP() << "the worker never woke during the job";
  EXPECT_GT(mine, 300) << "the caller should have taken the stalled worker's remaining chunks";
  EXPECT_EQ(std::count(by.begin(), by.end(), std::thread::id()), 0);
}

// an exception on any thread (a failed tlog write in a worker) reaches the caller of run(), the lowest range's when
// several throw, after every range has ended; the pool keeps working afterwards
TEST(WorkerPool, AnExceptionOnAnyThreadReachesTheCaller) {
  for (unsigned threads : {1u, 2u, 3u}) {
    WorkerPool pool(threads);
    for (int rep = 0; rep < 200; ++rep) {
      std::vector<std::atomic<int>> hits(64);
      try {
        pool.run(hits.size(), [&](size_t b, size_t e) {
          for (size_t i = b; i < e; ++i) {
            hits[i].fetch_add(1);
            if (i == 40 || i == 50) throw std::runtime_error("index " + std::to_string(i));
          }
        });
        ADD_FAILURE() << "no exception, threads " << threads;
      } catch (const std::runtime_error& e) {
        ASSERT_EQ(std::string(e.what()), "index 40") << "threads " << threads << " rep " << rep;
      }
      for (size_t i = 0; i < hits.size(); ++i) ASSERT_LE(hits[i].load(), 1) << "index " << i << " ran twice";
      std::atomic<size_t> after{0};
      pool.run(100, [&](size_t b, size_t e) { after.fetch_add(e - b); });
      ASSERT_EQ(after.load(), 100u);
    }
  }
}

}  // namespace
}  // namespace skyweave::engine
