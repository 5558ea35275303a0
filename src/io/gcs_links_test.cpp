// Ground-station links over loopback: real TCP/UDP sockets on 127.0.0.1, a simulation the test steps itself, and
// clients that speak only MAVLink v2 (as QGroundControl or pymavlink would). Every wait is bounded in both
// simulated and wall time, so a broken link fails the test instead of hanging it.
#include "skyweave/io/gcs_links.hpp"

#include <gtest/gtest.h>

#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <random>
#include <thread>
#include <sys/socket.h>
#include <unistd.h>

#include "skyweave/agent/builtin_missions.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;
using asio::ip::udp;
using mavlink::MavCmd;
using mavlink::MavResult;
using mavlink::to_wire;

constexpr auto kWallLimit = std::chrono::seconds(20);  // far beyond what loopback needs; only a hang reaches it
constexpr auto kDrainTime = std::chrono::milliseconds(500);  // for bytes still in the kernel after the last step

/// A port nobody listens on right now (the kernel's pick for port 0). Another process may take it before we bind;
/// callers retry with a fresh one when the bind fails.
int probe_free_tcp_port() {
  asio::io_context io;
  tcp::acceptor a(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return a.local_endpoint().port();
}

/// A simulation of `vehicles` MAVs (ids first_id, first_id + 1, ...) on the ground (no mission, no time limit) with
/// ground-station links opened; the first MAV's TCP port is one the kernel had free.
class Rig {
 public:
  /// With `signing`, the scenario has a signing key and those link kinds require it.
  explicit Rig(int vehicles, std::optional<std::string> udp_target = std::nullopt, bool tcp = true,
               std::optional<SigningLinks> signing = std::nullopt, MavId first_id = 1) {
    agent::register_builtin_missions(missions_);
    net::register_builtin_network_models(networks_);
    const auto scenario = engine::parse_scenario(
        "name: gcs-test\nseed: 1\nduration_s: none\nnetwork: {model: range, range_m: 100}\n" +
            (signing ? "signing_key: " + std::string(64, 'a') + "\n" : std::string()) + "vehicles:\n  - count: " +
            std::to_string(vehicles) + "\n    id: " + std::to_string(first_id) + "\n    spacing_north_m: 9\n",
        "gcs-test.yaml");
    engine::RunOptions run;
    run.out_dir = ::testing::TempDir() + "/sw-gcs-" + std::to_string(getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name();
    run.write_tlogs = false;
    std::filesystem::remove_all(run.out_dir);
    sim_ = std::make_unique<engine::Simulation>(scenario, missions_, networks_, run);
    GcsOptions o;
    o.udp_target = std::move(udp_target);
    if (signing) o.signing = *signing;
    o.tcp_base_port = 0;
    std::string last_error = "no port probed";
    for (int attempt = 0; tcp && attempt < 20 && !links_; ++attempt) {
      o.tcp_base_port = probe_free_tcp_port() - 10 * (first_id - 1);  // MAV first_id on the free port
      if (o.tcp_base_port <= 0 || o.tcp_base_port + 10 * (first_id - 1 + vehicles - 1) > 65535) continue;
      try {
        links_ = std::make_unique<GcsLinks>(*sim_, o);
      } catch (const ConfigError& e) {  // the port (or base + 10 for MAV 2) was taken meanwhile: try another
        last_error = e.what();
      }
    }
    try {
      if (!tcp) links_ = std::make_unique<GcsLinks>(*sim_, o);
    } catch (const ConfigError&) {  // the destructor does not run for a constructor that throws
      sim_.reset();
      std::filesystem::remove_all(run.out_dir);
      throw;
    }
    if (!links_) throw std::runtime_error("no free loopback TCP port found: " + last_error);
    sim_->add_live_link(links_.get());
  }
  ~Rig() {
    const std::string dir = sim_->out_dir();
    links_.reset();
    sim_.reset();
    std::filesystem::remove_all(dir);
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;

  GcsLinks& links() { return *links_; }
  engine::Simulation& sim() { return *sim_; }

  /// Steps the simulation (at most `sim_limit` of simulated time) and calls `poll` after every step until `done`;
  /// past the simulated limit it keeps polling for bytes still in flight until the wall-clock limit. True if done.
  bool run_until(const std::function<bool()>& done, Duration sim_limit, const std::function<void()>& poll) {
    const SimTime end = sim_->now() + sim_limit;
    const auto wall_end = std::chrono::steady_clock::now() + kWallLimit;
    std::optional<std::chrono::steady_clock::time_point> drain_end;  // set once the simulated limit is reached
    while (!done()) {
      const auto wall_now = std::chrono::steady_clock::now();
      if (wall_now > wall_end || (drain_end && wall_now > *drain_end)) return false;
      if (sim_->now() < end) {
        sim_->step();
      } else {
        if (!drain_end) drain_end = wall_now + kDrainTime;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      poll();
    }
    return true;
  }
  /// Steps the simulation for `d` of simulated time, polling after every step.
  void run_for(Duration d, const std::function<void()>& poll) {
    const SimTime end = sim_->now() + d;
    while (sim_->now() < end) {
      sim_->step();
      poll();
    }
  }

 private:
  agent::MissionRegistry missions_;
  net::NetworkRegistry networks_;
  std::unique_ptr<engine::Simulation> sim_;
  std::unique_ptr<GcsLinks> links_;
};

/// What a ground station sees of its link: every frame received, decoded by the real parser.
struct Inbox {
  mavlink::Parser parser;
  std::vector<mavlink::Frame> frames;

  void feed(std::span<const uint8_t> bytes) {
    parser.feed(bytes, [&](const mavlink::Frame& f) { frames.push_back(f); });
  }
  template <class M>
  std::vector<M> all() const {
    std::vector<M> out;
    for (const auto& f : frames)
      if (auto m = mavlink::decode<M>(f)) out.push_back(*m);
    return out;
  }
  template <class M>
  size_t count() const {
    return all<M>().size();
  }
  /// COMMAND_ACKs for `command`.
  std::vector<mavlink::CommandAck> acks_for(MavCmd command) const {
    std::vector<mavlink::CommandAck> out;
    for (const auto& a : all<mavlink::CommandAck>())
      if (a.command == to_wire(command)) out.push_back(a);
    return out;
  }
};

/// A TCP ground station (sysid, MAV_COMP_ID_MISSIONPLANNER) connected to one vehicle's port.
class TcpGcs {
 public:
  /// `receive_buffer_bytes` > 0 shrinks the kernel's receive buffer (set before connecting, so the window follows).
  TcpGcs(int port, uint8_t sysid, int receive_buffer_bytes = 0) : socket_(io_), sysid_(sysid) {
    socket_.open(tcp::v4());
    if (receive_buffer_bytes > 0) socket_.set_option(asio::socket_base::receive_buffer_size(receive_buffer_bytes));
    socket_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<uint16_t>(port)));
    socket_.non_blocking(true);
  }
  /// Reads whatever has arrived (never blocks).
  void poll() {
    std::array<uint8_t, 4096> buf{};
    for (;;) {
      asio::error_code ec;
      const size_t n = socket_.read_some(asio::buffer(buf), ec);
      if (ec == asio::error::would_block) return;
      if (ec || n == 0) {
        eof_ = true;
        return;
      }
      inbox.feed(std::span<const uint8_t>(buf.data(), n));
    }
  }
  void send_bytes(std::span<const uint8_t> bytes) {
    socket_.non_blocking(false);
    asio::write(socket_, asio::buffer(bytes.data(), bytes.size()));
    socket_.non_blocking(true);
  }
  template <class M>
  void send(const M& msg) {
    send_bytes(mavlink::encode(msg, mavlink::Header{sysid_, to_wire(mavlink::MavComponent::MissionPlanner), seq_++}));
  }
  /// Drops the connection abruptly (RST, as a killed ground station would).
  void abort() {
    socket_.set_option(asio::socket_base::linger(true, 0));
    socket_.close();
  }
  /// Closes the connection in order (FIN, as a ground station that quits does); the vehicle keeps writing to it
  /// until it notices.
  void close() { socket_.close(); }
  uint8_t sysid() const { return sysid_; }
  bool eof() const { return eof_; }
  Inbox inbox;

 private:
  asio::io_context io_;
  tcp::socket socket_;
  uint8_t sysid_;
  uint8_t seq_ = 0;
  bool eof_ = false;
};

mavlink::CommandLong command(MavCmd cmd, uint8_t target_sysid, float param1 = 0, float param2 = 0) {
  mavlink::CommandLong c{};
  c.target_system = target_sysid;
  c.target_component = to_wire(mavlink::MavComponent::Autopilot1);
  c.command = to_wire(cmd);
  c.param1 = param1;
  c.param2 = param2;
  return c;
}

/// SET_MESSAGE_INTERVAL for GLOBAL_POSITION_INT: -1 us stops it (MAVLink spec), so it tells the links apart.
mavlink::CommandLong stop_position_stream(uint8_t target_sysid) {
  return command(MavCmd::SetMessageInterval, target_sysid, static_cast<float>(mavlink::GlobalPositionInt::kId), -1.0f);
}

TEST(GcsLinks, TcpClientReceivesEachVehiclesHeartbeatOnItsPort) {
  Rig rig(2);
  const int port1 = rig.links().tcp_port_of(1);
  EXPECT_EQ(rig.links().tcp_port_of(2), port1 + 10);  // ArduPilot SITL's layout: base + 10 * (id - 1)
  EXPECT_EQ(rig.links().tcp_port_of(3), 0);
  TcpGcs to1(port1, 255), to2(port1 + 10, 255);
  const auto poll = [&] {
    to1.poll();
    to2.poll();
  };
  ASSERT_TRUE(rig.run_until([&] { return to1.inbox.count<mavlink::Heartbeat>() && to2.inbox.count<mavlink::Heartbeat>(); },
                            Duration::s(3), poll));
  EXPECT_EQ(rig.links().client_count(), 2u);
  for (auto* gcs : {&to1, &to2}) {
    for (const auto& f : gcs->inbox.frames) {
      EXPECT_EQ(f.sysid, gcs == &to1 ? 1 : 2) << "frame " << f.msgid;  // each port carries its own vehicle only
      EXPECT_EQ(f.compid, to_wire(mavlink::MavComponent::Autopilot1));
    }
    const auto hb = gcs->inbox.all<mavlink::Heartbeat>().front();
    EXPECT_EQ(hb.type, to_wire(mavlink::MavType::Quadrotor));
    EXPECT_EQ(hb.autopilot, to_wire(mavlink::MavAutopilot::Ardupilotmega));
    EXPECT_FALSE(mavlink::has_flag(hb.base_mode, mavlink::MavModeFlag::SafetyArmed));  // waits on the ground
  }
}

// Ids above 255 (issue 12, item 3): MAV 300's port carries MAV 300 alone, as MAVLink system 1 + 299 mod 255 = 45,
// and it answers commands addressed to that system id.
TEST(GcsLinks, AMavAboveId255IsItsOwnEightBitSystemOnItsPort) {
  Rig rig(2, std::nullopt, true, std::nullopt, 299);
  const int port = rig.links().tcp_port_of(300);
  ASSERT_GT(port, 0);
  EXPECT_EQ(port, rig.links().tcp_port_of(299) + 10);
  EXPECT_EQ(mavlink_sysid_of(299), 44);
  TcpGcs gcs(port, 255);
  const auto poll = [&] { gcs.poll(); };
  ASSERT_TRUE(rig.run_until([&] { return gcs.inbox.count<mavlink::Heartbeat>() > 0; }, Duration::s(3), poll));
  for (const auto& f : gcs.inbox.frames) EXPECT_EQ(f.sysid, 45) << "frame " << f.msgid;
  gcs.send(command(MavCmd::RequestMessage, 45, static_cast<float>(mavlink::AutopilotVersion::kId)));
  ASSERT_TRUE(rig.run_until([&] { return !gcs.inbox.acks_for(MavCmd::RequestMessage).empty(); }, Duration::s(2), poll));
  EXPECT_EQ(gcs.inbox.acks_for(MavCmd::RequestMessage).front().result, to_wire(MavResult::Accepted));
  EXPECT_TRUE(rig.links().not_on_udp().empty());  // no UDP link asked for
}

TEST(GcsLinks, TwoClientsBothGetTelemetryAndEachGetsItsOwnAcks) {
  Rig rig(1);
  const int port = rig.links().tcp_port_of(1);
  TcpGcs a(port, 255), b(port, 254);
  const auto poll = [&] {
    a.poll();
    b.poll();
  };
  ASSERT_TRUE(rig.run_until([&] { return a.inbox.count<mavlink::GlobalPositionInt>() && b.inbox.count<mavlink::GlobalPositionInt>(); },
                            Duration::s(3), poll));
  EXPECT_EQ(rig.links().client_count(), 2u);

  // A stops its position stream: the ACK comes back to A alone, and only A's link goes quiet
  a.send(stop_position_stream(1));
  ASSERT_TRUE(rig.run_until([&] { return !a.inbox.acks_for(MavCmd::SetMessageInterval).empty(); }, Duration::s(2), poll));
  const auto ack = a.inbox.acks_for(MavCmd::SetMessageInterval).front();
  EXPECT_EQ(ack.result, to_wire(MavResult::Accepted));
  EXPECT_EQ(ack.target_system, a.sysid());
  EXPECT_EQ(ack.target_component, to_wire(mavlink::MavComponent::MissionPlanner));
  rig.run_for(Duration::ms(200), poll);  // anything already queued drains
  const size_t a_before = a.inbox.count<mavlink::GlobalPositionInt>(), b_before = b.inbox.count<mavlink::GlobalPositionInt>();
  rig.run_for(Duration::s(2), poll);
  EXPECT_EQ(a.inbox.count<mavlink::GlobalPositionInt>(), a_before);
  EXPECT_GE(b.inbox.count<mavlink::GlobalPositionInt>(), b_before + 15);  // 10 Hz default profile for 2 s

  // B commands too: its ACK goes to B, and A never sees it
  b.send(command(MavCmd::RequestMessage, 1, static_cast<float>(mavlink::AutopilotVersion::kId)));
  ASSERT_TRUE(rig.run_until([&] { return !b.inbox.acks_for(MavCmd::RequestMessage).empty() && b.inbox.count<mavlink::AutopilotVersion>(); },
                            Duration::s(2), poll));
  EXPECT_EQ(b.inbox.acks_for(MavCmd::RequestMessage).front().result, to_wire(MavResult::Accepted));
  EXPECT_EQ(b.inbox.acks_for(MavCmd::RequestMessage).front().target_system, b.sysid());
  EXPECT_TRUE(b.inbox.acks_for(MavCmd::SetMessageInterval).empty());
  rig.run_for(Duration::ms(200), poll);
  EXPECT_TRUE(a.inbox.acks_for(MavCmd::RequestMessage).empty());
  EXPECT_EQ(a.inbox.count<mavlink::AutopilotVersion>(), 0u);
}

TEST(GcsLinks, ClientLeavingMidStreamLeavesTheOtherWorking) {
  Rig rig(1);
  const int port = rig.links().tcp_port_of(1);
  auto killed = std::make_unique<TcpGcs>(port, 255);
  auto quitting = std::make_unique<TcpGcs>(port, 252);
  TcpGcs staying(port, 254);
  const auto poll = [&] {
    if (killed) killed->poll();
    if (quitting) quitting->poll();
    staying.poll();
  };
  ASSERT_TRUE(rig.run_until([&] { return killed->inbox.count<mavlink::Heartbeat>() && staying.inbox.count<mavlink::Heartbeat>(); },
                            Duration::s(3), poll));
  ASSERT_EQ(rig.links().client_count(), 3u);
  // one ground station dies half-way through a command, another quits, while telemetry streams to both
  const auto half = mavlink::encode(command(MavCmd::RequestMessage, 1, static_cast<float>(mavlink::AutopilotVersion::kId)),
                                    mavlink::Header{255, 190, 0});
  killed->send_bytes(std::span<const uint8_t>(half.data(), half.size() / 2));
  killed->abort();
  killed.reset();
  quitting->close();
  quitting.reset();
  ASSERT_TRUE(rig.run_until([&] { return rig.links().client_count() == 1; }, Duration::s(2), poll));

  const size_t heartbeats = staying.inbox.count<mavlink::Heartbeat>();
  staying.send(command(MavCmd::RequestMessage, 1, static_cast<float>(mavlink::AutopilotVersion::kId)));
  ASSERT_TRUE(rig.run_until([&] { return !staying.inbox.acks_for(MavCmd::RequestMessage).empty(); }, Duration::s(2), poll));
  EXPECT_EQ(staying.inbox.acks_for(MavCmd::RequestMessage).front().result, to_wire(MavResult::Accepted));
  rig.run_for(Duration::s(3), poll);
  EXPECT_GE(staying.inbox.count<mavlink::Heartbeat>(), heartbeats + 2);
  EXPECT_FALSE(staying.eof());

  // and the port still takes new clients
  TcpGcs late(port, 253);
  ASSERT_TRUE(rig.run_until([&] { return late.inbox.count<mavlink::Heartbeat>() > 0; }, Duration::s(3), [&] {
    poll();
    late.poll();
  }));
  EXPECT_EQ(rig.links().client_count(), 2u);
}

/// REQUEST_DATA_STREAM for every stream as fast as the vehicle can send: a frozen ground station's last request.
mavlink::RequestDataStream every_stream_at_400_hz() {
  mavlink::RequestDataStream all{};
  all.target_system = 1;
  all.target_component = to_wire(mavlink::MavComponent::Autopilot1);
  all.req_stream_id = to_wire(mavlink::MavDataStream::All);
  all.req_message_rate = 400;
  all.start_stop = 1;
  return all;
}

TEST(GcsLinks, AClientThatStopsReadingStallsNeitherTheSimulationNorTheOthers) {
  Rig rig(1);
  const int port = rig.links().tcp_port_of(1);
  TcpGcs stuck(port, 250, 4096), staying(port, 254);
  ASSERT_TRUE(rig.run_until([&] { return staying.inbox.count<mavlink::Heartbeat>() > 0 && rig.links().client_count() == 2; },
                            Duration::s(3), [&] { staying.poll(); }));
  // the stuck client asks for every stream as fast as the vehicle can send, then never reads again (a frozen GCS)
  stuck.send(every_stream_at_400_hz());

  // watchdog: if the simulation blocks on the stuck socket, drain that socket from here so the test ends (and fails)
  std::atomic<bool> finished{false}, rescued{false};
  std::thread watchdog([&] {
    const auto deadline = std::chrono::steady_clock::now() + kWallLimit;
    while (!finished && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    while (!finished) {
      rescued = true;
      stuck.poll();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const size_t heartbeats = staying.inbox.count<mavlink::Heartbeat>();
  rig.run_for(Duration::s(30), [&] { staying.poll(); });  // megabytes for the stuck client, far beyond its buffers
  finished = true;
  watchdog.join();
  EXPECT_FALSE(rescued) << "the simulation blocked writing to a ground station that does not read";
  EXPECT_GE(staying.inbox.count<mavlink::Heartbeat>(), heartbeats + 25);
  // the other client's stream is whole: every frame parsed, none torn by the stuck one's backlog
  EXPECT_EQ(staying.inbox.parser.stats().crc_errors, 0u);
  EXPECT_EQ(staying.inbox.parser.stats().bytes_dropped, 0u);
  // the stuck client wakes up: it is still connected, and what was dropped for it was dropped as whole frames
  rig.run_for(Duration::s(1), [&] { stuck.poll(); });
  EXPECT_GT(stuck.inbox.count<mavlink::Heartbeat>(), 0u);
  EXPECT_EQ(stuck.inbox.parser.stats().crc_errors, 0u);
  EXPECT_EQ(stuck.inbox.parser.stats().bytes_dropped, 0u);
  EXPECT_FALSE(stuck.eof());
  EXPECT_EQ(rig.links().client_count(), 2u);
}

// A frozen ground station costs bounded memory: its oldest frames are dropped (counted), and after 60 s of simulated
// time without taking a byte it is disconnected; the other client and the port are unaffected.
TEST(GcsLinks, AClientStuckForAMinuteIsDisconnectedAndItsDropsCounted) {
  Rig rig(1);
  const int port = rig.links().tcp_port_of(1);
  TcpGcs stuck(port, 250, 4096), staying(port, 254);
  ASSERT_TRUE(rig.run_until([&] { return staying.inbox.count<mavlink::Heartbeat>() > 0 && rig.links().client_count() == 2; },
                            Duration::s(3), [&] { staying.poll(); }));
  stuck.send(every_stream_at_400_hz());
  // the kernel's socket buffers take bytes for a few seconds (the vehicle fixes its send buffer, so how much they
  // take does not follow the machine's load); from then on the client takes nothing
  rig.run_for(Duration::s(60), [&] { staying.poll(); });
  EXPECT_GT(rig.links().dropped_frames(), 0u);
  EXPECT_EQ(rig.links().client_count(), 2u);  // not yet: the limit is 60 s without a byte taken
  // disconnected 60 s after the kernel's buffers filled, i.e. well within 60 s + 20 s of the request
  ASSERT_TRUE(rig.run_until([&] { return rig.links().client_count() == 1; }, Duration::s(20), [&] { staying.poll(); }));
  const size_t heartbeats = staying.inbox.count<mavlink::Heartbeat>();
  rig.run_for(Duration::s(3), [&] { staying.poll(); });
  EXPECT_GE(staying.inbox.count<mavlink::Heartbeat>(), heartbeats + 2);
  EXPECT_EQ(staying.inbox.parser.stats().crc_errors, 0u);
}

/// Random bytes, v2 magics with absurd lengths, truncated frames and frames with a broken CRC.
std::vector<uint8_t> garbage(std::mt19937& gen) {
  std::vector<uint8_t> out;
  std::uniform_int_distribution<int> byte(0, 255);
  for (int i = 0; i < 3000; ++i) out.push_back(static_cast<uint8_t>(byte(gen)));
  for (int i = 0; i < 20; ++i) {
    const auto frame = mavlink::encode(command(MavCmd::ComponentArmDisarm, 1, 1.0f), mavlink::Header{255, 190, 0});
    std::vector<uint8_t> cut(frame.begin(), frame.begin() + 1 + static_cast<long>(gen() % (frame.size() - 1)));
    out.insert(out.end(), cut.begin(), cut.end());
    std::vector<uint8_t> bad_crc = frame;
    bad_crc.back() ^= 0x5A;
    out.insert(out.end(), bad_crc.begin(), bad_crc.end());
    out.insert(out.end(), {0xFD, 0xFF, 0x00, 0x00, 0x07, 0xFF, 0xBE, 0xFF, 0xFF, 0xFF});
  }
  return out;
}

TEST(GcsLinks, GarbageBytesNeitherCrashNorStopTheLink) {
  Rig rig(1);
  TcpGcs gcs(rig.links().tcp_port_of(1), 255);
  const auto poll = [&] { gcs.poll(); };
  ASSERT_TRUE(rig.run_until([&] { return gcs.inbox.count<mavlink::Heartbeat>() > 0; }, Duration::s(3), poll));
  std::mt19937 gen(8);
  for (int burst = 0; burst < 5; ++burst) {
    gcs.send_bytes(garbage(gen));
    rig.run_for(Duration::ms(50), poll);
  }
  // none of it was taken for a command: the broken-CRC ARM frames must not arm the vehicle
  EXPECT_TRUE(gcs.inbox.acks_for(MavCmd::ComponentArmDisarm).empty());
  // a parser still inside a bogus frame may swallow the next good one, so repeat the request as a ground station does
  const auto heartbeats = gcs.inbox.count<mavlink::Heartbeat>();
  SimTime next_send = rig.sim().now();
  ASSERT_TRUE(rig.run_until(
      [&] { return !gcs.inbox.acks_for(MavCmd::RequestMessage).empty(); }, Duration::s(5), [&] {
        poll();
        if (rig.sim().now() >= next_send) {
          gcs.send(command(MavCmd::RequestMessage, 1, static_cast<float>(mavlink::AutopilotVersion::kId)));
          next_send = rig.sim().now() + Duration::ms(250);
        }
      }));
  rig.run_for(Duration::s(2), poll);
  EXPECT_GT(gcs.inbox.count<mavlink::Heartbeat>(), heartbeats);
  EXPECT_EQ(rig.links().client_count(), 1u);
  EXPECT_FALSE(gcs.eof());
  for (const auto& hb : gcs.inbox.all<mavlink::Heartbeat>())
    EXPECT_FALSE(mavlink::has_flag(hb.base_mode, mavlink::MavModeFlag::SafetyArmed));
}

// A client that writes without pause (faster than the engine parses) once kept one tick reading forever: simulated time
// stopped and so did every other link. Now each tick takes a bounded share; the flood waits in the kernel.
TEST(GcsLinks, AnEndlessFloodHoldsNoTick) {
  Rig rig(1);
  const int port = rig.links().tcp_port_of(1);
  TcpGcs watcher(port, 255);
  asio::io_context io;
  tcp::socket flooder(io);
  flooder.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<uint16_t>(port)));
  std::atomic<bool> stop{false};
  std::thread writer([&] {
    std::mt19937 gen(9);
    std::vector<uint8_t> block(1 << 16);
    for (auto& b : block) b = static_cast<uint8_t>(gen());
    asio::error_code ec;
    while (!stop && !ec) asio::write(flooder, asio::buffer(block), ec);  // blocks while the kernel buffer is full
  });
  const auto start = std::chrono::steady_clock::now();
  const bool heard = rig.run_until([&] { return watcher.inbox.count<mavlink::Heartbeat>() >= 3; }, Duration::s(4),
                                   [&] { watcher.poll(); });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stop = true;
  ::shutdown(flooder.native_handle(), SHUT_RDWR);  // unblocks the writer
  writer.join();
  EXPECT_TRUE(heard) << "the other client's heartbeats stopped under the flood";
  EXPECT_LT(wall_s, 10.0);
  EXPECT_FALSE(watcher.eof());
}

/// A UDP ground station on a port the kernel picked (no collisions); it learns the vehicles' address from their frames.
class UdpGcs {
 public:
  UdpGcs() : socket_(io_, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) { socket_.non_blocking(true); }
  std::string address() const { return "127.0.0.1:" + std::to_string(socket_.local_endpoint().port()); }
  /// Reads every datagram that has arrived (never blocks).
  void poll() {
    std::array<uint8_t, 2048> buf{};
    for (;;) {
      asio::error_code ec;
      udp::endpoint from;
      const size_t n = socket_.receive_from(asio::buffer(buf), from, 0, ec);
      if (ec) return;
      vehicles_ = from;
      inbox.feed(std::span<const uint8_t>(buf.data(), n));
    }
  }
  /// Sends to the vehicles' socket, as learnt by `poll` or taken from another ground station.
  template <class M>
  void send(const M& msg, const udp::endpoint& to) {
    socket_.send_to(asio::buffer(mavlink::encode(msg, mavlink::Header{255, 190, seq_++})), to);
  }
  const udp::endpoint& vehicles() const { return vehicles_; }
  bool heard_heartbeat_of(uint8_t sysid) const {
    for (const auto& f : inbox.frames)
      if (f.msgid == mavlink::Heartbeat::kId && f.sysid == sysid) return true;
    return false;
  }
  Inbox inbox;

 private:
  asio::io_context io_;
  udp::socket socket_;
  udp::endpoint vehicles_;
  uint8_t seq_ = 0;
};

TEST(GcsLinks, UdpLinkSendsToItsPeerAndAnswersIt) {
  UdpGcs gcs;
  Rig rig(2, gcs.address(), /*tcp=*/false);
  EXPECT_EQ(rig.links().tcp_port_of(1), 0);
  const auto poll = [&] { gcs.poll(); };
  // both vehicles share the one UDP link
  ASSERT_TRUE(rig.run_until([&] { return gcs.heard_heartbeat_of(1) && gcs.heard_heartbeat_of(2); }, Duration::s(3), poll));

  gcs.send(command(MavCmd::RequestMessage, 2, static_cast<float>(mavlink::AutopilotVersion::kId)), gcs.vehicles());
  ASSERT_TRUE(rig.run_until([&] { return !gcs.inbox.acks_for(MavCmd::RequestMessage).empty(); }, Duration::s(2), poll));
  for (const auto& f : gcs.inbox.frames)
    if (auto a = mavlink::decode<mavlink::CommandAck>(f); a && a->command == to_wire(MavCmd::RequestMessage)) {
      EXPECT_EQ(f.sysid, 2) << "only the addressed vehicle answers";
      EXPECT_EQ(a->result, to_wire(MavResult::Accepted));
    }
}

// One UDP link for many MAVs must not show two vehicles under one system id: MAV 256 (system 1) is left off it.
TEST(GcsLinks, SharedUdpLinkCarriesMavs1To255Only) {
  UdpGcs gcs;
  Rig rig(2, gcs.address(), /*tcp=*/false, std::nullopt, 255);
  EXPECT_EQ(rig.links().not_on_udp(), std::vector<MavId>{256});
  const auto poll = [&] { gcs.poll(); };
  ASSERT_TRUE(rig.run_until([&] { return gcs.heard_heartbeat_of(255); }, Duration::s(3), poll));
  rig.run_for(Duration::s(2), poll);  // heartbeats are 1 Hz: MAV 256 would have been heard by now
  EXPECT_FALSE(gcs.heard_heartbeat_of(1));
}

TEST(GcsLinks, UdpLinkFollowsAGroundStationThatTalksFromAnotherPort) {
  UdpGcs first, second;
  Rig rig(1, first.address(), /*tcp=*/false);
  ASSERT_TRUE(rig.run_until([&] { return first.heard_heartbeat_of(1); }, Duration::s(3), [&] { first.poll(); }));
  // ArduPilot replies to the last sender
  mavlink::Heartbeat hb{};
  hb.type = to_wire(mavlink::MavType::Gcs);
  hb.autopilot = to_wire(mavlink::MavAutopilot::Invalid);
  second.send(hb, first.vehicles());
  ASSERT_TRUE(rig.run_until([&] { return second.inbox.count<mavlink::Heartbeat>() >= 2; }, Duration::s(3), [&] { second.poll(); }));
  first.poll();
  const size_t first_frames = first.inbox.frames.size();
  rig.run_for(Duration::s(2), [&] {
    first.poll();
    second.poll();
  });
  EXPECT_EQ(first.inbox.frames.size(), first_frames);  // the first peer no longer gets anything
  EXPECT_GE(second.inbox.count<mavlink::Heartbeat>(), 3u);
}

TEST(GcsLinks, SigningIsRequiredOnlyOnTheLinkKindsAsked) {
  // a signing key, required on TCP but not on UDP (--signing-links tcp): the same unsigned command is dropped on
  // the TCP link and answered on the UDP one
  UdpGcs udp_gcs;
  Rig rig(1, udp_gcs.address(), /*tcp=*/true, SigningLinks{.tcp = true, .udp = false});
  TcpGcs tcp_gcs(rig.links().tcp_port_of(1), 255);
  const auto poll = [&] {
    udp_gcs.poll();
    tcp_gcs.poll();
  };
  ASSERT_TRUE(rig.run_until([&] { return udp_gcs.heard_heartbeat_of(1) && tcp_gcs.inbox.count<mavlink::Heartbeat>() > 0; },
                            Duration::s(3), poll));
  const auto request = command(MavCmd::RequestMessage, 1, static_cast<float>(mavlink::AutopilotVersion::kId));
  tcp_gcs.send(request);
  udp_gcs.send(request, udp_gcs.vehicles());
  ASSERT_TRUE(rig.run_until([&] { return !udp_gcs.inbox.acks_for(MavCmd::RequestMessage).empty(); }, Duration::s(2), poll));
  EXPECT_EQ(udp_gcs.inbox.acks_for(MavCmd::RequestMessage).front().result, to_wire(MavResult::Accepted));
  rig.run_for(Duration::s(1), poll);
  EXPECT_TRUE(tcp_gcs.inbox.acks_for(MavCmd::RequestMessage).empty()) << "an unsigned command was obeyed on TCP";
}

TEST(GcsLinks, SigningLinksText) {
  EXPECT_TRUE(parse_signing_links("tcp,udp").tcp && parse_signing_links("tcp,udp").udp);
  EXPECT_TRUE(parse_signing_links("udp").udp && !parse_signing_links("udp").tcp);
  EXPECT_FALSE(parse_signing_links("none").tcp || parse_signing_links("none").udp);
  EXPECT_THROW(parse_signing_links("tcp,"), ConfigError);
  EXPECT_THROW(parse_signing_links("serial"), ConfigError);
}

TEST(GcsLinks, BadOptionsAreConfigErrors) {
  EXPECT_EQ(parse_gcs_udp_spec("udp:127.0.0.1:14550"), "127.0.0.1:14550");
  EXPECT_THROW(parse_gcs_udp_spec("tcp:127.0.0.1:14550"), ConfigError);
  EXPECT_THROW(parse_gcs_udp_spec("udp:localhost"), ConfigError);
  EXPECT_THROW(Rig(1, "not-an-address:14550", false), ConfigError);
  EXPECT_THROW(Rig(1, "127.0.0.1:70000", false), ConfigError);
}

TEST(GcsLinks, PortInUseNamesThePort) {
  // hold a listener on a free port, then ask the links for exactly that port
  asio::io_context io;
  tcp::acceptor holder(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const int port = holder.local_endpoint().port();
  agent::MissionRegistry missions;
  agent::register_builtin_missions(missions);
  net::NetworkRegistry networks;
  net::register_builtin_network_models(networks);
  const auto scenario = engine::parse_scenario(
      "name: t\nseed: 1\nduration_s: none\nnetwork: {model: range, range_m: 100}\nvehicles:\n  - count: 1\n", "t.yaml");
  engine::RunOptions run;
  run.out_dir = ::testing::TempDir() + "/sw-gcs-port-" + std::to_string(getpid());
  run.write_tlogs = false;
  engine::Simulation sim(scenario, missions, networks, run);
  GcsOptions o;
  o.tcp_base_port = port;
  try {
    GcsLinks links(sim, o);
    FAIL() << "bound a port that is in use";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(port)), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(run.out_dir);
}

}  // namespace
}  // namespace skyweave::io
