#pragma once
// Wall-clock pacing lives here and only here: it never changes what the simulation computes, only when.
#include <chrono>

#include "skyweave/core/time.hpp"

namespace skyweave::io {

/// Keeps simulated time at `factor` x real time (factor 1 = real time). Sleeps when ahead; when the
/// machine cannot keep up it simply runs behind and reports the lag.
class WallClockPacer {
 public:
  explicit WallClockPacer(double factor);
  /// Blocks until wall time has caught up with `sim_now` / factor.
  void wait_until(SimTime sim_now);
  /// The run stood still for `held` (paused from the live view): pacing goes on from where it stopped instead of
  /// racing to catch up.
  void hold(std::chrono::steady_clock::duration held) { start_ += held; }
  /// Seconds of wall time since construction.
  double elapsed_s() const;
  /// How far simulated time is behind its pacing target, in simulated seconds (>= 0).
  double lag_s() const { return lag_s_; }

 private:
  double factor_;
  std::chrono::steady_clock::time_point start_;
  double lag_s_ = 0.0;
};

/// Wall time since construction, for reports (never fed into the simulation).
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace skyweave::io
