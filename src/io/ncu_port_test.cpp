// A MAV's NCU port for an external agent over loopback UDP: the agent's packets enter the network as the MAV's,
// deliveries to the MAV go back to the agent, and datagrams speaking for another MAV or malformed are dropped.
#include "skyweave/io/ncu_port.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <asio.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "skyweave/agent/agent.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/io/ncu_wire.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::io {
namespace {

using asio::ip::udp;

/// MAV 1 answers every packet with "pong" to its sender and keeps what it got.
class Ponger final : public agent::Agent {
 public:
  explicit Ponger(std::vector<std::string>& got) : got_(got) {}
  void on_packet(agent::AgentContext& ctx, const agent::ReceivedPacket& p) override {
    got_.push_back(std::to_string(p.src) + ":" + std::string(p.payload.begin(), p.payload.end()));
    (void)ctx.ncu().send(p.src, std::string_view("pong"));
  }

 private:
  std::vector<std::string>& got_;
};

class NcuPortTest : public ::testing::Test {
 protected:
  void SetUp() override {
    net::register_builtin_network_models(networks_);
    missions_.add("ponger", "test", [this](const agent::MissionSetup&) { return std::make_unique<Ponger>(got_); });
    out_dir_ = ::testing::TempDir() + "/sw-ncu-port-" + std::to_string(getpid());
    std::filesystem::remove_all(out_dir_);
    {  // a port the kernel had free just now
      asio::io_context io;
      udp::socket probe(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
      port_ = probe.local_endpoint().port();
    }
    engine::RunOptions o;
    o.out_dir = out_dir_;
    o.write_tlogs = false;
    sim_ = std::make_unique<engine::Simulation>(
        engine::parse_scenario("name: p\nduration_s: 5\nloop_rate_hz: 100\nvehicles:\n  - id: 1\n    mission: ponger\n"
                               "  - id: 2\n    north_m: 5\n    ncu_port: " + std::to_string(port_) + "\n",
                               "p.yaml"),
        missions_, networks_, o);
  }

  std::vector<uint8_t> datagram(MavId src, MavId dst, const std::string& text, uint64_t id = 1) {
    NcuHeader h;
    h.src = src;
    h.dst = dst;
    h.packet_id = id;
    return encode_ncu(h, std::vector<uint8_t>(text.begin(), text.end()));
  }

  template <class Pred>
  void step_until(Pred done) {
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!done() && std::chrono::steady_clock::now() < give_up && sim_->step())
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  }

  std::vector<std::string> got_;
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::string out_dir_;
  uint16_t port_ = 0;
  std::unique_ptr<engine::Simulation> sim_;
};

TEST_F(NcuPortTest, AgentPacketsEnterTheNetworkAndDeliveriesComeBack) {
  auto ports = attach_ncu_ports(*sim_);
  ASSERT_EQ(ports.size(), 1u);
  EXPECT_EQ(ports[0]->description(), "MAV 2: udp:127.0.0.1:" + std::to_string(port_));
  asio::io_context io;
  udp::socket agent(io, udp::endpoint(udp::v4(), 0));
  agent.non_blocking(true);
  const udp::endpoint to(asio::ip::make_address("127.0.0.1"), port_);
  agent.send_to(asio::buffer(std::string("garbage")), to);
  agent.send_to(asio::buffer(datagram(3, 1, "not mine")), to);  // speaks for MAV 3 on MAV 2's port
  agent.send_to(asio::buffer(datagram(2, 1, "ping")), to);
  std::vector<uint8_t> buf(70000);
  std::optional<NcuDatagram> reply;
  step_until([&] {
    asio::error_code ec;
    const size_t n = agent.receive(asio::buffer(buf), 0, ec);
    if (!ec) reply = std::get<NcuDatagram>(decode_ncu(std::span<const uint8_t>(buf.data(), n)));
    return reply.has_value();
  });
  EXPECT_EQ(got_, (std::vector<std::string>{"2:ping"}));  // only the good one, through the range model
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->header.src, 1);
  EXPECT_EQ(reply->header.dst, 2);
  EXPECT_EQ(std::string(reply->payload.begin(), reply->payload.end()), "pong");
  const auto& c = ports[0]->counters();
  EXPECT_EQ(c.sent_in, 1u);
  EXPECT_EQ(c.delivered_out, 1u);
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.wrong_source, 1u);
}

TEST_F(NcuPortTest, DeliveriesBeforeTheAgentSpokeAreCountedAsUndeliverable) {
  auto ports = attach_ncu_ports(*sim_);
  ports[0]->send(9, 1, 2, std::vector<uint8_t>{1, 2}, SimTime());
  EXPECT_EQ(ports[0]->counters().undeliverable, 1u);
  EXPECT_EQ(ports[0]->counters().delivered_out, 0u);
}

}  // namespace
}  // namespace skyweave::io
