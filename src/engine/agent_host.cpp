#include "agent_host.hpp"

#include "recorder.hpp"

namespace skyweave::engine {

AgentHost::AgentHost(MavId id, uint8_t sysid, std::unique_ptr<agent::Agent> agent, Duration start_delay, Services services)
    : id_(id), agent_(std::move(agent)), start_delay_(start_delay), services_(std::move(services)) {
  agent::Mcu::Options o;
  o.own_sysid = sysid;
  o.target_sysid = sysid;
  // the MCU runs on the agent clock: the engine time of whatever event or phase is running it
  mcu_ = std::make_unique<agent::Mcu>(static_cast<agent::MavlinkTransport&>(*this), o, [this] { return services_.now; });
  mcu_->on_state_change([this](const agent::VehicleState& prev, const agent::VehicleState& cur) {
    if (agent_ && !finished_) agent_->on_vehicle_state(*this, prev, cur);
  });
}

AgentHost::~AgentHost() = default;

void AgentHost::schedule_start() {
  if (!agent_) return;
  services_.events.schedule(SimTime() + start_delay_, [this] {
    agent_->on_start(*this);
    const Duration period = agent_->tick_period();
    if (period > Duration()) services_.events.schedule(services_.now + period, [this] { tick(); });
  });
}

void AgentHost::tick() {
  if (finished_) return;
  agent_->on_tick(*this);
  services_.events.schedule(services_.now + agent_->tick_period(), [this] { tick(); });
}

void AgentHost::deliver(const net::Delivery& d) {
  if (!agent_ || finished_) return;
  agent::ReceivedPacket p;
  p.src = d.src;
  if (d.payload) p.payload = *d.payload;
  p.tx_time = d.tx_time;
  p.rx_time = d.rx_time;
  p.rss_dbm = d.rss_dbm;
  p.hops = d.hops;
  agent_->on_packet(*this, p);
}

void AgentHost::from_flight_controller(std::span<const uint8_t> bytes) {
  mcu_->on_bytes(bytes);
  mcu_->poll();
}

agent::TimerId AgentHost::schedule_after(Duration delay, std::function<void()> fn) {
  return services_.events.schedule(services_.now + delay, [this, f = std::move(fn)] {
    if (!finished_) f();
  });
}

void AgentHost::cancel(agent::TimerId id) { services_.events.cancel(id); }

void AgentHost::finish(std::string_view outcome) {
  if (finished_) return;
  finished_ = true;
  outcome_ = std::string(outcome);
  services_.recorder.event(services_.now, id_, "MISSION_END", outcome_);
}

uint64_t AgentHost::send(MavId dst, std::span<const uint8_t> payload) { return services_.send(id_, dst, payload); }
uint64_t AgentHost::broadcast(std::span<const uint8_t> payload) { return services_.send(id_, kBroadcastId, payload); }

const agent::SensorReadings& AgentHost::readings() const {
  const agent::Telemetry& t = mcu_->telemetry();
  readings_.battery_voltage_v = t.battery_voltage_v;
  readings_.battery_current_a = t.battery_current_a;
  readings_.battery_remaining_pct = t.battery_remaining_pct;
  readings_.pressure_hpa = t.pressure_hpa;
  readings_.temperature_c = t.temperature_c;
  readings_.groundspeed_m_s = t.groundspeed_m_s;
  readings_.climb_m_s = t.climb_m_s;
  readings_.updated = t.position_time;
  return readings_;
}

void AgentHost::log(std::string_view event, std::string_view detail) {
  services_.recorder.event(services_.now, id_, std::string(event), std::string(detail));
}

void AgentHost::write(std::span<const uint8_t> frame) { to_fc_.append(frame); }

}  // namespace skyweave::engine
