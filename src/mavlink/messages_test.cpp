// Checks the compile-time layout computed from each message's field table against mavlink.md §6: id, name,
// CRC_EXTRA, base and full lengths and the wire order of every field (the table below is data copied from §6).
#include "skyweave/mavlink/messages.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "skyweave/mavlink/codec.hpp"

namespace skyweave::mavlink {
namespace {

struct Expected {
  uint32_t id;
  const char* name;
  int crc_extra;
  int base_len;
  int full_len;
  const char* wire;  // "type name, ..." in wire order; " | " starts the extensions
};

// mavlink.md §6 (ranges like "servo1_raw … servo8_raw" expanded).
const std::vector<Expected> kTable = {
    {0, "HEARTBEAT", 50, 9, 9,
     "uint32_t custom_mode, uint8_t type, uint8_t autopilot, uint8_t base_mode, uint8_t system_status, uint8_t mavlink_version"},
    {1, "SYS_STATUS", 124, 31, 43,
     "uint32_t onboard_control_sensors_present, uint32_t onboard_control_sensors_enabled, uint32_t onboard_control_sensors_health, uint16_t load, uint16_t voltage_battery, int16_t current_battery, uint16_t drop_rate_comm, uint16_t errors_comm, uint16_t errors_count1, uint16_t errors_count2, uint16_t errors_count3, uint16_t errors_count4, int8_t battery_remaining | uint32_t onboard_control_sensors_present_extended, uint32_t onboard_control_sensors_enabled_extended, uint32_t onboard_control_sensors_health_extended"},
    {2, "SYSTEM_TIME", 137, 12, 12,
     "uint64_t time_unix_usec, uint32_t time_boot_ms"},
    {4, "PING", 237, 14, 14,
     "uint64_t time_usec, uint32_t seq, uint8_t target_system, uint8_t target_component"},
    {11, "SET_MODE", 89, 6, 6,
     "uint32_t custom_mode, uint8_t target_system, uint8_t base_mode"},
    {20, "PARAM_REQUEST_READ", 214, 20, 20,
     "int16_t param_index, uint8_t target_system, uint8_t target_component, char[16] param_id"},
    {21, "PARAM_REQUEST_LIST", 159, 2, 2,
     "uint8_t target_system, uint8_t target_component"},
    {22, "PARAM_VALUE", 220, 25, 25,
     "float param_value, uint16_t param_count, uint16_t param_index, char[16] param_id, uint8_t param_type"},
    {23, "PARAM_SET", 168, 23, 23,
     "float param_value, uint8_t target_system, uint8_t target_component, char[16] param_id, uint8_t param_type"},
    {24, "GPS_RAW_INT", 24, 30, 52,
     "uint64_t time_usec, int32_t lat, int32_t lon, int32_t alt, uint16_t eph, uint16_t epv, uint16_t vel, uint16_t cog, uint8_t fix_type, uint8_t satellites_visible | int32_t alt_ellipsoid, uint32_t h_acc, uint32_t v_acc, uint32_t vel_acc, uint32_t hdg_acc, uint16_t yaw"},
    {29, "SCALED_PRESSURE", 115, 14, 16,
     "uint32_t time_boot_ms, float press_abs, float press_diff, int16_t temperature | int16_t temperature_press_diff"},
    {30, "ATTITUDE", 39, 28, 28,
     "uint32_t time_boot_ms, float roll, float pitch, float yaw, float rollspeed, float pitchspeed, float yawspeed"},
    {32, "LOCAL_POSITION_NED", 185, 28, 28,
     "uint32_t time_boot_ms, float x, float y, float z, float vx, float vy, float vz"},
    {33, "GLOBAL_POSITION_INT", 104, 28, 28,
     "uint32_t time_boot_ms, int32_t lat, int32_t lon, int32_t alt, int32_t relative_alt, int16_t vx, int16_t vy, int16_t vz, uint16_t hdg"},
    {36, "SERVO_OUTPUT_RAW", 222, 21, 37,
     "uint32_t time_usec, uint16_t servo1_raw, uint16_t servo2_raw, uint16_t servo3_raw, uint16_t servo4_raw, uint16_t servo5_raw, uint16_t servo6_raw, uint16_t servo7_raw, uint16_t servo8_raw, uint8_t port | uint16_t servo9_raw, uint16_t servo10_raw, uint16_t servo11_raw, uint16_t servo12_raw, uint16_t servo13_raw, uint16_t servo14_raw, uint16_t servo15_raw, uint16_t servo16_raw"},
    {39, "MISSION_ITEM", 254, 37, 38,
     "float param1, float param2, float param3, float param4, float x, float y, float z, uint16_t seq, uint16_t command, uint8_t target_system, uint8_t target_component, uint8_t frame, uint8_t current, uint8_t autocontinue | uint8_t mission_type"},
    {40, "MISSION_REQUEST", 230, 4, 5,
     "uint16_t seq, uint8_t target_system, uint8_t target_component | uint8_t mission_type"},
    {41, "MISSION_SET_CURRENT", 28, 4, 4,
     "uint16_t seq, uint8_t target_system, uint8_t target_component"},
    {42, "MISSION_CURRENT", 28, 2, 18,
     "uint16_t seq | uint16_t total, uint8_t mission_state, uint8_t mission_mode, uint32_t mission_id, uint32_t fence_id, uint32_t rally_points_id"},
    {43, "MISSION_REQUEST_LIST", 132, 2, 3,
     "uint8_t target_system, uint8_t target_component | uint8_t mission_type"},
    {44, "MISSION_COUNT", 221, 4, 9,
     "uint16_t count, uint8_t target_system, uint8_t target_component | uint8_t mission_type, uint32_t opaque_id"},
    {45, "MISSION_CLEAR_ALL", 232, 2, 3,
     "uint8_t target_system, uint8_t target_component | uint8_t mission_type"},
    {46, "MISSION_ITEM_REACHED", 11, 2, 2,
     "uint16_t seq"},
    {47, "MISSION_ACK", 153, 3, 8,
     "uint8_t target_system, uint8_t target_component, uint8_t type | uint8_t mission_type, uint32_t opaque_id"},
    {49, "GPS_GLOBAL_ORIGIN", 39, 12, 20,
     "int32_t latitude, int32_t longitude, int32_t altitude | uint64_t time_usec"},
    {51, "MISSION_REQUEST_INT", 196, 4, 5,
     "uint16_t seq, uint8_t target_system, uint8_t target_component | uint8_t mission_type"},
    {62, "NAV_CONTROLLER_OUTPUT", 183, 26, 26,
     "float nav_roll, float nav_pitch, float alt_error, float aspd_error, float xtrack_error, int16_t nav_bearing, int16_t target_bearing, uint16_t wp_dist"},
    {65, "RC_CHANNELS", 118, 42, 42,
     "uint32_t time_boot_ms, uint16_t chan1_raw, uint16_t chan2_raw, uint16_t chan3_raw, uint16_t chan4_raw, uint16_t chan5_raw, uint16_t chan6_raw, uint16_t chan7_raw, uint16_t chan8_raw, uint16_t chan9_raw, uint16_t chan10_raw, uint16_t chan11_raw, uint16_t chan12_raw, uint16_t chan13_raw, uint16_t chan14_raw, uint16_t chan15_raw, uint16_t chan16_raw, uint16_t chan17_raw, uint16_t chan18_raw, uint8_t chancount, uint8_t rssi"},
    {66, "REQUEST_DATA_STREAM", 148, 6, 6,
     "uint16_t req_message_rate, uint8_t target_system, uint8_t target_component, uint8_t req_stream_id, uint8_t start_stop"},
    {69, "MANUAL_CONTROL", 243, 11, 30,
     "int16_t x, int16_t y, int16_t z, int16_t r, uint16_t buttons, uint8_t target | uint16_t buttons2, uint8_t enabled_extensions, int16_t s, int16_t t, int16_t aux1, int16_t aux2, int16_t aux3, int16_t aux4, int16_t aux5, int16_t aux6"},
    {70, "RC_CHANNELS_OVERRIDE", 124, 18, 38,
     "uint16_t chan1_raw, uint16_t chan2_raw, uint16_t chan3_raw, uint16_t chan4_raw, uint16_t chan5_raw, uint16_t chan6_raw, uint16_t chan7_raw, uint16_t chan8_raw, uint8_t target_system, uint8_t target_component | uint16_t chan9_raw, uint16_t chan10_raw, uint16_t chan11_raw, uint16_t chan12_raw, uint16_t chan13_raw, uint16_t chan14_raw, uint16_t chan15_raw, uint16_t chan16_raw, uint16_t chan17_raw, uint16_t chan18_raw"},
    {73, "MISSION_ITEM_INT", 38, 37, 38,
     "float param1, float param2, float param3, float param4, int32_t x, int32_t y, float z, uint16_t seq, uint16_t command, uint8_t target_system, uint8_t target_component, uint8_t frame, uint8_t current, uint8_t autocontinue | uint8_t mission_type"},
    {74, "VFR_HUD", 20, 20, 20,
     "float airspeed, float groundspeed, float alt, float climb, int16_t heading, uint16_t throttle"},
    {75, "COMMAND_INT", 158, 35, 35,
     "float param1, float param2, float param3, float param4, int32_t x, int32_t y, float z, uint16_t command, uint8_t target_system, uint8_t target_component, uint8_t frame, uint8_t current, uint8_t autocontinue"},
    {76, "COMMAND_LONG", 152, 33, 33,
     "float param1, float param2, float param3, float param4, float param5, float param6, float param7, uint16_t command, uint8_t target_system, uint8_t target_component, uint8_t confirmation"},
    {77, "COMMAND_ACK", 143, 3, 10,
     "uint16_t command, uint8_t result | uint8_t progress, int32_t result_param2, uint8_t target_system, uint8_t target_component"},
    {82, "SET_ATTITUDE_TARGET", 49, 39, 51,
     "uint32_t time_boot_ms, float[4] q, float body_roll_rate, float body_pitch_rate, float body_yaw_rate, float thrust, uint8_t target_system, uint8_t target_component, uint8_t type_mask | float[3] thrust_body"},
    {83, "ATTITUDE_TARGET", 22, 37, 37,
     "uint32_t time_boot_ms, float[4] q, float body_roll_rate, float body_pitch_rate, float body_yaw_rate, float thrust, uint8_t type_mask"},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53,
     "uint32_t time_boot_ms, float x, float y, float z, float vx, float vy, float vz, float afx, float afy, float afz, float yaw, float yaw_rate, uint16_t type_mask, uint8_t target_system, uint8_t target_component, uint8_t coordinate_frame"},
    {85, "POSITION_TARGET_LOCAL_NED", 140, 51, 51,
     "uint32_t time_boot_ms, float x, float y, float z, float vx, float vy, float vz, float afx, float afy, float afz, float yaw, float yaw_rate, uint16_t type_mask, uint8_t coordinate_frame"},
    {86, "SET_POSITION_TARGET_GLOBAL_INT", 5, 53, 53,
     "uint32_t time_boot_ms, int32_t lat_int, int32_t lon_int, float alt, float vx, float vy, float vz, float afx, float afy, float afz, float yaw, float yaw_rate, uint16_t type_mask, uint8_t target_system, uint8_t target_component, uint8_t coordinate_frame"},
    {87, "POSITION_TARGET_GLOBAL_INT", 150, 51, 51,
     "uint32_t time_boot_ms, int32_t lat_int, int32_t lon_int, float alt, float vx, float vy, float vz, float afx, float afy, float afz, float yaw, float yaw_rate, uint16_t type_mask, uint8_t coordinate_frame"},
    {109, "RADIO_STATUS", 185, 9, 9,
     "uint16_t rxerrors, uint16_t fixed, uint8_t rssi, uint8_t remrssi, uint8_t txbuf, uint8_t noise, uint8_t remnoise"},
    {111, "TIMESYNC", 34, 16, 18,
     "int64_t tc1, int64_t ts1 | uint8_t target_system, uint8_t target_component"},
    {141, "ALTITUDE", 47, 32, 32,
     "uint64_t time_usec, float altitude_monotonic, float altitude_amsl, float altitude_local, float altitude_relative, float altitude_terrain, float bottom_clearance"},
    {147, "BATTERY_STATUS", 154, 36, 54,
     "int32_t current_consumed, int32_t energy_consumed, int16_t temperature, uint16_t[10] voltages, int16_t current_battery, uint8_t id, uint8_t battery_function, uint8_t type, int8_t battery_remaining | int32_t time_remaining, uint8_t charge_state, uint16_t[4] voltages_ext, uint8_t mode, uint32_t fault_bitmask"},
    {148, "AUTOPILOT_VERSION", 178, 60, 78,
     "uint64_t capabilities, uint64_t uid, uint32_t flight_sw_version, uint32_t middleware_sw_version, uint32_t os_sw_version, uint32_t board_version, uint16_t vendor_id, uint16_t product_id, uint8_t[8] flight_custom_version, uint8_t[8] middleware_custom_version, uint8_t[8] os_custom_version | uint8_t[18] uid2"},
    {193, "EKF_STATUS_REPORT", 71, 22, 26,
     "float velocity_variance, float pos_horiz_variance, float pos_vert_variance, float compass_variance, float terrain_alt_variance, uint16_t flags | float airspeed_variance"},
    {241, "VIBRATION", 90, 32, 32,
     "uint64_t time_usec, float vibration_x, float vibration_y, float vibration_z, uint32_t clipping_0, uint32_t clipping_1, uint32_t clipping_2"},
    {242, "HOME_POSITION", 104, 52, 60,
     "int32_t latitude, int32_t longitude, int32_t altitude, float x, float y, float z, float[4] q, float approach_x, float approach_y, float approach_z | uint64_t time_usec"},
    {244, "MESSAGE_INTERVAL", 95, 6, 6,
     "int32_t interval_us, uint16_t message_id"},
    {245, "EXTENDED_SYS_STATE", 130, 2, 2,
     "uint8_t vtol_state, uint8_t landed_state"},
    {253, "STATUSTEXT", 83, 51, 54,
     "uint8_t severity, char[50] text | uint16_t id, uint8_t chunk_seq"},
    {435, "AVAILABLE_MODES", 134, 46, 46,
     "uint32_t custom_mode, uint32_t properties, uint8_t number_modes, uint8_t mode_index, uint8_t standard_mode, char[35] mode_name"},
    {436, "CURRENT_MODE", 193, 9, 9,
     "uint32_t custom_mode, uint32_t intended_custom_mode, uint8_t standard_mode"},
    {437, "AVAILABLE_MODES_MONITOR", 30, 1, 1,
     "uint8_t seq"},
};

template <class M>
std::string wire_description() {
  using L = detail::Layout<M>;
  std::string s;
  bool in_ext = false;
  for (size_t i : L::kWireOrder) {
    const detail::FieldMeta& m = L::kMeta[i];
    if (m.is_extension && !in_ext) {
      s += " | ";
      in_ext = true;
    } else if (!s.empty()) {
      s += ", ";
    }
    s += std::string(m.type_name);
    if (m.count != 0) s += "[" + std::to_string(m.count) + "]";
    s += " " + std::string(m.name);
  }
  return s;
}

struct Computed {
  std::string name;
  int crc_extra;
  int base_len;
  int full_len;
  std::string wire;
};

std::map<uint32_t, Computed> computed_table() {
  std::map<uint32_t, Computed> out;
  for_each_message_type([&](auto type) {
    using M = typename decltype(type)::type;
    out[M::kId] = Computed{M::kName, MessageTraits<M>::kCrcExtra, MessageTraits<M>::kBaseLen,
                           MessageTraits<M>::kFullLen, wire_description<M>()};
  });
  return out;
}

TEST(Messages, TableHasAll56Messages) {
  EXPECT_EQ(kTable.size(), 56u);
  EXPECT_EQ(kMessageCount, 56u);
  EXPECT_EQ(all_messages().size(), 56u);
}

TEST(Messages, ComputedLayoutMatchesReferenceTable) {
  const auto computed = computed_table();
  for (const Expected& e : kTable) {
    SCOPED_TRACE(e.name);
    const auto it = computed.find(e.id);
    ASSERT_NE(it, computed.end()) << "message id " << e.id << " not declared";
    EXPECT_EQ(it->second.name, e.name);
    EXPECT_EQ(it->second.crc_extra, e.crc_extra);
    EXPECT_EQ(it->second.base_len, e.base_len);
    EXPECT_EQ(it->second.full_len, e.full_len);
    EXPECT_EQ(it->second.wire, e.wire);
  }
}

TEST(Messages, RegistryMatchesReferenceTable) {
  for (const Expected& e : kTable) {
    SCOPED_TRACE(e.name);
    const MessageInfo* info = find_message(e.id);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->id, e.id);
    EXPECT_STREQ(info->name, e.name);
    EXPECT_EQ(info->crc_extra, e.crc_extra);
    EXPECT_EQ(info->base_len, e.base_len);
    EXPECT_EQ(info->full_len, e.full_len);
  }
}

TEST(Messages, RegistryIsSortedAndRejectsUnknownIds) {
  const auto all = all_messages();
  for (size_t i = 1; i < all.size(); ++i) EXPECT_LT(all[i - 1].id, all[i].id);
  EXPECT_EQ(find_message(3), nullptr);
  EXPECT_EQ(find_message(256), nullptr);  // SETUP_SIGNING is not in skyweave's set
  EXPECT_EQ(find_message(0xFFFFFF), nullptr);
  EXPECT_EQ(find_message(438), nullptr);
}

TEST(Messages, OffsetsFollowWireOrderWithoutPadding) {
  using L = detail::Layout<Heartbeat>;
  // XML order: type, autopilot, base_mode, custom_mode, system_status, mavlink_version
  EXPECT_EQ(L::kOffsets[3], 0u);  // custom_mode first on the wire
  EXPECT_EQ(L::kOffsets[0], 4u);
  EXPECT_EQ(L::kOffsets[1], 5u);
  EXPECT_EQ(L::kOffsets[2], 6u);
  EXPECT_EQ(L::kOffsets[4], 7u);
  EXPECT_EQ(L::kOffsets[5], 8u);
}

TEST(Messages, StringHelpersPadAndDoNotTerminateAtFullLength) {
  ParamValue pv;
  set_string(pv.param_id, "WPNAV_SPEED");
  EXPECT_EQ(get_string(pv.param_id), "WPNAV_SPEED");
  EXPECT_EQ(pv.param_id[11], '\0');
  EXPECT_EQ(pv.param_id[15], '\0');

  set_string(pv.param_id, "ABCDEFGHIJKLMNOP");  // exactly 16: no terminator
  EXPECT_EQ(get_string(pv.param_id), "ABCDEFGHIJKLMNOP");
  set_string(pv.param_id, "ABCDEFGHIJKLMNOPQRS");  // truncated to 16
  EXPECT_EQ(get_string(pv.param_id), "ABCDEFGHIJKLMNOP");
  set_string(pv.param_id, "X");  // shorter again: old characters cleared
  EXPECT_EQ(get_string(pv.param_id), "X");
  EXPECT_EQ(pv.param_id[1], '\0');

  Statustext st;
  const std::string fifty(50, 'z');
  set_string(st.text, fifty);
  EXPECT_EQ(get_string(st.text), fifty);
}

}  // namespace
}  // namespace skyweave::mavlink
