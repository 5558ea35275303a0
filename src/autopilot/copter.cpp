// The Copter shell: MAVLink channels around the Vehicle, routing every frame through one message-id -> handler
// table the services register into. Per step(): parse what each client sent (in channel-id order, frames in
// arrival order), run one loop period of the vehicle, then emit STATUSTEXTs, the extra HEARTBEAT after a
// mode/arming change, the vehicle's notices and each channel's due telemetry; finally hand each channel's frames
// to its link (signed where the link signs, link_signing.hpp).
#include "skyweave/autopilot/copter.hpp"

#include "copter_impl.hpp"
#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

Copter::Impl::Impl(const CopterConfig& cfg)
    : vehicle(cfg),
      loop_period(Duration::from_hz(cfg.loop_rate_hz)),
      router(vehicle.sysid()),
      signing(cfg.signing_key),
      commands(router),
      flight(vehicle, router, commands),
      telemetry(vehicle, router, commands),
      standard_modes(vehicle, telemetry),
      params(vehicle, router, channels),
      mission(vehicle, router, commands, channels),
      guided(vehicle, router, commands),
      rc(vehicle, router),
      time_sync(vehicle, router) {
  params.on_set([this](const std::string& name, double value) { telemetry.apply_stream_param(name, value); });
}

Channel& Copter::Impl::open_channel(bool require_signing) {
  Channel& ch = channels.open(vehicle.sysid());
  signing.open(ch.id, require_signing);
  telemetry.open(ch.id);
  params.open(ch.id);
  mission.open(ch.id);
  return ch;
}

void Copter::Impl::close_channel(int id) {
  channels.close(id);
  signing.close(id);
  telemetry.close(id);
  params.close(id);
  mission.close(id);
}

void Copter::Impl::receive_frames() {
  bytes_received = false;  // every inbox is emptied here
  channels.for_each([this](Channel& ch) {
    if (ch.inbox.empty()) return;
    ch.parser.feed(std::span<const uint8_t>(ch.inbox), [&](const mavlink::Frame& f) {
      if (signing.accept(ch, f)) router.dispatch(ch, f);
    });
    ch.inbox.clear();
  });
}

void Copter::Impl::send_statustexts() {
  auto& texts = vehicle.texts();
  for (const StatusText& t : texts) {
    mavlink::Statustext m;
    m.severity = static_cast<uint8_t>(t.severity);
    mavlink::set_string(m.text, t.text);
    channels.broadcast(m);
  }
  texts.clear();
}

void Copter::Impl::send_notices(bool guided_arrived) {
  if (vehicle.has_notices()) {
    const VehicleNotices notices = vehicle.take_notices();
    for (uint16_t seq : notices.reached_items) broadcast_item_reached(seq);
    if (notices.mission_current_changed) {
      channels.for_each([this](Channel& ch) { telemetry.send_now(ch, mavlink::MissionCurrent::kId); });
    }
    if (notices.home_changed) telemetry.queue_everywhere(mavlink::HomePosition::kId);
  }
  if (guided_arrived) broadcast_item_reached(0);  // GUIDED reports its arrival as item 0, as ArduCopter does
}

void Copter::Impl::broadcast_item_reached(uint16_t seq) {
  mavlink::MissionItemReached r;
  r.seq = seq;
  channels.broadcast(r);
}

void Copter::Impl::send_outputs(SimTime now) {
  // each of these costs a compare when it has nothing to send, which is most loops (telemetry is due every
  // 100 ms at most by default, i.e. once in 40 loops)
  mission.update();
  if (!vehicle.texts().empty()) send_statustexts();
  if (vehicle.take_state_changed()) send_heartbeat();
  const bool guided_arrived = guided.take_arrival();  // drained every step, so a stale arrival is never reported
  if (guided_arrived || vehicle.has_notices()) send_notices(guided_arrived);
  params.pump();
  if (telemetry.any_due(now)) {
    emit_telemetry(now);
  } else {
    channels.flush_pending([&](Channel& ch) { signing.flush(ch); });  // replies and notices of this step
  }
}

void Copter::Impl::send_heartbeat() { channels.broadcast(make_heartbeat(vehicle)); }

void Copter::Impl::emit_telemetry(SimTime now) {
  channels.for_each([&](Channel& ch) {
    telemetry.emit(ch, now);
    signing.flush(ch);
  });
  telemetry.reschedule();
}

VehicleMotion Copter::Impl::motion() const {
  const QuadState& s = vehicle.state();
  return {s.position_ned_m, s.velocity_ned_m_s, vehicle.armed(), vehicle.airborne()};
}

void Copter::Impl::update_truth() {
  const QuadState& s = vehicle.state();
  truth.position_ned_m = s.position_ned_m;
  truth.velocity_ned_m_s = s.velocity_ned_m_s;
  const Vec3& e = vehicle.euler();
  truth.roll_rad = e.x();
  truth.pitch_rad = e.y();
  truth.yaw_rad = e.z();
  truth.armed = vehicle.armed();
  truth.airborne = vehicle.airborne();
  truth.custom_mode = vehicle.mode_number();
  // mode names are the mode table's string literals: a new pointer is a new mode
  if (truth_mode_name != vehicle.current_mode_name()) {
    truth_mode_name = vehicle.current_mode_name();
    truth.mode_name = truth_mode_name;
  }
  truth.current_a = vehicle.current_a();
  truth.battery_voltage_v = vehicle.voltage_v();
  truth.consumed_mah = vehicle.consumed_mah();
  truth.energy_j = vehicle.energy_j();
  truth.pressure_pa = vehicle.pressure_pa();
}

const VehicleTruth& Copter::Impl::truth_now() {
  if (truth_stale) {
    update_truth();
    truth_stale = false;
  }
  return truth;
}

void Copter::Impl::step(SimTime now) {
  // commands use the time of this step; the vehicle's clock moves before any frame is handled (and the loop runs
  // with it: run_loop)
  vehicle.update_clock(now);
  signing.advance_clock(now);
  if (bytes_received) receive_frames();
  rc.expire();
  vehicle.run_loop();
  // the telemetry cache holds what is derived from the vehicle's motion, which only the loop changes: invalid from
  // here to the end of the next step's loop (the frames of the next step read the same motion)
  telemetry.invalidate_cache();
  send_outputs(now);
  // the engine reads motion() every step and the whole truth rarely (its attitude costs two atan2 and an asin):
  // the truth is copied out on its first read after a step; between steps nothing but step() changes the vehicle
  truth_stale = true;
}

// --- public API ---

Copter::Copter(const CopterConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Copter::~Copter() = default;
Copter::Copter(Copter&&) noexcept = default;
Copter& Copter::operator=(Copter&&) noexcept = default;

Copter::ChannelId Copter::open_channel(const ChannelOptions& options) {
  return impl_->open_channel(options.require_signing).id;
}

bool Copter::has_signing_key() const { return impl_->signing.has_key(); }

SigningStats Copter::signing_stats(ChannelId id) const { return impl_->signing.stats(id); }

void Copter::close_channel(ChannelId id) { impl_->close_channel(id); }

void Copter::receive(ChannelId id, std::span<const uint8_t> bytes) {
  Channel* ch = impl_->channels.find(id);
  if (ch == nullptr || bytes.empty()) return;
  ch->inbox.insert(ch->inbox.end(), bytes.begin(), bytes.end());
  impl_->bytes_received = true;
}

void Copter::step(SimTime now) { impl_->step(now); }

bool Copter::step_and_report(ChannelId id, std::span<const uint8_t> bytes, SimTime now, VehicleMotion& motion) {
  Impl& m = *impl_;
  if (!bytes.empty()) receive(id, bytes);  // most loops the agent sent nothing
  m.step(now);
  const QuadState& s = m.vehicle.state();
  motion.position_ned_m = s.position_ned_m;
  motion.velocity_ned_m_s = s.velocity_ned_m_s;
  motion.armed = m.vehicle.armed();
  motion.airborne = m.vehicle.airborne();
  return !m.vehicle.events().empty();
}

mavlink::FrameBuffer& Copter::outbox(ChannelId id) {
  Channel* ch = impl_->channels.find(id);
  SKYWEAVE_ASSERT(ch != nullptr, "outbox() of a channel that is not open");
  return ch->wire;
}

// copies the truth out on the first call after a step: the engine reads the truth from the thread that steps this
// copter or after the parallel phase has returned, never while another thread steps it
const VehicleTruth& Copter::truth() const { return impl_->truth_now(); }
VehicleMotion Copter::motion() const { return impl_->motion(); }
std::vector<FlightEvent>& Copter::events() { return impl_->vehicle.events(); }
Duration Copter::loop_period() const { return impl_->loop_period; }

}  // namespace skyweave::autopilot
