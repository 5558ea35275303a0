#pragma once
// Guided-mode targets from MAVLink: SET_POSITION_TARGET_GLOBAL_INT / _LOCAL_NED (type_mask dispatch, frames, as
// ArduCopter GCS_Mavlink.cpp handle_message_set_position_target_*), MAV_CMD_DO_REPOSITION (COMMAND_INT only) and
// MAV_CMD_CONDITION_YAW. Targets are ignored outside GUIDED. Also reports GUIDED's arrival at a position target
// (MISSION_ITEM_REACHED seq 0, as ArduCopter).
#include "command_service.hpp"
#include "message_router.hpp"
#include "modes/modes.hpp"

namespace skyweave::autopilot {

class GuidedTargets {
 public:
  GuidedTargets(Vehicle& vehicle, MessageRouter& router, CommandService& commands);
  GuidedTargets(const GuidedTargets&) = delete;
  GuidedTargets& operator=(const GuidedTargets&) = delete;

  /// True once when GUIDED, still the current mode, reached its position target this step. Inline: the shell
  /// asks every step.
  bool take_arrival() {
    // asked every step so an arrival flagged before a mode change is not reported later
    return guided_.take_arrival() && &vehicle_.mode() == &guided_;
  }

 private:
  void set_position_target_global(const mavlink::SetPositionTargetGlobalInt& m);
  void set_position_target_local(const mavlink::SetPositionTargetLocalNed& m);
  MavResult reposition(const CommandRequest& cmd);
  MavResult condition_yaw(const CommandRequest& cmd);

  Vehicle& vehicle_;
  ModeGuided& guided_;  // the vehicle's GUIDED mode, looked up once in its mode table
};

}  // namespace skyweave::autopilot
