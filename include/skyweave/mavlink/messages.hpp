#pragma once
// The MAVLink messages skyweave speaks (common.xml / ardupilotmega.xml of mavlink/mavlink), declared once: each
// struct lists its members in XML order
// with their MAVLink names, and fields() lists them again as the table the codec walks (member pointer + extension
// marker). Wire order, base/full lengths and CRC_EXTRA are computed from that table at compile time
// (detail/field.hpp) and checked against the reference table in messages_test.cpp. Units as in the XML message definitions.
#include <array>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "skyweave/mavlink/detail/field.hpp"

namespace skyweave::mavlink {

/// Copies `text` into a MAVLink char array: truncated to N, NUL-padded, not terminated when exactly N long.
template <size_t N>
void set_string(std::array<char, N>& dst, std::string_view text) {
  dst.fill('\0');
  for (size_t i = 0; i < N && i < text.size(); ++i) dst[i] = text[i];
}

/// Reads a MAVLink char array up to the first NUL (or all N chars).
template <size_t N>
std::string get_string(const std::array<char, N>& src) {
  size_t n = 0;
  while (n < N && src[n] != '\0') ++n;
  return std::string(src.data(), n);
}

// F(name): base field, X(name): extension field, of the enclosing struct `Self`. #undef'd at the end of this file.
#define SKYWEAVE_MAV_F(name) ::skyweave::mavlink::detail::base_field(#name, &Self::name)
#define SKYWEAVE_MAV_X(name) ::skyweave::mavlink::detail::ext_field(#name, &Self::name)
#define SKYWEAVE_MAV_HEAD(Type, id, wire_name) \
  using Self = Type;                           \
  static constexpr uint32_t kId = id;          \
  static constexpr const char* kName = wire_name

struct Heartbeat {
  SKYWEAVE_MAV_HEAD(Heartbeat, 0, "HEARTBEAT");
  uint8_t type = 0;
  uint8_t autopilot = 0;
  uint8_t base_mode = 0;
  uint32_t custom_mode = 0;
  uint8_t system_status = 0;
  uint8_t mavlink_version = 3;  // XML type uint8_t_mavlink_version, hashed as uint8_t
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(type), SKYWEAVE_MAV_F(autopilot), SKYWEAVE_MAV_F(base_mode),
                      SKYWEAVE_MAV_F(custom_mode), SKYWEAVE_MAV_F(system_status), SKYWEAVE_MAV_F(mavlink_version)};
  }
};

struct SysStatus {
  SKYWEAVE_MAV_HEAD(SysStatus, 1, "SYS_STATUS");
  uint32_t onboard_control_sensors_present = 0;
  uint32_t onboard_control_sensors_enabled = 0;
  uint32_t onboard_control_sensors_health = 0;
  uint16_t load = 0;              // 0.1 %
  uint16_t voltage_battery = 0;   // mV
  int16_t current_battery = 0;    // 10 mA, -1 unknown
  int8_t battery_remaining = 0;   // %, -1 unknown
  uint16_t drop_rate_comm = 0;
  uint16_t errors_comm = 0;
  uint16_t errors_count1 = 0;
  uint16_t errors_count2 = 0;
  uint16_t errors_count3 = 0;
  uint16_t errors_count4 = 0;
  uint32_t onboard_control_sensors_present_extended = 0;
  uint32_t onboard_control_sensors_enabled_extended = 0;
  uint32_t onboard_control_sensors_health_extended = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(onboard_control_sensors_present), SKYWEAVE_MAV_F(onboard_control_sensors_enabled),
                      SKYWEAVE_MAV_F(onboard_control_sensors_health),  SKYWEAVE_MAV_F(load),
                      SKYWEAVE_MAV_F(voltage_battery),                 SKYWEAVE_MAV_F(current_battery),
                      SKYWEAVE_MAV_F(battery_remaining),               SKYWEAVE_MAV_F(drop_rate_comm),
                      SKYWEAVE_MAV_F(errors_comm),                     SKYWEAVE_MAV_F(errors_count1),
                      SKYWEAVE_MAV_F(errors_count2),                   SKYWEAVE_MAV_F(errors_count3),
                      SKYWEAVE_MAV_F(errors_count4),                   SKYWEAVE_MAV_X(onboard_control_sensors_present_extended),
                      SKYWEAVE_MAV_X(onboard_control_sensors_enabled_extended),
                      SKYWEAVE_MAV_X(onboard_control_sensors_health_extended)};
  }
};

struct SystemTime {
  SKYWEAVE_MAV_HEAD(SystemTime, 2, "SYSTEM_TIME");
  uint64_t time_unix_usec = 0;
  uint32_t time_boot_ms = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(time_unix_usec), SKYWEAVE_MAV_F(time_boot_ms)}; }
};

struct Ping {
  SKYWEAVE_MAV_HEAD(Ping, 4, "PING");
  uint64_t time_usec = 0;
  uint32_t seq = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_usec), SKYWEAVE_MAV_F(seq), SKYWEAVE_MAV_F(target_system),
                      SKYWEAVE_MAV_F(target_component)};
  }
};

struct SetMode {
  SKYWEAVE_MAV_HEAD(SetMode, 11, "SET_MODE");
  uint8_t target_system = 0;
  uint8_t base_mode = 0;
  uint32_t custom_mode = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(base_mode), SKYWEAVE_MAV_F(custom_mode)};
  }
};

struct ParamRequestRead {
  SKYWEAVE_MAV_HEAD(ParamRequestRead, 20, "PARAM_REQUEST_READ");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  std::array<char, 16> param_id{};
  int16_t param_index = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(param_id),
                      SKYWEAVE_MAV_F(param_index)};
  }
};

struct ParamRequestList {
  SKYWEAVE_MAV_HEAD(ParamRequestList, 21, "PARAM_REQUEST_LIST");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component)}; }
};

struct ParamValue {
  SKYWEAVE_MAV_HEAD(ParamValue, 22, "PARAM_VALUE");
  std::array<char, 16> param_id{};
  float param_value = 0;
  uint8_t param_type = 0;
  uint16_t param_count = 0;
  uint16_t param_index = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(param_id), SKYWEAVE_MAV_F(param_value), SKYWEAVE_MAV_F(param_type),
                      SKYWEAVE_MAV_F(param_count), SKYWEAVE_MAV_F(param_index)};
  }
};

struct ParamSet {
  SKYWEAVE_MAV_HEAD(ParamSet, 23, "PARAM_SET");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  std::array<char, 16> param_id{};
  float param_value = 0;
  uint8_t param_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(param_id),
                      SKYWEAVE_MAV_F(param_value), SKYWEAVE_MAV_F(param_type)};
  }
};

struct GpsRawInt {
  SKYWEAVE_MAV_HEAD(GpsRawInt, 24, "GPS_RAW_INT");
  uint64_t time_usec = 0;
  uint8_t fix_type = 0;
  int32_t lat = 0;  // degE7
  int32_t lon = 0;  // degE7
  int32_t alt = 0;  // mm MSL
  uint16_t eph = 0;
  uint16_t epv = 0;
  uint16_t vel = 0;  // cm/s
  uint16_t cog = 0;  // cdeg
  uint8_t satellites_visible = 0;
  int32_t alt_ellipsoid = 0;
  uint32_t h_acc = 0;
  uint32_t v_acc = 0;
  uint32_t vel_acc = 0;
  uint32_t hdg_acc = 0;
  uint16_t yaw = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_usec), SKYWEAVE_MAV_F(fix_type),      SKYWEAVE_MAV_F(lat),
                      SKYWEAVE_MAV_F(lon),       SKYWEAVE_MAV_F(alt),           SKYWEAVE_MAV_F(eph),
                      SKYWEAVE_MAV_F(epv),       SKYWEAVE_MAV_F(vel),           SKYWEAVE_MAV_F(cog),
                      SKYWEAVE_MAV_F(satellites_visible), SKYWEAVE_MAV_X(alt_ellipsoid), SKYWEAVE_MAV_X(h_acc),
                      SKYWEAVE_MAV_X(v_acc),     SKYWEAVE_MAV_X(vel_acc),       SKYWEAVE_MAV_X(hdg_acc),
                      SKYWEAVE_MAV_X(yaw)};
  }
};

struct ScaledPressure {
  SKYWEAVE_MAV_HEAD(ScaledPressure, 29, "SCALED_PRESSURE");
  uint32_t time_boot_ms = 0;
  float press_abs = 0;
  float press_diff = 0;
  int16_t temperature = 0;
  int16_t temperature_press_diff = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(press_abs), SKYWEAVE_MAV_F(press_diff),
                      SKYWEAVE_MAV_F(temperature), SKYWEAVE_MAV_X(temperature_press_diff)};
  }
};

struct Attitude {
  SKYWEAVE_MAV_HEAD(Attitude, 30, "ATTITUDE");
  uint32_t time_boot_ms = 0;
  float roll = 0;
  float pitch = 0;
  float yaw = 0;
  float rollspeed = 0;
  float pitchspeed = 0;
  float yawspeed = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(roll),       SKYWEAVE_MAV_F(pitch),
                      SKYWEAVE_MAV_F(yaw),          SKYWEAVE_MAV_F(rollspeed), SKYWEAVE_MAV_F(pitchspeed),
                      SKYWEAVE_MAV_F(yawspeed)};
  }
};

struct LocalPositionNed {
  SKYWEAVE_MAV_HEAD(LocalPositionNed, 32, "LOCAL_POSITION_NED");
  uint32_t time_boot_ms = 0;
  float x = 0;
  float y = 0;
  float z = 0;
  float vx = 0;
  float vy = 0;
  float vz = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(x),  SKYWEAVE_MAV_F(y), SKYWEAVE_MAV_F(z),
                      SKYWEAVE_MAV_F(vx),           SKYWEAVE_MAV_F(vy), SKYWEAVE_MAV_F(vz)};
  }
};

struct GlobalPositionInt {
  SKYWEAVE_MAV_HEAD(GlobalPositionInt, 33, "GLOBAL_POSITION_INT");
  uint32_t time_boot_ms = 0;
  int32_t lat = 0;           // degE7
  int32_t lon = 0;           // degE7
  int32_t alt = 0;           // mm AMSL
  int32_t relative_alt = 0;  // mm above home
  int16_t vx = 0;            // cm/s, NED
  int16_t vy = 0;
  int16_t vz = 0;
  uint16_t hdg = 0;  // cdeg, 65535 unknown
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(lat), SKYWEAVE_MAV_F(lon),
                      SKYWEAVE_MAV_F(alt),          SKYWEAVE_MAV_F(relative_alt), SKYWEAVE_MAV_F(vx),
                      SKYWEAVE_MAV_F(vy),           SKYWEAVE_MAV_F(vz),  SKYWEAVE_MAV_F(hdg)};
  }
};

struct ServoOutputRaw {
  SKYWEAVE_MAV_HEAD(ServoOutputRaw, 36, "SERVO_OUTPUT_RAW");
  uint32_t time_usec = 0;
  uint8_t port = 0;
  uint16_t servo1_raw = 0, servo2_raw = 0, servo3_raw = 0, servo4_raw = 0;
  uint16_t servo5_raw = 0, servo6_raw = 0, servo7_raw = 0, servo8_raw = 0;
  uint16_t servo9_raw = 0, servo10_raw = 0, servo11_raw = 0, servo12_raw = 0;
  uint16_t servo13_raw = 0, servo14_raw = 0, servo15_raw = 0, servo16_raw = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_usec),   SKYWEAVE_MAV_F(port),        SKYWEAVE_MAV_F(servo1_raw),
                      SKYWEAVE_MAV_F(servo2_raw),  SKYWEAVE_MAV_F(servo3_raw),  SKYWEAVE_MAV_F(servo4_raw),
                      SKYWEAVE_MAV_F(servo5_raw),  SKYWEAVE_MAV_F(servo6_raw),  SKYWEAVE_MAV_F(servo7_raw),
                      SKYWEAVE_MAV_F(servo8_raw),  SKYWEAVE_MAV_X(servo9_raw),  SKYWEAVE_MAV_X(servo10_raw),
                      SKYWEAVE_MAV_X(servo11_raw), SKYWEAVE_MAV_X(servo12_raw), SKYWEAVE_MAV_X(servo13_raw),
                      SKYWEAVE_MAV_X(servo14_raw), SKYWEAVE_MAV_X(servo15_raw), SKYWEAVE_MAV_X(servo16_raw)};
  }
};

struct MissionItem {
  SKYWEAVE_MAV_HEAD(MissionItem, 39, "MISSION_ITEM");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t seq = 0;
  uint8_t frame = 0;
  uint16_t command = 0;
  uint8_t current = 0;
  uint8_t autocontinue = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  float x = 0, y = 0, z = 0;
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(seq),
                      SKYWEAVE_MAV_F(frame),         SKYWEAVE_MAV_F(command),          SKYWEAVE_MAV_F(current),
                      SKYWEAVE_MAV_F(autocontinue),  SKYWEAVE_MAV_F(param1),           SKYWEAVE_MAV_F(param2),
                      SKYWEAVE_MAV_F(param3),        SKYWEAVE_MAV_F(param4),           SKYWEAVE_MAV_F(x),
                      SKYWEAVE_MAV_F(y),             SKYWEAVE_MAV_F(z),                SKYWEAVE_MAV_X(mission_type)};
  }
};

struct MissionRequest {
  SKYWEAVE_MAV_HEAD(MissionRequest, 40, "MISSION_REQUEST");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t seq = 0;
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(seq),
                      SKYWEAVE_MAV_X(mission_type)};
  }
};

struct MissionSetCurrent {
  SKYWEAVE_MAV_HEAD(MissionSetCurrent, 41, "MISSION_SET_CURRENT");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t seq = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(seq)};
  }
};

struct MissionCurrent {
  SKYWEAVE_MAV_HEAD(MissionCurrent, 42, "MISSION_CURRENT");
  uint16_t seq = 0;
  uint16_t total = 0;
  uint8_t mission_state = 0;
  uint8_t mission_mode = 0;
  uint32_t mission_id = 0;
  uint32_t fence_id = 0;
  uint32_t rally_points_id = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(seq),          SKYWEAVE_MAV_X(total),    SKYWEAVE_MAV_X(mission_state),
                      SKYWEAVE_MAV_X(mission_mode), SKYWEAVE_MAV_X(mission_id), SKYWEAVE_MAV_X(fence_id),
                      SKYWEAVE_MAV_X(rally_points_id)};
  }
};

struct MissionRequestList {
  SKYWEAVE_MAV_HEAD(MissionRequestList, 43, "MISSION_REQUEST_LIST");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_X(mission_type)};
  }
};

struct MissionCount {
  SKYWEAVE_MAV_HEAD(MissionCount, 44, "MISSION_COUNT");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t count = 0;
  uint8_t mission_type = 0;
  uint32_t opaque_id = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(count),
                      SKYWEAVE_MAV_X(mission_type), SKYWEAVE_MAV_X(opaque_id)};
  }
};

struct MissionClearAll {
  SKYWEAVE_MAV_HEAD(MissionClearAll, 45, "MISSION_CLEAR_ALL");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_X(mission_type)};
  }
};

struct MissionItemReached {
  SKYWEAVE_MAV_HEAD(MissionItemReached, 46, "MISSION_ITEM_REACHED");
  uint16_t seq = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(seq)}; }
};

struct MissionAck {
  SKYWEAVE_MAV_HEAD(MissionAck, 47, "MISSION_ACK");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t type = 0;  // MAV_MISSION_RESULT
  uint8_t mission_type = 0;
  uint32_t opaque_id = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(type),
                      SKYWEAVE_MAV_X(mission_type), SKYWEAVE_MAV_X(opaque_id)};
  }
};

struct GpsGlobalOrigin {
  SKYWEAVE_MAV_HEAD(GpsGlobalOrigin, 49, "GPS_GLOBAL_ORIGIN");
  int32_t latitude = 0;
  int32_t longitude = 0;
  int32_t altitude = 0;
  uint64_t time_usec = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(latitude), SKYWEAVE_MAV_F(longitude), SKYWEAVE_MAV_F(altitude),
                      SKYWEAVE_MAV_X(time_usec)};
  }
};

struct MissionRequestInt {
  SKYWEAVE_MAV_HEAD(MissionRequestInt, 51, "MISSION_REQUEST_INT");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t seq = 0;
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(seq),
                      SKYWEAVE_MAV_X(mission_type)};
  }
};

struct NavControllerOutput {
  SKYWEAVE_MAV_HEAD(NavControllerOutput, 62, "NAV_CONTROLLER_OUTPUT");
  float nav_roll = 0;
  float nav_pitch = 0;
  int16_t nav_bearing = 0;
  int16_t target_bearing = 0;
  uint16_t wp_dist = 0;
  float alt_error = 0;
  float aspd_error = 0;
  float xtrack_error = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(nav_roll),  SKYWEAVE_MAV_F(nav_pitch),  SKYWEAVE_MAV_F(nav_bearing),
                      SKYWEAVE_MAV_F(target_bearing), SKYWEAVE_MAV_F(wp_dist), SKYWEAVE_MAV_F(alt_error),
                      SKYWEAVE_MAV_F(aspd_error), SKYWEAVE_MAV_F(xtrack_error)};
  }
};

struct RcChannels {
  SKYWEAVE_MAV_HEAD(RcChannels, 65, "RC_CHANNELS");
  uint32_t time_boot_ms = 0;
  uint8_t chancount = 0;
  uint16_t chan1_raw = 0, chan2_raw = 0, chan3_raw = 0, chan4_raw = 0, chan5_raw = 0, chan6_raw = 0;
  uint16_t chan7_raw = 0, chan8_raw = 0, chan9_raw = 0, chan10_raw = 0, chan11_raw = 0, chan12_raw = 0;
  uint16_t chan13_raw = 0, chan14_raw = 0, chan15_raw = 0, chan16_raw = 0, chan17_raw = 0, chan18_raw = 0;
  uint8_t rssi = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(chancount),  SKYWEAVE_MAV_F(chan1_raw),
                      SKYWEAVE_MAV_F(chan2_raw),    SKYWEAVE_MAV_F(chan3_raw),  SKYWEAVE_MAV_F(chan4_raw),
                      SKYWEAVE_MAV_F(chan5_raw),    SKYWEAVE_MAV_F(chan6_raw),  SKYWEAVE_MAV_F(chan7_raw),
                      SKYWEAVE_MAV_F(chan8_raw),    SKYWEAVE_MAV_F(chan9_raw),  SKYWEAVE_MAV_F(chan10_raw),
                      SKYWEAVE_MAV_F(chan11_raw),   SKYWEAVE_MAV_F(chan12_raw), SKYWEAVE_MAV_F(chan13_raw),
                      SKYWEAVE_MAV_F(chan14_raw),   SKYWEAVE_MAV_F(chan15_raw), SKYWEAVE_MAV_F(chan16_raw),
                      SKYWEAVE_MAV_F(chan17_raw),   SKYWEAVE_MAV_F(chan18_raw), SKYWEAVE_MAV_F(rssi)};
  }
};

struct RequestDataStream {
  SKYWEAVE_MAV_HEAD(RequestDataStream, 66, "REQUEST_DATA_STREAM");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t req_stream_id = 0;
  uint16_t req_message_rate = 0;  // Hz
  uint8_t start_stop = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(req_stream_id),
                      SKYWEAVE_MAV_F(req_message_rate), SKYWEAVE_MAV_F(start_stop)};
  }
};

struct ManualControl {
  SKYWEAVE_MAV_HEAD(ManualControl, 69, "MANUAL_CONTROL");
  uint8_t target = 0;
  int16_t x = 0;
  int16_t y = 0;
  int16_t z = 0;
  int16_t r = 0;
  uint16_t buttons = 0;
  uint16_t buttons2 = 0;
  uint8_t enabled_extensions = 0;
  int16_t s = 0;
  int16_t t = 0;
  int16_t aux1 = 0, aux2 = 0, aux3 = 0, aux4 = 0, aux5 = 0, aux6 = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target),   SKYWEAVE_MAV_F(x),  SKYWEAVE_MAV_F(y),
                      SKYWEAVE_MAV_F(z),        SKYWEAVE_MAV_F(r),  SKYWEAVE_MAV_F(buttons),
                      SKYWEAVE_MAV_X(buttons2), SKYWEAVE_MAV_X(enabled_extensions), SKYWEAVE_MAV_X(s),
                      SKYWEAVE_MAV_X(t),        SKYWEAVE_MAV_X(aux1), SKYWEAVE_MAV_X(aux2),
                      SKYWEAVE_MAV_X(aux3),     SKYWEAVE_MAV_X(aux4), SKYWEAVE_MAV_X(aux5),
                      SKYWEAVE_MAV_X(aux6)};
  }
};

struct RcChannelsOverride {
  SKYWEAVE_MAV_HEAD(RcChannelsOverride, 70, "RC_CHANNELS_OVERRIDE");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t chan1_raw = 0, chan2_raw = 0, chan3_raw = 0, chan4_raw = 0, chan5_raw = 0, chan6_raw = 0;
  uint16_t chan7_raw = 0, chan8_raw = 0, chan9_raw = 0, chan10_raw = 0, chan11_raw = 0, chan12_raw = 0;
  uint16_t chan13_raw = 0, chan14_raw = 0, chan15_raw = 0, chan16_raw = 0, chan17_raw = 0, chan18_raw = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(chan1_raw),
                      SKYWEAVE_MAV_F(chan2_raw),     SKYWEAVE_MAV_F(chan3_raw),        SKYWEAVE_MAV_F(chan4_raw),
                      SKYWEAVE_MAV_F(chan5_raw),     SKYWEAVE_MAV_F(chan6_raw),        SKYWEAVE_MAV_F(chan7_raw),
                      SKYWEAVE_MAV_F(chan8_raw),     SKYWEAVE_MAV_X(chan9_raw),        SKYWEAVE_MAV_X(chan10_raw),
                      SKYWEAVE_MAV_X(chan11_raw),    SKYWEAVE_MAV_X(chan12_raw),       SKYWEAVE_MAV_X(chan13_raw),
                      SKYWEAVE_MAV_X(chan14_raw),    SKYWEAVE_MAV_X(chan15_raw),       SKYWEAVE_MAV_X(chan16_raw),
                      SKYWEAVE_MAV_X(chan17_raw),    SKYWEAVE_MAV_X(chan18_raw)};
  }
};

struct MissionItemInt {
  SKYWEAVE_MAV_HEAD(MissionItemInt, 73, "MISSION_ITEM_INT");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t seq = 0;
  uint8_t frame = 0;
  uint16_t command = 0;
  uint8_t current = 0;
  uint8_t autocontinue = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  int32_t x = 0;  // degE7 (local frames: m * 1e4)
  int32_t y = 0;
  float z = 0;  // m
  uint8_t mission_type = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(seq),
                      SKYWEAVE_MAV_F(frame),         SKYWEAVE_MAV_F(command),          SKYWEAVE_MAV_F(current),
                      SKYWEAVE_MAV_F(autocontinue),  SKYWEAVE_MAV_F(param1),           SKYWEAVE_MAV_F(param2),
                      SKYWEAVE_MAV_F(param3),        SKYWEAVE_MAV_F(param4),           SKYWEAVE_MAV_F(x),
                      SKYWEAVE_MAV_F(y),             SKYWEAVE_MAV_F(z),                SKYWEAVE_MAV_X(mission_type)};
  }
};

struct VfrHud {
  SKYWEAVE_MAV_HEAD(VfrHud, 74, "VFR_HUD");
  float airspeed = 0;     // m/s
  float groundspeed = 0;  // m/s
  int16_t heading = 0;    // deg
  uint16_t throttle = 0;  // %
  float alt = 0;          // m
  float climb = 0;        // m/s
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(airspeed), SKYWEAVE_MAV_F(groundspeed), SKYWEAVE_MAV_F(heading),
                      SKYWEAVE_MAV_F(throttle), SKYWEAVE_MAV_F(alt),         SKYWEAVE_MAV_F(climb)};
  }
};

struct CommandInt {
  SKYWEAVE_MAV_HEAD(CommandInt, 75, "COMMAND_INT");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t frame = 0;
  uint16_t command = 0;
  uint8_t current = 0;
  uint8_t autocontinue = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0;
  int32_t x = 0;  // degE7
  int32_t y = 0;
  float z = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(frame),
                      SKYWEAVE_MAV_F(command),       SKYWEAVE_MAV_F(current),          SKYWEAVE_MAV_F(autocontinue),
                      SKYWEAVE_MAV_F(param1),        SKYWEAVE_MAV_F(param2),           SKYWEAVE_MAV_F(param3),
                      SKYWEAVE_MAV_F(param4),        SKYWEAVE_MAV_F(x),                SKYWEAVE_MAV_F(y),
                      SKYWEAVE_MAV_F(z)};
  }
};

struct CommandLong {
  SKYWEAVE_MAV_HEAD(CommandLong, 76, "COMMAND_LONG");
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint16_t command = 0;
  uint8_t confirmation = 0;
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component), SKYWEAVE_MAV_F(command),
                      SKYWEAVE_MAV_F(confirmation),  SKYWEAVE_MAV_F(param1),           SKYWEAVE_MAV_F(param2),
                      SKYWEAVE_MAV_F(param3),        SKYWEAVE_MAV_F(param4),           SKYWEAVE_MAV_F(param5),
                      SKYWEAVE_MAV_F(param6),        SKYWEAVE_MAV_F(param7)};
  }
};

struct CommandAck {
  SKYWEAVE_MAV_HEAD(CommandAck, 77, "COMMAND_ACK");
  uint16_t command = 0;
  uint8_t result = 0;  // MAV_RESULT
  uint8_t progress = 0;
  int32_t result_param2 = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(command),       SKYWEAVE_MAV_F(result),       SKYWEAVE_MAV_X(progress),
                      SKYWEAVE_MAV_X(result_param2), SKYWEAVE_MAV_X(target_system), SKYWEAVE_MAV_X(target_component)};
  }
};

struct SetAttitudeTarget {
  SKYWEAVE_MAV_HEAD(SetAttitudeTarget, 82, "SET_ATTITUDE_TARGET");
  uint32_t time_boot_ms = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t type_mask = 0;
  std::array<float, 4> q{};  // w, x, y, z
  float body_roll_rate = 0;
  float body_pitch_rate = 0;
  float body_yaw_rate = 0;
  float thrust = 0;
  std::array<float, 3> thrust_body{};
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms),   SKYWEAVE_MAV_F(target_system),   SKYWEAVE_MAV_F(target_component),
                      SKYWEAVE_MAV_F(type_mask),      SKYWEAVE_MAV_F(q),               SKYWEAVE_MAV_F(body_roll_rate),
                      SKYWEAVE_MAV_F(body_pitch_rate), SKYWEAVE_MAV_F(body_yaw_rate),  SKYWEAVE_MAV_F(thrust),
                      SKYWEAVE_MAV_X(thrust_body)};
  }
};

struct AttitudeTarget {
  SKYWEAVE_MAV_HEAD(AttitudeTarget, 83, "ATTITUDE_TARGET");
  uint32_t time_boot_ms = 0;
  uint8_t type_mask = 0;
  std::array<float, 4> q{};
  float body_roll_rate = 0;
  float body_pitch_rate = 0;
  float body_yaw_rate = 0;
  float thrust = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms),   SKYWEAVE_MAV_F(type_mask),       SKYWEAVE_MAV_F(q),
                      SKYWEAVE_MAV_F(body_roll_rate), SKYWEAVE_MAV_F(body_pitch_rate), SKYWEAVE_MAV_F(body_yaw_rate),
                      SKYWEAVE_MAV_F(thrust)};
  }
};

struct SetPositionTargetLocalNed {
  SKYWEAVE_MAV_HEAD(SetPositionTargetLocalNed, 84, "SET_POSITION_TARGET_LOCAL_NED");
  uint32_t time_boot_ms = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t coordinate_frame = 0;
  uint16_t type_mask = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0;
  float yaw_rate = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component),
                      SKYWEAVE_MAV_F(coordinate_frame), SKYWEAVE_MAV_F(type_mask), SKYWEAVE_MAV_F(x),
                      SKYWEAVE_MAV_F(y),   SKYWEAVE_MAV_F(z),   SKYWEAVE_MAV_F(vx),  SKYWEAVE_MAV_F(vy),
                      SKYWEAVE_MAV_F(vz),  SKYWEAVE_MAV_F(afx), SKYWEAVE_MAV_F(afy), SKYWEAVE_MAV_F(afz),
                      SKYWEAVE_MAV_F(yaw), SKYWEAVE_MAV_F(yaw_rate)};
  }
};

struct PositionTargetLocalNed {
  SKYWEAVE_MAV_HEAD(PositionTargetLocalNed, 85, "POSITION_TARGET_LOCAL_NED");
  uint32_t time_boot_ms = 0;
  uint8_t coordinate_frame = 0;
  uint16_t type_mask = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0;
  float yaw_rate = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(coordinate_frame), SKYWEAVE_MAV_F(type_mask),
                      SKYWEAVE_MAV_F(x),   SKYWEAVE_MAV_F(y),   SKYWEAVE_MAV_F(z),   SKYWEAVE_MAV_F(vx),
                      SKYWEAVE_MAV_F(vy),  SKYWEAVE_MAV_F(vz),  SKYWEAVE_MAV_F(afx), SKYWEAVE_MAV_F(afy),
                      SKYWEAVE_MAV_F(afz), SKYWEAVE_MAV_F(yaw), SKYWEAVE_MAV_F(yaw_rate)};
  }
};

struct SetPositionTargetGlobalInt {
  SKYWEAVE_MAV_HEAD(SetPositionTargetGlobalInt, 86, "SET_POSITION_TARGET_GLOBAL_INT");
  uint32_t time_boot_ms = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  uint8_t coordinate_frame = 0;
  uint16_t type_mask = 0;
  int32_t lat_int = 0;  // degE7
  int32_t lon_int = 0;  // degE7
  float alt = 0;        // m
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0;
  float yaw_rate = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(target_system), SKYWEAVE_MAV_F(target_component),
                      SKYWEAVE_MAV_F(coordinate_frame), SKYWEAVE_MAV_F(type_mask), SKYWEAVE_MAV_F(lat_int),
                      SKYWEAVE_MAV_F(lon_int), SKYWEAVE_MAV_F(alt), SKYWEAVE_MAV_F(vx),  SKYWEAVE_MAV_F(vy),
                      SKYWEAVE_MAV_F(vz),  SKYWEAVE_MAV_F(afx), SKYWEAVE_MAV_F(afy), SKYWEAVE_MAV_F(afz),
                      SKYWEAVE_MAV_F(yaw), SKYWEAVE_MAV_F(yaw_rate)};
  }
};

struct PositionTargetGlobalInt {
  SKYWEAVE_MAV_HEAD(PositionTargetGlobalInt, 87, "POSITION_TARGET_GLOBAL_INT");
  uint32_t time_boot_ms = 0;
  uint8_t coordinate_frame = 0;
  uint16_t type_mask = 0;
  int32_t lat_int = 0;
  int32_t lon_int = 0;
  float alt = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0;
  float yaw_rate = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_boot_ms), SKYWEAVE_MAV_F(coordinate_frame), SKYWEAVE_MAV_F(type_mask),
                      SKYWEAVE_MAV_F(lat_int), SKYWEAVE_MAV_F(lon_int), SKYWEAVE_MAV_F(alt), SKYWEAVE_MAV_F(vx),
                      SKYWEAVE_MAV_F(vy),  SKYWEAVE_MAV_F(vz),  SKYWEAVE_MAV_F(afx), SKYWEAVE_MAV_F(afy),
                      SKYWEAVE_MAV_F(afz), SKYWEAVE_MAV_F(yaw), SKYWEAVE_MAV_F(yaw_rate)};
  }
};

struct RadioStatus {
  SKYWEAVE_MAV_HEAD(RadioStatus, 109, "RADIO_STATUS");
  uint8_t rssi = 0;
  uint8_t remrssi = 0;
  uint8_t txbuf = 0;
  uint8_t noise = 0;
  uint8_t remnoise = 0;
  uint16_t rxerrors = 0;
  uint16_t fixed = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(rssi),     SKYWEAVE_MAV_F(remrssi),  SKYWEAVE_MAV_F(txbuf), SKYWEAVE_MAV_F(noise),
                      SKYWEAVE_MAV_F(remnoise), SKYWEAVE_MAV_F(rxerrors), SKYWEAVE_MAV_F(fixed)};
  }
};

struct Timesync {
  SKYWEAVE_MAV_HEAD(Timesync, 111, "TIMESYNC");
  int64_t tc1 = 0;
  int64_t ts1 = 0;
  uint8_t target_system = 0;
  uint8_t target_component = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(tc1), SKYWEAVE_MAV_F(ts1), SKYWEAVE_MAV_X(target_system),
                      SKYWEAVE_MAV_X(target_component)};
  }
};

struct Altitude {
  SKYWEAVE_MAV_HEAD(Altitude, 141, "ALTITUDE");
  uint64_t time_usec = 0;
  float altitude_monotonic = 0;
  float altitude_amsl = 0;
  float altitude_local = 0;
  float altitude_relative = 0;
  float altitude_terrain = 0;
  float bottom_clearance = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_usec),         SKYWEAVE_MAV_F(altitude_monotonic),
                      SKYWEAVE_MAV_F(altitude_amsl),     SKYWEAVE_MAV_F(altitude_local),
                      SKYWEAVE_MAV_F(altitude_relative), SKYWEAVE_MAV_F(altitude_terrain),
                      SKYWEAVE_MAV_F(bottom_clearance)};
  }
};

struct BatteryStatus {
  SKYWEAVE_MAV_HEAD(BatteryStatus, 147, "BATTERY_STATUS");
  uint8_t id = 0;
  uint8_t battery_function = 0;
  uint8_t type = 0;
  int16_t temperature = 0;              // cdegC
  std::array<uint16_t, 10> voltages{};  // mV
  int16_t current_battery = 0;          // 10 mA
  int32_t current_consumed = 0;         // mAh
  int32_t energy_consumed = 0;          // hJ
  int8_t battery_remaining = 0;         // %
  int32_t time_remaining = 0;           // s
  uint8_t charge_state = 0;
  std::array<uint16_t, 4> voltages_ext{};
  uint8_t mode = 0;
  uint32_t fault_bitmask = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(id),               SKYWEAVE_MAV_F(battery_function), SKYWEAVE_MAV_F(type),
                      SKYWEAVE_MAV_F(temperature),      SKYWEAVE_MAV_F(voltages),         SKYWEAVE_MAV_F(current_battery),
                      SKYWEAVE_MAV_F(current_consumed), SKYWEAVE_MAV_F(energy_consumed),  SKYWEAVE_MAV_F(battery_remaining),
                      SKYWEAVE_MAV_X(time_remaining),   SKYWEAVE_MAV_X(charge_state),     SKYWEAVE_MAV_X(voltages_ext),
                      SKYWEAVE_MAV_X(mode),             SKYWEAVE_MAV_X(fault_bitmask)};
  }
};

struct AutopilotVersion {
  SKYWEAVE_MAV_HEAD(AutopilotVersion, 148, "AUTOPILOT_VERSION");
  uint64_t capabilities = 0;  // MAV_PROTOCOL_CAPABILITY bits
  uint32_t flight_sw_version = 0;
  uint32_t middleware_sw_version = 0;
  uint32_t os_sw_version = 0;
  uint32_t board_version = 0;
  std::array<uint8_t, 8> flight_custom_version{};
  std::array<uint8_t, 8> middleware_custom_version{};
  std::array<uint8_t, 8> os_custom_version{};
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  uint64_t uid = 0;
  std::array<uint8_t, 18> uid2{};
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(capabilities),          SKYWEAVE_MAV_F(flight_sw_version),
                      SKYWEAVE_MAV_F(middleware_sw_version), SKYWEAVE_MAV_F(os_sw_version),
                      SKYWEAVE_MAV_F(board_version),         SKYWEAVE_MAV_F(flight_custom_version),
                      SKYWEAVE_MAV_F(middleware_custom_version), SKYWEAVE_MAV_F(os_custom_version),
                      SKYWEAVE_MAV_F(vendor_id),             SKYWEAVE_MAV_F(product_id),
                      SKYWEAVE_MAV_F(uid),                   SKYWEAVE_MAV_X(uid2)};
  }
};

struct EkfStatusReport {
  SKYWEAVE_MAV_HEAD(EkfStatusReport, 193, "EKF_STATUS_REPORT");
  uint16_t flags = 0;
  float velocity_variance = 0;
  float pos_horiz_variance = 0;
  float pos_vert_variance = 0;
  float compass_variance = 0;
  float terrain_alt_variance = 0;
  float airspeed_variance = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(flags),             SKYWEAVE_MAV_F(velocity_variance),
                      SKYWEAVE_MAV_F(pos_horiz_variance), SKYWEAVE_MAV_F(pos_vert_variance),
                      SKYWEAVE_MAV_F(compass_variance),  SKYWEAVE_MAV_F(terrain_alt_variance),
                      SKYWEAVE_MAV_X(airspeed_variance)};
  }
};

struct Vibration {
  SKYWEAVE_MAV_HEAD(Vibration, 241, "VIBRATION");
  uint64_t time_usec = 0;
  float vibration_x = 0;
  float vibration_y = 0;
  float vibration_z = 0;
  uint32_t clipping_0 = 0;
  uint32_t clipping_1 = 0;
  uint32_t clipping_2 = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(time_usec),  SKYWEAVE_MAV_F(vibration_x), SKYWEAVE_MAV_F(vibration_y),
                      SKYWEAVE_MAV_F(vibration_z), SKYWEAVE_MAV_F(clipping_0), SKYWEAVE_MAV_F(clipping_1),
                      SKYWEAVE_MAV_F(clipping_2)};
  }
};

struct HomePosition {
  SKYWEAVE_MAV_HEAD(HomePosition, 242, "HOME_POSITION");
  int32_t latitude = 0;   // degE7
  int32_t longitude = 0;  // degE7
  int32_t altitude = 0;   // mm
  float x = 0, y = 0, z = 0;  // m, local NED
  std::array<float, 4> q{};
  float approach_x = 0, approach_y = 0, approach_z = 0;
  uint64_t time_usec = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(latitude),   SKYWEAVE_MAV_F(longitude),  SKYWEAVE_MAV_F(altitude),
                      SKYWEAVE_MAV_F(x),          SKYWEAVE_MAV_F(y),          SKYWEAVE_MAV_F(z),
                      SKYWEAVE_MAV_F(q),          SKYWEAVE_MAV_F(approach_x), SKYWEAVE_MAV_F(approach_y),
                      SKYWEAVE_MAV_F(approach_z), SKYWEAVE_MAV_X(time_usec)};
  }
};

struct MessageInterval {
  SKYWEAVE_MAV_HEAD(MessageInterval, 244, "MESSAGE_INTERVAL");
  uint16_t message_id = 0;
  int32_t interval_us = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(message_id), SKYWEAVE_MAV_F(interval_us)}; }
};

struct ExtendedSysState {
  SKYWEAVE_MAV_HEAD(ExtendedSysState, 245, "EXTENDED_SYS_STATE");
  uint8_t vtol_state = 0;
  uint8_t landed_state = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(vtol_state), SKYWEAVE_MAV_F(landed_state)}; }
};

struct Statustext {
  SKYWEAVE_MAV_HEAD(Statustext, 253, "STATUSTEXT");
  uint8_t severity = 0;
  std::array<char, 50> text{};
  uint16_t id = 0;
  uint8_t chunk_seq = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(severity), SKYWEAVE_MAV_F(text), SKYWEAVE_MAV_X(id), SKYWEAVE_MAV_X(chunk_seq)};
  }
};

struct AvailableModes {
  SKYWEAVE_MAV_HEAD(AvailableModes, 435, "AVAILABLE_MODES");
  uint8_t number_modes = 0;
  uint8_t mode_index = 0;
  uint8_t standard_mode = 0;
  uint32_t custom_mode = 0;
  uint32_t properties = 0;
  std::array<char, 35> mode_name{};
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(number_modes), SKYWEAVE_MAV_F(mode_index), SKYWEAVE_MAV_F(standard_mode),
                      SKYWEAVE_MAV_F(custom_mode),  SKYWEAVE_MAV_F(properties), SKYWEAVE_MAV_F(mode_name)};
  }
};

struct CurrentMode {
  SKYWEAVE_MAV_HEAD(CurrentMode, 436, "CURRENT_MODE");
  uint8_t standard_mode = 0;
  uint32_t custom_mode = 0;
  uint32_t intended_custom_mode = 0;
  static constexpr auto fields() {
    return std::tuple{SKYWEAVE_MAV_F(standard_mode), SKYWEAVE_MAV_F(custom_mode), SKYWEAVE_MAV_F(intended_custom_mode)};
  }
};

struct AvailableModesMonitor {
  SKYWEAVE_MAV_HEAD(AvailableModesMonitor, 437, "AVAILABLE_MODES_MONITOR");
  uint8_t seq = 0;
  static constexpr auto fields() { return std::tuple{SKYWEAVE_MAV_F(seq)}; }
};

#undef SKYWEAVE_MAV_F
#undef SKYWEAVE_MAV_X
#undef SKYWEAVE_MAV_HEAD

/// Every message type, sorted by id. Used to build the registry (find_message) and by visit().
using AllMessages = std::tuple<
    Heartbeat, SysStatus, SystemTime, Ping, SetMode, ParamRequestRead, ParamRequestList, ParamValue, ParamSet, GpsRawInt,
    ScaledPressure, Attitude, LocalPositionNed, GlobalPositionInt, ServoOutputRaw, MissionItem, MissionRequest,
    MissionSetCurrent, MissionCurrent, MissionRequestList, MissionCount, MissionClearAll, MissionItemReached, MissionAck,
    GpsGlobalOrigin, MissionRequestInt, NavControllerOutput, RcChannels, RequestDataStream, ManualControl,
    RcChannelsOverride, MissionItemInt, VfrHud, CommandInt, CommandLong, CommandAck, SetAttitudeTarget, AttitudeTarget,
    SetPositionTargetLocalNed, PositionTargetLocalNed, SetPositionTargetGlobalInt, PositionTargetGlobalInt, RadioStatus,
    Timesync, Altitude, BatteryStatus, AutopilotVersion, EkfStatusReport, Vibration, HomePosition, MessageInterval,
    ExtendedSysState, Statustext, AvailableModes, CurrentMode, AvailableModesMonitor>;

inline constexpr size_t kMessageCount = std::tuple_size_v<AllMessages>;

/// Calls f(std::type_identity<M>{}) for every message type, in id order.
template <class F>
constexpr void for_each_message_type(F&& f) {
  [&]<size_t... I>(std::index_sequence<I...>) {
    (f(std::type_identity<std::tuple_element_t<I, AllMessages>>{}), ...);
  }(std::make_index_sequence<kMessageCount>{});
}

/// True for the message structs above (anything with kId, kName and fields()).
template <class M>
concept Message = requires {
  { M::kId } -> std::convertible_to<uint32_t>;
  { M::kName } -> std::convertible_to<const char*>;
  M::fields();
};

}  // namespace skyweave::mavlink
