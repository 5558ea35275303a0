// The engine's side of progressive emulation (`net: {bridge: ...}`): which packets of a bridged MAV go to its
// port and which into the network model, what inject() delivers and how packets.csv marks bridged packets.
// The UDP socket itself is src/io/ncu_bridge.cpp's; here a fake port stands in for it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "skyweave/agent/agent.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/engine/simulation.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::engine {
namespace {

using ::testing::HasSubstr;

struct Sent {
  uint64_t id;
  MavId src, dst;
  std::string payload;
  SimTime tx_time;
};

class FakePort final : public PacketPort {
 public:
  void send(uint64_t id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) override {
    sent.push_back({id, src, dst, std::string(payload.begin(), payload.end()), tx_time});
  }
  std::vector<Sent> sent;
};

/// Everything each vehicle received, as "src:payload".
using Inbox = std::map<MavId, std::vector<std::string>>;

/// MAV 1 (bridged) broadcasts and sends to 2 (bridged), 3 (simulated) and 9 (not in the run); MAV 3 sends to 1.
class Talker final : public agent::Agent {
 public:
  explicit Talker(Inbox& inbox) : inbox_(inbox) {}
  void on_start(agent::AgentContext& ctx) override {
    if (ctx.id() == 1) {
      (void)ctx.ncu().broadcast(std::string_view("all"));
      (void)ctx.ncu().send(2, std::string_view("to2"));
      (void)ctx.ncu().send(3, std::string_view("to3"));
      (void)ctx.ncu().send(9, std::string_view("to9"));
    } else if (ctx.id() == 3) {
      (void)ctx.ncu().send(1, std::string_view("3to1"));
    }
  }
  void on_packet(agent::AgentContext& ctx, const agent::ReceivedPacket& p) override {
    inbox_[ctx.id()].push_back(std::to_string(p.src) + ":" + std::string(p.payload.begin(), p.payload.end()));
  }

 private:
  Inbox& inbox_;
};

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

constexpr const char* kScenario = R"(name: bridge-hooks
duration_s: 0.5
loop_rate_hz: 100
network: {model: range, range_m: 100}
vehicles:
  - id: 1
    mission: talker
    net: {bridge: udp:127.0.0.1:14601, peer: 127.0.0.1:14602}
  - id: 2
    north_m: 5
    mission: talker
    net: {bridge: "udp:127.0.0.1:14602", peer: "udp:127.0.0.1:14601"}
  - id: 3
    north_m: 10
    mission: talker
    net: simulated
)";

class BridgeHooks : public ::testing::Test {
 protected:
  void SetUp() override {
    net::register_builtin_network_models(networks_);
    missions_.add("talker", "test", [this](const agent::MissionSetup&) { return std::make_unique<Talker>(inbox_); });
    out_dir_ = ::testing::TempDir() + "/sw-bridge-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(out_dir_);
    RunOptions o;
    o.out_dir = out_dir_;
    o.write_tlogs = false;
    sim_ = std::make_unique<Simulation>(parse_scenario(kScenario, "bridge.yaml"), missions_, networks_, o);
    sim_->attach_bridge(1, &port1_);
    sim_->attach_bridge(2, &port2_);
  }

  Inbox inbox_;
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::string out_dir_;
  FakePort port1_, port2_;
  std::unique_ptr<Simulation> sim_;
};

TEST_F(BridgeHooks, LinksBetweenBridgedMavsAndOutsideGoToThePortTheRestStaysInTheModel) {
  while (sim_->step()) {
  }
  // to the port: the broadcast, the packet to bridged MAV 2 and the one to MAV 9 outside the run; not the one to 3
  ASSERT_EQ(port1_.sent.size(), 3u);
  EXPECT_EQ(port1_.sent[0].payload, "all");
  EXPECT_EQ(port1_.sent[0].dst, kBroadcastId);
  EXPECT_EQ(port1_.sent[1].payload, "to2");
  EXPECT_EQ(port1_.sent[2].payload, "to9");
  EXPECT_EQ(port1_.sent[2].dst, 9);
  EXPECT_EQ(port1_.sent[0].tx_time, SimTime() + Duration::ms(10));  // as for the model: send + one loop period
  EXPECT_TRUE(port2_.sent.empty());
  // the model: the broadcast reaches simulated MAV 3 but not bridged MAV 2 (that link is the real one)
  EXPECT_EQ(inbox_[3], (std::vector<std::string>{"1:all", "1:to3"}));
  EXPECT_TRUE(inbox_[2].empty());
  EXPECT_EQ(inbox_[1], (std::vector<std::string>{"3:3to1"}));  // simulated MAVs still reach a bridged one
}

TEST_F(BridgeHooks, InjectedPacketsAreDeliveredNowAndRecordedAsBridged) {
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(sim_->step());
  ASSERT_EQ(port1_.sent.size(), 3u);
  const Sent& all = port1_.sent[0];
  const std::vector<uint8_t> bytes(all.payload.begin(), all.payload.end());
  EXPECT_FALSE(sim_->inject(2, all.id, 1, 3, bytes, all.tx_time));  // addressed to another MAV: not delivered
  ASSERT_TRUE(sim_->inject(2, all.id, 1, kBroadcastId, bytes, all.tx_time));
  EXPECT_EQ(inbox_[2], (std::vector<std::string>{"1:all"}));
  ASSERT_TRUE(sim_->inject(2, 77, 40, 2, {'x'}, SimTime() + Duration::s(123)));  // a sender outside the run
  while (sim_->step()) {
  }
  sim_->finish(0.0);
  const auto rows = lines(out_dir_ + "/packets.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0], "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at,via");
  std::vector<std::string> bridged, simulated;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].ends_with(",bridge")) bridged.push_back(rows[i]);
    else if (rows[i].ends_with(",sim")) simulated.push_back(rows[i]);
    else ADD_FAILURE() << "row without via: " << rows[i];
  }
  ASSERT_EQ(bridged.size(), 3u);
  // the broadcast at MAV 2: its send-time distance (5 m), received in tick 3 (0.03 s)
  EXPECT_EQ(bridged[0], std::to_string(all.id) + ",1,2,3,0.010000,0.030000,1,5.000,,,,,,bridge");
  EXPECT_EQ(bridged[1], "77,40,2,1,123.000000,0.030000,1,,,,,,,bridge");  // no distance to a MAV outside the run
  // "to2" never arrived: lost, reason unknown, when the run ends
  EXPECT_EQ(bridged[2], std::to_string(port1_.sent[1].id) + ",1,2,3,0.010000,,0,5.000,,,,unknown,,bridge");
  for (const auto& r : simulated) EXPECT_EQ(r.find(",1,2,"), std::string::npos) << "a model record of 1 -> 2: " << r;
}

TEST(NcuPortConfig, ParsesAPortPerVehicle) {
  const auto sc = parse_scenario("name: x\nvehicles:\n  - id: 1\n  - id: 2\n    ncu_port: 14700\n", "x.yaml");
  EXPECT_FALSE(sc.vehicles[0].ncu_port.has_value());
  ASSERT_TRUE(sc.vehicles[1].ncu_port.has_value());
  EXPECT_EQ(*sc.vehicles[1].ncu_port, 14700);
  EXPECT_EQ(sc.vehicles[1].ncu_port_where, "x.yaml:5: field 'vehicles.1.ncu_port'");
  auto error = [](const std::string& entry) {
    try {
      (void)parse_scenario("name: x\nvehicles:\n  - " + entry + "\n", "x.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(error("{id: 1, ncu_port: 0}"), HasSubstr("field 'vehicles.0.ncu_port': value 0 is outside [1, 65535]"));
  EXPECT_THAT(error("{id: 1, ncu_port: high}"), HasSubstr("expected an integer"));
  EXPECT_THAT(error("{count: 2, ncu_port: 14700}"), HasSubstr("a port belongs to one vehicle"));
}

TEST(BridgeConfig, ParsesNetAndNamesTheFieldOnBadInput) {
  const auto sc = parse_scenario(kScenario, "b.yaml");
  ASSERT_TRUE(sc.vehicles[0].bridge.has_value());
  EXPECT_EQ(sc.vehicles[0].bridge->bind_host, "127.0.0.1");
  EXPECT_EQ(sc.vehicles[0].bridge->bind_port, 14601);
  EXPECT_EQ(sc.vehicles[1].bridge->peer_port, 14601);  // "udp:" before the peer is accepted too
  EXPECT_FALSE(sc.vehicles[2].bridge.has_value());
  auto error = [](const std::string& net) {
    try {
      (void)parse_scenario("name: x\nvehicles:\n  - id: 1\n    net: " + net + "\n", "x.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(error("real"), HasSubstr("x.yaml:4: field 'vehicles.0.net': expected 'simulated' or {bridge:"));
  EXPECT_THAT(error("{bridge: tcp:1.2.3.4:5, peer: 1.2.3.4:6}"), HasSubstr("is not udp:BIND_ADDR:PORT"));
  EXPECT_THAT(error("{bridge: udp:1.2.3.4:70000, peer: 1.2.3.4:6}"), HasSubstr("'udp:1.2.3.4:70000' is not udp:BIND_ADDR:PORT"));
  EXPECT_THAT(error("{bridge: udp:1.2.3.4:5}"), HasSubstr("needs both"));
  EXPECT_THAT(error("{bridge: udp:1.2.3.4:5, peer: nowhere}"), HasSubstr("field 'vehicles.0.net.peer'"));
  EXPECT_THAT(error("{bridge: udp:1.2.3.4:5, peer: 1.2.3.4:6, port: 3}"), HasSubstr("unknown field"));
  try {
    (void)parse_scenario("name: x\nvehicles:\n  - count: 2\n    net: {bridge: udp:1.2.3.4:5, peer: 1.2.3.4:6}\n", "x.yaml");
    ADD_FAILURE() << "a bridge shared by two vehicles was accepted";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("a bridge belongs to one vehicle"));
  }
}

}  // namespace
}  // namespace skyweave::engine
