#include "guided_targets.hpp"

#include "location_limits.hpp"

#include <cmath>

#include "mode_lookup.hpp"
#include "skyweave/core/assert.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

using mavlink::MavCmd;

// type_mask bits (POSITION_TARGET_TYPEMASK): 1 = ignore
using mavlink::MavFrame;
using mavlink::PositionTargetTypemask;
constexpr uint16_t kIgnorePos = to_wire(mavlink::kIgnorePositionMask);
constexpr uint16_t kIgnoreVel = to_wire(mavlink::kIgnoreVelocityMask);
constexpr uint16_t kIgnoreAcc = to_wire(mavlink::kIgnoreAccelerationMask);
constexpr uint16_t kForceSet = to_wire(PositionTargetTypemask::ForceSet);
constexpr uint16_t kIgnoreYaw = to_wire(PositionTargetTypemask::YawIgnore);
constexpr uint16_t kIgnoreYawRate = to_wire(PositionTargetTypemask::YawRateIgnore);

bool valid_latlon(int32_t lat_e7, int32_t lon_e7) {
  return lat_e7 >= -900000000 && lat_e7 <= 900000000 && lon_e7 >= -1800000000 && lon_e7 <= 1800000000;
}

constexpr double kPi = 3.14159265358979323846;

ModeGuided& require_guided(Vehicle& v) {
  ModeGuided* guided = find_mode_as<ModeGuided>(v, ModeNumber::Guided);
  SKYWEAVE_ASSERT(guided != nullptr, "every copter has a GUIDED mode");
  return *guided;
}

// Altitude above home for a global frame (0/5 AMSL, 3/6 relative, 10/11 terrain = relative over flat ground).
bool global_alt_above_home(const Vehicle& v, uint8_t frame, double alt_m, double& out) {
  switch (static_cast<MavFrame>(frame)) {
    case MavFrame::Global:
    case MavFrame::GlobalInt: out = alt_m - v.home().geo.alt_m; return true;
    case MavFrame::GlobalRelativeAlt:
    case MavFrame::GlobalRelativeAltInt:
    case MavFrame::GlobalTerrainAlt:
    case MavFrame::GlobalTerrainAltInt: out = alt_m; return true;
    default: return false;
  }
}

}  // namespace

GuidedTargets::GuidedTargets(Vehicle& vehicle, MessageRouter& router, CommandService& commands)
    : vehicle_(vehicle), guided_(require_guided(vehicle)) {
  router.on_addressed<mavlink::SetPositionTargetGlobalInt>(
      [this](Channel&, const mavlink::Frame&, const mavlink::SetPositionTargetGlobalInt& m) {
        set_position_target_global(m);
      });
  router.on_addressed<mavlink::SetPositionTargetLocalNed>(
      [this](Channel&, const mavlink::Frame&, const mavlink::SetPositionTargetLocalNed& m) {
        set_position_target_local(m);
      });
  commands.add(to_wire(MavCmd::DoReposition), [this](const CommandSource&, const CommandRequest& cmd) {
    // a location command needs a frame: not over COMMAND_LONG
    return cmd.is_int ? reposition(cmd) : MavResult::Unsupported;
  });
  commands.add(to_wire(MavCmd::ConditionYaw),
               [this](const CommandSource&, const CommandRequest& cmd) { return condition_yaw(cmd); });
}

void GuidedTargets::set_position_target_global(const mavlink::SetPositionTargetGlobalInt& m) {
  Vehicle& v = vehicle_;
  ModeGuided* guided = active_mode_as<ModeGuided>(v, ModeNumber::Guided);
  if (!v.mode().in_guided_mode() || guided == nullptr) return;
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
    if (!representable_alt_m(alt_above_home)) return;
    const GeoPoint g{m.lat_int * 1e-7, m.lon_int * 1e-7, v.home().geo.alt_m + alt_above_home};
    pos_ned = v.to_ned(g);
    pos_ned.z() = v.home().ned_m.z() - alt_above_home;
  }
  const Vec3 vel(m.vx, m.vy, m.vz);
  if (!vel_ignore && !vel.allFinite()) return;  // a NaN or infinite velocity is no target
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

void GuidedTargets::set_position_target_local(const mavlink::SetPositionTargetLocalNed& m) {
  Vehicle& v = vehicle_;
  ModeGuided* guided = active_mode_as<ModeGuided>(v, ModeNumber::Guided);
  if (!v.mode().in_guided_mode() || guided == nullptr) return;
  const auto frame = static_cast<MavFrame>(m.coordinate_frame);
  const bool body = frame == MavFrame::BodyNed || frame == MavFrame::BodyOffsetNed;
  const bool offset = body || frame == MavFrame::LocalOffsetNed;
  if (frame != MavFrame::LocalNed && !offset) return;
  const uint16_t mask = m.type_mask;
  const bool pos_ignore = (mask & kIgnorePos) != 0;
  const bool vel_ignore = (mask & kIgnoreVel) != 0;
  const bool acc_ignore = (mask & kIgnoreAcc) != 0;
  if ((mask & kForceSet) && !acc_ignore) return;
  const double yaw_now = v.yaw_rad();
  auto rotate = [&](Vec3 p) {
    if (!body) return p;
    const double c = std::cos(yaw_now), s = std::sin(yaw_now);
    return Vec3(p.x() * c - p.y() * s, p.x() * s + p.y() * c, p.z());
  };
  Vec3 pos(m.x, m.y, m.z);
  if (!pos_ignore && !(representable_alt_m(m.x) && representable_alt_m(m.y) && representable_alt_m(m.z))) return;
  if (!vel_ignore && !Vec3(m.vx, m.vy, m.vz).allFinite()) return;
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

MavResult GuidedTargets::reposition(const CommandRequest& cmd) {
  Vehicle& v = vehicle_;
  const bool change_mode = (param_as<int32_t>(cmd.param2).value_or(0) & 1) != 0;  // MAV_DO_REPOSITION_FLAGS_CHANGE_MODE
  const bool in_guided = active_mode_as<ModeGuided>(v, ModeNumber::Guided) != nullptr;
  if (!in_guided && !change_mode) return MavResult::Denied;
  if (!(std::abs(cmd.x) <= 90.0 && std::abs(cmd.y) <= 180.0)) return MavResult::Denied;  // NaN included
  const int32_t lat_e7 = static_cast<int32_t>(std::llround(cmd.x * 1e7));
  const int32_t lon_e7 = static_cast<int32_t>(std::llround(cmd.y * 1e7));
  if (!valid_latlon(lat_e7, lon_e7) || (lat_e7 == 0 && lon_e7 == 0)) return MavResult::Denied;
  double alt_above_home = v.alt_above_home_m();
  if (std::isfinite(cmd.z) && !global_alt_above_home(v, cmd.frame, cmd.z, alt_above_home)) return MavResult::Denied;
  if (std::isfinite(cmd.z) && !representable_alt_m(alt_above_home)) return MavResult::Denied;
  const Vec3 ned = v.to_ned(GeoPoint{cmd.x, cmd.y, v.home().geo.alt_m});
  if (!in_guided && !v.set_mode(static_cast<uint32_t>(ModeNumber::Guided), ModeReason::Command)) {
    return MavResult::Failed;
  }
  ModeGuided* guided = find_mode_as<ModeGuided>(v, ModeNumber::Guided);
  if (guided == nullptr || !guided->set_destination(ned.head<2>(), alt_above_home, false, 0.0)) {
    return MavResult::Failed;
  }
  return MavResult::Accepted;
}

MavResult GuidedTargets::condition_yaw(const CommandRequest& cmd) {
  // param1 angle (deg), param3 direction (-1 ccw), param4 1 = relative to the current heading
  if (cmd.param1 < 0.0f || cmd.param1 > 360.0f || (cmd.param4 != 0.0f && cmd.param4 != 1.0f)) return MavResult::Failed;
  if (ModeGuided* guided = active_mode_as<ModeGuided>(vehicle_, ModeNumber::Guided)) {
    const double dir = cmd.param3 < 0.0f ? -1.0 : 1.0;
    const double deg = cmd.param4 == 1.0f ? vehicle_.yaw_rad() * 180.0 / kPi + dir * cmd.param1 : cmd.param1;
    guided->set_yaw(deg * kPi / 180.0);
  }
  return MavResult::Accepted;
}

}  // namespace skyweave::autopilot
