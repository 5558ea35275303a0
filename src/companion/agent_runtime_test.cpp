// AgentRuntime in one process: a fake flight controller (HEARTBEAT and GLOBAL_POSITION_INT over loopback TCP, every
// COMMAND_LONG acknowledged) and a probe mission that sends where nothing can arrive. Checks what the runtime asks the
// flight controller for, the rows the sender writes for packets that never left, and summary.json.
#include "skyweave/companion/agent_runtime.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <asio.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::companion {
namespace {

using asio::ip::tcp;
using namespace std::chrono_literals;

/// A flight controller on the ground in STABILIZE with a position, on its own thread: sends HEARTBEAT and
/// GLOBAL_POSITION_INT every 5 ms, acknowledges every COMMAND_LONG (MAV_RESULT_ACCEPTED) and remembers them.
class FakeFlightController {
 public:
  FakeFlightController() : acceptor_(io_, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {
    acceptor_.non_blocking(true);
    thread_ = std::thread([this] { serve(); });
  }
  ~FakeFlightController() {
    stop_ = true;
    thread_.join();
  }
  uint16_t port() const { return acceptor_.local_endpoint().port(); }
  /// (command, param1) of every COMMAND_LONG received.
  std::vector<std::pair<uint16_t, float>> commands() {
    std::lock_guard lock(mutex_);
    return commands_;
  }

 private:
  void serve() {
    tcp::socket s(io_);
    while (!stop_) {
      asio::error_code ec;
      acceptor_.accept(s, ec);
      if (!ec) break;
      std::this_thread::sleep_for(5ms);
    }
    if (stop_) return;
    s.non_blocking(true);
    mavlink::Header h{1, 1, 0};
    mavlink::Parser parser;
    std::array<uint8_t, 1024> buf{};
    while (!stop_) {
      mavlink::Heartbeat hb{};
      hb.type = mavlink::to_wire(mavlink::MavType::Quadrotor);
      hb.autopilot = mavlink::to_wire(mavlink::MavAutopilot::Ardupilotmega);
      send(s, h, hb);
      mavlink::GlobalPositionInt g{};
      g.lat = 430007550;
      g.lon = -787760230;
      g.alt = 180000;
      send(s, h, g);
      asio::error_code ec;
      const size_t n = s.read_some(asio::buffer(buf), ec);
      if (!ec) parser.feed(std::span<const uint8_t>(buf.data(), n), [&](const mavlink::Frame& f) { on_frame(s, h, f); });
      std::this_thread::sleep_for(5ms);
    }
  }
  void on_frame(tcp::socket& s, mavlink::Header& h, const mavlink::Frame& f) {
    if (f.msgid != mavlink::CommandLong::kId) return;
    const auto c = mavlink::decode<mavlink::CommandLong>(f);
    {
      std::lock_guard lock(mutex_);
      commands_.emplace_back(c->command, c->param1);
    }
    mavlink::CommandAck ack{};
    ack.command = c->command;
    ack.result = mavlink::to_wire(mavlink::MavResult::Accepted);
    send(s, h, ack);
  }
  template <class M>
  static void send(tcp::socket& s, mavlink::Header& h, const M& m) {
    const auto frame = mavlink::encode(m, h);
    ++h.seq;
    asio::error_code ec;
    asio::write(s, asio::buffer(frame), ec);
  }

  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<std::pair<uint16_t, float>> commands_;
  std::thread thread_;
};

/// Sends to a MAV nobody knows, to itself and to everyone, logs a line, and finishes 500 ms later (time enough for
/// the runtime's four acknowledged stream requests, which go one after another).
class ProbeMission final : public agent::Agent {
 public:
  void on_start(agent::AgentContext& ctx) override {
    ctx.ncu().send(9, std::string_view("to nobody"));
    ctx.ncu().send(ctx.id(), std::string_view("to myself"));
    ctx.ncu().broadcast(std::string_view("to all"));
    ctx.lu().log("probe", "three packets sent");
    ctx.schedule_after(Duration::ms(500), [&ctx] { ctx.finish("completed"); });
  }
};

uint16_t free_udp_port() {
  asio::io_context io;
  asio::ip::udp::socket s(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return s.local_endpoint().port();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RuntimeOptions options_for(uint16_t fc_port, const std::string& log_dir) {
  RuntimeOptions o;
  o.id = 1;
  o.sysid = 1;
  o.mission = "probe";
  o.fc = io::parse_endpoint("tcp:127.0.0.1:" + std::to_string(fc_port), "test");
  o.fc_link.retry = 20ms;
  o.net.id = 1;
  o.net.bind_address = "127.0.0.1";
  o.net.port = free_udp_port();
  o.log_dir = log_dir;
  return o;
}

std::string temp_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/sw-agent-" + std::to_string(getpid()) + "-" + name;
  std::filesystem::remove_all(d);
  return d;
}

/// Runs `runtime` on a thread with a watchdog: a runtime that never ends gets SIGTERM after 10 s (and fails).
RunResult run_bounded(AgentRuntime& runtime, std::atomic<int>& stop) {
  RunResult result;
  std::atomic<bool> done{false};
  std::thread t([&] {
    result = runtime.run(stop);
    done = true;
  });
  const auto limit = std::chrono::steady_clock::now() + 10s;
  while (!done && std::chrono::steady_clock::now() < limit) std::this_thread::sleep_for(10ms);
  if (!done) stop = SIGTERM;
  t.join();
  return result;
}

TEST(AgentRuntime, FliesAMissionAgainstAFlightControllerAndLogsWhatNeverLeft) {
  FakeFlightController fc;
  const std::string dir = temp_dir("probe");
  AgentRuntime runtime(options_for(fc.port(), dir), std::make_unique<ProbeMission>());
  std::atomic<int> stop{0};
  const RunResult r = run_bounded(runtime, stop);
  ASSERT_EQ(r.signal, 0) << "the run did not end by itself";
  EXPECT_TRUE(r.mission_finished);
  EXPECT_EQ(r.outcome, "completed");

  // the telemetry rates the runtime depends on were asked for (SET_MESSAGE_INTERVAL, param1 = message id)
  std::set<float> intervals;
  for (const auto& [command, param1] : fc.commands())
    if (command == mavlink::to_wire(mavlink::MavCmd::SetMessageInterval)) intervals.insert(param1);
  EXPECT_EQ(intervals, (std::set<float>{float(mavlink::SysStatus::kId), float(mavlink::Attitude::kId),
                                        float(mavlink::GlobalPositionInt::kId), float(mavlink::ExtendedSysState::kId)}));

  // the sender's packets.csv has the two packets that could not leave, and not the broadcast
  const std::string packets = read_file(dir + "/packets.csv");
  EXPECT_NE(packets.find("\n1,1,9,9,"), std::string::npos) << packets;
  EXPECT_NE(packets.find(",0,,,,,no_route,1\n"), std::string::npos) << packets;
  EXPECT_NE(packets.find("\n2,1,1,9,"), std::string::npos) << packets;
  EXPECT_NE(packets.find(",0,,,,,no_such_node,1\n"), std::string::npos) << packets;
  EXPECT_EQ(packets.find("\n3,"), std::string::npos) << packets;

  const std::string events = read_file(dir + "/events.csv");
  for (const char* line : {",1,fc_waiting,for the flight controller at tcp:127.0.0.1:", ",1,fc_link,connected to tcp:",
                           ",1,fc_heartbeat,\"system 1: STABILIZE, disarmed\"", ",1,probe,three packets sent",
                           ",1,MISSION_END,completed"})
    EXPECT_NE(events.find(line), std::string::npos) << line << "\n" << events;
  const std::string telemetry = read_file(dir + "/telemetry.csv");
  EXPECT_GE(std::count(telemetry.begin(), telemetry.end(), '\n'), 2) << telemetry;  // the header and a row

  const auto j = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(j["runtime"], "agent");
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_TRUE(j["signal"].is_null());
  EXPECT_EQ(j["packets_sent"], 3);
  EXPECT_EQ(j["packet_losses"]["no_route"], 1);
  EXPECT_EQ(j["packet_losses"]["no_such_node"], 1);
  EXPECT_EQ(j["ncu"]["sent"], 1);
  EXPECT_EQ(j["ncu"]["no_route"], 1);
  EXPECT_EQ(j["fc_link"]["connections"], 1);
  EXPECT_EQ(j["mavs"][0]["outcome"], "completed");
  EXPECT_EQ(j["all_missions_finished"], true);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/mav-1.tlog") > 0);
}

TEST(AgentRuntime, AStopSignalEndsTheWaitWithAnInterruptedSummary) {
  uint16_t port = 0;
  {
    FakeFlightController probe;  // a port nobody will listen on
    port = probe.port();
  }
  const std::string dir = temp_dir("stopped");
  AgentRuntime runtime(options_for(port, dir), std::make_unique<ProbeMission>());
  std::atomic<int> stop{SIGINT};
  const RunResult r = runtime.run(stop);
  EXPECT_EQ(r.signal, SIGINT);
  EXPECT_FALSE(r.mission_finished);
  const auto j = nlohmann::json::parse(read_file(dir + "/summary.json"));
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_EQ(j["signal"], "SIGINT");
  EXPECT_EQ(j["all_missions_finished"], false);
  const std::string events = read_file(dir + "/events.csv");
  EXPECT_NE(events.find(",1,interrupted,SIGINT\n"), std::string::npos) << events;
}

}  // namespace
}  // namespace skyweave::companion
