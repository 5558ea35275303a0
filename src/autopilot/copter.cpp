// The Copter shell: MAVLink channels around the Vehicle. Per step(): parse what each client sent (in channel-id
// order, frames in arrival order), run one loop period of the vehicle, then emit STATUSTEXTs, the extra HEARTBEAT
// after a mode/arming change, and each channel's due telemetry; finally hand each channel's frames to its link
// (signed where the link signs, link_signing.cpp).
#include "skyweave/autopilot/copter.hpp"

#include <algorithm>

#include "copter_impl.hpp"
#include "modes/modes.hpp"
#include "skyweave/core/assert.hpp"

namespace skyweave::autopilot {

Channel* Copter::Impl::channel(int id) {
  for (auto& ch : channels) {
    if (ch->id == id) return ch.get();
  }
  return nullptr;
}

bool Copter::Impl::addressed_to_us(uint8_t target_system, uint8_t target_component) const {
  return (target_system == 0 || target_system == vehicle.sysid()) && (target_component == 0 || target_component == 1);
}

void Copter::Impl::handle_frame(Channel& ch, const mavlink::Frame& f) {
  ch.peer_sysid = f.sysid;
  ch.peer_compid = f.compid;
  switch (f.msgid) {
    case mavlink::Heartbeat::kId:
      if (f.sysid == vehicle.params().get_int(ParamId::SYSID_MYGCS)) vehicle.gcs_heartbeat();
      return;
    case mavlink::Timesync::kId: {
      // tc1 = 0 is a request: answer with our time in tc1 and echo ts1
      const auto m = mavlink::decode<mavlink::Timesync>(f);
      if (m->tc1 == 0) {
        mavlink::Timesync r;
        r.tc1 = vehicle.now().count_ns();
        r.ts1 = m->ts1;
        r.target_system = f.sysid;
        r.target_component = f.compid;
        ch.sender.send(r, ch.outbox);
      }
      return;
    }
    case mavlink::CommandLong::kId: {
      const auto m = decode_addressed<mavlink::CommandLong>(f);
      if (!m) return;
      CommandRequest c;
      c.command = m->command;
      c.param1 = m->param1;
      c.param2 = m->param2;
      c.param3 = m->param3;
      c.param4 = m->param4;
      c.x = m->param5;
      c.y = m->param6;
      c.z = m->param7;
      c.is_int = false;
      handle_command(CommandSource{ch, f.sysid, f.compid}, c);
      return;
    }
    case mavlink::CommandInt::kId: {
      const auto m = decode_addressed<mavlink::CommandInt>(f);
      if (!m) return;
      CommandRequest c;
      c.command = m->command;
      c.param1 = m->param1;
      c.param2 = m->param2;
      c.param3 = m->param3;
      c.param4 = m->param4;
      c.x = m->x * 1e-7;
      c.y = m->y * 1e-7;
      c.z = m->z;
      c.frame = m->frame;
      c.is_int = true;
      handle_command(CommandSource{ch, f.sysid, f.compid}, c);
      return;
    }
    case mavlink::SetMode::kId: {
      const auto m = mavlink::decode<mavlink::SetMode>(f);
      if (m->target_system != vehicle.sysid()) return;
      // only custom modes are honoured (no ACK for SET_MODE)
      if (m->base_mode & 1) vehicle.set_mode(m->custom_mode, ModeReason::Gcs);
      return;
    }
    case mavlink::SetPositionTargetGlobalInt::kId: {
      if (const auto m = decode_addressed<mavlink::SetPositionTargetGlobalInt>(f)) handle_set_position_target_global(*m);
      return;
    }
    case mavlink::SetPositionTargetLocalNed::kId: {
      if (const auto m = decode_addressed<mavlink::SetPositionTargetLocalNed>(f)) handle_set_position_target_local(*m);
      return;
    }
    case mavlink::RequestDataStream::kId: {
      const auto m = decode_addressed<mavlink::RequestDataStream>(f);
      if (!m) return;
      ch.streams.request_stream(m->req_stream_id, m->req_message_rate, m->start_stop != 0, vehicle.now());
      return;
    }
    case mavlink::ParamRequestList::kId: {
      if (const auto m = decode_addressed<mavlink::ParamRequestList>(f)) handle_param_request_list(ch);
      return;
    }
    case mavlink::ParamRequestRead::kId: {
      if (const auto m = decode_addressed<mavlink::ParamRequestRead>(f)) handle_param_request_read(ch, *m);
      return;
    }
    case mavlink::ParamSet::kId: {
      if (const auto m = decode_addressed<mavlink::ParamSet>(f)) handle_param_set(*m);
      return;
    }
    case mavlink::RcChannelsOverride::kId: {
      if (const auto m = decode_addressed<mavlink::RcChannelsOverride>(f)) handle_rc_override(*m);
      return;
    }
    case mavlink::ManualControl::kId: {
      const auto m = mavlink::decode<mavlink::ManualControl>(f);
      if (m->target == vehicle.sysid()) handle_manual_control(*m);
      return;
    }
    default:
      handle_mission_frame(ch, f);
      return;
  }
}

void Copter::Impl::send_statustexts() {
  auto& texts = vehicle.texts();
  for (const StatusText& t : texts) {
    mavlink::Statustext m;
    m.severity = static_cast<uint8_t>(t.severity);
    mavlink::set_string(m.text, t.text);
    broadcast(m);
  }
  texts.clear();
}

void Copter::Impl::update_truth() {
  const QuadState& s = vehicle.state();
  const Vec3& e = vehicle.euler();
  truth.position_ned_m = s.position_ned_m;
  truth.velocity_ned_m_s = s.velocity_ned_m_s;
  truth.roll_rad = e.x();
  truth.pitch_rad = e.y();
  truth.yaw_rad = e.z();
  truth.armed = vehicle.armed();
  truth.airborne = vehicle.airborne();
  truth.custom_mode = vehicle.mode_number();
  if (truth.mode_name != vehicle.current_mode_name()) truth.mode_name = vehicle.current_mode_name();
  truth.current_a = vehicle.current_a();
  truth.battery_voltage_v = vehicle.voltage_v();
}

void Copter::Impl::step(SimTime now) {
  cache.invalidate();
  // commands use the time of this step; the vehicle's clock moves before any frame is handled
  vehicle.update_clock(now);
  if (signing_key) {
    signing_clock_10us = std::max(signing_clock_10us, mavlink::signing_timestamp(kSimEpochUnixUs + now.micros()));
  }
  for (auto& ch : channels) {
    if (ch->inbox.empty()) continue;
    Channel& c = *ch;
    c.parser.feed(std::span<const uint8_t>(c.inbox), [&](const mavlink::Frame& f) {
      if (accept_signed(c, f)) handle_frame(c, f);
    });
    c.inbox.clear();
  }
  expire_pilot_input();
  vehicle.update(now);
  cache.invalidate();

  update_mission_upload();
  send_statustexts();
  if (vehicle.take_state_changed()) broadcast(make_heartbeat(vehicle));
  for (uint16_t seq : vehicle.reached_items) {
    mavlink::MissionItemReached r;
    r.seq = seq;
    broadcast(r);
  }
  vehicle.reached_items.clear();
  if (vehicle.mission_current_changed) {
    vehicle.mission_current_changed = false;
    for (auto& ch : channels) send_telemetry(mavlink::MissionCurrent::kId, vehicle, cache, ch->sender, ch->outbox);
  }
  if (vehicle.home_changed) {
    vehicle.home_changed = false;
    for (auto& ch : channels) ch->queued.push_back(mavlink::HomePosition::kId);
  }
  if (guided != nullptr && guided->take_arrival() && &vehicle.mode() == guided) {
    mavlink::MissionItemReached r;
    r.seq = 0;
    broadcast(r);
  }
  pump_param_lists();
  for (auto& ch : channels) {
    Channel& c = *ch;
    for (uint32_t id : c.queued) send_telemetry(id, vehicle, cache, c.sender, c.outbox);
    c.queued.clear();
    c.streams.poll(now, [&](uint32_t id) { send_telemetry(id, vehicle, cache, c.sender, c.outbox); });
    flush_outbox(c);
  }
  update_truth();
}

// --- public API ---

Copter::Copter(const CopterConfig& config) : impl_(std::make_unique<Impl>(config)) {
  impl_->guided = dynamic_cast<ModeGuided*>(impl_->vehicle.find_mode(static_cast<uint32_t>(ModeNumber::Guided)));
  impl_->auto_mode = dynamic_cast<ModeAuto*>(impl_->vehicle.find_mode(static_cast<uint32_t>(ModeNumber::Auto)));
  if (config.signing_key) {
    impl_->signing_key = mavlink::SigningKey{*config.signing_key};
    impl_->verifier.emplace(*impl_->signing_key);
  }
  impl_->update_truth();
}
Copter::~Copter() = default;
Copter::Copter(Copter&&) noexcept = default;
Copter& Copter::operator=(Copter&&) noexcept = default;

Copter::ChannelId Copter::open_channel(const ChannelOptions& options) {
  SKYWEAVE_ASSERT(!options.require_signing || impl_->signing_key, "a signing channel needs CopterConfig::signing_key");
  const int id = impl_->next_channel_id++;
  impl_->channels.push_back(std::make_unique<Channel>(id, impl_->vehicle.sysid()));
  impl_->channels.back()->require_signing = options.require_signing;
  return id;
}

bool Copter::has_signing_key() const { return impl_->signing_key.has_value(); }

SigningStats Copter::signing_stats(ChannelId id) const {
  const Channel* ch = impl_->channel(id);
  return ch != nullptr ? ch->signing : SigningStats{};
}

void Copter::close_channel(ChannelId id) {
  auto& chs = impl_->channels;
  chs.erase(std::remove_if(chs.begin(), chs.end(), [id](const auto& c) { return c->id == id; }), chs.end());
}

void Copter::receive(ChannelId id, std::span<const uint8_t> bytes) {
  Channel* ch = impl_->channel(id);
  if (ch != nullptr) ch->inbox.insert(ch->inbox.end(), bytes.begin(), bytes.end());
}

void Copter::step(SimTime now) { impl_->step(now); }

mavlink::FrameBuffer& Copter::outbox(ChannelId id) {
  Channel* ch = impl_->channel(id);
  SKYWEAVE_ASSERT(ch != nullptr, "outbox() of a channel that is not open");
  return ch->wire;
}

const VehicleTruth& Copter::truth() const { return impl_->truth; }
std::vector<FlightEvent>& Copter::events() { return impl_->vehicle.events(); }
Duration Copter::loop_period() const { return impl_->loop_period; }

}  // namespace skyweave::autopilot
