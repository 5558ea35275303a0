#pragma once
// The commands that fly the vehicle, with ArduCopter's MAV_RESULT for each case (ArduCopter GCS_Mavlink.cpp):
// arm/disarm, takeoff, mode changes (DO_SET_MODE, NAV_LAND/RTL/LOITER_UNLIM, MISSION_START, DO_LAND_START),
// DO_CHANGE_SPEED, DO_SET_HOME, DO_PAUSE_CONTINUE, RUN_PREARM_CHECKS; plus the two messages that steer it without a
// command: SET_MODE and the HEARTBEATs of the ground station (SYSID_MYGCS, for the GCS failsafe) and of the
// vehicle's companion computer (its own system id, MAV_TYPE_ONBOARD_CONTROLLER, for the lost-companion failsafe).
#include "command_service.hpp"
#include "message_router.hpp"
#include "vehicle.hpp"

namespace skyweave::autopilot {

class FlightCommands {
 public:
  FlightCommands(Vehicle& vehicle, MessageRouter& router, CommandService& commands);
  FlightCommands(const FlightCommands&) = delete;
  FlightCommands& operator=(const FlightCommands&) = delete;

 private:
  void register_mode_commands(CommandService& commands);
  void register_vehicle_commands(CommandService& commands);
  MavResult arm_disarm(const CommandRequest& cmd);
  MavResult takeoff(const CommandRequest& cmd);
  MavResult change_speed(const CommandRequest& cmd);
  MavResult mission_start(const CommandRequest& cmd);
  MavResult set_home(const CommandRequest& cmd);
  MavResult pause_continue(const CommandRequest& cmd);
  /// A mode change asked for by a command: ACCEPTED if the mode took it, else FAILED.
  MavResult switch_to(uint32_t mode, ModeReason reason);

  Vehicle& vehicle_;
};

}  // namespace skyweave::autopilot
