// The MCU speaks plain MAVLink v2 to whatever flight controller sits on the other end of the transport.
#include "skyweave/agent/mcu.hpp"

#include "skyweave/agent/mission_client.hpp"
#include "skyweave/agent/param_client.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <deque>

#include "skyweave/core/assert.hpp"
#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::agent {

using mavlink::kIgnoreAccelerationMask;
using mavlink::kIgnoreVelocityMask;
using mavlink::MavAutopilot;
using mavlink::MavCmd;
using mavlink::MavFrame;
using mavlink::MavState;
using mavlink::MavType;
using mavlink::PositionTargetTypemask;
using mavlink::to_wire;

const char* to_string(CommandResult r) {
  switch (r) {
    case CommandResult::Accepted: return "ACCEPTED";
    case CommandResult::TemporarilyRejected: return "TEMPORARILY_REJECTED";
    case CommandResult::Denied: return "DENIED";
    case CommandResult::Unsupported: return "UNSUPPORTED";
    case CommandResult::Failed: return "FAILED";
    case CommandResult::InProgress: return "IN_PROGRESS";
    case CommandResult::Cancelled: return "CANCELLED";
    case CommandResult::Timeout: return "TIMEOUT";
  }
  return "?";
}

const char* copter_mode_name(uint32_t m) {
  switch (static_cast<CopterMode>(m)) {
    case CopterMode::Stabilize: return "STABILIZE";
    case CopterMode::Acro: return "ACRO";
    case CopterMode::AltHold: return "ALT_HOLD";
    case CopterMode::Auto: return "AUTO";
    case CopterMode::Guided: return "GUIDED";
    case CopterMode::Loiter: return "LOITER";
    case CopterMode::Rtl: return "RTL";
    case CopterMode::Circle: return "CIRCLE";
    case CopterMode::Land: return "LAND";
    case CopterMode::Drift: return "DRIFT";
    case CopterMode::Sport: return "SPORT";
    case CopterMode::Flip: return "FLIP";
    case CopterMode::AutoTune: return "AUTOTUNE";
    case CopterMode::PosHold: return "POSHOLD";
    case CopterMode::Brake: return "BRAKE";
    case CopterMode::Throw: return "THROW";
    case CopterMode::AvoidAdsb: return "AVOID_ADSB";
    case CopterMode::GuidedNoGps: return "GUIDED_NOGPS";
    case CopterMode::SmartRtl: return "SMART_RTL";
    case CopterMode::FlowHold: return "FLOWHOLD";
    case CopterMode::Follow: return "FOLLOW";
    case CopterMode::ZigZag: return "ZIGZAG";
    case CopterMode::SystemId: return "SYSTEMID";
    case CopterMode::AutoRotate: return "AUTOROTATE";
    case CopterMode::AutoRtl: return "AUTO_RTL";
    case CopterMode::Turtle: return "TURTLE";
  }
  return "UNKNOWN";
}

namespace {
constexpr Duration kHeartbeatPeriod = Duration::s(1);
constexpr Duration kLinkTimeout = Duration::ms(3500);  // as QGroundControl

CommandResult from_mav_result(uint8_t r) {
  using mavlink::MavResult;
  switch (static_cast<MavResult>(r)) {
    case MavResult::Accepted: return CommandResult::Accepted;
    case MavResult::TemporarilyRejected: return CommandResult::TemporarilyRejected;
    case MavResult::Denied: return CommandResult::Denied;
    case MavResult::Unsupported: return CommandResult::Unsupported;
    case MavResult::Failed: return CommandResult::Failed;
    case MavResult::InProgress: return CommandResult::InProgress;
    case MavResult::Cancelled: return CommandResult::Cancelled;
    default: return CommandResult::Failed;
  }
}
}  // namespace

struct Mcu::Impl {
  Impl(MavlinkTransport& t, Options o, Clock c)
      : transport(t),
        options(o),
        clock(std::move(c)),
        sender(o.own_sysid, o.own_compid),
        missions(t, MissionClient::Options{o.own_sysid, o.own_compid, o.target_sysid, o.target_compid, Duration::ms(1500), 5,
                                           &sender},
                 clock),
        params(t, make_param_options(o, &sender), clock) {
    SKYWEAVE_ASSERT(clock != nullptr, "the MCU needs the agent's clock");
  }

  static ParamClient::Options make_param_options(const Options& o, mavlink::Sender* shared) {
    ParamClient::Options p;
    p.shared_sender = shared;
    p.own_sysid = o.own_sysid;
    p.own_compid = o.own_compid;
    p.target_sysid = o.target_sysid;
    p.target_compid = o.target_compid;
    return p;
  }

  struct Pending {
    mavlink::CommandLong cmd;
    ResultCallback done;
  };

  MavlinkTransport& transport;
  Options options;
  Clock clock;
  mavlink::Sender sender;
  MissionClient missions;  // share `sender`, so the link keeps one sequence counter
  ParamClient params;
  mavlink::Parser parser;
  mavlink::FrameBuffer scratch;
  std::deque<Pending> queue;  // front is in flight when in_flight
  bool in_flight = false;
  int attempts = 0;
  SimTime sent_at;  // of the command in flight, by the agent's clock
  SimTime last_heartbeat_tx;
  bool heartbeat_sent = false;
  SimTime last_heartbeat_rx;
  // poll()'s own work (heartbeat out, link timeout, ack timeout) is due no earlier than next_work, unless
  // recheck: set by whatever changes its inputs (frames in, a command sent), cleared by the poll that recomputes it.
  // Most polls then cost a compare.
  bool recheck = true;
  SimTime next_work;
  std::vector<FrameListener> listeners;

  /// The earliest time poll() may have something to do, from its three conditions (see Mcu::poll).
  SimTime earliest_work(bool connected) const {
    SimTime t = last_heartbeat_tx + kHeartbeatPeriod;
    if (connected) t = std::min(t, last_heartbeat_rx + kLinkTimeout);  // times out once now is past this
    if (in_flight) t = std::min(t, sent_at + options.ack_timeout);
    return t;
  }

  template <class M>
  void send(const M& msg) {
    scratch.clear();
    sender.send(msg, scratch);
    transport.write(scratch.bytes());
  }

  void send_front() {
    Pending& p = queue.front();
    p.cmd.confirmation = static_cast<uint8_t>(attempts);
    send(p.cmd);
    in_flight = true;
    sent_at = clock();
    recheck = true;
    ++attempts;
  }

  void complete_front(CommandResult r) {
    Pending p = std::move(queue.front());
    queue.pop_front();
    in_flight = false;
    attempts = 0;
    if (p.done) p.done(r);
    if (!queue.empty() && !in_flight) send_front();
  }

  /// COMMAND_ACK for the command in flight: completes it, or (MAV_RESULT_IN_PROGRESS) restarts its ack timer.
  void on_command_ack(const mavlink::Frame& f);
  /// Parses `bytes` and applies every frame from the flight controller. Not inlined into on_bytes(), whose
  /// common case (no bytes this loop) then costs a compare instead of this function's stack frame.
  [[gnu::noinline]] void on_frames(std::span<const uint8_t> bytes, VehicleState& state, Telemetry& telemetry,
                                   const StateCallback& state_cb);

  void enqueue(uint16_t command, const std::array<float, 7>& p, ResultCallback done) {
    mavlink::CommandLong c{};
    c.param1 = p[0];
    c.param2 = p[1];
    c.param3 = p[2];
    c.param4 = p[3];
    c.param5 = p[4];
    c.param6 = p[5];
    c.param7 = p[6];
    c.command = command;
    c.target_system = options.target_sysid;
    c.target_component = options.target_compid;
    queue.push_back({c, std::move(done)});
    if (!in_flight) send_front();
  }
};

Mcu::Mcu(MavlinkTransport& transport, Options options, Clock clock)
    : impl_(std::make_unique<Impl>(transport, options, std::move(clock))) {}
Mcu::~Mcu() = default;

void Mcu::add_frame_listener(FrameListener listener) { impl_->listeners.push_back(std::move(listener)); }
MissionClient& Mcu::missions() { return impl_->missions; }
ParamClient& Mcu::params() { return impl_->params; }
MavlinkTransport& Mcu::transport() { return impl_->transport; }
const Mcu::Options& Mcu::options() const { return impl_->options; }

uint64_t Mcu::frames_received() const { return impl_->parser.stats().frames_ok; }
uint64_t Mcu::frames_dropped() const {
  const auto& s = impl_->parser.stats();
  return s.crc_errors + s.unknown_msgid + s.bad_incompat_flags;
}

namespace {

/// What a handler of one flight-controller message may change: the MCU's view of the vehicle.
struct Inbound {
  VehicleState& state;
  Telemetry& telemetry;
  SimTime& last_heartbeat_rx;  // link liveness (kLinkTimeout)
  SimTime now;
};

// One handler per MAVLink message the MCU tracks (common.xml field units: degE7, mm, cm/s, cdeg, mV, cA, cdegC).
void on_heartbeat(const mavlink::Frame& f, Inbound& in) {
  const auto h = mavlink::decode<mavlink::Heartbeat>(f);
  in.state.armed = mavlink::has_flag(h->base_mode, mavlink::MavModeFlag::SafetyArmed);
  in.state.custom_mode = h->custom_mode;
  in.state.system_status = h->system_status;
  in.state.connected = true;
  in.last_heartbeat_rx = in.now;
}

void on_extended_sys_state(const mavlink::Frame& f, Inbound& in) {
  in.state.landed_state = mavlink::decode<mavlink::ExtendedSysState>(f)->landed_state;
}

void on_global_position_int(const mavlink::Frame& f, Inbound& in) {
  const auto g = mavlink::decode<mavlink::GlobalPositionInt>(f);
  Telemetry& t = in.telemetry;
  t.position = {g->lat * 1e-7, g->lon * 1e-7, g->alt * 1e-3};
  t.relative_alt_m = g->relative_alt * 1e-3;
  t.velocity_ned_m_s = Vec3(g->vx * 0.01, g->vy * 0.01, g->vz * 0.01);
  if (g->hdg != 65535) t.heading_deg = g->hdg * 0.01;  // UINT16_MAX: heading unknown
  t.position_time = in.now;
  t.has_position = true;
}

void on_attitude(const mavlink::Frame& f, Inbound& in) {
  const auto a = mavlink::decode<mavlink::Attitude>(f);
  in.telemetry.roll_rad = a->roll;
  in.telemetry.pitch_rad = a->pitch;
  in.telemetry.yaw_rad = a->yaw;
}

void on_vfr_hud(const mavlink::Frame& f, Inbound& in) {
  const auto v = mavlink::decode<mavlink::VfrHud>(f);
  in.telemetry.groundspeed_m_s = v->groundspeed;
  in.telemetry.climb_m_s = v->climb;
}

void on_sys_status(const mavlink::Frame& f, Inbound& in) {
  const auto s = mavlink::decode<mavlink::SysStatus>(f);
  in.telemetry.battery_voltage_v = s->voltage_battery * 1e-3;
  in.telemetry.battery_current_a = s->current_battery < 0 ? 0.0 : s->current_battery * 0.01;  // -1: not measured
  in.telemetry.battery_remaining_pct = s->battery_remaining;
}

void on_battery_status(const mavlink::Frame& f, Inbound& in) {
  const auto b = mavlink::decode<mavlink::BatteryStatus>(f);
  if (b->id != 0) return;  // the first battery, as SYS_STATUS reports it
  if (b->current_consumed >= 0) in.telemetry.consumed_mah = b->current_consumed;  // -1: not measured
  if (b->energy_consumed >= 0) in.telemetry.energy_j = b->energy_consumed * 100.0;
}

void on_scaled_pressure(const mavlink::Frame& f, Inbound& in) {
  const auto p = mavlink::decode<mavlink::ScaledPressure>(f);
  in.telemetry.pressure_hpa = p->press_abs;
  in.telemetry.temperature_c = p->temperature * 0.01;
}

void on_gps_raw_int(const mavlink::Frame& f, Inbound& in) {
  in.telemetry.gps_fix_type = mavlink::decode<mavlink::GpsRawInt>(f)->fix_type;
}

void on_home_position(const mavlink::Frame& f, Inbound& in) {
  const auto h = mavlink::decode<mavlink::HomePosition>(f);
  in.telemetry.home = GeoPoint{h->latitude * 1e-7, h->longitude * 1e-7, h->altitude * 1e-3};
}

using StateHandler = void (*)(const mavlink::Frame&, Inbound&);
struct StateRoute {
  uint32_t msgid;
  StateHandler handler;
};
// message id -> handler for the vehicle-state and telemetry messages (COMMAND_ACK goes to the command queue)
constexpr std::array<StateRoute, 10> kStateRoutes{{
    {mavlink::Heartbeat::kId, on_heartbeat},
    {mavlink::ExtendedSysState::kId, on_extended_sys_state},
    {mavlink::GlobalPositionInt::kId, on_global_position_int},
    {mavlink::Attitude::kId, on_attitude},
    {mavlink::VfrHud::kId, on_vfr_hud},
    {mavlink::SysStatus::kId, on_sys_status},
    {mavlink::ScaledPressure::kId, on_scaled_pressure},
    {mavlink::BatteryStatus::kId, on_battery_status},
    {mavlink::GpsRawInt::kId, on_gps_raw_int},
    {mavlink::HomePosition::kId, on_home_position},
}};

StateHandler state_handler(uint32_t msgid) {
  for (const StateRoute& r : kStateRoutes)
    if (r.msgid == msgid) return r.handler;
  return nullptr;
}

}  // namespace

void Mcu::Impl::on_command_ack(const mavlink::Frame& f) {
  const auto a = mavlink::decode<mavlink::CommandAck>(f);
  if (!in_flight || a->command != queue.front().cmd.command) return;
  if (a->result == mavlink::to_wire(mavlink::MavResult::InProgress)) {  // keep waiting for the final ack
    sent_at = clock();
  } else {
    complete_front(from_mav_result(a->result));
  }
}

void Mcu::Impl::on_frames(std::span<const uint8_t> bytes, VehicleState& state, Telemetry& telemetry,
                          const StateCallback& state_cb) {
  const SimTime now = clock();
  recheck = true;  // a HEARTBEAT or COMMAND_ACK may change the link or the command in flight
  const VehicleState before = state;
  Inbound in{state, telemetry, last_heartbeat_rx, now};
  parser.feed(bytes, [&](const mavlink::Frame& f) {
    if (f.sysid != options.target_sysid || f.compid != options.target_compid) return;
    if (const StateHandler h = state_handler(f.msgid)) h(f, in);
    if (f.msgid == mavlink::CommandAck::kId) on_command_ack(f);
    missions.on_frame(f);
    params.on_frame(f);
    for (auto& l : listeners) l(f, now);
  });
  if (!(before == state) && state_cb) state_cb(before, state);
}

void Mcu::on_bytes(std::span<const uint8_t> bytes) {
  // most loop periods bring no telemetry: nothing to parse, so no frame and no state change (the parser keeps
  // a partial frame across calls, and more bytes are what completes it)
  if (!bytes.empty()) impl_->on_frames(bytes, state_, telemetry_, state_cb_);
}

void Mcu::poll() {
  Impl& m = *impl_;
  const SimTime now = m.clock();
  m.missions.poll();
  m.params.poll();
  if (m.recheck || now >= m.next_work) poll_work(now);  // most polls: nothing due
}

void Mcu::poll_work(SimTime now) {
  Impl& m = *impl_;
  if (!m.heartbeat_sent || now - m.last_heartbeat_tx >= kHeartbeatPeriod) {
    mavlink::Heartbeat hb{};
    hb.type = to_wire(MavType::OnboardController);
    hb.autopilot = to_wire(MavAutopilot::Invalid);
    hb.system_status = to_wire(MavState::Active);
    hb.mavlink_version = 3;
    m.send(hb);
    m.last_heartbeat_tx = now;
    m.heartbeat_sent = true;
  }
  if (state_.connected && now - m.last_heartbeat_rx > kLinkTimeout) {
    const VehicleState before = state_;
    state_.connected = false;
    if (state_cb_) state_cb_(before, state_);
  }
  if (m.in_flight && now - m.sent_at >= m.options.ack_timeout) {
    if (m.attempts > m.options.max_retries) {
      m.complete_front(CommandResult::Timeout);
    } else {
      m.send_front();
    }
  }
  // after the callbacks above, which may have sent a command or changed the link
  m.next_work = m.earliest_work(state_.connected);
  m.recheck = false;
}

void Mcu::arm(ResultCallback done) {
  impl_->enqueue(to_wire(MavCmd::ComponentArmDisarm), {1, 0, 0, 0, 0, 0, 0}, std::move(done));
}

void Mcu::disarm(ResultCallback done, bool force) {
  impl_->enqueue(to_wire(MavCmd::ComponentArmDisarm), {0, force ? 21196.0f : 0.0f, 0, 0, 0, 0, 0}, std::move(done));
}

void Mcu::set_mode(CopterMode mode, ResultCallback done) { set_mode(static_cast<uint32_t>(mode), std::move(done)); }

void Mcu::set_mode(uint32_t custom_mode, ResultCallback done) {
  // base_mode must carry MAV_MODE_FLAG_CUSTOM_MODE_ENABLED for ArduPilot to honour custom_mode
  impl_->enqueue(to_wire(MavCmd::DoSetMode), {1, static_cast<float>(custom_mode), 0, 0, 0, 0, 0}, std::move(done));
}

void Mcu::takeoff(double rel_alt_m, ResultCallback done) {
  impl_->enqueue(to_wire(MavCmd::NavTakeoff), {0, 0, 0, NAN, NAN, NAN, static_cast<float>(rel_alt_m)}, std::move(done));
}

void Mcu::land(ResultCallback done) {
  impl_->enqueue(to_wire(MavCmd::NavLand), {0, 0, 0, NAN, NAN, NAN, NAN}, std::move(done));
}

void Mcu::return_to_launch(ResultCallback done) {
  impl_->enqueue(to_wire(MavCmd::NavReturnToLaunch), {0, 0, 0, 0, 0, 0, 0}, std::move(done));
}

void Mcu::set_message_interval(uint32_t msgid, Duration interval, ResultCallback done) {
  const float us = interval <= Duration() ? -1.0f : static_cast<float>(interval.count_ns() / 1000);
  impl_->enqueue(to_wire(MavCmd::SetMessageInterval), {static_cast<float>(msgid), us, 0, 0, 0, 0, 0}, std::move(done));
}

void Mcu::command_long(uint16_t command, const std::array<float, 7>& params, ResultCallback done) {
  impl_->enqueue(command, params, std::move(done));
}

namespace {
mavlink::SetPositionTargetGlobalInt position_target(const Mcu::Options& o, double lat, double lon, double alt, uint8_t frame,
                                                    SimTime now) {
  mavlink::SetPositionTargetGlobalInt t{};
  t.time_boot_ms = now.millis();
  t.lat_int = static_cast<int32_t>(std::lround(lat * 1e7));
  t.lon_int = static_cast<int32_t>(std::lround(lon * 1e7));
  t.alt = static_cast<float>(alt);
  t.type_mask = to_wire(kIgnoreVelocityMask | kIgnoreAccelerationMask | PositionTargetTypemask::YawIgnore |
                        PositionTargetTypemask::YawRateIgnore);  // position only
  t.target_system = o.target_sysid;
  t.target_component = o.target_compid;
  t.coordinate_frame = frame;
  return t;
}
}  // namespace

void Mcu::go_to(const GeoPoint& target) {
  impl_->send(position_target(impl_->options, target.lat_deg, target.lon_deg, target.alt_m,
                              to_wire(MavFrame::GlobalInt), impl_->clock()));
}

void Mcu::go_to_relative(double lat_deg, double lon_deg, double rel_alt_m) {
  impl_->send(position_target(impl_->options, lat_deg, lon_deg, rel_alt_m, to_wire(MavFrame::GlobalRelativeAltInt),
                              impl_->clock()));
}

}  // namespace skyweave::agent

namespace skyweave::agent {

void Mcu::go_to_relative_with_velocity(double lat_deg, double lon_deg, double rel_alt_m, const Vec3& v) {
  auto t =
      position_target(impl_->options, lat_deg, lon_deg, rel_alt_m, to_wire(MavFrame::GlobalRelativeAltInt), impl_->clock());
  t.vx = static_cast<float>(v.x());
  t.vy = static_cast<float>(v.y());
  t.vz = static_cast<float>(v.z());
  t.type_mask = to_wire(kIgnoreAccelerationMask | PositionTargetTypemask::YawIgnore |
                        PositionTargetTypemask::YawRateIgnore);  // position + velocity
  impl_->send(t);
}

SensorReadings sensor_readings(const Telemetry& t) {
  SensorReadings r;
  r.battery_voltage_v = t.battery_voltage_v;
  r.battery_current_a = t.battery_current_a;
  r.battery_remaining_pct = t.battery_remaining_pct;
  r.consumed_mah = t.consumed_mah;
  r.energy_j = t.energy_j;
  r.pressure_hpa = t.pressure_hpa;
  r.pressure_pa = t.pressure_hpa * 100.0;
  r.temperature_c = t.temperature_c;
  r.groundspeed_m_s = t.groundspeed_m_s;
  r.climb_m_s = t.climb_m_s;
  r.updated = t.position_time;
  return r;
}

}  // namespace skyweave::agent
