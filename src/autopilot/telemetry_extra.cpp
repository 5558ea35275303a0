// The less frequent telemetry: HOME_POSITION, AUTOPILOT_VERSION (capabilities), SYSTEM_TIME, BATTERY_STATUS,
// SCALED_PRESSURE, NAV_CONTROLLER_OUTPUT, POSITION_TARGET_GLOBAL_INT, SERVO_OUTPUT_RAW, RC_CHANNELS,
// EKF_STATUS_REPORT, VIBRATION, CURRENT_MODE, AVAILABLE_MODES_MONITOR. Values follow ArduCopter SITL's conventions
// (ArduPilot GCS_Common.cpp, libraries/SITL).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "modes/mode.hpp"
#include "standard_modes.hpp"
#include "telemetry_messages.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// MISSION_FLOAT|PARAM_FLOAT|MISSION_INT|COMMAND_INT|SET_ATTITUDE_TARGET|SET_POSITION_TARGET_LOCAL_NED|
// SET_POSITION_TARGET_GLOBAL_INT|FLIGHT_TERMINATION|COMPASS_CALIBRATION|MAVLINK2 (no FTP, fence or rally lists)
constexpr uint64_t kCapabilities = 1 | 2 | 4 | 8 | 64 | 128 | 256 | 2048 | 4096 | 8192;
// ArduCopter 4.6.3, type OFFICIAL
constexpr uint32_t kFlightSwVersion = (4u << 24) | (6u << 16) | (3u << 8) | 255u;

int32_t deg_e7(double deg) { return static_cast<int32_t>(std::llround(deg * 1e7)); }
uint16_t pwm_us(double normalised) {
  return static_cast<uint16_t>(std::lround(1000.0 + 1000.0 * std::clamp(normalised, 0.0, 1.0)));
}

bool send_home_position(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  if (!v.home().set) return false;
  mavlink::HomePosition m;
  m.latitude = deg_e7(v.home().geo.lat_deg);
  m.longitude = deg_e7(v.home().geo.lon_deg);
  m.altitude = static_cast<int32_t>(std::lround(v.home().geo.alt_m * 1000.0));
  m.x = static_cast<float>(v.home().ned_m.x());
  m.y = static_cast<float>(v.home().ned_m.y());
  m.z = static_cast<float>(v.home().ned_m.z());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  m.q = {nan, nan, nan, nan};
  m.approach_x = m.approach_y = m.approach_z = 0.0f;
  m.time_usec = static_cast<uint64_t>((v.now() - v.boot_time()).count_ns() / 1000);
  return out.send(m);
}

bool send_autopilot_version(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::AutopilotVersion m;
  m.capabilities = kCapabilities;
  m.flight_sw_version = kFlightSwVersion;
  m.middleware_sw_version = 0;
  m.os_sw_version = 0;
  m.board_version = 0;
  const char hash[8] = {'s', 'k', 'y', 'w', 'e', 'a', 'v', 'e'};
  std::copy(hash, hash + 8, m.flight_custom_version.begin());
  m.vendor_id = 0x1209;
  m.product_id = 0x5740;
  m.uid = 0x5357000000000000ULL | v.sysid();
  return out.send(m);
}

bool send_system_time(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::SystemTime m;
  m.time_unix_usec = kSimEpochUnixUs + v.now().micros();
  m.time_boot_ms = v.time_boot_ms();
  return out.send(m);
}

bool send_battery_status(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::BatteryStatus m;
  m.id = 0;
  m.battery_function = 0;
  m.type = 1;  // LIPO
  m.temperature = std::numeric_limits<int16_t>::max();
  m.voltages.fill(std::numeric_limits<uint16_t>::max());
  m.voltages[0] = static_cast<uint16_t>(std::lround(v.voltage_v() * 1000.0));
  m.current_battery = static_cast<int16_t>(std::lround(v.current_a() * 100.0));
  m.current_consumed = static_cast<int32_t>(std::lround(v.consumed_mah()));
  m.energy_consumed = static_cast<int32_t>(std::lround(v.energy_j() / 100.0));  // hJ
  m.battery_remaining = static_cast<int8_t>(v.battery_remaining_pct());
  m.time_remaining = 0;
  m.charge_state = 1;  // OK
  return out.send(m);
}

bool send_scaled_pressure(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  // the barometer's latest sample (ISA at the altitude plus its noise; power/barometer.hpp)
  mavlink::ScaledPressure m;
  m.time_boot_ms = v.time_boot_ms();
  m.press_abs = static_cast<float>(v.pressure_pa() / 100.0);  // hPa
  m.press_diff = 0.0f;
  m.temperature = static_cast<int16_t>(std::lround(v.baro_temperature_c() * 100.0));  // cdegC
  return out.send(m);
}

bool send_nav_controller_output(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const QuadState& s = v.state();
  const ControlStack& st = v.stack();
  const Vec2 target = st.position.pos_target_xy();
  const Vec2 to_target = target - s.position_ned_m.head<2>();
  mavlink::NavControllerOutput m;
  m.nav_roll = static_cast<float>(st.attitude.target_roll_rad() * kRadToDeg);
  m.nav_pitch = static_cast<float>(st.attitude.target_pitch_rad() * kRadToDeg);
  const double bearing = std::atan2(to_target.y(), to_target.x()) * kRadToDeg;
  m.nav_bearing = static_cast<int16_t>(std::lround(st.attitude.target_yaw_rad() * kRadToDeg));
  m.target_bearing = static_cast<int16_t>(std::lround(bearing));
  m.wp_dist = static_cast<uint16_t>(std::min(65535.0, std::round(to_target.norm())));
  m.alt_error = static_cast<float>(st.position.pos_target_z() + s.position_ned_m.z());
  m.aspd_error = 0.0f;
  m.xtrack_error = 0.0f;
  return out.send(m);
}

bool send_position_target_global_int(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const ControlStack& st = v.stack();
  const Vec2 t = st.position.pos_target_xy();
  const GeoPoint g = v.to_geo(Vec3(t.x(), t.y(), -st.position.pos_target_z()));
  mavlink::PositionTargetGlobalInt m;
  m.time_boot_ms = v.time_boot_ms();
  m.coordinate_frame = 5;  // GLOBAL_INT (AMSL)
  m.type_mask = 0xFFF8;
  m.lat_int = deg_e7(g.lat_deg);
  m.lon_int = deg_e7(g.lon_deg);
  m.alt = static_cast<float>(g.alt_m);
  return out.send(m);
}

bool send_servo_output_raw(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const QuadState& s = v.state();
  mavlink::ServoOutputRaw m;
  m.time_usec = static_cast<uint32_t>(((v.now() - v.boot_time()).count_ns() / 1000) & 0xFFFFFFFF);
  m.port = 0;
  m.servo1_raw = pwm_us(s.motor_pwm[0]);
  m.servo2_raw = pwm_us(s.motor_pwm[1]);
  m.servo3_raw = pwm_us(s.motor_pwm[2]);
  m.servo4_raw = pwm_us(s.motor_pwm[3]);
  return out.send(m);
}

bool send_rc_channels(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const PilotInput& p = v.pilot();
  mavlink::RcChannels m;
  m.time_boot_ms = v.time_boot_ms();
  m.chancount = 16;
  auto stick = [](double x) { return static_cast<uint16_t>(std::lround(1500.0 + 400.0 * std::clamp(x, -1.0, 1.0))); };
  m.chan1_raw = stick(p.roll);
  m.chan2_raw = stick(p.pitch);
  m.chan3_raw = static_cast<uint16_t>(std::lround(1100.0 + 800.0 * std::clamp(p.throttle, 0.0, 1.0)));
  m.chan4_raw = stick(p.yaw);
  m.chan5_raw = m.chan6_raw = m.chan7_raw = m.chan8_raw = 1500;
  m.rssi = p.valid ? 255 : 0;
  return out.send(m);
}

bool send_ekf_status_report(const Vehicle&, TelemetryCache&, TelemetryOut& out) {
  mavlink::EkfStatusReport m;
  // attitude, velocity horiz/vert, pos horiz rel/abs, pos vert abs, const pos mode off, pred pos horiz rel/abs
  m.flags = 0x1 | 0x2 | 0x4 | 0x8 | 0x10 | 0x20 | 0x100 | 0x200;
  m.velocity_variance = 0.01f;
  m.pos_horiz_variance = 0.01f;
  m.pos_vert_variance = 0.01f;
  m.compass_variance = 0.01f;
  return out.send(m);
}

bool send_current_mode(const Vehicle& v, TelemetryCache&, TelemetryOut& out) { return out.send(make_current_mode(v)); }

bool send_available_modes_monitor(const Vehicle&, TelemetryCache&, TelemetryOut& out) {
  return out.send(make_available_modes_monitor());
}

bool send_vibration(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::Vibration m;
  m.time_usec = static_cast<uint64_t>((v.now() - v.boot_time()).count_ns() / 1000);
  return out.send(m);
}

bool send_mission_current(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const Mission& mi = v.mission();
  mavlink::MissionCurrent m;
  m.seq = mi.current;
  m.total = static_cast<uint16_t>(mi.count() - 1);
  const bool in_auto = v.mode_number() == static_cast<uint32_t>(ModeNumber::Auto);
  if (mi.count() <= 1) {
    m.mission_state = 1;  // NO_MISSION
  } else if (mi.complete) {
    m.mission_state = 5;  // COMPLETE
  } else if (in_auto && mi.started) {
    m.mission_state = 3;  // ACTIVE
  } else if (mi.started) {
    m.mission_state = 4;  // PAUSED
  } else {
    m.mission_state = 2;  // NOT_STARTED
  }
  m.mission_mode = in_auto ? 1 : 0;
  return out.send(m);
}

constexpr std::array<TelemetryEntry, 14> kExtraEntries{{
    {mavlink::HomePosition::kId, send_home_position},
    {mavlink::AutopilotVersion::kId, send_autopilot_version},
    {mavlink::SystemTime::kId, send_system_time},
    {mavlink::BatteryStatus::kId, send_battery_status},
    {mavlink::ScaledPressure::kId, send_scaled_pressure},
    {mavlink::NavControllerOutput::kId, send_nav_controller_output},
    {mavlink::PositionTargetGlobalInt::kId, send_position_target_global_int},
    {mavlink::ServoOutputRaw::kId, send_servo_output_raw},
    {mavlink::RcChannels::kId, send_rc_channels},
    {mavlink::EkfStatusReport::kId, send_ekf_status_report},
    {mavlink::Vibration::kId, send_vibration},
    {mavlink::MissionCurrent::kId, send_mission_current},
    {mavlink::CurrentMode::kId, send_current_mode},
    {mavlink::AvailableModesMonitor::kId, send_available_modes_monitor},
}};

}  // namespace

std::span<const TelemetryEntry> extra_telemetry_entries() { return kExtraEntries; }

}  // namespace skyweave::autopilot
