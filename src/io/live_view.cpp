#include "skyweave/io/live_view.hpp"

#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "skyweave/core/settings.hpp"
#include "skyweave/engine/scenario.hpp"
#include "view_frames.hpp"
#include "web_server.hpp"

namespace skyweave::io {
namespace {
int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
// how many of the latest events a page that connects mid-run gets for its log
constexpr size_t kRecentEvents = 20000;

// the snapshot that has waited in the slot keeps its events and packets: they go out with the newer one
void carry_over(engine::RunSnapshot& older, engine::RunSnapshot& newer) {
  older.events.insert(older.events.end(), newer.events.begin(), newer.events.end());
  newer.events = std::move(older.events);
  if (newer.events.size() > engine::RunSnapshot::kMaxEvents) {
    newer.events_left_out += newer.events.size() - engine::RunSnapshot::kMaxEvents;
    newer.events.resize(engine::RunSnapshot::kMaxEvents);
  }
  newer.events_left_out += older.events_left_out;
  older.packets.insert(older.packets.end(), newer.packets.begin(), newer.packets.end());
  newer.packets = std::move(older.packets);
  if (newer.packets.size() > engine::RunSnapshot::kMaxPackets) {
    newer.packets_left_out += newer.packets.size() - engine::RunSnapshot::kMaxPackets;
    newer.packets.resize(engine::RunSnapshot::kMaxPackets);
  }
  newer.packets_left_out += older.packets_left_out;
}
}  // namespace

struct LiveView::Shared {
  // between the engine's thread and the server's: the newest snapshot not yet serialised
  std::mutex slot_mutex;
  std::optional<engine::RunSnapshot> slot;
  std::atomic<bool> drain_posted{false};
  std::atomic<bool>* paused = nullptr;
  std::atomic<uint64_t>* frames_sent = nullptr;

  // the server's thread only
  nlohmann::json hello;
  FailureMarks failures;
  RecentEvents recent{kRecentEvents};
  std::string last_frame;
  double last_sim_s = -1, last_wall_s = 0, speed_x = 0;
  std::unique_ptr<WebServer> server;  // last: destroyed (its thread joined) before everything it calls

  void drain() {
    drain_posted.store(false);
    std::optional<engine::RunSnapshot> s;
    {
      std::lock_guard<std::mutex> lock(slot_mutex);
      s.swap(slot);
    }
    if (!s) return;
    for (const auto& e : s->events) {
      failures.note(e);
      recent.add(e);
    }
    const double wall_s = static_cast<double>(steady_ns()) * 1e-9, sim_s = s->now.seconds();
    if (last_sim_s >= 0 && wall_s > last_wall_s) {
      const double instant = (sim_s - last_sim_s) / (wall_s - last_wall_s);
      speed_x = speed_x > 0 ? 0.8 * speed_x + 0.2 * instant : instant;  // about a second's worth at 15 Hz
    }
    last_sim_s = sim_s;
    last_wall_s = wall_s;
    if (server->connections() == 0) {  // nobody is watching: a page that connects gets the next frame
      last_frame.clear();
      return;
    }
    last_frame = frame_json(*s, failures, FrameInfo{speed_x, paused->load(), false});
    server->send_all(last_frame);
    frames_sent->fetch_add(1, std::memory_order_relaxed);
  }

  void opened(WebServer::ConnectionId id) {
    nlohmann::json h = hello;
    h["log"] = recent.to_json();
    server->send(id, h.dump());
    if (!last_frame.empty()) server->send(id, last_frame);
  }

  // {"cmd": "pause"} / {"cmd": "resume"}; anything else from a page is ignored
  void message(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("cmd") || !j["cmd"].is_string()) return;
    const std::string cmd = j["cmd"];
    if (cmd == "pause" || cmd == "resume") paused->store(cmd == "pause");
  }
};

LiveView::LiveView(const engine::ScenarioConfig& sc, std::string page, ViewOptions options, bool paced)
    : shared_(std::make_shared<Shared>()),
      period_ns_(static_cast<int64_t>(1e9 / (options.rate_hz > 0 ? options.rate_hz : 15.0))) {
  Shared& sh = *shared_;
  sh.paused = &paused_;
  sh.frames_sent = &frames_sent_;
  std::vector<MavId> ids;
  for (const auto& v : sc.vehicles) ids.push_back(v.id);
  sh.hello = {{"type", "hello"},
              {"source", "live"},
              {"scenario", sc.name},
              {"network", sc.network_model},
              {"ids", ids},
              {"duration_s", sc.duration ? nlohmann::json(sc.duration->seconds()) : nlohmann::json(nullptr)},
              {"paced", paced},
              {"states", kViewStateNames}};
  Shared* raw = &sh;  // the server lives inside Shared, so its handlers never outlive it
  WebServer::Handlers handlers{[raw](WebServer::ConnectionId id) { raw->opened(id); },
                               [raw](WebServer::ConnectionId, const std::string& text) { raw->message(text); }};
  sh.server = listen_for_view(options, std::move(page), std::move(handlers), "--view");
  sh.server->start();
}

LiveView::~LiveView() = default;

uint16_t LiveView::port() const { return shared_->server->port(); }

bool LiveView::wants_snapshot() {
  const int64_t now = steady_ns();
  if (now < next_snapshot_ns_) return false;
  next_snapshot_ns_ = now + period_ns_;
  return true;
}

void LiveView::publish(engine::RunSnapshot&& snapshot) {
  Shared& sh = *shared_;
  {
    std::lock_guard<std::mutex> lock(sh.slot_mutex);  // held by the server's thread only for a swap
    if (sh.slot) carry_over(*sh.slot, snapshot);
    sh.slot = std::move(snapshot);
  }
  if (!sh.drain_posted.exchange(true)) sh.server->post([raw = &sh] { raw->drain(); });
}

void LiveView::finish() {
  Shared* raw = shared_.get();
  raw->server->post([raw] {
    raw->drain();
    raw->server->send_all(nlohmann::json{{"type", "end"}}.dump());
  });
}

}  // namespace skyweave::io
