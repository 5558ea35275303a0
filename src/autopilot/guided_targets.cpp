// Guided-mode targets from MAVLink: SET_POSITION_TARGET_GLOBAL_INT / _LOCAL_NED (type_mask dispatch, frames,
// ArduCopter/GCS_MAVLink_Copter.cpp, mode_guided.cpp) and MAV_CMD_DO_REPOSITION (COMMAND_INT). Targets are ignored
// outside a guided mode.
#include <cmath>

#include "copter_impl.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

// type_mask bits: 1 = ignore
constexpr uint16_t kIgnorePos = 0x7;
constexpr uint16_t kIgnoreVel = 0x38;
constexpr uint16_t kIgnoreAcc = 0x1C0;
constexpr uint16_t kForceSet = 0x200;
constexpr uint16_t kIgnoreYaw = 0x400;
constexpr uint16_t kIgnoreYawRate = 0x800;

bool valid_latlon(int32_t lat_e7, int32_t lon_e7) {
  return lat_e7 >= -900000000 && lat_e7 <= 900000000 && lon_e7 >= -1800000000 && lon_e7 <= 1800000000;
}

}  // namespace

namespace {

// Altitude above home for a global frame (0/5 AMSL, 3/6 relative, 10/11 terrain = relative over flat ground).
bool global_alt_above_home(const Vehicle& v, uint8_t frame, double alt_m, double& out) {
  switch (frame) {
    case 0:
    case 5:
      out = alt_m - v.home().geo.alt_m;
      return true;
    case 3:
    case 6:
    case 10:
    case 11:
      out = alt_m;
      return true;
    default:
      return false;
  }
}

}  // namespace

void Copter::Impl::handle_set_position_target_global(const mavlink::SetPositionTargetGlobalInt& m) {
  Vehicle& v = vehicle;
  if (!v.mode().in_guided_mode() || guided == nullptr || &v.mode() != guided) return;
  const uint16_t mask = m.type_mask;
  const bool pos_ignore = (mask & kIgnorePos) != 0;
  const bool vel_ignore = (mask & kIgnoreVel) != 0;
  const bool acc_ignore = (mask & kIgnoreAcc) != 0;
  if ((mask & kForceSet) && !acc_ignore) return;  // FORCE_SET with acceleration is rejected
  const bool use_yaw = (mask & kIgnoreYaw) == 0 && std::isfinite(m.yaw);
  const bool use_yaw_rate = (mask & kIgnoreYawRate) == 0 && std::isfinite(m.yaw_rate);
  Vec3 pos_ned = Vec3::Zero();
  double alt_above_home = 0.0;
  if (!pos_ignore) {
    if (!valid_latlon(m.lat_int, m.lon_int)) return;
    if (!global_alt_above_home(v, m.coordinate_frame, m.alt, alt_above_home)) return;
    const GeoPoint g{m.lat_int * 1e-7, m.lon_int * 1e-7, v.home().geo.alt_m + alt_above_home};
    pos_ned = v.to_ned(g);
    pos_ned.z() = v.home().ned_m.z() - alt_above_home;
  }
  const Vec3 vel(m.vx, m.vy, m.vz);
  if (!pos_ignore && !vel_ignore) {
    guided->set_destination_posvel(pos_ned, vel, use_yaw, m.yaw);
  } else if (pos_ignore && !vel_ignore) {
    guided->set_velocity(vel, use_yaw, m.yaw, use_yaw_rate, m.yaw_rate);
  } else if (!pos_ignore) {
    guided->set_destination(pos_ned.head<2>(), alt_above_home, use_yaw, m.yaw);
  } else {
    // acceleration-only or nothing usable: ArduCopter stops and holds
    guided->stop();
  }
}

void Copter::Impl::handle_set_position_target_local(const mavlink::SetPositionTargetLocalNed& m) {
  Vehicle& v = vehicle;
  if (!v.mode().in_guided_mode() || guided == nullptr || &v.mode() != guided) return;
  const uint8_t frame = m.coordinate_frame;
  if (frame != 1 && frame != 7 && frame != 8 && frame != 9) return;  // LOCAL_NED, LOCAL_OFFSET_NED, BODY_NED, BODY_OFFSET_NED
  const uint16_t mask = m.type_mask;
  const bool pos_ignore = (mask & kIgnorePos) != 0;
  const bool vel_ignore = (mask & kIgnoreVel) != 0;
  const bool acc_ignore = (mask & kIgnoreAcc) != 0;
  if ((mask & kForceSet) && !acc_ignore) return;
  const bool body = frame == 8 || frame == 9;
  const bool offset = frame == 7 || frame == 8 || frame == 9;
  const double yaw_now = v.yaw_rad();
  auto rotate = [&](Vec3 p) {
    if (!body) return p;
    const double c = std::cos(yaw_now), s = std::sin(yaw_now);
    return Vec3(p.x() * c - p.y() * s, p.x() * s + p.y() * c, p.z());
  };
  Vec3 pos(m.x, m.y, m.z);
  pos = rotate(pos);
  if (offset) pos += v.state().position_ned_m;
  const Vec3 vel = rotate(Vec3(m.vx, m.vy, m.vz));
  const bool use_yaw = (mask & kIgnoreYaw) == 0 && std::isfinite(m.yaw);
  const double yaw = body ? yaw_now + m.yaw : m.yaw;
  const bool use_yaw_rate = (mask & kIgnoreYawRate) == 0 && std::isfinite(m.yaw_rate);
  if (!pos_ignore && !vel_ignore) {
    guided->set_destination_posvel(pos, vel, use_yaw, yaw);
  } else if (pos_ignore && !vel_ignore) {
    guided->set_velocity(vel, use_yaw, yaw, use_yaw_rate, m.yaw_rate);
  } else if (!pos_ignore) {
    guided->set_destination(pos.head<2>(), v.home().ned_m.z() - pos.z(), use_yaw, yaw);
  } else {
    guided->stop();
  }
}

uint8_t Copter::Impl::run_reposition(const CommandRequest& cmd) {
  constexpr uint8_t kAccepted = 0, kDenied = 2, kFailed = 4;
  Vehicle& v = vehicle;
  const bool change_mode = (static_cast<int32_t>(cmd.param2) & 1) != 0;
  const bool in_guided = &v.mode() == guided;
  if (!in_guided && !change_mode) return kDenied;
  const int32_t lat_e7 = static_cast<int32_t>(std::llround(cmd.x * 1e7));
  const int32_t lon_e7 = static_cast<int32_t>(std::llround(cmd.y * 1e7));
  if (!valid_latlon(lat_e7, lon_e7) || (lat_e7 == 0 && lon_e7 == 0)) return kDenied;
  double alt_above_home = v.alt_above_home_m();
  if (std::isfinite(cmd.z) && !global_alt_above_home(v, cmd.frame, cmd.z, alt_above_home)) return kDenied;
  const Vec3 ned = v.to_ned(GeoPoint{cmd.x, cmd.y, v.home().geo.alt_m});
  if (!in_guided && !v.set_mode(static_cast<uint32_t>(ModeNumber::Guided), ModeReason::Command)) return kFailed;
  if (!guided->set_destination(ned.head<2>(), alt_above_home, false, 0.0)) return kFailed;
  return kAccepted;
}

}  // namespace skyweave::autopilot
