skyweave_add_component(autopilot
  SOURCES
    dynamics/quad_dynamics.cpp power/rotor_power.cpp power/battery.cpp power/barometer.cpp
    control/shaping.cpp control/pid.cpp control/motors.cpp control/attitude_controller.cpp
    control/position_controller.cpp
    params.cpp params_apply.cpp land_detector.cpp vehicle.cpp failsafe.cpp
    modes/mode.cpp modes/modes.cpp modes/takeoff.cpp modes/mode_stabilize.cpp modes/mode_guided.cpp
    modes/mode_land.cpp modes/mode_althold.cpp modes/mode_loiter.cpp modes/mode_brake.cpp modes/mode_rtl.cpp modes/mode_auto.cpp
    modes/mode_circle.cpp modes/mode_poshold.cpp
    channel.cpp message_router.cpp command_service.cpp flight_commands.cpp
    telemetry_streams.cpp telemetry_messages.cpp telemetry_extra.cpp telemetry_service.cpp standard_modes.cpp
    guided_targets.cpp param_protocol.cpp rc_input.cpp mission_protocol.cpp link_signing.cpp time_sync.cpp
    copter.cpp
  PUBLIC_DEPS skyweave::core skyweave::mavlink
  TESTS
    dynamics/quad_dynamics_test.cpp power/power_test.cpp battery_failsafe_test.cpp control/shaping_test.cpp control/control_stack_test.cpp
    copter_test.cpp modes_test.cpp param_protocol_test.cpp mission_test.cpp commands_failsafe_test.cpp
    companion_failsafe_test.cpp link_signing_test.cpp message_fuzz_test.cpp
    channel_test.cpp message_router_test.cpp command_service_test.cpp flight_commands_test.cpp telemetry_service_test.cpp
    standard_modes_test.cpp mission_protocol_test.cpp guided_targets_test.cpp rc_input_test.cpp time_sync_test.cpp
    control/pid_test.cpp control/half_angle_test.cpp
    control/motors_test.cpp
    control/attitude_controller_test.cpp
    control/position_controller_test.cpp
    land_detector_test.cpp
    modes/mode_table_test.cpp
    modes/mode_auto_test.cpp)
