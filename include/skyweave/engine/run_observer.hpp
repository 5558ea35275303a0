#pragma once
// What a watcher outside the engine sees of a run as it goes (the live web view in src/io/view_*.cpp): a compact
// snapshot of every MAV, and the events and packet records since the previous snapshot. The engine offers one at the
// end of a tick only when the observer asks for it, so the observer (not the engine) decides the rate, e.g. from the
// wall clock in the io layer. Read-only: attaching an observer never changes what the run computes or writes.
#include <cstdint>
#include <string>
#include <vector>

#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::engine {

/// One MAV at the snapshot's time, in the scenario's local frame (metres from the scenario's home).
struct MavSample {
  MavId id = 0;
  double north_m = 0, east_m = 0;
  double alt_m = 0;       // above the vehicle's home (rel_alt_m of telemetry.csv)
  double speed_m_s = 0;   // 3-D ground-truth speed
  double battery_v = 0;   // 0 where the flight controller does not say
  std::string mode;       // e.g. "GUIDED"
  bool armed = false;
  bool airborne = false;
};

/// One events.csv row.
struct EventSample {
  SimTime time;
  MavId mav = 0;
  std::string kind, detail;
};

/// One packets.csv row, reduced to what a picture of the network needs.
struct PacketSample {
  SimTime tx_time;
  MavId src = 0, dst = 0;
  bool delivered = false;
  double rss_dbm = 0;  // NaN where the model has no radio
};

struct RunSnapshot {
  SimTime now;
  std::vector<MavSample> mavs;        // every vehicle, in id order
  std::vector<EventSample> events;    // since the previous snapshot, in record order
  std::vector<PacketSample> packets;  // since the previous snapshot, at most kMaxPackets
  uint64_t packets_left_out = 0;      // packet records beyond kMaxPackets since the previous snapshot
  uint64_t events_left_out = 0;       // events beyond kMaxEvents since the previous snapshot
  static constexpr size_t kMaxPackets = 2000;
  static constexpr size_t kMaxEvents = 5000;
};

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// Asked once per tick, after the record phase: true when the observer wants a snapshot now.
  virtual bool wants_snapshot() = 0;
  /// Hands over the snapshot. Must return at once (never block the engine): a busy observer drops it.
  virtual void publish(RunSnapshot&& snapshot) = 0;
};

}  // namespace skyweave::engine
