#pragma once
// The live web view of a run (`skyweave run --view [PORT]`, README "Watching a run"): an engine::RunObserver that
// takes a snapshot of the run at most `rate_hz` times per second of wall time, and a web server on its own thread
// (127.0.0.1 only, at a lower priority) that turns the newest snapshot into one binary frame and pushes it to every
// browser over a WebSocket. The engine never waits for it: wants_snapshot() is one atomic load, publish() swaps
// buffers, and a browser that falls behind is asked fewer frames (the rule of gcs_links.cpp). The wall clock is read
// here, in the io layer, never in the engine.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "skyweave/engine/run_observer.hpp"

namespace skyweave::engine {
struct ScenarioConfig;
}

namespace skyweave::io {

struct ViewOptions {
  std::string address = "127.0.0.1";
  uint16_t port = 0;         // 0: the system picks a free one
  double rate_hz = 15;       // snapshots per second of wall time while a page watches (at most: the rate adapts)
  double idle_rate_hz = 4;   // while none does: the events still reach the log a page gets when it connects
};

/// What the view has cost so far: snapshots the engine copied, frames sent, and CPU time on each side.
struct ViewCost {
  uint64_t snapshots = 0;
  uint64_t frames_sent = 0;
  double engine_copy_cpu_s = 0;  // the simulation thread's, in copying snapshots and handing them over
  double view_cpu_s = 0;         // the view thread's, in taking snapshots, serialising and sending frames
};

class LiveView final : public engine::RunObserver {
 public:
  /// Listens at once (throws ConfigError naming the port when it cannot), so a run can be refused before its run
  /// folder exists. `page` is the HTML served at /; `paced`: the page offers to pause the run.
  LiveView(const engine::ScenarioConfig& scenario, std::string page, ViewOptions options, bool paced);
  ~LiveView() override;

  uint16_t port() const;
  bool wants_snapshot() override;
  void publish(engine::RunSnapshot& snapshot) override;
  /// The page asked to pause the run (resume clears it). The caller holds the engine; the view never does.
  bool paused() const { return paused_.load(std::memory_order_relaxed); }
  /// Tells the browsers the run is over (the last frame stays on their screen).
  void finish();
  /// Frames serialised and handed to the server so far, and frames a slow browser missed (for tests).
  uint64_t frames_sent() const { return frames_sent_.load(std::memory_order_relaxed); }
  ViewCost cost() const;

 private:
  struct Shared;
  std::atomic<bool> paused_{false};       // before shared_: the server's thread uses these until shared_ is gone
  std::atomic<uint64_t> frames_sent_{0};
  std::shared_ptr<Shared> shared_;
  int64_t copy_started_ns_ = -1;  // the engine thread's CPU clock when it was last told yes (-1: not copying)
};

/// A finished run folder replayed in the same page (`skyweave view RUN_DIR`): the page asks for a time and gets the
/// frame of the telemetry sample at or before it. Loads telemetry.csv, events.csv and packets.csv (ConfigError naming
/// file and line when they are missing or malformed).
class RunReplay {
 public:
  RunReplay(const std::string& run_dir, std::string page, ViewOptions options);
  ~RunReplay();
  uint16_t port() const;
  double start_s() const;
  double end_s() const;
  size_t vehicles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::io
