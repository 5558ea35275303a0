// COMMAND_LONG / COMMAND_INT: exactly one COMMAND_ACK per command, with ArduCopter's result for each case
// (ArduCopter/GCS_MAVLink_Copter.cpp, libraries/GCS_MAVLink/GCS_Common.cpp). COMMAND_LONG is treated as COMMAND_INT;
// location commands get the frame ArduPilot gives them.
#include <cmath>

#include "copter_impl.hpp"
#include "standard_modes.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

// MAV_RESULT
constexpr uint8_t kAccepted = 0;
constexpr uint8_t kTemporarilyRejected = 1;
constexpr uint8_t kDenied = 2;
constexpr uint8_t kUnsupported = 3;
constexpr uint8_t kFailed = 4;

// MAV_CMD
constexpr uint16_t kNavLoiterUnlim = 17;
constexpr uint16_t kNavReturnToLaunch = 20;
constexpr uint16_t kNavLand = 21;
constexpr uint16_t kNavTakeoff = 22;
constexpr uint16_t kDoSetMode = 176;
constexpr uint16_t kDoReposition = 192;
constexpr uint16_t kRunPrearmChecks = 401;
constexpr uint16_t kComponentArmDisarm = 400;
constexpr uint16_t kGetHomePosition = 410;
constexpr uint16_t kGetMessageInterval = 510;
constexpr uint16_t kSetMessageInterval = 511;
constexpr uint16_t kRequestMessage = 512;
constexpr uint16_t kRequestAutopilotCapabilities = 520;

constexpr uint16_t kConditionYaw = 115;
constexpr uint16_t kDoChangeSpeed = 178;
constexpr uint16_t kDoSetHome = 179;
constexpr uint16_t kDoLandStart = 189;
constexpr uint16_t kDoPauseContinue = 193;
constexpr uint16_t kDoSetMissionCurrent = 224;
constexpr uint16_t kMissionStart = 300;

constexpr float kForceArm = 2989.0f;
constexpr float kForceArmDisarm = 21196.0f;
constexpr uint8_t kFrameGlobalRelativeAlt = 3;

}  // namespace

void Copter::Impl::handle_command(const CommandSource& src, const CommandRequest& cmd) {
  const uint8_t result = run_command(src, cmd);
  mavlink::CommandAck ack;
  ack.command = cmd.command;
  ack.result = result;
  ack.progress = 0;
  ack.result_param2 = 0;
  ack.target_system = src.sysid;
  ack.target_component = src.compid;
  src.channel.sender.send(ack, src.channel.outbox);
}

uint8_t Copter::Impl::run_command(const CommandSource& src, const CommandRequest& cmd) {
  Vehicle& v = vehicle;
  switch (cmd.command) {
    case kComponentArmDisarm: {
      if (cmd.param1 == 1.0f) {
        if (v.armed()) return kAccepted;
        const bool force = cmd.param2 == kForceArm || cmd.param2 == kForceArmDisarm;
        return v.arm(ArmMethod::Mavlink, force) ? kAccepted : kFailed;
      }
      if (cmd.param1 == 0.0f) {
        if (!v.armed()) return kAccepted;
        if (!v.land_complete() && cmd.param2 != kForceArmDisarm) {
          v.send_text(Severity::Critical, "Disarm: vehicle is flying");
          return kFailed;
        }
        v.disarm("MAVLINK");
        return kAccepted;
      }
      return kUnsupported;
    }
    case kNavTakeoff: {
      // COMMAND_LONG takeoffs are given GLOBAL_RELATIVE_ALT; COMMAND_INT must say so itself
      const uint8_t frame = cmd.is_int ? cmd.frame : kFrameGlobalRelativeAlt;
      if (frame != kFrameGlobalRelativeAlt) return kDenied;
      const bool must_navigate = cmd.param3 == 0.0f;
      const double alt_m = cmd.z;
      if (!v.armed() || !v.land_complete()) return kFailed;
      if (!v.mode().has_user_takeoff(must_navigate)) return kFailed;
      if (!std::isfinite(alt_m) || alt_m <= v.alt_above_home_m()) return kFailed;
      if (!v.mode().do_user_takeoff_start(alt_m)) return kFailed;
      v.set_auto_armed(true);
      return kAccepted;
    }
    case kDoSetMode: {
      const uint32_t base_mode = static_cast<uint32_t>(cmd.param1);
      if ((base_mode & 1u) == 0) return kDenied;
      return v.set_mode(static_cast<uint32_t>(cmd.param2), ModeReason::Gcs) ? kAccepted : kFailed;
    }
    case kNavLand:
      return v.set_mode(static_cast<uint32_t>(ModeNumber::Land), ModeReason::Command) ? kAccepted : kFailed;
    case kNavReturnToLaunch:
      return v.set_mode(static_cast<uint32_t>(ModeNumber::Rtl), ModeReason::Command) ? kAccepted : kFailed;
    case kNavLoiterUnlim:
      return v.set_mode(static_cast<uint32_t>(ModeNumber::Loiter), ModeReason::Command) ? kAccepted : kFailed;
    case kDoReposition:
      // a location command needs a frame: not over COMMAND_LONG
      if (!cmd.is_int) return kUnsupported;
      return run_reposition(cmd);
    case kDoChangeSpeed: {
      const int type = static_cast<int>(cmd.param1);
      if (!(cmd.param2 > 0.0f) || type < 0 || type > 3) return kDenied;
      // only the modes that fly the waypoint controller take a new speed
      const uint32_t m = v.mode_number();
      if (m != static_cast<uint32_t>(ModeNumber::Guided) && m != static_cast<uint32_t>(ModeNumber::Auto) &&
          m != static_cast<uint32_t>(ModeNumber::Rtl)) {
        return kFailed;
      }
      if (type <= 1) v.speed_override_xy = cmd.param2;
      if (type == 2) v.speed_override_up = cmd.param2;
      if (type == 3) v.speed_override_dn = cmd.param2;
      return kAccepted;
    }
    case kMissionStart: {
      if (cmd.param1 != 0.0f || cmd.param2 != 0.0f) return kDenied;
      if (!v.set_mode(static_cast<uint32_t>(ModeNumber::Auto), ModeReason::Command)) return kFailed;
      v.set_auto_armed(true);
      return kAccepted;
    }
    case kDoSetMissionCurrent:
      if (auto_mode == nullptr || !auto_mode->set_current(static_cast<uint16_t>(cmd.param1))) return kFailed;
      return kAccepted;
    case kDoSetHome: {
      if (cmd.param1 == 1.0f) {
        v.set_home_to_current();
        v.home_changed = true;
        return kAccepted;
      }
      // COMMAND_LONG: lat/lon in param5/6 (already in x/y), alt AMSL in param7
      if (cmd.x == 0.0 && cmd.y == 0.0) return kFailed;
      if (std::fabs(cmd.x) > 90.0 || std::fabs(cmd.y) > 180.0) return kFailed;
      double alt = cmd.z;
      if (cmd.is_int && (cmd.frame == 3 || cmd.frame == 6)) alt = v.home().geo.alt_m + cmd.z;
      if (!v.set_home(GeoPoint{cmd.x, cmd.y, alt})) return kFailed;
      v.home_changed = true;
      return kAccepted;
    }
    case kConditionYaw: {
      if (cmd.param1 < 0.0f || cmd.param1 > 360.0f || (cmd.param4 != 0.0f && cmd.param4 != 1.0f)) return kFailed;
      if (&v.mode() == guided) {
        const double dir = cmd.param3 < 0.0f ? -1.0 : 1.0;
        const double deg = cmd.param4 == 1.0f ? v.yaw_rad() * 180.0 / 3.14159265358979323846 + dir * cmd.param1
                                              : cmd.param1;
        guided->set_yaw(deg * 3.14159265358979323846 / 180.0);
      }
      return kAccepted;
    }
    case kDoPauseContinue: {
      const bool in_auto = &v.mode() == auto_mode;
      const bool in_guided = &v.mode() == guided;
      if (cmd.param1 == 0.0f) {
        if (in_auto) return auto_mode->pause() ? kAccepted : kFailed;
        if (in_guided) return guided->pause() ? kAccepted : kFailed;
        return kFailed;
      }
      if (cmd.param1 == 1.0f) {
        if (in_auto) return auto_mode->resume() ? kAccepted : kFailed;
        if (in_guided) return guided->resume() ? kAccepted : kFailed;
        return kFailed;
      }
      return kDenied;
    }
    case kDoLandStart:
      // AUTO_RTL (DO_LAND_START missions) is not implemented
      return v.set_mode(static_cast<uint32_t>(ModeNumber::AutoRtl), ModeReason::Command) ? kAccepted : kFailed;
    case kRunPrearmChecks:
      return v.armed() ? kTemporarilyRejected : kAccepted;
    case kSetMessageInterval: {
      if (cmd.param3 != 0.0f) return kDenied;
      const uint32_t id = static_cast<uint32_t>(cmd.param1);
      return src.channel.streams.set_interval_us(id, cmd.param2, v.now()) ? kAccepted : kDenied;
    }
    case kGetMessageInterval: {
      mavlink::MessageInterval mi;
      mi.message_id = static_cast<uint16_t>(cmd.param1);
      mi.interval_us = src.channel.streams.interval_us(static_cast<uint32_t>(cmd.param1));
      src.channel.sender.send(mi, src.channel.outbox);
      return kAccepted;
    }
    case kRequestMessage: {
      const uint32_t id = static_cast<uint32_t>(cmd.param1);
      if (id == mavlink::AvailableModes::kId) {  // param2: 1-based mode index, 0 = all
        const float index = cmd.param2;
        if (!(index >= 0.0f) || index != std::floor(index)) return kFailed;
        return send_available_modes(v, static_cast<uint32_t>(index), src.channel.sender, src.channel.outbox) ? kAccepted
                                                                                                            : kFailed;
      }
      if (!can_send_on_request(id)) return kFailed;
      src.channel.queued.push_back(id);
      return kAccepted;
    }
    case kRequestAutopilotCapabilities:
      if (cmd.param1 != 1.0f) return kFailed;
      src.channel.queued.push_back(mavlink::AutopilotVersion::kId);
      return kAccepted;
    case kGetHomePosition:
      if (!v.home().set) return kFailed;
      src.channel.queued.push_back(mavlink::HomePosition::kId);
      return kAccepted;
    default:
      return kUnsupported;
  }
}

}  // namespace skyweave::autopilot
