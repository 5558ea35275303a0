#include "telemetry_messages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "modes/mode.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// MAV_SYS_STATUS_SENSOR bits skyweave's simulated copter has
constexpr uint32_t kSensorsPresent = 0x1 | 0x2 | 0x4 | 0x8 | 0x20 | 0x400 | 0x800 | 0x1000 | 0x2000 | 0x4000 | 0x8000 |
                                     0x10000 | 0x200000 | 0x2000000 | 0x10000000;
constexpr uint32_t kMotorOutputs = 0x8000;
constexpr uint32_t kRcReceiver = 0x10000;
constexpr uint32_t kPrearmCheck = 0x10000000;

int32_t deg_e7(double deg) { return static_cast<int32_t>(std::llround(deg * 1e7)); }
int16_t cm_s(double m_s) { return static_cast<int16_t>(std::clamp(std::lround(m_s * 100.0), -32767L, 32767L)); }
double wrap_360(double deg) {
  deg = std::fmod(deg, 360.0);
  return deg < 0.0 ? deg + 360.0 : deg;
}
double yaw_deg(const Vehicle& v) { return wrap_360(v.euler().z() * kRadToDeg); }

bool send_heartbeat(const Vehicle& v, TelemetryCache&, TelemetryOut& out) { return out.send(make_heartbeat(v)); }

bool send_sys_status(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::SysStatus m;
  m.onboard_control_sensors_present = kSensorsPresent;
  uint32_t enabled = kSensorsPresent & ~(kMotorOutputs | kPrearmCheck | kRcReceiver);
  if (v.armed()) enabled |= kMotorOutputs;
  if (!v.armed()) enabled |= kPrearmCheck;  // pre-arm checks run while disarmed
  if (v.pilot().valid) enabled |= kRcReceiver;
  m.onboard_control_sensors_enabled = enabled;
  // PREARM_CHECK is healthy when the pre-arm checks pass: not while the simulated EKF is starting up
  m.onboard_control_sensors_health = v.position_estimate_ok() ? kSensorsPresent : (kSensorsPresent & ~kPrearmCheck);
  m.load = 150;
  m.voltage_battery = static_cast<uint16_t>(std::lround(v.voltage_v() * 1000.0));
  m.current_battery = static_cast<int16_t>(std::lround(v.current_a() * 100.0));
  m.battery_remaining = static_cast<int8_t>(v.battery_remaining_pct());
  return out.send(m);
}

/// Course over ground in cdeg; 0 when too slow for a meaningful course.
uint16_t course_cdeg(const Vec3& velocity_ned_m_s) {
  const double gs = velocity_ned_m_s.head<2>().norm();
  if (!(gs > 0.2)) return 0;
  const double deg = wrap_360(std::atan2(velocity_ned_m_s.y(), velocity_ned_m_s.x()) * kRadToDeg);
  return static_cast<uint16_t>(std::lround(deg * 100.0)) % 36000;
}

bool send_gps_raw_int(const Vehicle& v, TelemetryCache& cache, TelemetryOut& out) {
  const GeoPoint& g = cache.position(v);
  const QuadState& s = v.state();
  mavlink::GpsRawInt m;
  m.time_usec = static_cast<uint64_t>((v.now() - v.boot_time()).count_ns() / 1000);
  m.fix_type = 6;  // RTK_FIXED, as SITL's simulated u-blox reports
  m.lat = deg_e7(g.lat_deg);
  m.lon = deg_e7(g.lon_deg);
  m.alt = static_cast<int32_t>(std::lround(g.alt_m * 1000.0));
  m.eph = 121;
  m.epv = 200;
  m.vel = static_cast<uint16_t>(std::lround(s.velocity_ned_m_s.head<2>().norm() * 100.0));
  m.cog = course_cdeg(s.velocity_ned_m_s);
  m.satellites_visible = 10;
  m.alt_ellipsoid = m.alt;
  m.h_acc = 300;
  m.v_acc = 500;
  m.vel_acc = 100;
  return out.send(m);
}

bool send_attitude(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const QuadState& s = v.state();
  mavlink::Attitude m;
  m.time_boot_ms = v.time_boot_ms();
  m.roll = static_cast<float>(v.euler().x());
  m.pitch = static_cast<float>(v.euler().y());
  m.yaw = static_cast<float>(v.euler().z());
  m.rollspeed = static_cast<float>(s.gyro_body_rad_s.x());
  m.pitchspeed = static_cast<float>(s.gyro_body_rad_s.y());
  m.yawspeed = static_cast<float>(s.gyro_body_rad_s.z());
  return out.send(m);
}

bool send_local_position_ned(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  const QuadState& s = v.state();
  mavlink::LocalPositionNed m;
  m.time_boot_ms = v.time_boot_ms();
  m.x = static_cast<float>(s.position_ned_m.x());
  m.y = static_cast<float>(s.position_ned_m.y());
  m.z = static_cast<float>(s.position_ned_m.z());
  m.vx = static_cast<float>(s.velocity_ned_m_s.x());
  m.vy = static_cast<float>(s.velocity_ned_m_s.y());
  m.vz = static_cast<float>(s.velocity_ned_m_s.z());
  return out.send(m);
}

bool send_global_position_int(const Vehicle& v, TelemetryCache& cache, TelemetryOut& out) {
  const GeoPoint& g = cache.position(v);
  const QuadState& s = v.state();
  mavlink::GlobalPositionInt m;
  m.time_boot_ms = v.time_boot_ms();
  m.lat = deg_e7(g.lat_deg);
  m.lon = deg_e7(g.lon_deg);
  m.alt = static_cast<int32_t>(std::lround(g.alt_m * 1000.0));
  m.relative_alt = static_cast<int32_t>(std::lround(v.alt_above_home_m() * 1000.0));
  m.vx = cm_s(s.velocity_ned_m_s.x());
  m.vy = cm_s(s.velocity_ned_m_s.y());
  m.vz = cm_s(s.velocity_ned_m_s.z());
  m.hdg = static_cast<uint16_t>(std::lround(yaw_deg(v) * 100.0) % 36000);
  return out.send(m);
}

bool send_vfr_hud(const Vehicle& v, TelemetryCache& cache, TelemetryOut& out) {
  const GeoPoint& g = cache.position(v);
  const QuadState& s = v.state();
  mavlink::VfrHud m;
  const double gs = s.velocity_ned_m_s.head<2>().norm();
  m.airspeed = static_cast<float>(gs);
  m.groundspeed = static_cast<float>(gs);
  m.heading = static_cast<int16_t>(std::lround(yaw_deg(v)) % 360);
  m.throttle = static_cast<uint16_t>(std::lround(std::clamp(v.stack().motors.throttle_out(), 0.0, 1.0) * 100.0));
  m.alt = static_cast<float>(g.alt_m);
  m.climb = static_cast<float>(-s.velocity_ned_m_s.z());
  return out.send(m);
}

bool send_extended_sys_state(const Vehicle& v, TelemetryCache&, TelemetryOut& out) {
  mavlink::ExtendedSysState m;
  m.vtol_state = 0;
  m.landed_state = landed_state(v);
  return out.send(m);
}

constexpr std::array<TelemetryEntry, 8> kStreamEntries{{
    {mavlink::Heartbeat::kId, send_heartbeat},
    {mavlink::SysStatus::kId, send_sys_status},
    {mavlink::GpsRawInt::kId, send_gps_raw_int},
    {mavlink::Attitude::kId, send_attitude},
    {mavlink::LocalPositionNed::kId, send_local_position_ned},
    {mavlink::GlobalPositionInt::kId, send_global_position_int},
    {mavlink::VfrHud::kId, send_vfr_hud},
    {mavlink::ExtendedSysState::kId, send_extended_sys_state},
}};

/// Every sender, sorted by message id (built once).
const std::vector<TelemetryEntry>& table() {
  static const std::vector<TelemetryEntry> entries = [] {
    std::vector<TelemetryEntry> all(kStreamEntries.begin(), kStreamEntries.end());
    const auto extra = extra_telemetry_entries();
    all.insert(all.end(), extra.begin(), extra.end());
    std::sort(all.begin(), all.end(),
              [](const TelemetryEntry& a, const TelemetryEntry& b) { return a.msgid < b.msgid; });
    return all;
  }();
  return entries;
}

const TelemetryEntry* find_entry(uint32_t msgid) {
  const auto& t = table();
  const auto it =
      std::lower_bound(t.begin(), t.end(), msgid, [](const TelemetryEntry& e, uint32_t id) { return e.msgid < id; });
  return it != t.end() && it->msgid == msgid ? &*it : nullptr;
}

}  // namespace

bool telemetry_supported(uint32_t msgid) { return find_entry(msgid) != nullptr; }

const GeoPoint& TelemetryCache::position(const Vehicle& v) {
  if (!valid_) {
    geo_ = v.to_geo(v.state().position_ned_m);
    valid_ = true;
  }
  return geo_;
}

mavlink::Heartbeat make_heartbeat(const Vehicle& v) {
  mavlink::Heartbeat hb;
  hb.type = 2;       // MAV_TYPE_QUADROTOR
  hb.autopilot = 3;  // MAV_AUTOPILOT_ARDUPILOTMEGA
  hb.custom_mode = v.mode_number();
  // CUSTOM_MODE_ENABLED | STABILIZE_ENABLED | MANUAL_INPUT_ENABLED, + GUIDED, + SAFETY_ARMED
  uint8_t base = 1 | 16 | 64;
  if (v.mode().guided_flag()) base |= 8;
  if (v.armed()) base |= 128;
  hb.base_mode = base;
  if (v.any_failsafe()) {
    hb.system_status = 5;  // CRITICAL
  } else if (v.land_complete()) {
    hb.system_status = 3;  // STANDBY
  } else {
    hb.system_status = 4;  // ACTIVE
  }
  hb.mavlink_version = 3;
  return hb;
}

uint8_t landed_state(const Vehicle& v) {
  if (v.land_complete()) return 1;         // ON_GROUND
  if (v.mode().is_landing()) return 4;     // LANDING
  if (v.mode().is_taking_off()) return 3;  // TAKEOFF
  return 2;                                // IN_AIR
}

bool send_telemetry(uint32_t msgid, const Vehicle& v, TelemetryCache& cache, mavlink::Sender& sender,
                    mavlink::FrameBuffer& out) {
  const TelemetryEntry* e = find_entry(msgid);
  if (e == nullptr) return false;
  TelemetryOut to{sender, out};
  return e->send(v, cache, to);
}

}  // namespace skyweave::autopilot
