#pragma once
// Simulated time: int64 nanoseconds since the simulation epoch (t = 0 at scenario start).
// Floating seconds appear only at the edges (logs, MAVLink fields, physics inside one step).
#include <cstdint>
#include <compare>

namespace skyweave {

/// A span of simulated time in integer nanoseconds.
class Duration {
 public:
  constexpr Duration() = default;
  static constexpr Duration ns(int64_t v) { return Duration(v); }
  static constexpr Duration us(int64_t v) { return Duration(v * 1000); }
  static constexpr Duration ms(int64_t v) { return Duration(v * 1000000); }
  static constexpr Duration s(int64_t v) { return Duration(v * 1000000000); }
  /// Rounds to the nearest nanosecond; for converting user-facing seconds.
  static constexpr Duration from_seconds(double s) {
    return Duration(static_cast<int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)));
  }
  /// Period of a rate; e.g. 400 Hz -> 2.5 ms.
  static constexpr Duration from_hz(double hz) { return from_seconds(1.0 / hz); }

  constexpr int64_t count_ns() const { return ns_; }
  constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }
  constexpr auto operator<=>(const Duration&) const = default;
  constexpr Duration operator+(Duration o) const { return Duration(ns_ + o.ns_); }
  constexpr Duration operator-(Duration o) const { return Duration(ns_ - o.ns_); }
  constexpr Duration operator*(int64_t k) const { return Duration(ns_ * k); }
  constexpr int64_t operator/(Duration o) const { return ns_ / o.ns_; }
  constexpr Duration& operator+=(Duration o) { ns_ += o.ns_; return *this; }

 private:
  constexpr explicit Duration(int64_t v) : ns_(v) {}
  int64_t ns_ = 0;
};

/// A point in simulated time (nanoseconds since the simulation epoch).
class SimTime {
 public:
  constexpr SimTime() = default;
  static constexpr SimTime from_ns(int64_t v) { return SimTime(v); }
  static constexpr SimTime from_seconds(double s) { return SimTime() + Duration::from_seconds(s); }
  static constexpr SimTime max() { return SimTime(INT64_MAX); }
  constexpr int64_t count_ns() const { return ns_; }
  constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }
  constexpr uint64_t micros() const { return static_cast<uint64_t>(ns_ / 1000); }
  constexpr uint32_t millis() const { return static_cast<uint32_t>(ns_ / 1000000); }
  constexpr auto operator<=>(const SimTime&) const = default;
  constexpr SimTime operator+(Duration d) const { return SimTime(ns_ + d.count_ns()); }
  constexpr SimTime operator-(Duration d) const { return SimTime(ns_ - d.count_ns()); }
  constexpr Duration operator-(SimTime o) const { return Duration::ns(ns_ - o.ns_); }
  constexpr SimTime& operator+=(Duration d) { ns_ += d.count_ns(); return *this; }

 private:
  constexpr explicit SimTime(int64_t v) : ns_(v) {}
  int64_t ns_ = 0;
};

/// Wall-clock anchor of the simulation epoch, used only to stamp logs (tlog, pcap, SYSTEM_TIME)
/// so identical runs give identical files: a fixed date, never the machine's clock.
inline constexpr uint64_t kSimEpochUnixUs = 1767225600ULL * 1000000ULL;  // 2026-01-01T00:00:00Z

}  // namespace skyweave
