#include "skyweave/engine/external_fc.hpp"

#include <cmath>

#include "skyweave/agent/mcu.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"

namespace skyweave::engine {
namespace {

constexpr uint8_t kAutopilotCompid = mavlink::to_wire(mavlink::MavComponent::Autopilot1);
// Without EXTENDED_SYS_STATE, "airborne" is armed and this high above home (GLOBAL_POSITION_INT.relative_alt)
constexpr double kAirborneRelAltM = 0.5;
// Stream requests sent on each (re)connection, from a ground-station identity (MAVProxy sends the same): ArduPilot
// streams each group at its port's SRn_ rate, which may be 0, until a REQUEST_DATA_STREAM sets it
// (GCS_MAVLINK::handle_request_data_stream); PX4 ignores the message and streams by default.
constexpr uint8_t kGcsSysid = 255;  // the ground-station system id by convention (MAVProxy, QGroundControl)
constexpr uint8_t kGcsCompid = mavlink::to_wire(mavlink::MavComponent::MissionPlanner);
struct StreamRequest {
  mavlink::MavDataStream stream;
  uint16_t rate_hz;
};
constexpr StreamRequest kStreamRequests[] = {
    {mavlink::MavDataStream::Position, 10},        // GLOBAL_POSITION_INT: the network model's position
    {mavlink::MavDataStream::Extra1, 10},          // ATTITUDE
    {mavlink::MavDataStream::ExtendedStatus, 2},   // SYS_STATUS, GPS_RAW_INT (the agent's SCU readings)
    {mavlink::MavDataStream::RawSensors, 2},       // SCALED_PRESSURE (the SCU's and telemetry.csv's pressure)
    {mavlink::MavDataStream::Extra3, 2},           // BATTERY_STATUS (consumed energy)
};

std::string mode_name(bool ardupilot, uint32_t custom_mode) {
  if (ardupilot) return agent::copter_mode_name(custom_mode);
  return "MODE_" + std::to_string(custom_mode);  // another autopilot's numbers: shown, not interpreted
}

}  // namespace

ExternalFcTelemetry::ExternalFcTelemetry(uint8_t sysid, const GeoPoint& start) : sysid_(sysid), frame_(start) {}

void ExternalFcTelemetry::on_frame(const mavlink::Frame& f, SimTime now, std::vector<autopilot::FlightEvent>& events) {
  if (f.sysid != sysid_ || f.compid != kAutopilotCompid) {
    // a flight controller with another system id would never answer the agent: say so once
    if (f.msgid == mavlink::Heartbeat::kId && !sysid_warned_ && f.compid == kAutopilotCompid) {
      const auto h = mavlink::decode<mavlink::Heartbeat>(f);
      if (h && h->type != mavlink::to_wire(mavlink::MavType::Gcs) &&
          h->autopilot != mavlink::to_wire(mavlink::MavAutopilot::Invalid)) {
        sysid_warned_ = true;
        events.push_back({now, "FC_SYSID",
                          "flight controller is system " + std::to_string(f.sysid) + ", the agent targets " +
                              std::to_string(sysid_) + " (set its SYSID_THISMAV to " + std::to_string(sysid_) + ")"});
      }
    }
    return;
  }
  switch (f.msgid) {
    case mavlink::Heartbeat::kId: on_heartbeat(f, now, events); break;
    case mavlink::GlobalPositionInt::kId: on_global_position(f); break;
    case mavlink::Attitude::kId: on_attitude(f); break;
    case mavlink::ExtendedSysState::kId: on_extended_sys_state(f); break;
    case mavlink::SysStatus::kId:
    case mavlink::BatteryStatus::kId:
    case mavlink::ScaledPressure::kId: on_sensors(f); return;
    default: return;
  }
  update_airborne(now, events);
}

void ExternalFcTelemetry::on_heartbeat(const mavlink::Frame& f, SimTime now, std::vector<autopilot::FlightEvent>& events) {
  const auto h = mavlink::decode<mavlink::Heartbeat>(f);
  if (!h || h->autopilot == mavlink::to_wire(mavlink::MavAutopilot::Invalid)) return;  // not the autopilot itself
  ardupilot_ = h->autopilot == mavlink::to_wire(mavlink::MavAutopilot::Ardupilotmega);
  const bool armed = mavlink::has_flag(h->base_mode, mavlink::MavModeFlag::SafetyArmed);
  const std::string mode = mode_name(ardupilot_, h->custom_mode);
  // the first heartbeat only establishes the mode (the built-in one logs no MODE at boot either)
  if (heartbeat_seen_ && h->custom_mode != state_.custom_mode) events.push_back({now, "MODE", mode});
  state_.custom_mode = h->custom_mode;
  state_.mode_name = mode;
  heartbeat_seen_ = true;
  if (armed && !state_.armed) events.push_back({now, "ARM", mode});
  const bool disarmed = !armed && state_.armed;
  state_.armed = armed;
  if (disarmed) {
    update_airborne(now, events);  // a disarmed copter is on the ground: LAND first if no report said so yet
    events.push_back({now, "DISARM", "reported by the flight controller"});
  }
}

void ExternalFcTelemetry::on_global_position(const mavlink::Frame& f) {
  const auto g = mavlink::decode<mavlink::GlobalPositionInt>(f);
  if (!g || (g->lat == 0 && g->lon == 0)) return;  // ArduPilot sends zeros until its EKF has an origin
  const GeoPoint p{g->lat * 1e-7, g->lon * 1e-7, g->alt * 1e-3};  // degE7, mm AMSL
  state_.position_ned_m = frame_.to_ned(p);
  state_.velocity_ned_m_s = Vec3(g->vx * 0.01, g->vy * 0.01, g->vz * 0.01);  // cm/s
  if (g->hdg != UINT16_MAX) state_.yaw_rad = g->hdg * 0.01 * M_PI / 180.0;   // until ATTITUDE says better
  relative_alt_m_ = g->relative_alt * 1e-3;
  position_ = p;
  has_position_ = true;
}

void ExternalFcTelemetry::on_attitude(const mavlink::Frame& f) {
  const auto a = mavlink::decode<mavlink::Attitude>(f);
  if (!a) return;
  state_.roll_rad = a->roll;
  state_.pitch_rad = a->pitch;
  state_.yaw_rad = a->yaw;
}

// the sensor columns of telemetry.csv and summary.json's energy_j, as the controller reports them (its own battery
// monitor and barometer; an external FC's energy is BATTERY_STATUS's, in 100 J steps)
void ExternalFcTelemetry::on_sensors(const mavlink::Frame& f) {
  if (const auto s = mavlink::decode<mavlink::SysStatus>(f)) {
    state_.battery_voltage_v = s->voltage_battery == UINT16_MAX ? 0.0 : s->voltage_battery * 1e-3;
    state_.current_a = s->current_battery < 0 ? 0.0 : s->current_battery * 0.01;
  } else if (const auto b = mavlink::decode<mavlink::BatteryStatus>(f); b && b->id == 0) {
    if (b->current_consumed >= 0) state_.consumed_mah = b->current_consumed;
    if (b->energy_consumed >= 0) state_.energy_j = b->energy_consumed * 100.0;
  } else if (const auto p = mavlink::decode<mavlink::ScaledPressure>(f)) {
    state_.pressure_pa = p->press_abs * 100.0;
  }
}

void ExternalFcTelemetry::on_extended_sys_state(const mavlink::Frame& f) {
  const auto e = mavlink::decode<mavlink::ExtendedSysState>(f);
  if (e) landed_state_ = e->landed_state;
}

// TAKEOFF / LAND as the built-in logs them (lift-off, touchdown), from MAV_LANDED_STATE when the controller reports it
void ExternalFcTelemetry::update_airborne(SimTime now, std::vector<autopilot::FlightEvent>& events) {
  using mavlink::MavLandedState;
  bool airborne = state_.armed && relative_alt_m_ > kAirborneRelAltM;
  if (landed_state_ != mavlink::to_wire(MavLandedState::Undefined))
    airborne = state_.armed && landed_state_ != mavlink::to_wire(MavLandedState::OnGround);
  if (airborne && !state_.airborne) events.push_back({now, "TAKEOFF", state_.mode_name});
  if (!airborne && state_.airborne) events.push_back({now, "LAND", state_.mode_name});
  state_.airborne = airborne;
}

ExternalFlightController::ExternalFlightController(MavId id, uint8_t sysid, std::string endpoint, const GeoPoint& start)
    : id_(id), sysid_(sysid), endpoint_(std::move(endpoint)), telemetry_(sysid, start) {}

void ExternalFlightController::add_own_frames(mavlink::FrameBuffer& to_fc) {
  if (!request_streams_) return;
  request_streams_ = false;
  mavlink::Header h{kGcsSysid, kGcsCompid, 0};
  for (const StreamRequest& r : kStreamRequests) {
    mavlink::RequestDataStream m;
    m.target_system = sysid_;
    m.target_component = kAutopilotCompid;
    m.req_stream_id = mavlink::to_wire(r.stream);
    m.req_message_rate = r.rate_hz;
    m.start_stop = 1;
    to_fc.append(mavlink::encode(m, h));
    ++h.seq;
  }
}

void ExternalFlightController::from_agent(std::span<const uint8_t> bytes) {
  if (link_up_) to_fc_.insert(to_fc_.end(), bytes.begin(), bytes.end());  // a controller that is not there hears nothing
}

void ExternalFlightController::on_bytes_from_fc(std::span<const uint8_t> bytes, SimTime now) {
  parser_.feed(bytes, [&](const mavlink::Frame& f) {
    telemetry_.on_frame(f, now, events_);
    to_agent_.append(f.bytes());  // every frame goes to the MCU, which keeps those of its target system
  });
}

void ExternalFlightController::take_bytes_to_fc(std::vector<uint8_t>& out) {
  out.insert(out.end(), to_fc_.begin(), to_fc_.end());
  to_fc_.clear();
}

void ExternalFlightController::on_link_up(SimTime now, const std::string& detail) {
  link_up_ = true;
  request_streams_ = true;
  events_.push_back({now, "FC_LINK", detail});
}

void ExternalFlightController::on_link_lost(SimTime now, const std::string& detail) {
  link_up_ = false;
  parser_.reset();  // a half frame from the old connection must not join the new one's bytes
  to_fc_.clear();
  events_.push_back({now, "FC_LINK", detail});
}

}  // namespace skyweave::engine
