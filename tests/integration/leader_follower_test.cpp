// The paper's leader-follower mission (scenarios/leader-follower.yaml) flown end to end, and its progressive-
// emulation variant (scenarios/leader-follower-bridge.yaml) with MAV 1 <-> MAV 2 over real loopback UDP, paced to
// real time: every follower keeps 10 m +- 2 m from its leader (p95, summary.json "follow"), and packets.csv marks
// the bridged packets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <asio.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_helpers.hpp"
#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/analysis/run_data.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/io/ncu_bridge.hpp"
#include "skyweave/io/pacer.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::testing {
namespace {

nlohmann::json summary_of(const std::string& dir) { return nlohmann::json::parse(read_file(dir + "/summary.json")); }

/// Every follower of the summary's "follow" section within 2 m of the 10 m gap at p95, over `min_samples`.
void expect_formation_kept(const nlohmann::json& summary, size_t min_samples) {
  ASSERT_TRUE(summary.contains("follow"));
  const auto& pairs = summary["follow"]["pairs"];
  ASSERT_EQ(pairs.size(), 4u);
  for (const auto& p : pairs) {
    SCOPED_TRACE("MAV " + std::to_string(p["follower"].get<int>()) + " behind MAV " + std::to_string(p["leader"].get<int>()));
    EXPECT_EQ(p["leader"].get<int>() + 1, p["follower"].get<int>());
    EXPECT_GE(p["samples"].get<size_t>(), min_samples);
    EXPECT_LE(p["p95_error_m"].get<double>(), 2.0);
    EXPECT_GE(p["p5_m"].get<double>(), 8.0);
    EXPECT_LE(p["p95_m"].get<double>(), 12.0);
    EXPECT_GT(p["min_m"].get<double>(), 5.0);  // never close to a collision
  }
  for (const auto& m : summary["mavs"]) EXPECT_EQ(m["outcome"], "completed") << "MAV " << m["id"];
}

TEST(LeaderFollowerScenario, FiveMavsKeepTenMetresOverTheSimulatedNetwork) {
  const std::string dir = run_scenario("scenarios/leader-follower.yaml", "leader-follower");
  const auto summary = summary_of(dir);
  // steady flight: the 187 m route at 2 m/s less 5 s of settling, at 10 Hz
  expect_formation_kept(summary, 800);
  const auto run = analysis::load_run(dir);
  for (MavId m = 2; m <= 5; ++m) {
    EXPECT_GT(first_event(run, m, "leader_landing"), first_event(run, 1, "route_end")) << "MAV " << m;
    EXPECT_GT(first_event(run, m, "leader_landing"), first_event(run, m - 1, "reached_altitude"));
  }
}

TEST(LeaderFollowerScenario, SameSeedSameOutputs) {
  // beacons, path tracking and the follow metrics use simulated time only: two runs agree byte for byte
  const std::vector<engine::Override> shorter{{"vehicles.0.params.route", "0,0;0,30;-20,30"}};
  const std::string a = run_scenario("scenarios/leader-follower.yaml", "lf-det-a", shorter);
  const std::string b = run_scenario("scenarios/leader-follower.yaml", "lf-det-b", shorter);
  for (const char* f : {"events.csv", "telemetry.csv", "packets.csv"}) {
    const std::string fa = read_file(a + "/" + f);
    EXPECT_FALSE(fa.empty()) << f;
    EXPECT_EQ(fa, read_file(b + "/" + f)) << f;
  }
  auto follow_a = summary_of(a)["follow"], follow_b = summary_of(b)["follow"];
  EXPECT_EQ(follow_a, follow_b);
}

TEST(LeaderFollowerScenario, FiveMavsKeepTenMetresOverTheBuiltInWifiModel) {
  // 802.11b with carrier sense: beacons of MAVs that started together must not collide every period
  const std::string dir = run_scenario("scenarios/leader-follower.yaml", "leader-follower-wifi", {{"network", "{model: wifi}"}});
  const auto summary = summary_of(dir);
  EXPECT_EQ(summary["network_model"], "wifi");
  expect_formation_kept(summary, 800);
}

// the bridge scenario shortened to a 24 m leg at 5 m (about 40 s of real time), on ports of this process
std::vector<engine::Override> short_bridged_run(uint16_t port1, uint16_t port2) {
  const std::string a = "127.0.0.1:" + std::to_string(port1), b = "127.0.0.1:" + std::to_string(port2);
  return {{"vehicles.0.params.route", "0,0;0,24"}, {"vehicles.0.params.hold_s", "3"},
          {"vehicles.0.params.altitude_m", "5"},   {"vehicles.1.params.altitude_m", "5"},
          {"vehicles.2.params.altitude_m", "5"},   {"vehicles.0.net.bridge", "udp:" + a},
          {"vehicles.0.net.peer", b},              {"vehicles.1.net.bridge", "udp:" + b},
          {"vehicles.1.net.peer", a}};
}

TEST(LeaderFollowerScenario, BridgedMavsOneAndTwoKeepTenMetresOverRealUdp) {
  // two ports the kernel had free just now
  asio::io_context io;
  auto probe = [&io] {
    return std::make_unique<asio::ip::udp::socket>(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  };
  auto a = probe(), b = probe();
  const uint16_t port1 = a->local_endpoint().port(), port2 = b->local_endpoint().port();
  a.reset();
  b.reset();
  const auto sc = engine::load_scenario(source_dir() + "/scenarios/leader-follower-bridge.yaml",
                                        short_bridged_run(port1, port2));
  agent::MissionRegistry missions;
  agent::register_builtin_missions(missions);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  engine::RunOptions o;
  o.out_dir = ::testing::TempDir() + "/skyweave-it-" + std::to_string(getpid()) + "/leader-follower-bridge";
  o.write_tlogs = false;
  std::filesystem::remove_all(o.out_dir);
  {
    engine::Simulation sim(sc, missions, networks, o);
    const auto bridges = io::attach_bridges(sim);
    ASSERT_EQ(bridges.size(), 2u);
    io::WallClockPacer pacer(1.0);  // as skyweave run --speed 1
    while (sim.step()) pacer.wait_until(sim.now());
    sim.finish(pacer.elapsed_s());
    EXPECT_GT(bridges[0]->counters().sent, 100u);
    EXPECT_GT(bridges[1]->counters().received, 100u);
    EXPECT_EQ(bridges[1]->counters().malformed, 0u);
  }
  const auto summary = summary_of(o.out_dir);
  expect_formation_kept(summary, 100);
  // packets.csv: MAV 1 <-> MAV 2 only over the bridge, everything else simulated
  const std::string csv = read_file(o.out_dir + "/packets.csv");
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_TRUE(line.ends_with(",lost_at,via")) << line;
  std::map<std::string, int> bridged, simulated;
  while (std::getline(lines, line)) {
    const auto cols = analysis::split_csv_line(line);
    ASSERT_EQ(cols.size(), 14u) << line;
    const std::string link = cols[1] + "->" + cols[2];
    (cols[13] == "bridge" ? bridged : simulated)[link] += cols[6] == "1" ? 1 : 0;
  }
  EXPECT_EQ(bridged.size(), 2u);
  EXPECT_GT(bridged["1->2"], 100);
  EXPECT_GT(bridged["2->1"], 100);
  EXPECT_EQ(simulated.count("1->2") + simulated.count("2->1"), 0u);
  EXPECT_GT(simulated["2->3"], 100);  // MAV 2 still reaches MAV 3 through the simulated network
  EXPECT_GT(simulated["1->3"], 100);
}

}  // namespace
}  // namespace skyweave::testing
