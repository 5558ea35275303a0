// Land detector after ArduCopter land_detector.cpp: every landed condition held for LAND_DETECTOR_TRIGGER_SEC
// (1 s), "maybe landed" after LAND_DETECTOR_MAYBE_TRIGGER_SEC (0.2 s), a flying throttle clears landed.
#include "land_detector.hpp"

#include <gtest/gtest.h>

namespace skyweave::autopilot {
namespace {

// 1/16 s steps: 16 steps are exactly LAND_DETECTOR_TRIGGER_SEC, 4 steps the first >= 0.2 s
constexpr double kDt = 0.0625;
constexpr int kTriggerSteps = 16;
constexpr int kMaybeSteps = 4;

/// Inputs of a vehicle sitting on the ground with the motors at their lower limit.
LandDetectorInputs landed_inputs() {
  LandDetectorInputs in;
  in.armed = true;
  in.motor_at_lower_limit = true;
  in.throttle_mix_at_min = true;
  in.throttle_unlimited = true;
  in.throttle_out = 0.0;
  return in;
}

/// Inputs of a hovering vehicle (not landed).
LandDetectorInputs flying_inputs() {
  LandDetectorInputs in;
  in.armed = true;
  in.throttle_unlimited = true;
  in.throttle_out = 0.39;
  return in;
}

/// A detector that has just taken off (land_complete cleared by a flying throttle).
LandDetector flying_detector() {
  LandDetector d;
  EXPECT_TRUE(d.update(flying_inputs(), kDt));
  EXPECT_FALSE(d.land_complete());
  return d;
}

TEST(LandDetector, StartsLandedAndDisarmedMeansLanded) {
  LandDetector d;
  EXPECT_TRUE(d.land_complete());
  EXPECT_TRUE(d.land_complete_maybe());
  d = flying_detector();
  LandDetectorInputs in = flying_inputs();
  in.armed = false;
  EXPECT_TRUE(d.update(in, kDt));
  EXPECT_TRUE(d.land_complete());
  EXPECT_TRUE(d.land_complete_maybe());
}

TEST(LandDetector, FlyingThrottleClearsLandedUnlessTakingOff) {
  LandDetector d;
  LandDetectorInputs in = flying_inputs();
  in.taking_off = true;  // a takeoff clears land_complete itself
  EXPECT_FALSE(d.update(in, kDt));
  EXPECT_TRUE(d.land_complete());
  in.taking_off = false;
  in.throttle_out = 0.5 * in.hover_throttle;  // not above half hover
  EXPECT_FALSE(d.update(in, kDt));
  EXPECT_TRUE(d.land_complete());
  in.throttle_unlimited = false;  // still spooling
  in.throttle_out = in.hover_throttle;
  EXPECT_FALSE(d.update(in, kDt));
  EXPECT_TRUE(d.land_complete());
  in.throttle_unlimited = true;
  EXPECT_TRUE(d.update(in, kDt));
  EXPECT_FALSE(d.land_complete());
  EXPECT_FALSE(d.land_complete_maybe());
}

TEST(LandDetector, LandsAfterConditionsHeldForTriggerTime) {
  LandDetector d = flying_detector();
  for (int i = 1; i < kTriggerSteps; ++i) {
    EXPECT_FALSE(d.update(landed_inputs(), kDt)) << i;
    EXPECT_FALSE(d.land_complete()) << i;
    EXPECT_EQ(d.land_complete_maybe(), i >= kMaybeSteps) << i;
  }
  EXPECT_TRUE(d.update(landed_inputs(), kDt));
  EXPECT_TRUE(d.land_complete());
  EXPECT_TRUE(d.land_complete_maybe());
}

TEST(LandDetector, AnyBrokenConditionRestartsTheCount) {
  LandDetectorInputs breaks[4] = {landed_inputs(), landed_inputs(), landed_inputs(), landed_inputs()};
  breaks[0].motor_at_lower_limit = false;
  breaks[1].throttle_mix_at_min = false;
  breaks[2].climb_rate_m_s = -1.0;  // |climb| must stay below LAND_DETECTOR_VEL_Z_MAX
  breaks[3].climb_rate_m_s = 1.5;
  for (const LandDetectorInputs& broken : breaks) {
    LandDetector d = flying_detector();
    for (int i = 1; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
    d.update(broken, kDt);
    EXPECT_FALSE(d.land_complete());
    EXPECT_FALSE(d.land_complete_maybe());
    // the full trigger time is needed again
    for (int i = 1; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
    EXPECT_FALSE(d.land_complete());
    d.update(landed_inputs(), kDt);
    EXPECT_TRUE(d.land_complete());
  }
}

TEST(LandDetector, SustainedAccelerationPreventsLanding) {
  LandDetector d = flying_detector();
  LandDetectorInputs in = landed_inputs();
  in.accel_ned_m_s2 = Vec3(0.0, 2.0, 0.0);  // the 1 Hz filtered |a| soon exceeds LAND_DETECTOR_ACCEL_MAX
  for (int i = 0; i < 10 * kTriggerSteps; ++i) d.update(in, kDt);
  EXPECT_FALSE(d.land_complete());
  // once the filtered acceleration has decayed, the trigger time runs
  in.accel_ned_m_s2 = Vec3::Zero();
  int steps = 0;
  while (!d.land_complete() && steps < 100) {
    d.update(in, kDt);
    ++steps;
  }
  EXPECT_TRUE(d.land_complete());
  EXPECT_GT(steps, kTriggerSteps);
}

TEST(LandDetector, BriefAccelerationSpikeIsFilteredOut) {
  LandDetector d = flying_detector();
  for (int i = 1; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
  LandDetectorInputs spike = landed_inputs();
  spike.accel_ned_m_s2 = Vec3(0.0, 0.0, 3.0);  // one step: filtered to well under 1 m/s^2
  d.update(spike, kDt);
  EXPECT_TRUE(d.land_complete());
}

TEST(LandDetector, SetLandCompleteRestartsCounting) {
  LandDetector d = flying_detector();
  for (int i = 1; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
  d.set_land_complete(false);
  d.update(landed_inputs(), kDt);
  EXPECT_FALSE(d.land_complete());
  EXPECT_FALSE(d.land_complete_maybe());
  d.set_land_complete(true);
  EXPECT_TRUE(d.land_complete());
  EXPECT_TRUE(d.land_complete_maybe());
}

TEST(LandDetector, TakeoffAfterLandingResetsTheDetector) {
  LandDetector d = flying_detector();
  for (int i = 0; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
  ASSERT_TRUE(d.land_complete());
  EXPECT_TRUE(d.update(flying_inputs(), kDt));
  EXPECT_FALSE(d.land_complete());
  EXPECT_FALSE(d.land_complete_maybe());
  // a second landing again needs the whole trigger time
  for (int i = 1; i < kTriggerSteps; ++i) d.update(landed_inputs(), kDt);
  EXPECT_FALSE(d.land_complete());
  d.update(landed_inputs(), kDt);
  EXPECT_TRUE(d.land_complete());
}

}  // namespace
}  // namespace skyweave::autopilot
