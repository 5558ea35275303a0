// The io side of external flight controllers: the checks a run gets before it starts (endpoints, pacing) and a
// Simulation whose vehicle's flight controller is a TCP peer played by the test (bytes both ways, FC_LINK events).
#include "skyweave/io/external_fc_links.hpp"

#include <gtest/gtest.h>

#include <asio.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "skyweave/agent/agent.hpp"
#include "skyweave/engine/external_fc.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;
using namespace std::chrono_literals;

const char* kMixed = R"(name: t
vehicles:
  - id: 1
  - id: 2
    fc: {connect: tcp:127.0.0.1:5770}
)";

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExternalFcChecks, EndpointErrorsNameFileLineAndField) {
  EXPECT_NO_THROW(check_external_fc_endpoints(engine::parse_scenario(kMixed, "s.yaml")));
  const auto bad = engine::parse_scenario("name: t\nvehicles:\n  - id: 1\n  - id: 2\n    fc: {connect: tcp:nowhere}\n", "s.yaml");
  const std::string e = error_of([&] { check_external_fc_endpoints(bad); });
  EXPECT_EQ(e.rfind("s.yaml:5: field 'vehicles.1.fc.connect': ", 0), 0u) << e;
  EXPECT_NE(e.find("expected tcp:HOST:PORT, udp:HOST:PORT, udpin:ADDR:PORT or serial:DEVICE:BAUD"), std::string::npos) << e;
}

TEST(ExternalFcChecks, AnExternalControllerPacesTheRunToRealTimeAndRefusesOtherSpeeds) {
  const auto builtin_only = engine::parse_scenario("name: t\nvehicles: [{id: 1}]\n", "s.yaml");
  EXPECT_EQ(run_speed(builtin_only, std::nullopt), 0.0);  // max, as always
  EXPECT_EQ(run_speed(builtin_only, 5.0), 5.0);
  const auto mixed = engine::parse_scenario(kMixed, "s.yaml");
  EXPECT_EQ(run_speed(mixed, std::nullopt), 1.0);  // implied
  EXPECT_EQ(run_speed(mixed, 1.0), 1.0);
  EXPECT_EQ(error_of([&] { (void)run_speed(mixed, 0.0); }),
            "--speed max: vehicle 2 has an external flight controller (tcp:127.0.0.1:5770), which flies in real time, "
            "so the run is paced to real time; drop --speed or give --speed 1");
  EXPECT_NE(error_of([&] { (void)run_speed(mixed, 2.0); }).find("--speed 2: vehicle 2"), std::string::npos);
}

/// The flight controller's end of the TCP link: accepts without blocking, sends frames, collects what arrives.
class FcPeer {
 public:
  FcPeer() : acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) { acceptor_.non_blocking(true); }
  uint16_t port() const { return acceptor_.local_endpoint().port(); }
  bool accept() {
    if (socket_) return true;
    asio::error_code ec;
    tcp::socket s(io_);
    acceptor_.accept(s, ec);
    if (ec) return false;
    s.non_blocking(true);
    socket_.emplace(std::move(s));
    return true;
  }
  void send(const std::vector<uint8_t>& bytes) { asio::write(*socket_, asio::buffer(bytes)); }
  /// Reads what arrived; returns the message ids of the complete frames among it.
  std::vector<uint32_t> received_msgids() {
    std::array<uint8_t, 4096> buf;
    for (;;) {
      asio::error_code ec;
      const size_t n = socket_->read_some(asio::buffer(buf), ec);
      if (ec) break;
      parser_.feed(std::span<const uint8_t>(buf.data(), n), [&](const mavlink::Frame& f) { msgids_.push_back(f.msgid); });
    }
    return msgids_;
  }
  void hang_up() { socket_.reset(); }

 private:
  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::optional<tcp::socket> socket_;
  mavlink::Parser parser_;
  std::vector<uint32_t> msgids_;
};

std::vector<uint8_t> autopilot_frames(uint8_t seq) {
  mavlink::Heartbeat h;
  h.type = mavlink::to_wire(mavlink::MavType::Quadrotor);
  h.autopilot = mavlink::to_wire(mavlink::MavAutopilot::Ardupilotmega);
  h.custom_mode = static_cast<uint32_t>(mavlink::CopterMode::Guided);
  auto bytes = mavlink::encode(h, mavlink::Header{1, 1, seq});
  mavlink::GlobalPositionInt g;
  g.lat = 430000000;
  g.lon = -780000000;
  g.alt = 180000;
  const auto pos = mavlink::encode(g, mavlink::Header{1, 1, static_cast<uint8_t>(seq + 1)});
  bytes.insert(bytes.end(), pos.begin(), pos.end());
  return bytes;
}

TEST(ExternalFcLinks, CarriesBytesBothWaysAndLogsConnectionAndLoss) {
  FcPeer peer;
  const auto sc = engine::parse_scenario("name: t\nduration_s: 30\nloop_rate_hz: 100\nhome: {lat_deg: 43, lon_deg: -78, alt_m: 180}\n"
                                         "vehicles:\n  - id: 1\n    fc: {connect: tcp:127.0.0.1:" +
                                             std::to_string(peer.port()) + "}\n",
                                         "s.yaml");
  agent::MissionRegistry missions;
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  engine::RunOptions o;
  o.out_dir = ::testing::TempDir() + "/sw-extfc-links-" + std::to_string(getpid());
  std::filesystem::remove_all(o.out_dir);
  {
    engine::Simulation sim(sc, missions, networks, o);
    ExternalFcLinks links(sim, ByteLink::Options{.retry = 10ms, .udp_silence = 3000ms, .max_queued_bytes = 1 << 20});
    sim.add_live_link(&links);
    // step (unpaced, with a short sleep per tick) until `done`, at most 2000 ticks
    auto run_until = [&](const std::function<bool()>& done) {
      for (int i = 0; i < 2000; ++i) {
        if (done()) return true;
        EXPECT_TRUE(sim.step());
        std::this_thread::sleep_for(1ms);
      }
      return false;
    };
    ASSERT_TRUE(run_until([&] { return peer.accept() && links.connected_count() == 1; }));
    peer.send(autopilot_frames(0));
    // the engine's stream requests reach the controller, and the controller's frames the engine
    ASSERT_TRUE(run_until([&] {
      const auto ids = peer.received_msgids();
      return std::count(ids.begin(), ids.end(), mavlink::RequestDataStream::kId) == 5 &&
             sim.external_flight_controllers()[0]->has_position();
    }));
    EXPECT_EQ(sim.external_flight_controllers()[0]->state().mode_name, "GUIDED");
    peer.hang_up();
    ASSERT_TRUE(run_until([&] { return links.connected_count() == 0; }));
    for (int i = 0; i < 10; ++i) sim.step();  // the next record phase writes the event
    sim.finish(0.0);
  }
  std::ifstream in(o.out_dir + "/events.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string events = ss.str();
  const auto up = events.find(",1,FC_LINK,connected to tcp:127.0.0.1:" + std::to_string(peer.port()));
  const auto lost = events.find(",1,FC_LINK,lost");
  EXPECT_NE(up, std::string::npos) << events;
  EXPECT_NE(lost, std::string::npos) << events;
  EXPECT_LT(up, lost);
  // it has a position from the start: the telemetry rows begin once the controller reported one
  std::ifstream tel(o.out_dir + "/telemetry.csv");
  std::string header, first;
  std::getline(tel, header);
  ASSERT_TRUE(std::getline(tel, first));
  EXPECT_NE(first.find(",1,43.00000000,-78.00000000,180.000,"), std::string::npos) << first;
  std::filesystem::remove_all(o.out_dir);
}

}  // namespace
}  // namespace skyweave::io
