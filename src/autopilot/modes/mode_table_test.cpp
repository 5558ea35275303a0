// The mode table: one row per implemented mode, in mode-number order, and Vehicle's lookups agree with it.
#include "modes/mode_table.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "modes/modes.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

TEST(ModeTable, RowsAreInModeNumberOrderWithUniqueNames) {
  const auto table = mode_table();
  ASSERT_FALSE(table.empty());
  std::set<std::string> names;
  for (size_t i = 0; i < table.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(static_cast<uint32_t>(table[i - 1].number), static_cast<uint32_t>(table[i].number));
    }
    EXPECT_TRUE(names.insert(table[i].name).second) << table[i].name;
    EXPECT_EQ(find_mode_info(static_cast<uint32_t>(table[i].number)), &table[i]);
  }
  EXPECT_EQ(find_mode_info(8), nullptr);   // not an ArduCopter mode number
  EXPECT_EQ(find_mode_info(1), nullptr);   // ACRO: an ArduCopter mode this autopilot does not have
  EXPECT_EQ(find_mode_info(1000), nullptr);
}

TEST(ModeTable, VehicleBuildsOneModePerRowAndFindsItByNumber) {
  Vehicle v(CopterConfig{});
  const auto table = mode_table();
  ASSERT_EQ(v.modes().size(), table.size());
  for (size_t i = 0; i < table.size(); ++i) {
    const uint32_t number = static_cast<uint32_t>(table[i].number);
    Mode* m = v.find_mode(number);
    ASSERT_NE(m, nullptr) << table[i].name;
    EXPECT_EQ(m, v.modes()[i].get());
    EXPECT_EQ(m->number(), table[i].number);
    EXPECT_STREQ(m->name(), table[i].name);
  }
  EXPECT_EQ(v.find_mode(1), nullptr);
  EXPECT_STREQ(v.current_mode_name(), "STABILIZE");
}

TEST(ModeTable, StandardModesFollowArduCopter) {
  // ArduPilot Copter mode.h: the modes that map to a MAV_STANDARD_MODE
  EXPECT_EQ(find_mode_info(16)->standard_mode, StandardMode::PositionHold);  // POSHOLD
  EXPECT_EQ(find_mode_info(7)->standard_mode, StandardMode::Orbit);          // CIRCLE
  EXPECT_EQ(find_mode_info(2)->standard_mode, StandardMode::AltitudeHold);   // ALT_HOLD
  EXPECT_EQ(find_mode_info(6)->standard_mode, StandardMode::SafeRecovery);   // RTL
  EXPECT_EQ(find_mode_info(3)->standard_mode, StandardMode::Mission);        // AUTO
  EXPECT_EQ(find_mode_info(9)->standard_mode, StandardMode::Land);           // LAND
  EXPECT_EQ(find_mode_info(4)->standard_mode, StandardMode::NonStandard);    // GUIDED
}

TEST(ModeTable, SetModeUsesTheTable) {
  Vehicle v(CopterConfig{});
  EXPECT_TRUE(v.set_mode(static_cast<uint32_t>(ModeNumber::Loiter), ModeReason::Gcs));
  EXPECT_STREQ(v.current_mode_name(), "LOITER");
  EXPECT_EQ(v.mode_number(), 5u);
  EXPECT_FALSE(v.set_mode(1, ModeReason::Gcs));  // ACRO is not implemented
  EXPECT_EQ(v.mode_number(), 5u);
  ASSERT_FALSE(v.texts().empty());
  EXPECT_EQ(v.texts().back().text, "No such mode");
}

}  // namespace
}  // namespace skyweave::autopilot
