#pragma once
// skyweave's built-in ArduCopter-compatible flight controller: one simulated quadcopter (SITL "+" physics),
// its cascaded controllers and flight modes, and a MAVLink server. It is commanded and observed ONLY through
// MAVLink frames on its channels (agent, ground stations); truth() is for the engine's logs and the network model.
// Time comes only from step(now); there is no wall clock, no thread and no randomness.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "skyweave/autopilot/battery_config.hpp"
#include "skyweave/autopilot/companion_failsafe.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/mavlink/signing.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/frame.hpp"

namespace skyweave::autopilot {

/// Something that happened to the vehicle, for the event log.
/// kind: ARM, DISARM, TAKEOFF (lift-off), LAND (touchdown), MODE (detail = new mode name), FAILSAFE (detail = which:
/// BATTERY, GCS, FENCE, COMPANION).
struct FlightEvent {
  SimTime time;
  std::string kind;
  std::string detail;
};

/// Ground truth of the simulated vehicle (not what its sensors report).
struct VehicleTruth {
  Vec3 position_ned_m = Vec3::Zero();    // relative to CopterConfig::home (z = 0 is the ground)
  Vec3 velocity_ned_m_s = Vec3::Zero();
  double roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  bool armed = false;
  bool airborne = false;
  uint32_t custom_mode = 0;              // ArduCopter mode number
  std::string mode_name;                 // e.g. "GUIDED"
  double current_a = 0.0;
  double battery_voltage_v = 0.0;
  double consumed_mah = 0.0;
  double energy_j = 0.0;       // electrical energy drawn from the battery since boot (integral of V I dt)
  double pressure_pa = 0.0;    // the barometer's reading (ISA at the altitude plus its noise)
};

/// The part of the truth the engine reads every tick (network positions, airborne time, path length): unlike the
/// whole truth it needs no attitude angles (two atan2 and an asin a loop), so reading it costs a few copies.
struct VehicleMotion {
  Vec3 position_ned_m = Vec3::Zero();    // as VehicleTruth
  Vec3 velocity_ned_m_s = Vec3::Zero();
  bool armed = false;
  bool airborne = false;
};

struct CopterConfig {
  uint8_t sysid = 1;
  GeoPoint home;                  // the vehicle's start position (ground level, AMSL)
  double initial_yaw_deg = 0.0;
  double loop_rate_hz = 400.0;    // controller and physics rate; step() is called at this rate
  std::vector<std::pair<std::string, double>> param_overrides;  // ArduPilot names, applied at boot
  /// MAVLink 2 signing secret (MAVLink guide "Message Signing"), checked on require_signing channels; none = off.
  std::optional<std::array<uint8_t, 32>> signing_key;
  CompanionFailsafe companion_failsafe;
  /// skyweave's own (not an ArduPilot parameter): the simulated GPS/EKF needs this long after boot before it gives a
  /// position estimate, as ArduCopter SITL does (about 42 s); until then arming is refused with MAV_RESULT_FAILED
  /// and "PreArm: Need Position Estimate" (AP_Arming_Copter::mandatory_gps_checks). 0: ready at once.
  double ekf_warmup_s = 0.0;
  /// The simulated pack; at boot BATT_CAPACITY is set to its capacity and BATT_LOW_VOLT to 3.5 V a cell (ArduPilot's
  /// default 10.5 V is that for 3S) before param_overrides apply, as a user configures the monitor for the pack.
  BatteryConfig battery;
  /// Seed of the sensors' noise (the engine derives it by name from the scenario seed).
  uint64_t sensor_seed = 0;
};

/// How one MAVLink link treats message signing (ArduPilot's behaviour with a signing key loaded).
struct ChannelOptions {
  /// Needs CopterConfig::signing_key. Incoming frames must carry a valid signature with a fresh timestamp: unsigned
  /// (except RADIO_STATUS, which radios inject unsigned), wrongly signed, replayed and too old frames are dropped and
  /// counted. Once a valid signed frame has arrived, everything sent on the link is signed with its link id.
  /// Ground-station links set this when a key is configured. The agent's link does not: it models the companion MCU
  /// wired to the flight controller inside the airframe (a serial port no third party can inject into), and the
  /// agent's code must keep working unchanged against autopilots that do not sign.
  bool require_signing = false;
};

/// Per-channel signing counters (all zero on a channel that does not require signing).
using SigningStats = mavlink::SignatureCounts;  // per ground-station link

class Copter {
 public:
  /// Throws ConfigError for an unknown parameter name in param_overrides or a non-positive loop rate.
  explicit Copter(const CopterConfig&);
  ~Copter();
  Copter(Copter&&) noexcept;
  Copter& operator=(Copter&&) noexcept;
  Copter(const Copter&) = delete;
  Copter& operator=(const Copter&) = delete;

  using ChannelId = int;
  /// Opens a MAVLink link (agent or a ground-station client); ids are never reused. require_signing without a
  /// signing key in the config is a programming error (asserts).
  ChannelId open_channel(const ChannelOptions& options = {});
  bool has_signing_key() const;
  /// Signing counters of an open channel (zeros for unknown ids).
  SigningStats signing_stats(ChannelId) const;
  /// Closes a link; its unread outbox is dropped. Unknown ids are ignored.
  void close_channel(ChannelId);
  /// Raw bytes from the client (any framing, split frames fine); parsed at the next step().
  void receive(ChannelId, std::span<const uint8_t> bytes);
  /// One loop period at simulated time `now`: received frames, modes, control, physics, telemetry out.
  void step(SimTime now);
  /// receive(id, bytes), step(now) and motion() in one call, for a caller that steps every loop (the engine): the
  /// motion after the step goes to `motion`; returns !events().empty(). Same effect as the three calls.
  bool step_and_report(ChannelId id, std::span<const uint8_t> bytes, SimTime now, VehicleMotion& motion);
  /// Frames produced for that client since the caller last cleared it.
  mavlink::FrameBuffer& outbox(ChannelId);
  const VehicleTruth& truth() const;
  /// truth()'s position, velocity, armed and airborne, without working out the attitude angles.
  VehicleMotion motion() const;
  /// Events since the engine last drained (cleared) this list.
  std::vector<FlightEvent>& events();
  Duration loop_period() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace skyweave::autopilot
