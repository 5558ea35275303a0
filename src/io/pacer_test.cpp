// WallClockPacer against the steady clock. Only bounds that hold on any machine, however loaded, are asserted:
// sleeping never ends early, and lag is at least what the test itself waited.
#include "skyweave/io/pacer.hpp"

#include <gtest/gtest.h>

namespace skyweave::io {
namespace {

/// Spins (without sleeping) until `pacer` has existed for `s` seconds of wall time.
void spin_until(const WallClockPacer& pacer, double s) {
  while (pacer.elapsed_s() < s) {
  }
}

TEST(Pacer, WaitsUntilWallTimeCatchesUpWithSimTime) {
  WallClockPacer pacer(1.0);
  pacer.wait_until(SimTime::from_seconds(0.03));
  EXPECT_GE(pacer.elapsed_s(), 0.03);
}

TEST(Pacer, FactorScalesSimTimeToWallTime) {
  WallClockPacer pacer(0.5);  // half real time: 20 ms simulated take 40 ms of wall time (1x would take 20)
  pacer.wait_until(SimTime::from_seconds(0.02));
  EXPECT_GE(pacer.elapsed_s(), 0.04);
}

TEST(Pacer, BehindScheduleReportsLagInSimSecondsWithoutSleeping) {
  WallClockPacer pacer(10.0);
  spin_until(pacer, 0.02);  // the "simulation" was slow: 20 ms wall = 0.2 s simulated behind at 10x
  pacer.wait_until(SimTime::from_seconds(0.0));
  EXPECT_GE(pacer.lag_s(), 0.2);
  // catching up (a target ahead of the wall clock again) clears the lag
  pacer.wait_until(SimTime::from_seconds(pacer.elapsed_s() * 10.0 + 2.0));  // 200 ms ahead
  EXPECT_EQ(pacer.lag_s(), 0.0);
}

TEST(Stopwatch, CountsUp) {
  const Stopwatch w;
  const double a = w.elapsed_s();
  WallClockPacer(1.0).wait_until(SimTime::from_seconds(0.01));
  EXPECT_GE(w.elapsed_s(), a + 0.01);
}

}  // namespace
}  // namespace skyweave::io
