// Fidelity against ArduCopter SITL (issue 15): the single-MAV take-off, step, hold and LAND mission measured from its
// run folder (analysis/flight.cpp, the code behind docs/fidelity.md) must keep every segment within its tolerance of
// ArduCopter 4.7.0-dev SITL's figure; and SITL's GPS/EKF start-up (ekf_warmup_s) delays arming, not the mission.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run_helpers.hpp"
#include "skyweave/analysis/flight.hpp"

namespace skyweave::testing {
namespace {

TEST(Fidelity, EverySegmentIsWithinItsToleranceOfArduCopterSitl) {
  const std::string dir = run_scenario("scenarios/fidelity.yaml", "fidelity");
  const auto rows = analysis::compare_with_sitl(analysis::measure_flight(dir, 1, {}));
  std::printf("%s", analysis::fidelity_markdown(rows).c_str());
  int checked = 0;
  for (const auto& r : rows) {
    EXPECT_TRUE(r.within()) << r.segment << ": " << r.skyweave << " " << r.unit << " vs SITL " << r.sitl;
    if (!std::isnan(r.sitl)) ++checked;
  }
  EXPECT_EQ(checked, 9);  // every segment with a SITL figure is checked
}

TEST(Fidelity, EkfWarmupDelaysArmingAndTheMissionRetriesUntilReady) {
  const std::string dir = run_scenario("scenarios/fidelity.yaml", "fidelity-ekf", {{"ekf_warmup_s", "42"}});
  const auto run = analysis::load_run(dir);
  const double armed = first_event(run, 1, "ARM");
  EXPECT_GE(armed, 42.0);  // refused (MAV_RESULT_FAILED) until the simulated EKF is ready ...
  EXPECT_LT(armed, 43.5);  // ... and the mission's next retry (1 s later at most) arms it
  EXPECT_GT(first_event(run, 1, "MISSION_END"), armed);
  EXPECT_GT(first_event(run, 1, "DISARM"), armed);
  // the flight after arming is the same flight
  const auto f = analysis::measure_flight(dir, 1, {});
  EXPECT_NEAR(f.arm_to_liftoff_s, 4.04, 0.404);
}

}  // namespace
}  // namespace skyweave::testing
