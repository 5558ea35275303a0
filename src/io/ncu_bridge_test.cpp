// Bridged MAVs over real loopback UDP: packets leave in the NCU framing and come back in as deliveries,
// malformed datagrams are counted and dropped, and a port already taken is a clear ConfigError.
#include "skyweave/io/ncu_bridge.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <asio.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "skyweave/agent/agent.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/io/ncu_wire.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::io {
namespace {

using ::testing::HasSubstr;

/// MAV 1 sends "ping" to MAV 2 at start; every MAV keeps what it receives.
class Pinger final : public agent::Agent {
 public:
  explicit Pinger(std::vector<agent::ReceivedPacket>& got) : got_(got) {}
  void on_start(agent::AgentContext& ctx) override {
    if (ctx.id() == 1) (void)ctx.ncu().send(2, std::string_view("ping"));
  }
  void on_packet(agent::AgentContext&, const agent::ReceivedPacket& p) override { got_.push_back(p); }

 private:
  std::vector<agent::ReceivedPacket>& got_;
};

/// Two UDP ports the kernel had free just now (bound together to port 0, then closed), the same for the whole test.
const std::pair<uint16_t, uint16_t>& free_ports() {
  static const std::pair<uint16_t, uint16_t> ports = [] {
    asio::io_context io;
    asio::ip::udp::socket a(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    asio::ip::udp::socket b(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    return std::pair<uint16_t, uint16_t>(a.local_endpoint().port(), b.local_endpoint().port());
  }();
  return ports;
}
uint16_t port1() { return free_ports().first; }
uint16_t port2() { return free_ports().second; }

class NcuBridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    net::register_builtin_network_models(networks_);
    missions_.add("pinger", "test", [this](const agent::MissionSetup&) { return std::make_unique<Pinger>(got_); });
    out_dir_ = ::testing::TempDir() + "/sw-ncu-bridge-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(out_dir_);
  }

  std::string scenario() const {
    const std::string p1 = std::to_string(port1()), p2 = std::to_string(port2());
    return "name: b\nduration_s: 5\nloop_rate_hz: 100\nvehicles:\n"
           "  - id: 1\n    mission: pinger\n    net: {bridge: udp:127.0.0.1:" + p1 + ", peer: 127.0.0.1:" + p2 + "}\n"
           "  - id: 2\n    north_m: 5\n    mission: pinger\n    net: {bridge: udp:127.0.0.1:" + p2 +
           ", peer: 127.0.0.1:" + p1 + "}\n";
  }

  std::unique_ptr<engine::Simulation> make_sim() {
    engine::RunOptions o;
    o.out_dir = out_dir_;
    o.write_tlogs = false;
    return std::make_unique<engine::Simulation>(engine::parse_scenario(scenario(), "b.yaml"), missions_, networks_, o);
  }

  /// Steps until `done` or two wall seconds (the datagrams cross the loopback between ticks).
  template <class Pred>
  void step_until(engine::Simulation& sim, Pred done) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!done() && std::chrono::steady_clock::now() < give_up && sim.step())
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }

  std::vector<agent::ReceivedPacket> got_;
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::string out_dir_;
};

TEST_F(NcuBridgeTest, APacketCrossesRealUdpAndIsRecordedAsBridged) {
  auto sim = make_sim();
  auto bridges = attach_bridges(*sim);
  ASSERT_EQ(bridges.size(), 2u);
  EXPECT_EQ(bridges[0]->description(), "MAV 1: udp:127.0.0.1:" + std::to_string(port1()) +
                                            " -> 127.0.0.1:" + std::to_string(port2()));
  step_until(*sim, [&] { return !got_.empty(); });
  ASSERT_EQ(got_.size(), 1u);
  EXPECT_EQ(got_[0].src, 1);
  EXPECT_EQ(std::string(got_[0].payload.begin(), got_[0].payload.end()), "ping");
  EXPECT_EQ(got_[0].tx_time, SimTime() + Duration::ms(10));  // the header's send time
  EXPECT_EQ(got_[0].rx_time, sim->now());                    // taken in the current tick
  EXPECT_EQ(bridges[0]->counters().sent, 1u);
  EXPECT_EQ(bridges[1]->counters().received, 1u);
  sim->finish(0.0);
  std::ifstream csv(out_dir_ + "/packets.csv");
  std::string header, row, extra;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_TRUE(header.ends_with(",via"));
  EXPECT_THAT(row, ::testing::StartsWith("1,1,2,4,0.010000,"));
  EXPECT_TRUE(row.ends_with(",1,5.000,,,,,,bridge")) << row;
  EXPECT_FALSE(std::getline(csv, extra)) << "one packet, one row: " << extra;
}

TEST_F(NcuBridgeTest, MalformedAndMisaddressedDatagramsAreCountedNotDelivered) {
  auto sim = make_sim();
  auto bridges = attach_bridges(*sim);
  asio::io_context io;
  asio::ip::udp::socket raw(io, asio::ip::udp::endpoint(asio::ip::udp::v4(), 0));
  const asio::ip::udp::endpoint mav2(asio::ip::make_address("127.0.0.1"), port2());
  raw.send_to(asio::buffer(std::string("not an NCU datagram")), mav2);
  NcuHeader h;
  h.src = 7;
  h.dst = 3;  // another MAV
  h.packet_id = 5;
  const std::vector<uint8_t> payload{1, 2, 3};
  raw.send_to(asio::buffer(encode_ncu(h, payload)), mav2);
  h.dst = 2;
  raw.send_to(asio::buffer(encode_ncu(h, payload)), mav2);
  step_until(*sim, [&] { return got_.size() >= 2; });  // MAV 1's ping and the good one from MAV 7
  ASSERT_EQ(got_.size(), 2u);
  EXPECT_EQ(bridges[1]->counters().malformed, 1u);
  EXPECT_EQ(bridges[1]->counters().not_for_us, 1u);
  EXPECT_EQ(bridges[1]->counters().received, 2u);
  const bool from7 = got_[0].src == 7 || got_[1].src == 7;
  EXPECT_TRUE(from7);
}

TEST_F(NcuBridgeTest, APortAlreadyTakenNamesTheScenarioField) {
  auto sim = make_sim();
  asio::io_context io;
  asio::ip::udp::socket squatter(
      io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), port1()));
  try {
    (void)attach_bridges(*sim);
    FAIL() << "bound a port that is taken";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("b.yaml:7: field 'vehicles.0.net': cannot bind udp:127.0.0.1:"));
  }
}

TEST_F(NcuBridgeTest, SocketCheckBindsEverythingAtOnceAndLetsGoAgain) {
  const auto sc = engine::parse_scenario(scenario(), "b.yaml");
  check_network_sockets(sc);
  check_network_sockets(sc);  // the first check closed its sockets again
  const std::string p1 = std::to_string(port1());
  const auto clash = engine::parse_scenario(scenario(), "b.yaml", {{"vehicles.1.net.bridge", "udp:127.0.0.1:" + p1}});
  try {
    check_network_sockets(clash);
    FAIL() << "two bridges on one port passed";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("field 'vehicles.1.net': cannot bind udp:127.0.0.1:" + p1));
  }
}

}  // namespace
}  // namespace skyweave::io
