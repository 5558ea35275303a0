#include "telemetry_messages.hpp"

#include <algorithm>
#include <cmath>

#include "modes/mode.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// MAV_SYS_STATUS_SENSOR bits skyweave's simulated copter has
constexpr uint32_t kSensorsPresent = 0x1 | 0x2 | 0x4 | 0x8 | 0x20 | 0x400 | 0x800 | 0x1000 | 0x2000 | 0x4000 |
                                     0x8000 | 0x10000 | 0x200000 | 0x2000000 | 0x10000000;
constexpr uint32_t kMotorOutputs = 0x8000;
constexpr uint32_t kRcReceiver = 0x10000;
constexpr uint32_t kPrearmCheck = 0x10000000;

int32_t deg_e7(double deg) { return static_cast<int32_t>(std::llround(deg * 1e7)); }
int16_t cm_s(double m_s) { return static_cast<int16_t>(std::clamp(std::lround(m_s * 100.0), -32767L, 32767L)); }
double wrap_360(double deg) {
  deg = std::fmod(deg, 360.0);
  return deg < 0.0 ? deg + 360.0 : deg;
}

}  // namespace

bool telemetry_supported(uint32_t msgid) {
  switch (msgid) {
    case mavlink::Heartbeat::kId:
    case mavlink::SysStatus::kId:
    case mavlink::GpsRawInt::kId:
    case mavlink::Attitude::kId:
    case mavlink::LocalPositionNed::kId:
    case mavlink::GlobalPositionInt::kId:
    case mavlink::VfrHud::kId:
    case mavlink::ExtendedSysState::kId:
      return true;
    default:
      return extra_telemetry_supported(msgid);
  }
}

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
  if (v.land_complete()) return 1;          // ON_GROUND
  if (v.mode().is_landing()) return 4;      // LANDING
  if (v.mode().is_taking_off()) return 3;   // TAKEOFF
  return 2;                                 // IN_AIR
}

bool send_telemetry(uint32_t msgid, const Vehicle& v, TelemetryCache& cache, mavlink::Sender& sender,
                    mavlink::FrameBuffer& out) {
  const QuadState& s = v.state();
  const Vec3& euler = v.euler();
  const double yaw_deg = wrap_360(euler.z() * kRadToDeg);
  switch (msgid) {
    case mavlink::Heartbeat::kId:
      sender.send(make_heartbeat(v), out);
      return true;
    case mavlink::SysStatus::kId: {
      mavlink::SysStatus m;
      m.onboard_control_sensors_present = kSensorsPresent;
      uint32_t enabled = kSensorsPresent & ~(kMotorOutputs | kPrearmCheck | kRcReceiver);
      if (v.armed()) enabled |= kMotorOutputs;
      if (!v.armed()) enabled |= kPrearmCheck;  // pre-arm checks run while disarmed
      if (v.pilot().valid) enabled |= kRcReceiver;
      m.onboard_control_sensors_enabled = enabled;
      m.onboard_control_sensors_health = kSensorsPresent;
      m.load = 150;
      m.voltage_battery = static_cast<uint16_t>(std::lround(v.voltage_v() * 1000.0));
      m.current_battery = static_cast<int16_t>(std::lround(v.current_a() * 100.0));
      m.battery_remaining = static_cast<int8_t>(v.battery_remaining_pct());
      sender.send(m, out);
      return true;
    }
    case mavlink::GpsRawInt::kId: {
      const GeoPoint& g = cache.position(v);
      mavlink::GpsRawInt m;
      m.time_usec = static_cast<uint64_t>((v.now() - v.boot_time()).count_ns() / 1000);
      m.fix_type = 6;  // RTK_FIXED, as SITL's simulated u-blox reports
      m.lat = deg_e7(g.lat_deg);
      m.lon = deg_e7(g.lon_deg);
      m.alt = static_cast<int32_t>(std::lround(g.alt_m * 1000.0));
      m.eph = 121;
      m.epv = 200;
      const double gs = s.velocity_ned_m_s.head<2>().norm();
      m.vel = static_cast<uint16_t>(std::lround(gs * 100.0));
      m.cog = gs > 0.2 ? static_cast<uint16_t>(std::lround(
                             wrap_360(std::atan2(s.velocity_ned_m_s.y(), s.velocity_ned_m_s.x()) * kRadToDeg) * 100.0)) % 36000
                       : 0;
      m.satellites_visible = 10;
      m.alt_ellipsoid = m.alt;
      m.h_acc = 300;
      m.v_acc = 500;
      m.vel_acc = 100;
      sender.send(m, out);
      return true;
    }
    case mavlink::Attitude::kId: {
      mavlink::Attitude m;
      m.time_boot_ms = v.time_boot_ms();
      m.roll = static_cast<float>(euler.x());
      m.pitch = static_cast<float>(euler.y());
      m.yaw = static_cast<float>(euler.z());
      m.rollspeed = static_cast<float>(s.gyro_body_rad_s.x());
      m.pitchspeed = static_cast<float>(s.gyro_body_rad_s.y());
      m.yawspeed = static_cast<float>(s.gyro_body_rad_s.z());
      sender.send(m, out);
      return true;
    }
    case mavlink::LocalPositionNed::kId: {
      mavlink::LocalPositionNed m;
      m.time_boot_ms = v.time_boot_ms();
      m.x = static_cast<float>(s.position_ned_m.x());
      m.y = static_cast<float>(s.position_ned_m.y());
      m.z = static_cast<float>(s.position_ned_m.z());
      m.vx = static_cast<float>(s.velocity_ned_m_s.x());
      m.vy = static_cast<float>(s.velocity_ned_m_s.y());
      m.vz = static_cast<float>(s.velocity_ned_m_s.z());
      sender.send(m, out);
      return true;
    }
    case mavlink::GlobalPositionInt::kId: {
      const GeoPoint& g = cache.position(v);
      mavlink::GlobalPositionInt m;
      m.time_boot_ms = v.time_boot_ms();
      m.lat = deg_e7(g.lat_deg);
      m.lon = deg_e7(g.lon_deg);
      m.alt = static_cast<int32_t>(std::lround(g.alt_m * 1000.0));
      m.relative_alt = static_cast<int32_t>(std::lround(v.alt_above_home_m() * 1000.0));
      m.vx = cm_s(s.velocity_ned_m_s.x());
      m.vy = cm_s(s.velocity_ned_m_s.y());
      m.vz = cm_s(s.velocity_ned_m_s.z());
      m.hdg = static_cast<uint16_t>(std::lround(yaw_deg * 100.0) % 36000);
      sender.send(m, out);
      return true;
    }
    case mavlink::VfrHud::kId: {
      const GeoPoint& g = cache.position(v);
      mavlink::VfrHud m;
      const double gs = s.velocity_ned_m_s.head<2>().norm();
      m.airspeed = static_cast<float>(gs);
      m.groundspeed = static_cast<float>(gs);
      m.heading = static_cast<int16_t>(std::lround(yaw_deg) % 360);
      m.throttle = static_cast<uint16_t>(std::lround(std::clamp(v.stack().motors.throttle_out(), 0.0, 1.0) * 100.0));
      m.alt = static_cast<float>(g.alt_m);
      m.climb = static_cast<float>(-s.velocity_ned_m_s.z());
      sender.send(m, out);
      return true;
    }
    case mavlink::ExtendedSysState::kId: {
      mavlink::ExtendedSysState m;
      m.vtol_state = 0;
      m.landed_state = landed_state(v);
      sender.send(m, out);
      return true;
    }
    default:
      return send_extra_telemetry(msgid, v, cache, sender, out);
  }
}

}  // namespace skyweave::autopilot
