// COMMAND_LONG / COMMAND_INT: exactly one COMMAND_ACK per command, with ArduCopter's result for each case
// (arducopter.md §4). COMMAND_LONG is treated as COMMAND_INT; location commands get the frame ArduPilot gives them.
#include <cmath>

#include "copter_impl.hpp"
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
