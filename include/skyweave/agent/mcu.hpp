#pragma once
// MAVLink control unit: the agent's MAVLink client of its flight controller. It only writes and reads
// MAVLink frames through a byte transport, so it works against skyweave's built-in autopilot, ArduPilot
// SITL or a real flight controller alike. Commands are queued and sent one at a time with retries (like
// MAVSDK); results come back asynchronously in sim time through callbacks.
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "skyweave/agent/clock.hpp"
#include "skyweave/agent/units.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/mavlink/copter_mode.hpp"
#include "skyweave/mavlink/frame.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::agent {

enum class CommandResult {
  Accepted,
  TemporarilyRejected,
  Denied,
  Unsupported,
  Failed,
  InProgress,
  Cancelled,
  Timeout,  // no COMMAND_ACK after all retries
};
const char* to_string(CommandResult r);

/// ArduCopter flight modes (custom_mode numbers).
using CopterMode = mavlink::CopterMode;
const char* copter_mode_name(uint32_t custom_mode);

/// The flight controller's state as last reported in HEARTBEAT / EXTENDED_SYS_STATE.
struct VehicleState {
  bool connected = false;      // heartbeat seen within the last 3 s
  bool armed = false;
  uint32_t custom_mode = 0;
  uint8_t system_status = 0;   // MAV_STATE
  uint8_t landed_state = 0;    // MAV_LANDED_STATE (0 unknown)
  bool operator==(const VehicleState&) const = default;
};

/// Latest telemetry values (from GLOBAL_POSITION_INT, ATTITUDE, VFR_HUD, SYS_STATUS, BATTERY_STATUS, SCALED_PRESSURE,
/// HOME_POSITION...).
struct Telemetry {
  GeoPoint position;            // AMSL
  double relative_alt_m = 0.0;  // above home
  Vec3 velocity_ned_m_s = Vec3::Zero();
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  double heading_deg = 0.0;
  double groundspeed_m_s = 0.0;
  double climb_m_s = 0.0;
  double battery_voltage_v = 0.0;
  double battery_current_a = 0.0;
  int battery_remaining_pct = -1;
  double consumed_mah = 0.0;     // BATTERY_STATUS.current_consumed
  double energy_j = 0.0;         // BATTERY_STATUS.energy_consumed (hJ on the wire, so 100 J steps)
  double pressure_hpa = 0.0;
  double temperature_c = 0.0;
  uint8_t gps_fix_type = 0;
  std::optional<GeoPoint> home;
  SimTime position_time;        // when `position` was last updated
  bool has_position = false;
};

/// The SCU's readings from the MCU's latest telemetry (every SCU, in emulation and on a companion computer).
SensorReadings sensor_readings(const Telemetry& t);

/// Bytes towards the flight controller (serial port, UDP socket or the emulator's in-memory link).
class MavlinkTransport {
 public:
  virtual ~MavlinkTransport() = default;
  virtual void write(std::span<const uint8_t> frame) = 0;
};

class MissionClient;
class ParamClient;

class Mcu {
 public:
  using ResultCallback = std::function<void(CommandResult)>;
  using StateCallback = std::function<void(const VehicleState& previous, const VehicleState& current)>;

  struct Options {
    uint8_t own_sysid = 1;         // companion computers share the vehicle's sysid
    uint8_t own_compid = 191;      // MAV_COMP_ID_ONBOARD_COMPUTER
    uint8_t target_sysid = 1;
    uint8_t target_compid = 1;
    Duration ack_timeout = Duration::ms(1500);
    int max_retries = 3;
  };

  /// `clock` is the agent's time: commands are stamped and their ack timeouts measured from it.
  Mcu(MavlinkTransport& transport, Options options, Clock clock);
  ~Mcu();
  Mcu(const Mcu&) = delete;
  Mcu& operator=(const Mcu&) = delete;

  /// Feed bytes received from the flight controller (any chunking). Runs callbacks.
  void on_bytes(std::span<const uint8_t> bytes);
  /// Call regularly (the runtime does, every tick): heartbeats to the autopilot, retries, timeouts.
  void poll();
  void on_state_change(StateCallback cb) { state_cb_ = std::move(cb); }
  /// Every frame from the flight controller (after the MCU's own handling): for protocol clients
  /// (missions, parameters) that share this link.
  using FrameListener = std::function<void(const mavlink::Frame&, SimTime now)>;
  void add_frame_listener(FrameListener listener);
  /// The mission-protocol client on this link (upload/download/clear, MISSION_CURRENT, ITEM_REACHED).
  MissionClient& missions();
  /// The parameter-protocol client on this link (list, read, set).
  ParamClient& params();
  /// The transport and identity, for protocol clients that share this link.
  MavlinkTransport& transport();
  const Options& options() const;

  // Commands. Each is queued; `done` (optional) receives the COMMAND_ACK result.
  void arm(ResultCallback done = {});
  void disarm(ResultCallback done = {}, bool force = false);
  void set_mode(CopterMode mode, ResultCallback done = {});
  void set_mode(uint32_t custom_mode, ResultCallback done = {});
  /// NAV_TAKEOFF to `rel_alt_m` above home (vehicle must be armed in GUIDED).
  void takeoff(double rel_alt_m, ResultCallback done = {});
  void land(ResultCallback done = {});
  void return_to_launch(ResultCallback done = {});
  /// Guided go-to with SET_POSITION_TARGET_GLOBAL_INT (no ACK in MAVLink: fire and forget).
  void go_to(const GeoPoint& target_amsl);
  /// Same, with altitude relative to home.
  void go_to_relative(double lat_deg, double lon_deg, double rel_alt_m);
  /// Guided position target with velocity feed-forward (m/s, NED): smooth path following.
  void go_to_relative_with_velocity(double lat_deg, double lon_deg, double rel_alt_m, const Vec3& velocity_ned_m_s);
  /// SET_MESSAGE_INTERVAL for one message id (interval <= 0 disables, per MAVLink).
  void set_message_interval(uint32_t msgid, Duration interval, ResultCallback done = {});
  /// A raw COMMAND_LONG for anything without a helper.
  void command_long(uint16_t command, const std::array<float, 7>& params, ResultCallback done = {});

  const VehicleState& state() const { return state_; }
  const Telemetry& telemetry() const { return telemetry_; }
  /// Frames received with a bad CRC or unknown id (link health).
  uint64_t frames_received() const;
  uint64_t frames_dropped() const;

 private:
  struct Impl;
  /// poll()'s heartbeat, link-timeout and ack-timeout work at `now`, once one of them may be due.
  [[gnu::noinline]] void poll_work(SimTime now);
  std::unique_ptr<Impl> impl_;
  VehicleState state_;
  Telemetry telemetry_;
  StateCallback state_cb_;
};

}  // namespace skyweave::agent
