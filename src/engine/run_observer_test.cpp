// A run observer (run_observer.hpp) sees every MAV, event and packet of the run, only when it asks, and never
// changes what the run writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <unistd.h>

#include "skyweave/engine/run_observer.hpp"
#include "run_test_support.hpp"
#include "skyweave/engine/simulation.hpp"

namespace skyweave::engine {
namespace {

using testing_support::slurp;

/// Wants a snapshot every `every`-th time it is asked, and keeps them all.
class Keeper final : public RunObserver {
 public:
  explicit Keeper(int every) : every_(every) {}
  bool wants_snapshot() override { return ++asked_ % every_ == 0; }
  void publish(RunSnapshot& s) override { kept.push_back(std::exchange(s, RunSnapshot{})); }
  std::vector<RunSnapshot> kept;
  int asked_ = 0;

 private:
  int every_;
};

std::string fly(RunObserver* observer, const std::string& tag) {
  const testing_support::BuiltinRegistries reg;
  const auto sc = parse_scenario(
      "name: t\nseed: 5\nduration_s: 30\nloop_rate_hz: 100\nnetwork: {model: range, range_m: 30}\nvehicles:\n"
      "  - count: 4\n    spacing_north_m: 6\n    mission: takeoff-loiter-land\n"
      "    params: {altitude_m: 4, east_m: 3, loiter_s: 5}\n",
      "t.yaml");
  RunOptions o;
  o.out_dir = ::testing::TempDir() + "/sw-observer-" + std::to_string(getpid()) + "-" + tag;
  std::filesystem::remove_all(o.out_dir);
  o.write_tlogs = false;
  Simulation sim(sc, reg.missions, reg.networks, o);
  sim.set_observer(observer);
  while (sim.step()) {
  }
  sim.finish(0.0);
  return o.out_dir;
}

TEST(RunObserver, SeesEveryMavEventAndPacketWithoutChangingTheOutputs) {
  Keeper keeper(10);  // every 10th tick: 0.1 s of simulated time
  const std::string watched = fly(&keeper, "watched"), alone = fly(nullptr, "alone");
  for (const char* f : {"events.csv", "telemetry.csv", "packets.csv", "summary.json"})
    EXPECT_EQ(slurp(watched + "/" + f), slurp(alone + "/" + f)) << f;

  ASSERT_GT(keeper.kept.size(), 100u);
  EXPECT_EQ(keeper.kept.size(), static_cast<size_t>(keeper.asked_ / 10));
  size_t events = 0, packets = 0;
  bool flew = false;
  std::set<std::string> kinds;
  SimTime previous;
  for (const RunSnapshot& s : keeper.kept) {
    ASSERT_EQ(s.mavs.size(), 4u);
    EXPECT_EQ(s.mavs[0].id, 1u);
    EXPECT_EQ(s.mavs[3].id, 4u);
    EXPECT_GT(s.now, previous);
    previous = s.now;
    for (const auto& e : s.events) kinds.insert(e.kind);
    events += s.events.size();
    packets += s.packets.size();
    for (const auto& m : s.mavs) flew = flew || (m.airborne && m.alt_m > 3.0 && m.armed && m.battery_v > 0);
    EXPECT_EQ(s.events_left_out + s.packets_left_out, 0u);
  }
  EXPECT_TRUE(flew);
  // events.csv's rows (less its header) and packets.csv's rows reached the observer, bar the last tenth of a second
  const std::string ev = slurp(watched + "/events.csv"), pk = slurp(watched + "/packets.csv");
  const size_t ev_rows = std::count(ev.begin(), ev.end(), '\n') - 1, pk_rows = std::count(pk.begin(), pk.end(), '\n') - 1;
  EXPECT_LE(events, ev_rows);
  EXPECT_GE(events + 8, ev_rows);
  EXPECT_LE(packets, pk_rows);
  EXPECT_GT(packets, 0u);
  for (const char* k : {"ARM", "TAKEOFF", "LAND", "DISARM", "MISSION_END"}) EXPECT_TRUE(kinds.count(k)) << k;
}

TEST(RunObserver, AnObserverThatNeverAsksGetsNothing) {
  Keeper never(1 << 30);
  fly(&never, "never");
  EXPECT_TRUE(never.kept.empty());
  EXPECT_GT(never.asked_, 1000);
}

}  // namespace
}  // namespace skyweave::engine
