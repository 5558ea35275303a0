// The live view's server and the replay: the page at /, the WebSocket's hello and frames, pause from the page, a
// busy port refused, publish never waiting, and a run folder replayed at the times asked for.
#include <gtest/gtest.h>

#include <asio.hpp>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <unistd.h>

#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "skyweave/io/live_view.hpp"
#include "view_frames.hpp"

namespace skyweave::io {
namespace {

using asio::ip::tcp;

std::string http_get(uint16_t port, const std::string& path) {
  asio::io_context io;
  tcp::socket s(io);
  s.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
  const std::string req = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  asio::write(s, asio::buffer(req));
  std::string out;
  std::error_code ec;
  char buf[4096];
  for (size_t n; (n = s.read_some(asio::buffer(buf), ec)) > 0 || !ec;) out.append(buf, n);
  return out;
}

/// The binary frame read back as the page reads it (web/view/src/frame.js, PROTOCOL.md), into the JSON shape the
/// page's code then sees: the head's JSON part plus one array per column and packets as [tx_s, src, dst, ok, rss].
nlohmann::json decode_frame(const std::string& bytes) {
  auto u32 = [&bytes](size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(u32(0), kViewFrameMagic);
  const size_t json_bytes = u32(4), n = u32(8), p = u32(12);
  EXPECT_EQ(json_bytes % 4, 0u);
  nlohmann::json f = nlohmann::json::parse(bytes.substr(16, json_bytes));
  size_t at = 16 + json_bytes;
  auto take = [&]<class T>(T, size_t count) {
    std::vector<T> out(count);
    if (count > 0) std::memcpy(out.data(), bytes.data() + at, count * sizeof(T));  // no null pointer to memcpy
    at += count * sizeof(T);
    return out;
  };
  for (const char* k : {"north", "east", "alt", "speed", "battery"}) f[k] = take(float{}, n);
  const auto tx = take(float{}, p), rss = take(float{}, p);
  f["ids"] = take(uint16_t{}, n);
  const auto src = take(uint16_t{}, p), dst = take(uint16_t{}, p);
  at = (at + 3) / 4 * 4;
  for (const char* k : {"state", "armed", "mode"}) f[k] = take(uint8_t{}, n);
  const auto ok = take(uint8_t{}, p);
  EXPECT_EQ(at, bytes.size());
  f["packets"] = nlohmann::json::array();
  for (size_t k = 0; k < p; ++k)
    f["packets"].push_back({tx[k], src[k], dst[k], ok[k], std::isnan(rss[k]) ? nlohmann::json(nullptr) : nlohmann::json(rss[k])});
  return f;
}

/// A minimal WebSocket client for the tests (RFC 6455 framing, text frames only): the server under test is
/// websocketpp, so this only has to speak well enough to be understood.
class WsClient {
 public:
  explicit WsClient(uint16_t port) : s_(io_) {
    s_.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    const std::string req =
        "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
    asio::write(s_, asio::buffer(req));
    asio::read_until(s_, buf_, "\r\n\r\n");
    std::string head(asio::buffers_begin(buf_.data()), asio::buffers_end(buf_.data()));
    head = head.substr(0, head.find("\r\n\r\n") + 4);
    buf_.consume(head.size());
    status_line = head.substr(0, head.find("\r\n"));
  }
  std::string status_line;

  /// The next message as JSON: a text one parsed, a binary frame decoded (decode_frame).
  nlohmann::json read() {
    bool binary = false;
    const std::string payload = read_payload(binary);
    return binary ? decode_frame(payload) : nlohmann::json::parse(payload);
  }
  std::string read_payload(bool& binary) {
    uint8_t h[2];
    read_exact(h, 2);
    uint64_t len = h[1] & 0x7f;
    if (len == 126) {
      uint8_t e[2];
      read_exact(e, 2);
      len = (uint64_t(e[0]) << 8) | e[1];
    } else if (len == 127) {
      uint8_t e[8];
      read_exact(e, 8);
      len = 0;
      for (uint8_t b : e) len = (len << 8) | b;
    }
    std::string payload(len, '\0');
    read_exact(reinterpret_cast<uint8_t*>(payload.data()), len);
    binary = (h[0] & 0x0f) == 0x2;
    return payload;
  }
  void send(const std::string& text) {  // a client's frames are masked (here with a zero key)
    std::string f;
    f += char(0x81);
    f += char(0x80 | text.size());  // short texts only
    f.append(4, '\0');
    f += text;
    asio::write(s_, asio::buffer(f));
  }

 private:
  void read_exact(uint8_t* out, size_t n) {
    while (buf_.size() < n) asio::read(s_, buf_, asio::transfer_at_least(1));
    asio::buffer_copy(asio::buffer(out, n), buf_.data(), n);
    buf_.consume(n);
  }
  asio::io_context io_;
  tcp::socket s_;
  asio::streambuf buf_;
};

engine::ScenarioConfig two_mavs() {
  return engine::parse_scenario("name: two\nduration_s: 10\nvehicles:\n  - count: 2\n    spacing_north_m: 5\n", "two.yaml");
}

engine::RunSnapshot snapshot(double t_s, bool airborne) {
  engine::RunSnapshot s;
  s.now = SimTime::from_seconds(t_s);
  for (MavId id : {1u, 2u}) {
    engine::MavSample m;
    m.id = id;
    m.north_m = 5.0 * (id - 1);
    m.east_m = t_s;
    m.alt_m = airborne ? 10 : 0;
    m.mode = airborne ? "GUIDED" : "STABILIZE";
    m.armed = m.airborne = airborne;
    s.mavs.push_back(m);
  }
  s.events.push_back({s.now, 2, "FAILSAFE", "BATTERY"});
  s.packets.push_back({s.now, 1, 2, true, -60.5});
  return s;
}

TEST(LiveView, ServesThePageAtRootAndNothingElse) {
  LiveView view(two_mavs(), "<html>the page</html>", ViewOptions{}, false);
  ASSERT_GT(view.port(), 0);
  const std::string page = http_get(view.port(), "/");
  EXPECT_NE(page.find("200 OK"), std::string::npos) << page;
  EXPECT_NE(page.find("text/html"), std::string::npos);
  EXPECT_NE(page.find("<html>the page</html>"), std::string::npos);
  EXPECT_NE(http_get(view.port(), "/etc/passwd").find("404"), std::string::npos);
}

TEST(LiveView, ABusyPortIsAConfigErrorNamingIt) {
  LiveView first(two_mavs(), "x", ViewOptions{}, false);
  ViewOptions same;
  same.port = first.port();
  try {
    LiveView second(two_mavs(), "x", same, false);
    FAIL() << "a second view on the same port";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port())), std::string::npos) << e.what();
  }
}

TEST(LiveView, APageGetsHelloThenFramesAndCanPauseTheRun) {
  LiveView view(two_mavs(), "x", ViewOptions{}, true);
  WsClient ws(view.port());
  ASSERT_NE(ws.status_line.find("101"), std::string::npos) << ws.status_line;
  const nlohmann::json hello = ws.read();
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["scenario"], "two");
  EXPECT_EQ(hello["ids"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(hello["paced"], true);
  engine::RunSnapshot s = snapshot(1.0, false);
  view.publish(s);
  EXPECT_TRUE(s.mavs.empty() && s.events.empty() && s.packets.empty());  // the view's spare, empty
  nlohmann::json f = ws.read();
  EXPECT_EQ(f["type"], "frame");
  EXPECT_EQ(f["t"], 1.0);
  EXPECT_EQ(f["ids"], nlohmann::json::array({1, 2}));
  EXPECT_EQ(f["state"], nlohmann::json::array({int(ViewState::Ground), int(ViewState::Failed)}));  // FAILSAFE
  EXPECT_EQ(f["events"][0][2], "FAILSAFE");
  EXPECT_EQ(f["packets"][0], nlohmann::json::array({1.0, 1, 2, 1, -60.5}));
  s = snapshot(2.0, true);
  view.publish(s);
  f = ws.read();
  EXPECT_EQ(f["state"][0], int(ViewState::Flying));
  EXPECT_EQ(f["modes"][f["mode"][0].get<int>()], "GUIDED");
  EXPECT_EQ(f["airborne"], 2);
  EXPECT_FALSE(view.paused());
  ws.send(R"({"cmd":"pause"})");
  for (int i = 0; i < 200 && !view.paused(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(view.paused());
  ws.send("not json at all");
  ws.send(R"({"cmd":"resume"})");
  for (int i = 0; i < 200 && view.paused(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(view.paused());
}

// how often the view asks for a snapshot over `ms` of wall time, answering each ask as the engine does
int asks_over(LiveView& view, int ms) {
  int asked = 0;
  engine::RunSnapshot s;
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < until) {
    // a tick of the simulation each millisecond: a loop spinning flat out would starve the view's thread, which
    // runs at a lower priority, on a loaded machine
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (!view.wants_snapshot()) continue;
    ++asked;
    s = snapshot(1.0, true);
    view.publish(s);
  }
  return asked;
}

TEST(LiveView, PublishNeverWaitsAndAsksAtTheWallClockRate) {
  ViewOptions o;
  o.rate_hz = 20;
  o.idle_rate_hz = 4;
  LiveView view(two_mavs(), "x", o, false);
  // nobody watching: the idle rate, which only keeps the log for a page that connects later
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const int idle = asks_over(view, 1000);
  EXPECT_LE(idle, 6);  // 4 Hz over a second (and one at the start)
  EXPECT_GE(idle, 2);  // a loaded machine may deschedule the view's thread for a while
  WsClient ws(view.port());  // connected, never reading
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 20000; ++i) {
    engine::RunSnapshot s = snapshot(i * 0.01, true);
    view.publish(s);  // unasked: piles up in the slot, events and packets carried over, never waiting
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));  // ~0.1 s idle; a loaded machine is slower
  // time to send what piled up (ThreadSanitizer's CI pass asked only 3 times in the half second after 200 ms)
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const int asked = asks_over(view, 1000);
  EXPECT_LE(asked, 22);  // never above 20 Hz over a second (the first at once)
  // and it keeps asking: not a rate bound, since the view's thread is what paces it, and under ThreadSanitizer it
  // manages only ~5 a second on an idle machine
  EXPECT_GE(asked, 3);
  const ViewCost cost = view.cost();
  EXPECT_EQ(cost.snapshots, static_cast<uint64_t>(idle + asked));  // only the asked ones are timed
  EXPECT_GT(cost.engine_copy_cpu_s, 0.0);
  EXPECT_GT(cost.view_cpu_s, 0.0);
}

TEST(LiveView, CarriedOverEventsAndPacketsStayWithinTheirCaps) {
  LiveView view(two_mavs(), "x", ViewOptions{}, false);
  WsClient ws(view.port());
  (void)ws.read();  // hello
  engine::RunSnapshot s;
  for (int i = 0; i < 3; ++i) {  // three unasked snapshots in a row, before the view's thread takes any
    s = snapshot(1.0 + i, true);
    s.events.assign(engine::RunSnapshot::kMaxEvents / 2, {s.now, 1, "E", ""});
    s.packets.assign(engine::RunSnapshot::kMaxPackets / 2, {s.now, 1, 2, true, -70});
    view.publish(s);
  }
  size_t events = 0, packets = 0;  // the view's thread may have taken one between two: count over every frame
  for (double t = 0; t < 3.0;) {
    const nlohmann::json f = ws.read();
    ASSERT_EQ(f["type"], "frame");
    t = f["t"].get<double>();
    EXPECT_LE(f["events"].size(), engine::RunSnapshot::kMaxEvents);
    EXPECT_LE(f["packets"].size(), engine::RunSnapshot::kMaxPackets);
    events += f["events"].size() + f["events_left_out"].get<size_t>();
    packets += f["packets"].size() + f["packets_left_out"].get<size_t>();
  }
  EXPECT_EQ(events, 3 * (engine::RunSnapshot::kMaxEvents / 2));
  EXPECT_EQ(packets, 3 * (engine::RunSnapshot::kMaxPackets / 2));
}

TEST(ViewFrames, StatesFollowArmedAirborneModeAndFailures) {
  engine::MavSample m;
  EXPECT_EQ(view_state(m, false), ViewState::Ground);
  m.armed = true;
  EXPECT_EQ(view_state(m, false), ViewState::Armed);
  m.airborne = true;
  m.mode = "GUIDED";
  EXPECT_EQ(view_state(m, false), ViewState::Flying);
  m.mode = "LAND";
  EXPECT_EQ(view_state(m, false), ViewState::Landing);
  EXPECT_EQ(view_state(m, true), ViewState::Failed);
  FailureMarks marks;
  marks.note({SimTime(), 3, "MISSION_END", "done"});
  marks.note({SimTime(), 4, "MISSION_END", "failed: no GPS"});
  marks.note({SimTime(), 5, "mission_error", "threw"});
  EXPECT_FALSE(marks.failed(3));
  EXPECT_TRUE(marks.failed(4));
  EXPECT_TRUE(marks.failed(5));
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(RunReplay, ServesTheFrameOfTheTimeAskedFor) {
  const std::string dir = ::testing::TempDir() + "/sw-replay-" + std::to_string(getpid());
  std::filesystem::create_directories(dir);
  write(dir + "/summary.json", R"({"scenario": "tiny", "sim_time_s": 2.0, "network": {"model": "range"}})");
  write(dir + "/events.csv", "time_s,mav,event,detail\n0.5000,1,ARM,\n0.6000,1,TAKEOFF,\n1.5000,1,LAND,\n");
  write(dir + "/packets.csv",
        "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at\n"
        "1,1,2,10,0.900000,0.901000,1,5.000,-55.00,,1,,\n");
  // columns found by name: the energy model's five columns come after `armed`
  const std::string h = "time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed,"
                        "current_a,energy_j,pressure_pa,speed_m_s,battery_v\n";
  write(dir + "/telemetry.csv", h +
        "0.000,1,43.00000000,-78.00000000,180.0,0.000,0,0,0,0,0,0,STABILIZE,0,0.5,0,101300,0,16.75\n"
        "0.000,2,43.00004500,-78.00000000,180.0,0.000,0,0,0,0,0,0,STABILIZE,0,0.5,0,101300,0,16.75\n"
        "1.000,1,43.00000000,-78.00000000,190.0,10.000,0,3,4,0,0,0,GUIDED,1,19.2,300,101180,5,16.25\n"
        "1.000,2,43.00004500,-78.00000000,180.0,0.000,0,0,0,0,0,0,STABILIZE,0,0.5,0,101300,0,16.75\n");
  RunReplay replay(dir, "x", ViewOptions{});
  EXPECT_EQ(replay.vehicles(), 2u);
  EXPECT_EQ(replay.end_s(), 2.0);
  WsClient ws(replay.port());
  const nlohmann::json hello = ws.read();
  EXPECT_EQ(hello["source"], "replay");
  EXPECT_EQ(hello["log"].size(), 3u);
  ws.send(R"({"cmd":"seek","t":1.2})");
  const nlohmann::json f = ws.read();
  EXPECT_EQ(f["t"], 1.2);
  EXPECT_EQ(f["alt"], nlohmann::json::array({10.0, 0.0}));
  EXPECT_EQ(f["speed"][0], 5.0);
  EXPECT_EQ(f["battery"], nlohmann::json::array({16.25, 16.75}));
  EXPECT_NEAR(f["north"][1].get<double>(), 5.0, 0.1);  // 0.000045 deg of latitude
  EXPECT_EQ(f["state"], nlohmann::json::array({int(ViewState::Flying), int(ViewState::Ground)}));
  EXPECT_EQ(f["packets"].size(), 1u);
  ws.send(R"({"cmd":"seek","t":0.2})");
  EXPECT_EQ(ws.read()["state"][0], int(ViewState::Ground));
  std::filesystem::remove_all(dir);
}

TEST(RunReplay, AFolderWithoutARunIsAConfigError) {
  EXPECT_THROW(RunReplay("/nonexistent/run", "x", ViewOptions{}), ConfigError);
}

}  // namespace
}  // namespace skyweave::io
