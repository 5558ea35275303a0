#pragma once
// MAVLink enum values skyweave uses (message_definitions/v1.0/common.xml of mavlink/mavlink): the one place a
// MAVLink number (MAV_CMD, MAV_RESULT, MAV_FRAME, type-mask bits...) is defined; everything else names these
// (tests/lint/mavlink_numbers_once.sh checks). ArduCopter's flight-mode numbers are not MAVLink's: they live in
// copter_mode.hpp. Each is an enum class with the MAVLink underlying width, a to_string() and to_wire() for
// message fields: `ack.result = to_wire(MavResult::Accepted)`. Bitmask enums (MavModeFlag, MavProtocolCapability,
// MavSysStatusSensor, PositionTargetTypemask) also have |, & and has_flag().
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace skyweave::mavlink {

// X-lists: X(CamelCaseName, value). One list per enum, expanded into the enum and its to_string().
#define SKYWEAVE_MAV_MODE_FLAG(X)                                                                          \
  X(CustomModeEnabled, 1) X(Test, 2) X(Auto, 4) X(Guided, 8) X(Stabilize, 16) X(Hil, 32)                  \
  X(ManualInputEnabled, 64) X(SafetyArmed, 128)
#define SKYWEAVE_MAV_STATE(X)                                                                              \
  X(Uninit, 0) X(Boot, 1) X(Calibrating, 2) X(Standby, 3) X(Active, 4) X(Critical, 5) X(Emergency, 6)     \
  X(Poweroff, 7) X(FlightTermination, 8)
#define SKYWEAVE_MAV_TYPE(X) X(Generic, 0) X(Quadrotor, 2) X(Gcs, 6) X(Hexarotor, 13) X(OnboardController, 18)
#define SKYWEAVE_MAV_AUTOPILOT(X) X(Generic, 0) X(Ardupilotmega, 3) X(Invalid, 8) X(Px4, 12)
#define SKYWEAVE_MAV_COMPONENT(X) X(All, 0) X(Autopilot1, 1) X(MissionPlanner, 190)
#define SKYWEAVE_MAV_FRAME(X)                                                                              \
  X(Global, 0) X(LocalNed, 1) X(Mission, 2) X(GlobalRelativeAlt, 3) X(LocalEnu, 4) X(GlobalInt, 5)        \
  X(GlobalRelativeAltInt, 6) X(LocalOffsetNed, 7) X(BodyNed, 8) X(BodyOffsetNed, 9) X(GlobalTerrainAlt, 10) \
  X(GlobalTerrainAltInt, 11) X(BodyFrd, 12) X(LocalFrd, 20) X(LocalFlu, 21)
#define SKYWEAVE_MAV_RESULT(X)                                                                             \
  X(Accepted, 0) X(TemporarilyRejected, 1) X(Denied, 2) X(Unsupported, 3) X(Failed, 4) X(InProgress, 5)   \
  X(Cancelled, 6) X(CommandLongOnly, 7) X(CommandIntOnly, 8) X(CommandUnsupportedMavFrame, 9)
#define SKYWEAVE_MAV_MISSION_RESULT(X)                                                                     \
  X(Accepted, 0) X(Error, 1) X(UnsupportedFrame, 2) X(Unsupported, 3) X(NoSpace, 4) X(Invalid, 5)         \
  X(InvalidParam1, 6) X(InvalidParam2, 7) X(InvalidParam3, 8) X(InvalidParam4, 9) X(InvalidParam5X, 10)   \
  X(InvalidParam6Y, 11) X(InvalidParam7, 12) X(InvalidSequence, 13) X(Denied, 14) X(OperationCancelled, 15)
#define SKYWEAVE_MAV_MISSION_TYPE(X) X(Mission, 0) X(Fence, 1) X(Rally, 2) X(All, 255)
#define SKYWEAVE_GPS_FIX_TYPE(X)                                                                           \
  X(NoGps, 0) X(NoFix, 1) X(Fix2d, 2) X(Fix3d, 3) X(Dgps, 4) X(RtkFloat, 5) X(RtkFixed, 6) X(Static, 7) X(Ppp, 8)
#define SKYWEAVE_MAV_LANDED_STATE(X) X(Undefined, 0) X(OnGround, 1) X(InAir, 2) X(Takeoff, 3) X(Landing, 4)
#define SKYWEAVE_MAV_VTOL_STATE(X) X(Undefined, 0)
#define SKYWEAVE_MAV_DATA_STREAM(X)                                                                        \
  X(All, 0) X(RawSensors, 1) X(ExtendedStatus, 2) X(RcChannels, 3) X(RawController, 4) X(Position, 6)     \
  X(Extra1, 10) X(Extra2, 11) X(Extra3, 12)
#define SKYWEAVE_MAV_PARAM_TYPE(X)                                                                         \
  X(Uint8, 1) X(Int8, 2) X(Uint16, 3) X(Int16, 4) X(Uint32, 5) X(Int32, 6) X(Uint64, 7) X(Int64, 8)       \
  X(Real32, 9) X(Real64, 10)
#define SKYWEAVE_MAV_PROTOCOL_CAPABILITY(X)                                                                \
  X(MissionFloat, 1) X(ParamFloat, 2) X(MissionInt, 4) X(CommandInt, 8) X(ParamEncodeBytewise, 16)        \
  X(Ftp, 32) X(SetAttitudeTarget, 64) X(SetPositionTargetLocalNed, 128) X(SetPositionTargetGlobalInt, 256) \
  X(Terrain, 512) X(FlightTermination, 2048) X(CompassCalibration, 4096) X(Mavlink2, 8192)                \
  X(MissionFence, 16384) X(MissionRally, 32768) X(ParamEncodeCCast, 131072)
#define SKYWEAVE_MAV_SYS_STATUS_SENSOR(X)                                                                  \
  X(Gyro3d, 0x1) X(Accel3d, 0x2) X(Mag3d, 0x4) X(AbsolutePressure, 0x8) X(Gps, 0x20)                      \
  X(AngularRateControl, 0x400) X(AttitudeStabilization, 0x800) X(YawPosition, 0x1000)                    \
  X(ZAltitudeControl, 0x2000) X(XyPositionControl, 0x4000) X(MotorOutputs, 0x8000) X(RcReceiver, 0x10000) \
  X(Geofence, 0x100000) X(Ahrs, 0x200000) X(Terrain, 0x400000) X(Logging, 0x1000000) X(Battery, 0x2000000) \
  X(Proximity, 0x4000000) X(PrearmCheck, 0x10000000) X(Propulsion, 0x40000000) X(ExtensionUsed, 0x80000000)
#define SKYWEAVE_MAV_SEVERITY(X)                                                                           \
  X(Emergency, 0) X(Alert, 1) X(Critical, 2) X(Error, 3) X(Warning, 4) X(Notice, 5) X(Info, 6) X(Debug, 7)
#define SKYWEAVE_SPEED_TYPE(X) X(Airspeed, 0) X(Groundspeed, 1) X(Climb, 2) X(Descent, 3)
#define SKYWEAVE_MAV_DO_REPOSITION_FLAGS(X) X(ChangeMode, 1) X(RelativeYaw, 2)
#define SKYWEAVE_MISSION_STATE(X)                                                                          \
  X(Unknown, 0) X(NoMission, 1) X(NotStarted, 2) X(Active, 3) X(Paused, 4) X(Complete, 5)
#define SKYWEAVE_FIRMWARE_VERSION_TYPE(X) X(Dev, 0) X(Alpha, 64) X(Beta, 128) X(Rc, 192) X(Official, 255)
#define SKYWEAVE_MAV_CMD(X)                                                                                \
  X(NavWaypoint, 16) X(NavLoiterUnlim, 17) X(NavLoiterTurns, 18) X(NavLoiterTime, 19)                    \
  X(NavReturnToLaunch, 20) X(NavLand, 21) X(NavTakeoff, 22) X(NavLoiterToAlt, 31) X(NavSplineWaypoint, 82) \
  X(NavGuidedEnable, 92) X(NavDelay, 93) X(NavLast, 95) X(ConditionDelay, 112) X(ConditionDistance, 114)  \
  X(ConditionYaw, 115) X(DoSetMode, 176) X(DoJump, 177) X(DoChangeSpeed, 178) X(DoSetHome, 179)           \
  X(DoSetServo, 183) X(DoLandStart, 189) X(DoReposition, 192) X(DoPauseContinue, 193)                     \
  X(DoSetRoiLocation, 195) X(DoSetRoiNone, 197) X(DoSetRoi, 201) X(DoDigicamConfigure, 202)              \
  X(DoDigicamControl, 203) X(DoMountControl, 205)                                                          \
  X(DoSetCamTriggDist, 206) X(DoSetMissionCurrent, 224) X(PreflightRebootShutdown, 246)                   \
  X(MissionStart, 300) X(ComponentArmDisarm, 400) X(RunPrearmChecks, 401) X(GetHomePosition, 410)         \
  X(GetMessageInterval, 510) X(SetMessageInterval, 511) X(RequestMessage, 512) X(DoGimbalManagerPitchyaw, 1000) \
  X(RequestAutopilotCapabilities, 520) X(NavFencePolygonVertexInclusion, 5001)                             \
  X(NavFencePolygonVertexExclusion, 5002) X(NavFenceCircleInclusion, 5003) X(NavFenceCircleExclusion, 5004) \
  X(NavRallyPoint, 5100) X(NavAttitudeTime, 42703) /* ardupilotmega.xml */
// POSITION_TARGET_TYPEMASK (SET_POSITION_TARGET_*.type_mask): a set bit means "ignore this field".
#define SKYWEAVE_POSITION_TARGET_TYPEMASK(X)                                                               \
  X(XIgnore, 1) X(YIgnore, 2) X(ZIgnore, 4) X(VxIgnore, 8) X(VyIgnore, 16) X(VzIgnore, 32) X(AxIgnore, 64) \
  X(AyIgnore, 128) X(AzIgnore, 256) X(ForceSet, 512) X(YawIgnore, 1024) X(YawRateIgnore, 2048)

#define SKYWEAVE_MAV_ENUM_VALUE(name, value) name = value,
#define SKYWEAVE_MAV_ENUM_CASE(name, value) \
  case decltype(e)::name:                   \
    return #name;
#define SKYWEAVE_MAV_DECLARE_ENUM(Enum, Underlying, LIST)                    \
  enum class Enum : Underlying { LIST(SKYWEAVE_MAV_ENUM_VALUE) };            \
  /** Value name, or "unknown" for values outside the list. */              \
  constexpr std::string_view to_string(Enum e) {                            \
    switch (e) { LIST(SKYWEAVE_MAV_ENUM_CASE) }                             \
    return "unknown";                                                        \
  }

SKYWEAVE_MAV_DECLARE_ENUM(MavModeFlag, uint8_t, SKYWEAVE_MAV_MODE_FLAG)
SKYWEAVE_MAV_DECLARE_ENUM(MavState, uint8_t, SKYWEAVE_MAV_STATE)
SKYWEAVE_MAV_DECLARE_ENUM(MavType, uint8_t, SKYWEAVE_MAV_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(MavAutopilot, uint8_t, SKYWEAVE_MAV_AUTOPILOT)
SKYWEAVE_MAV_DECLARE_ENUM(MavComponent, uint8_t, SKYWEAVE_MAV_COMPONENT)
SKYWEAVE_MAV_DECLARE_ENUM(MavFrame, uint8_t, SKYWEAVE_MAV_FRAME)
SKYWEAVE_MAV_DECLARE_ENUM(MavResult, uint8_t, SKYWEAVE_MAV_RESULT)
SKYWEAVE_MAV_DECLARE_ENUM(MavMissionResult, uint8_t, SKYWEAVE_MAV_MISSION_RESULT)
SKYWEAVE_MAV_DECLARE_ENUM(MavMissionType, uint8_t, SKYWEAVE_MAV_MISSION_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(GpsFixType, uint8_t, SKYWEAVE_GPS_FIX_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(MavLandedState, uint8_t, SKYWEAVE_MAV_LANDED_STATE)
SKYWEAVE_MAV_DECLARE_ENUM(MavVtolState, uint8_t, SKYWEAVE_MAV_VTOL_STATE)
SKYWEAVE_MAV_DECLARE_ENUM(MavDataStream, uint8_t, SKYWEAVE_MAV_DATA_STREAM)
SKYWEAVE_MAV_DECLARE_ENUM(MavParamType, uint8_t, SKYWEAVE_MAV_PARAM_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(MavProtocolCapability, uint64_t, SKYWEAVE_MAV_PROTOCOL_CAPABILITY)
SKYWEAVE_MAV_DECLARE_ENUM(MavSysStatusSensor, uint32_t, SKYWEAVE_MAV_SYS_STATUS_SENSOR)
SKYWEAVE_MAV_DECLARE_ENUM(MavSeverity, uint8_t, SKYWEAVE_MAV_SEVERITY)
SKYWEAVE_MAV_DECLARE_ENUM(SpeedType, uint8_t, SKYWEAVE_SPEED_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(MavDoRepositionFlags, uint8_t, SKYWEAVE_MAV_DO_REPOSITION_FLAGS)
SKYWEAVE_MAV_DECLARE_ENUM(MissionState, uint8_t, SKYWEAVE_MISSION_STATE)
SKYWEAVE_MAV_DECLARE_ENUM(FirmwareVersionType, uint8_t, SKYWEAVE_FIRMWARE_VERSION_TYPE)
SKYWEAVE_MAV_DECLARE_ENUM(MavCmd, uint16_t, SKYWEAVE_MAV_CMD)
SKYWEAVE_MAV_DECLARE_ENUM(PositionTargetTypemask, uint16_t, SKYWEAVE_POSITION_TARGET_TYPEMASK)

#undef SKYWEAVE_MAV_DECLARE_ENUM
#undef SKYWEAVE_MAV_ENUM_CASE
#undef SKYWEAVE_MAV_ENUM_VALUE

/// The value to put in a message field (C++20 lacks std::to_underlying).
template <class E>
  requires std::is_enum_v<E>
constexpr std::underlying_type_t<E> to_wire(E e) {
  return static_cast<std::underlying_type_t<E>>(e);
}

template <class E>
concept MavBitmask = std::is_same_v<E, MavModeFlag> || std::is_same_v<E, MavProtocolCapability> ||
                     std::is_same_v<E, MavSysStatusSensor> || std::is_same_v<E, PositionTargetTypemask>;

/// Combine bitmask values: `to_wire(MavModeFlag::SafetyArmed | MavModeFlag::CustomModeEnabled)`.
template <MavBitmask E>
constexpr E operator|(E a, E b) {
  return static_cast<E>(to_wire(a) | to_wire(b));
}
template <MavBitmask E>
constexpr E operator&(E a, E b) {
  return static_cast<E>(to_wire(a) & to_wire(b));
}
/// True if every bit of `flag` is set in the raw field value `bits`.
template <MavBitmask E>
constexpr bool has_flag(std::underlying_type_t<E> bits, E flag) {
  return (bits & to_wire(flag)) == to_wire(flag);
}

/// True for navigation commands (ids up to MAV_CMD_NAV_LAST, inclusive): ArduPilot's AP_Mission::is_nav_cmd is
/// `id <= MAV_CMD_NAV_LAST`, and a mission executor waits on these while it runs DO_/CONDITION_ items at once.
constexpr bool is_nav_command(uint16_t command) { return command <= to_wire(MavCmd::NavLast); }

// Field groups of POSITION_TARGET_TYPEMASK, as SET_POSITION_TARGET_* senders combine them.
inline constexpr PositionTargetTypemask kIgnorePositionMask =
    PositionTargetTypemask::XIgnore | PositionTargetTypemask::YIgnore | PositionTargetTypemask::ZIgnore;
inline constexpr PositionTargetTypemask kIgnoreVelocityMask =
    PositionTargetTypemask::VxIgnore | PositionTargetTypemask::VyIgnore | PositionTargetTypemask::VzIgnore;
inline constexpr PositionTargetTypemask kIgnoreAccelerationMask =
    PositionTargetTypemask::AxIgnore | PositionTargetTypemask::AyIgnore | PositionTargetTypemask::AzIgnore;

}  // namespace skyweave::mavlink
