#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "skyweave/core/settings.hpp"

#include "service_test_support.hpp"

namespace skyweave::autopilot {
namespace {

using namespace testing;

TEST(ParamProtocol, FullListEveryIndexOnce) {
  Gcs g;
  mavlink::ParamRequestList rl;
  rl.target_system = 1;
  rl.target_component = 0;
  g.send(rl);
  g.run(2.0);
  ASSERT_FALSE(g.params.empty());
  const uint16_t count = g.params.front().param_count;
  EXPECT_GT(count, 150);
  std::set<uint16_t> seen;
  for (const auto& p : g.params) {
    EXPECT_EQ(p.param_count, count);
    EXPECT_TRUE(seen.insert(p.param_index).second) << "index " << p.param_index << " twice";
  }
  EXPECT_EQ(seen.size(), count);
  EXPECT_TRUE(g.has_text("Frame: QUAD/PLUS"));
  auto value_of = [&](const std::string& name) {
    for (const auto& p : g.params) {
      if (mavlink::get_string(p.param_id) == name) return p.param_value;
    }
    return -1.0f;
  };
  EXPECT_FLOAT_EQ(value_of("WPNAV_SPEED"), 1000.0f);
  EXPECT_FLOAT_EQ(value_of("RTL_ALT"), 1500.0f);
  EXPECT_FLOAT_EQ(value_of("DISARM_DELAY"), 10.0f);
  EXPECT_FLOAT_EQ(value_of("SYSID_THISMAV"), 1.0f);
  EXPECT_FLOAT_EQ(value_of("FRAME_CLASS"), 1.0f);
}

TEST(ParamProtocol, ReadByNameAndIndexSetAndUnknown) {
  Gcs g;
  mavlink::ParamRequestRead rr;
  rr.target_system = 1;
  rr.param_index = -1;
  mavlink::set_string(rr.param_id, "LAND_SPEED");
  g.send(rr);
  g.run(0.05);
  ASSERT_EQ(g.params.size(), 1u);
  EXPECT_FLOAT_EQ(g.params[0].param_value, 50.0f);
  EXPECT_EQ(g.params[0].param_type, 4);  // INT16
  const uint16_t idx = g.params[0].param_index;
  rr.param_index = static_cast<int16_t>(idx);
  mavlink::set_string(rr.param_id, "");
  g.send(rr);
  g.run(0.05);
  ASSERT_EQ(g.params.size(), 2u);
  EXPECT_EQ(mavlink::get_string(g.params[1].param_id), "LAND_SPEED");
  // set: echoed with index 65535
  g.set_param("LAND_SPEED", 80.0f);
  ASSERT_EQ(g.params.size(), 3u);
  EXPECT_FLOAT_EQ(g.params[2].param_value, 80.0f);
  EXPECT_EQ(g.params[2].param_index, 65535);
  // unknown name and NaN: no reply
  g.set_param("NO_SUCH_PARAM", 1.0f);
  g.set_param("LAND_SPEED", std::numeric_limits<float>::quiet_NaN());
  rr.param_index = -1;
  mavlink::set_string(rr.param_id, "NO_SUCH_PARAM");
  g.send(rr);
  g.run(0.05);
  EXPECT_EQ(g.params.size(), 3u);
  // read-only: old value and a STATUSTEXT
  g.set_param("FRAME_CLASS", 2.0f);
  ASSERT_EQ(g.params.size(), 4u);
  EXPECT_FLOAT_EQ(g.params[3].param_value, 1.0f);
  g.run(0.01);
  EXPECT_TRUE(g.has_text("Param write denied (FRAME_CLASS)"));
}

TEST(ParamProtocol, ChangesTakeEffect) {
  // a faster landing
  auto land_time = [](float land_speed_cm_s) {
    Gcs g;
    g.set_param("LAND_SPEED", land_speed_cm_s);
    g.take_off_guided(5.0f);
    EXPECT_EQ(g.command(21), kAccepted);
    return g.run_until([&] { return g.rel_alt() < 0.2; }, 30.0);
  };
  const double slow = land_time(50.0f);
  const double fast = land_time(100.0f);
  EXPECT_NEAR(slow, 10.0, 1.0);
  EXPECT_NEAR(fast, 5.3, 1.0);
  // DISARM_DELAY
  Gcs g;
  g.set_param("DISARM_DELAY", 3.0f);
  g.set_mode(4);
  g.arm();
  const double t = g.run_until([&] { return !g.copter.truth().armed; }, 10.0);
  EXPECT_NEAR(t, 3.0, 0.1);
  // SR0_ stream rates apply to channel 0 at once
  g.set_param("SR0_EXTRA3", 2.0f);
  g.msgids.clear();
  g.run(5.0);
  EXPECT_NEAR(std::count(g.msgids.begin(), g.msgids.end(), 147u), 10, 1);  // BATTERY_STATUS
}

TEST(ParamProtocol, OverridesAtBootAndUnknownOverrideThrows) {
  CopterConfig cfg = Gcs::make_config();
  cfg.param_overrides = {{"WPNAV_SPEED_UP", 100.0}};
  Gcs g(cfg);
  g.take_off_guided(10.0f);
  double peak = 0;
  g.run_until([&] {
    peak = std::max(peak, -g.copter.truth().velocity_ned_m_s.z());
    return false;
  }, 1.0);
  EXPECT_LE(peak, 1.05);
  cfg.param_overrides = {{"NOT_A_PARAM", 1.0}};
  EXPECT_THROW(Copter c(cfg), skyweave::ConfigError);
}

// Each link has its own list download; a read is answered on the asking link only; a PARAM_SET reaches every link.
TEST(ParamProtocol, DownloadsAndReadsArePerLinkSetIsBroadcast) {
  Gcs g;
  ExtraLink other(g.copter, 254, 190);
  mavlink::ParamRequestList rl;
  rl.target_system = 1;
  rl.target_component = 1;
  g.send(rl);
  run_with(g, other, 0.01);  // g's download is under way when the other link starts its own
  other.send(rl);
  run_with(g, other, 2.0);
  const auto theirs = other.received<mavlink::ParamValue>();
  ASSERT_FALSE(g.params.empty());
  ASSERT_FALSE(theirs.empty());
  EXPECT_EQ(g.params.size(), g.params.front().param_count);
  EXPECT_EQ(theirs.size(), theirs.front().param_count);
  std::set<uint16_t> indices;
  for (const auto& p : theirs) indices.insert(p.param_index);
  EXPECT_EQ(indices.size(), theirs.size());

  g.params.clear();
  other.frames.clear();
  mavlink::ParamRequestRead rr;
  rr.target_system = 1;
  rr.param_index = -1;
  mavlink::set_string(rr.param_id, "RTL_ALT");
  other.send(rr);
  run_with(g, other, 0.01);
  ASSERT_EQ(other.received<mavlink::ParamValue>().size(), 1u);
  EXPECT_TRUE(g.params.empty());

  other.frames.clear();
  g.set_param("RTL_ALT", 2000.0f);
  other.drain();
  const auto set_echo = other.received<mavlink::ParamValue>();
  ASSERT_EQ(set_echo.size(), 1u);
  EXPECT_EQ(set_echo[0].param_index, 65535);
  EXPECT_FLOAT_EQ(set_echo[0].param_value, 2000.0f);
  ASSERT_EQ(g.params.size(), 1u);
}

}  // namespace
}  // namespace skyweave::autopilot
