#pragma once
// What a watcher outside the engine sees of a run as it goes (the live web view in src/io/view_*.cpp): a compact
// snapshot of every MAV, and the events and packet records since the previous snapshot. The engine offers one at the
// end of a tick only when the observer asks for it, so the observer (not the engine) decides the rate, e.g. from the
// wall clock in the io layer. Read-only: attaching an observer never changes what the run computes or writes.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "skyweave/core/ids.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::engine {

/// A flight mode's name in a fixed-size field (the longest of ArduCopter's mode names, GUIDED_NOGPS, has 12 letters;
/// longer names are cut at 15), so a MavSample is plain bytes: the engine copies it without allocating.
class ModeName {
 public:
  ModeName& operator=(std::string_view name) {
    assign(name);
    return *this;
  }
  void assign(std::string_view name) {
    size_ = static_cast<uint8_t>(std::min(name.size(), text_.size()));
    std::memcpy(text_.data(), name.data(), size_);
  }
  std::string_view view() const { return {text_.data(), size_}; }
  bool operator==(std::string_view name) const { return view() == name; }

 private:
  std::array<char, 15> text_{};
  uint8_t size_ = 0;
};

/// One MAV at the snapshot's time, in the scenario's local frame (metres from the scenario's home). Single precision:
/// a picture of the swarm needs millimetres at most, and the snapshot of 1000 MAVs stays at 40 kB.
struct MavSample {
  MavId id = 0;
  bool armed = false;
  bool airborne = false;
  float north_m = 0, east_m = 0;
  float alt_m = 0;       // above the vehicle's home (rel_alt_m of telemetry.csv)
  float speed_m_s = 0;   // 3-D ground-truth speed
  float battery_v = 0;   // 0 where the flight controller does not say
  ModeName mode;         // e.g. "GUIDED"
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
  /// Hands over the snapshot: the observer takes its contents and leaves an emptied snapshot in their place (its
  /// spare buffer, so that once both have grown neither side allocates: a double buffer). Must return at once (never
  /// block the engine).
  virtual void publish(RunSnapshot& snapshot) = 0;
};

}  // namespace skyweave::engine
