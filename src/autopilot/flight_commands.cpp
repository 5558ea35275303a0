#include "flight_commands.hpp"

#include "location_limits.hpp"

#include <cmath>

#include "mode_lookup.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {
namespace {

using mavlink::MavCmd;
using mavlink::MavFrame;

constexpr float kForceArm = 2989.0f;
constexpr float kForceArmDisarm = 21196.0f;

MavResult accepted_if(bool ok) { return ok ? MavResult::Accepted : MavResult::Failed; }

}  // namespace

FlightCommands::FlightCommands(Vehicle& vehicle, MessageRouter& router, CommandService& commands) : vehicle_(vehicle) {
  register_mode_commands(commands);
  register_vehicle_commands(commands);
  router.on<mavlink::Heartbeat>([this](Channel&, const mavlink::Frame& f, const mavlink::Heartbeat& h) {
    if (f.sysid == vehicle_.params().get_int(ParamId::SYSID_MYGCS)) vehicle_.gcs_heartbeat();
    // the companion shares its vehicle's system id (MAVLink guide, "Companion Computers")
    if (f.sysid == vehicle_.sysid() && h.type == mavlink::to_wire(mavlink::MavType::OnboardController))
      vehicle_.companion_heartbeat();
  });
  router.on<mavlink::SetMode>([this](Channel&, const mavlink::Frame&, const mavlink::SetMode& m) {
    if (m.target_system != vehicle_.sysid()) return;
    // only custom modes are honoured (no ACK for SET_MODE)
    if (mavlink::has_flag(m.base_mode, mavlink::MavModeFlag::CustomModeEnabled)) vehicle_.set_mode(m.custom_mode, ModeReason::Gcs);
  });
}

void FlightCommands::register_mode_commands(CommandService& commands) {
  commands.add(to_wire(MavCmd::DoSetMode), [this](const CommandSource&, const CommandRequest& cmd) {
    const auto base_mode = param_as<uint32_t>(cmd.param1);
    const auto custom_mode = param_as<uint32_t>(cmd.param2);
    if (!base_mode || !custom_mode) return MavResult::Denied;
    if ((*base_mode & to_wire(mavlink::MavModeFlag::CustomModeEnabled)) == 0) return MavResult::Denied;
    return switch_to(*custom_mode, ModeReason::Gcs);
  });
  const auto to_mode = [this](ModeNumber mode) {
    return [this, mode](const CommandSource&, const CommandRequest&) {
      return switch_to(static_cast<uint32_t>(mode), ModeReason::Command);
    };
  };
  commands.add(to_wire(MavCmd::NavLand), to_mode(ModeNumber::Land));
  commands.add(to_wire(MavCmd::NavReturnToLaunch), to_mode(ModeNumber::Rtl));
  commands.add(to_wire(MavCmd::NavLoiterUnlim), to_mode(ModeNumber::Loiter));
  // AUTO_RTL (DO_LAND_START missions) is not implemented, so this fails like a refused mode change
  commands.add(to_wire(MavCmd::DoLandStart), to_mode(ModeNumber::AutoRtl));
  commands.add(to_wire(MavCmd::MissionStart),
               [this](const CommandSource&, const CommandRequest& cmd) { return mission_start(cmd); });
  commands.add(to_wire(MavCmd::DoPauseContinue),
               [this](const CommandSource&, const CommandRequest& cmd) { return pause_continue(cmd); });
}

void FlightCommands::register_vehicle_commands(CommandService& commands) {
  commands.add(to_wire(MavCmd::ComponentArmDisarm),
               [this](const CommandSource&, const CommandRequest& cmd) { return arm_disarm(cmd); });
  commands.add(to_wire(MavCmd::NavTakeoff),
               [this](const CommandSource&, const CommandRequest& cmd) { return takeoff(cmd); });
  commands.add(to_wire(MavCmd::DoChangeSpeed),
               [this](const CommandSource&, const CommandRequest& cmd) { return change_speed(cmd); });
  commands.add(to_wire(MavCmd::DoSetHome),
               [this](const CommandSource&, const CommandRequest& cmd) { return set_home(cmd); });
  commands.add(to_wire(MavCmd::RunPrearmChecks), [this](const CommandSource&, const CommandRequest&) {
    return vehicle_.armed() ? MavResult::TemporarilyRejected : MavResult::Accepted;
  });
}

MavResult FlightCommands::switch_to(uint32_t mode, ModeReason reason) {
  return accepted_if(vehicle_.set_mode(mode, reason));
}

MavResult FlightCommands::arm_disarm(const CommandRequest& cmd) {
  Vehicle& v = vehicle_;
  if (cmd.param1 == 1.0f) {
    if (v.armed()) return MavResult::Accepted;
    const bool force = cmd.param2 == kForceArm || cmd.param2 == kForceArmDisarm;
    return accepted_if(v.arm(ArmMethod::Mavlink, force));
  }
  if (cmd.param1 == 0.0f) {
    if (!v.armed()) return MavResult::Accepted;
    if (!v.land_complete() && cmd.param2 != kForceArmDisarm) {
      v.send_text(Severity::Critical, "Disarm: vehicle is flying");
      return MavResult::Failed;
    }
    v.disarm("MAVLINK");
    return MavResult::Accepted;
  }
  return MavResult::Unsupported;
}

MavResult FlightCommands::takeoff(const CommandRequest& cmd) {
  Vehicle& v = vehicle_;
  // COMMAND_LONG takeoffs are given GLOBAL_RELATIVE_ALT; COMMAND_INT must say so itself
  const uint8_t frame = cmd.is_int ? cmd.frame : to_wire(MavFrame::GlobalRelativeAlt);
  if (frame != to_wire(MavFrame::GlobalRelativeAlt)) return MavResult::Denied;
  const bool must_navigate = cmd.param3 == 0.0f;
  const double alt_m = cmd.z;
  if (!v.armed() || !v.land_complete()) return MavResult::Failed;
  if (!v.mode().has_user_takeoff(must_navigate)) return MavResult::Failed;
  if (!representable_alt_m(alt_m) || alt_m <= v.alt_above_home_m()) return MavResult::Failed;
  if (!v.mode().do_user_takeoff_start(alt_m)) return MavResult::Failed;
  v.set_auto_armed(true);
  return MavResult::Accepted;
}

MavResult FlightCommands::change_speed(const CommandRequest& cmd) {
  const int type = param_as<int>(cmd.param1).value_or(-1);
  if (!(cmd.param2 > 0.0f) || type < 0 || type > 3) return MavResult::Denied;
  // only the modes that fly the waypoint controller take a new speed
  const uint32_t m = vehicle_.mode_number();
  if (m != static_cast<uint32_t>(ModeNumber::Guided) && m != static_cast<uint32_t>(ModeNumber::Auto) &&
      m != static_cast<uint32_t>(ModeNumber::Rtl)) {
    return MavResult::Failed;
  }
  const SpeedAxis axis = type <= 1 ? SpeedAxis::Horizontal : type == 2 ? SpeedAxis::Climb : SpeedAxis::Descent;
  vehicle_.set_speed_override(axis, cmd.param2);
  return MavResult::Accepted;
}

MavResult FlightCommands::mission_start(const CommandRequest& cmd) {
  if (cmd.param1 != 0.0f || cmd.param2 != 0.0f) return MavResult::Denied;
  if (!vehicle_.set_mode(static_cast<uint32_t>(ModeNumber::Auto), ModeReason::Command)) return MavResult::Failed;
  vehicle_.set_auto_armed(true);
  return MavResult::Accepted;
}

MavResult FlightCommands::set_home(const CommandRequest& cmd) {
  Vehicle& v = vehicle_;
  if (cmd.param1 == 1.0f) {
    v.set_home_to_current();
    v.note_home_changed();
    return MavResult::Accepted;
  }
  // COMMAND_LONG: lat/lon in param5/6 (already in x/y), alt AMSL in param7
  if (cmd.x == 0.0 && cmd.y == 0.0) return MavResult::Failed;
  if (std::fabs(cmd.x) > 90.0 || std::fabs(cmd.y) > 180.0) return MavResult::Failed;
  double alt = cmd.z;
  if (cmd.is_int && (cmd.frame == 3 || cmd.frame == 6)) alt = v.home().geo.alt_m + cmd.z;
  if (!v.set_home(GeoPoint{cmd.x, cmd.y, alt})) return MavResult::Failed;
  v.note_home_changed();
  return MavResult::Accepted;
}

MavResult FlightCommands::pause_continue(const CommandRequest& cmd) {
  // param1: 0 pause (hold position), 1 continue; only AUTO and GUIDED can pause
  if (cmd.param1 != 0.0f && cmd.param1 != 1.0f) return MavResult::Denied;
  const bool pause = cmd.param1 == 0.0f;
  if (auto* m = active_mode_as<ModeAuto>(vehicle_, ModeNumber::Auto)) {
    return accepted_if(pause ? m->pause() : m->resume());
  }
  if (auto* m = active_mode_as<ModeGuided>(vehicle_, ModeNumber::Guided)) {
    return accepted_if(pause ? m->pause() : m->resume());
  }
  return MavResult::Failed;
}

}  // namespace skyweave::autopilot
