// AUTO's mission-item handlers over MAVLink: NAV_LOITER_TURNS, an unsupported NAV command (skipped), an unknown DO
// command (passed over), DO_CHANGE_SPEED, NAV_LAND at a location (fly there, then land, disarm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "skyweave/mavlink/enums.hpp"
#include "copter_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

constexpr uint16_t kTakeoff = mavlink::to_wire(mavlink::MavCmd::NavTakeoff);
constexpr uint16_t kLoiterTurns = mavlink::to_wire(mavlink::MavCmd::NavLoiterTurns);
constexpr uint16_t kNavDelay = mavlink::to_wire(mavlink::MavCmd::NavDelay);
constexpr uint16_t kSpeed = mavlink::to_wire(mavlink::MavCmd::DoChangeSpeed);
constexpr uint16_t kRoiNone = mavlink::to_wire(mavlink::MavCmd::DoSetRoiNone);
constexpr uint16_t kLand = mavlink::to_wire(mavlink::MavCmd::NavLand);

TEST(ModeAuto, LoiterTurnsSkipsUnknownItemsAndLandsAtTheLandLocation) {
  Gcs g;
  ASSERT_EQ(g.upload({g.item(1, kTakeoff, 0, 0, 6), g.item(2, kLoiterTurns, 12, 0, 6, 1.0f, 0.0f, 4.0f),
                      g.item(3, kNavDelay, 0, 0, 0, 1.0f), g.item(4, kSpeed, 0, 0, 0, 3.0f, 1.0f),
                      g.item(5, kRoiNone, 0, 0, 0), g.item(6, kLand, 0, 8, 0)}),
            0);
  ASSERT_EQ(g.set_mode(4), kAccepted);
  ASSERT_EQ(g.arm(), kAccepted);
  ASSERT_EQ(g.command(300), kAccepted);  // MISSION_START
  g.keep_frames = true;
  g.frames.clear();
  // on the circle (radius 4 m around 12 m north) once item 2 has reached its edge
  double max_radius_error = 0.0;
  std::optional<SimTime> loiter_started, loiter_done;
  const double t = g.run_until([&] {
    const auto reached = g.received<mavlink::MissionItemReached>();
    const bool turning = g.has_text("Mission: 2 LoitTurns") && reached.size() == 1;
    const double r = (g.pos().head<2>() - Eigen::Vector2d(12.0, 0.0)).norm();
    if (turning && std::fabs(r - 4.0) < 0.3 && !loiter_started) loiter_started = g.now;
    if (turning && loiter_started && (g.now - *loiter_started).seconds() > 2.0) {
      max_radius_error = std::max(max_radius_error, std::fabs(r - 4.0));
    }
    if (reached.size() >= 2 && !loiter_done) loiter_done = g.now;
    return !g.copter.truth().armed;
  }, 200.0);
  ASSERT_GT(t, 0.0);
  std::vector<uint16_t> reached;
  for (const auto& r : g.received<mavlink::MissionItemReached>()) reached.push_back(r.seq);
  // NAV_DELAY is not implemented: started and at once completed; the DO items never report reached
  const std::vector<uint16_t> expected{1, 2, 3, 6};
  EXPECT_EQ(reached, expected);
  EXPECT_TRUE(g.has_text("Mission: 3 Cmd"));
  EXPECT_TRUE(g.has_text("Reached command #3"));
  EXPECT_TRUE(g.has_text("Mission: 4 ChangeSpeed"));
  EXPECT_TRUE(g.has_text("Mission: 5 Cmd"));
  EXPECT_TRUE(g.has_text("Mission: 6 Land"));
  ASSERT_TRUE(loiter_started && loiter_done);
  EXPECT_LT(max_radius_error, 0.5);
  // one turn at the default CIRCLE_RATE of 20 deg/s takes 18 s, after settling on the edge (a few seconds)
  const double loiter_s = (*loiter_done - *loiter_started).seconds();
  EXPECT_GT(loiter_s, 18.0);
  EXPECT_LT(loiter_s, 23.0);
  // landed at the NAV_LAND location, not where the loiter ended
  EXPECT_NEAR(g.pos().x(), 0.0, 1.0);
  EXPECT_NEAR(g.pos().y(), 8.0, 1.0);
}

}  // namespace
}  // namespace skyweave::autopilot
