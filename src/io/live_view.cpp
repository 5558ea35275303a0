#include "skyweave/io/live_view.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <mutex>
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
// CPU time of the calling thread (clock_gettime(2), CLOCK_THREAD_CPUTIME_ID): what the view costs each thread,
// whatever else the machine runs
int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
// how many of the latest events a page that connects mid-run gets for its log
constexpr size_t kRecentEvents = 20000;
// The adaptive rate's budgets: the snapshot's copy may take at most this share of the simulation thread's time, and
// the view's own thread at most this share of a core; past them the view takes fewer frames (PROTOCOL.md).
constexpr double kEngineShare = 0.01;
constexpr double kViewShare = 0.05;
constexpr double kSlowestPeriodS = 2.0;

template <class T>
void keep_at_most(std::vector<T>& items, size_t limit, uint64_t& left_out) {
  if (items.size() <= limit) return;
  left_out += items.size() - limit;
  items.resize(limit);
}

// a snapshot still in the slot when the next one comes (only at the run's end, or from a test that publishes
// unasked) keeps its events and packets: they go out with the newer one
void carry_over(engine::RunSnapshot& older, engine::RunSnapshot& newer) {
  older.events.insert(older.events.end(), newer.events.begin(), newer.events.end());
  newer.events.swap(older.events);
  keep_at_most(newer.events, engine::RunSnapshot::kMaxEvents, newer.events_left_out);
  newer.events_left_out += older.events_left_out;
  older.packets.insert(older.packets.end(), newer.packets.begin(), newer.packets.end());
  newer.packets.swap(older.packets);
  keep_at_most(newer.packets, engine::RunSnapshot::kMaxPackets, newer.packets_left_out);
  newer.packets_left_out += older.packets_left_out;
}

void empty(engine::RunSnapshot& s) {
  s.events.clear();
  s.packets.clear();
  s.events_left_out = s.packets_left_out = 0;
}
}  // namespace

// Three buffers: the engine fills its own (the simulation's pending snapshot), swaps it into `slot` when the view
// asked, and the view's thread swaps `slot` with `work` on its next tick. Nothing is allocated once they have grown.
struct LiveView::Shared {
  // between the engine's thread and the server's
  std::mutex slot_mutex;          // held only for a swap
  engine::RunSnapshot slot;       // guarded by slot_mutex
  bool slot_fresh = false;        // guarded by slot_mutex: `slot` holds a snapshot the view has not taken yet
  std::atomic<bool> want{false};  // the view asks for the next snapshot (set by its thread, cleared by publish)
  std::atomic<int64_t> engine_copy_ns{0};  // the engine thread's CPU time spent copying snapshots, all told
  std::atomic<uint64_t> snapshots{0};
  std::atomic<int64_t> view_cpu_ns{0};     // the view thread's CPU time in its ticks, all told
  std::atomic<bool>* paused = nullptr;
  std::atomic<uint64_t>* frames_sent = nullptr;

  // the server's thread only
  engine::RunSnapshot work;
  nlohmann::json hello;
  FailureMarks failures;
  RecentEvents recent{kRecentEvents};
  std::string frame;  // the newest frame, for a page that connects between two
  double last_sim_s = -1, last_wall_s = 0, speed_x = 0;
  double period_s = 1.0 / 15, idle_period_s = 0.25;
  uint64_t ticks = 0;
  std::unique_ptr<WebServer> server;  // last: destroyed (its thread joined) before everything it calls

  // takes the newest snapshot, if any, and sends it as a frame to every page that keeps up
  void collect() {
    {
      std::lock_guard<std::mutex> lock(slot_mutex);
      if (!slot_fresh) return;
      work.events.swap(slot.events);  // `slot` gets `work`'s emptied buffers back
      work.packets.swap(slot.packets);
      work.mavs.swap(slot.mavs);
      work.now = slot.now;
      work.events_left_out = slot.events_left_out;
      work.packets_left_out = slot.packets_left_out;
      slot_fresh = false;
    }
    for (const auto& e : work.events) {
      failures.note(e);
      recent.add(e);
    }
    const double wall_s = static_cast<double>(steady_ns()) * 1e-9, sim_s = work.now.seconds();
    if (last_sim_s >= 0 && wall_s > last_wall_s) {
      const double instant = (sim_s - last_sim_s) / (wall_s - last_wall_s);
      speed_x = speed_x > 0 ? 0.8 * speed_x + 0.2 * instant : instant;  // about a second's worth at 15 Hz
    }
    last_sim_s = sim_s;
    last_wall_s = wall_s;
    if (server->connections() == 0) {  // nobody is watching: a page that connects gets the next frame
      frame.clear();
    } else {
      frame_binary(work, failures, FrameInfo{speed_x, paused->load(), false}, frame);
      if (server->send_all(frame, true) > 0) frames_sent->fetch_add(1, std::memory_order_relaxed);
    }
    empty(work);
  }

  // The view's clock, on its own thread: take what the engine left, then ask for the next snapshot, unless every page
  // is still reading the last frame. The period adapts: slower with nobody watching (the snapshots then only keep
  // the log for a page that connects later), and slower when a snapshot costs the engine (or the view) more than
  // its budget, as it does for a very large swarm or a starved thread.
  void tick() {
    const int64_t cpu0 = thread_cpu_ns();
    const size_t pages = server->connections();
    const bool keeping_up = pages == 0 || server->idle_connections() > 0;  // before this tick's frame is queued
    collect();
    if (keeping_up) want.store(true, std::memory_order_release);
    const uint64_t n = snapshots.load(std::memory_order_relaxed);
    double next_s = pages > 0 ? period_s : idle_period_s;
    if (n > 0) next_s = std::max(next_s, static_cast<double>(engine_copy_ns.load()) * 1e-9 / n / kEngineShare);
    if (ticks > 0) next_s = std::max(next_s, static_cast<double>(view_cpu_ns.load()) * 1e-9 / ticks / kViewShare);
    ++ticks;
    view_cpu_ns.fetch_add(thread_cpu_ns() - cpu0, std::memory_order_relaxed);
    server->after(static_cast<long>(std::min(next_s, kSlowestPeriodS) * 1000.0), [this] { tick(); });
  }

  void opened(WebServer::ConnectionId id) {
    nlohmann::json h = hello;
    h["log"] = recent.to_json();
    server->send(id, h.dump());
    if (!frame.empty()) server->send(id, frame, true);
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
    : shared_(std::make_shared<Shared>()) {
  Shared& sh = *shared_;
  sh.paused = &paused_;
  sh.frames_sent = &frames_sent_;
  sh.period_s = 1.0 / (options.rate_hz > 0 ? options.rate_hz : 15.0);
  sh.idle_period_s = 1.0 / (options.idle_rate_hz > 0 ? options.idle_rate_hz : 4.0);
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
  sh.server->post([raw] { raw->tick(); });
}

LiveView::~LiveView() = default;

uint16_t LiveView::port() const { return shared_->server->port(); }

// once per tick of the simulation: one atomic load, and a clock read only when the answer is yes
bool LiveView::wants_snapshot() {
  if (!shared_->want.load(std::memory_order_acquire)) return false;
  copy_started_ns_ = thread_cpu_ns();
  return true;
}

void LiveView::publish(engine::RunSnapshot& snapshot) {
  Shared& sh = *shared_;
  sh.want.store(false, std::memory_order_relaxed);  // before the swap: the view's next ask comes after it
  {
    std::lock_guard<std::mutex> lock(sh.slot_mutex);  // held by the server's thread only for a swap
    if (sh.slot_fresh) carry_over(sh.slot, snapshot);
    std::swap(sh.slot, snapshot);
    sh.slot_fresh = true;
  }
  empty(snapshot);  // the spare: emptied by the view already, unless carry_over left the older one's here
  if (copy_started_ns_ >= 0) {  // asked for (not the run's last, published unasked)
    sh.engine_copy_ns.fetch_add(thread_cpu_ns() - copy_started_ns_, std::memory_order_relaxed);
    sh.snapshots.fetch_add(1, std::memory_order_relaxed);
    copy_started_ns_ = -1;
  }
}

ViewCost LiveView::cost() const {
  const Shared& sh = *shared_;
  return ViewCost{sh.snapshots.load(), frames_sent_.load(), static_cast<double>(sh.engine_copy_ns.load()) * 1e-9,
                  static_cast<double>(sh.view_cpu_ns.load()) * 1e-9};
}

void LiveView::finish() {
  Shared* raw = shared_.get();
  raw->server->post([raw] {
    raw->collect();
    raw->server->send_all(nlohmann::json{{"type", "end"}}.dump());
  });
}

}  // namespace skyweave::io
