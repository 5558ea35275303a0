#pragma once
// The vehicle's inner loop as one object: attitude/rate control -> motor mixer -> rigid-body physics, run once per
// control period with `physics_substeps` physics steps (the vehicle: one at 400 Hz; SITL steps its physics at
// 1200 Hz, which flies the same to millimetres, control_stack_test.cpp, at a third of the cost). Flight modes set
// the attitude and throttle targets (usually through the PositionController) before each run().
#include "control/attitude_controller.hpp"
#include "control/motors.hpp"
#include "control/position_controller.hpp"
#include "dynamics/quad_dynamics.hpp"

namespace skyweave::autopilot {

struct ControlStack {
  QuadDynamics dynamics;
  Motors motors;
  AttitudeController attitude;
  PositionController position;
  int physics_substeps = 1;
  /// Throttle demand (thrust fraction) set by the mode for this period; angle boost is applied in run().
  double throttle = 0.0;
  bool angle_boost = true;

  ControlStack() = default;
  ControlStack(const QuadParams& quad, const MotorsParams& mot) : dynamics(quad), motors(mot) {}

  const QuadState& state() const { return dynamics.state(); }

  /// Rate loops, motor output and physics for one control period of dt_s.
  void run(double dt_s, const Vec3& wind_ned_m_s = Vec3::Zero()) {
    motors.set_throttle(angle_boost ? AttitudeController::boosted_throttle(throttle, dynamics.state()) : throttle);
    motors.update_spool(dt_s);
    // Stopped or idling motors do not use the rate loops' demands; with the rate PIDs reset and not run since (the
    // modes reset them every loop on the ground) an update would only set up filter state that the next reset
    // clears again, so it is left out (issue 12: 7 % of the 100-MAV bench run's loops). Without such a next reset
    // (motors spooling up in a loop that does not reset) the PIDs start from that loop's error, not an idle loop's.
    if (!(motors.demands_ignored() && attitude.rate_reset_pending())) {
      const RateOutputs rpy = attitude.update(dynamics.state(), motors.limits(), dt_s);
      motors.set_roll_pitch_yaw(rpy.roll, rpy.pitch, rpy.yaw);
    }
    const MotorCommands cmd = motors.output_commands();
    const double sub_dt = dt_s / physics_substeps;
    for (int i = 0; i < physics_substeps; ++i) dynamics.step(cmd, sub_dt, wind_ned_m_s);
  }
};

}  // namespace skyweave::autopilot
