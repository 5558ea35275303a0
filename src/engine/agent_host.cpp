#include "agent_host.hpp"

#include "recorder.hpp"

namespace skyweave::engine {
namespace {

// Unwinds out of the MCU once the mission failed inside one of its callbacks: the rest of that call (more frames,
// the HEARTBEAT of poll()) belongs to a companion that is no longer running.
struct CompanionStopped {};

}  // namespace

AgentHost::AgentHost(MavId id, uint8_t sysid, std::unique_ptr<agent::Agent> agent, Duration start_delay, Services services,
                     std::exception_ptr unbuilt)
    : id_(id),
      agent_(std::move(agent)),
      start_delay_(start_delay),
      services_(std::move(services)),
      unbuilt_(std::move(unbuilt)) {
  agent::Mcu::Options o;
  o.own_sysid = sysid;
  o.target_sysid = sysid;
  // the MCU runs on the agent clock: the engine time of whatever event or phase is running it
  mcu_ = std::make_unique<agent::Mcu>(static_cast<agent::MavlinkTransport&>(*this), o, [this] { return services_.now; });
  mcu_->on_state_change([this](const agent::VehicleState& prev, const agent::VehicleState& cur) {
    if (!agent_ || finished_) return;
    guarded("on_vehicle_state", [&] { agent_->on_vehicle_state(*this, prev, cur); });
    if (stopped_) throw CompanionStopped{};
  });
}

AgentHost::~AgentHost() = default;

void AgentHost::schedule_start() {
  // a mission that could not be built fails before the companion's first HEARTBEAT, as a program crashing at boot
  if (unbuilt_) {
    events().schedule(SimTime(), [this] {
      guarded("the mission's constructor", [this] { std::rethrow_exception(unbuilt_); });
    });
    return;
  }
  if (!agent_) return;
  events().schedule(SimTime() + start_delay_, [this] { start(); });
}

void AgentHost::start() {
  guarded("on_start", [this] { agent_->on_start(*this); });
  schedule_tick();
}

void AgentHost::tick() {
  if (finished_) return;
  guarded("on_tick", [this] { agent_->on_tick(*this); });
  schedule_tick();
}

void AgentHost::schedule_tick() {
  Duration period;
  guarded("tick_period", [&] { period = agent_->tick_period(); });
  if (!stopped_ && period > Duration()) events().schedule(services_.now + period, [this] { tick(); });
}

template <class F>
void AgentHost::guarded(const char* callback, F&& mission_code) {
  if (stopped_) return;
  try {
    mission_code();
  } catch (const CompanionStopped&) {
    // already failed and logged, deeper in this call
  } catch (const std::exception& e) {
    crashed(callback, e.what());
  } catch (...) {
    crashed(callback, "an exception that is not a std::exception");
  }
}

void AgentHost::crashed(const char* callback, std::string_view what) {
  const std::string detail = std::string(callback) + " threw: " + std::string(what);
  log("mission_error", detail);
  fail(detail);
}

void AgentHost::fail(std::string_view what) {
  if (stopped_) return;
  finish("failed: " + std::string(what));  // no-op when the mission had already finished
  stopped_ = true;
  recorder().event(services_.now, id_, "COMPANION_STOPPED", "no more HEARTBEAT or commands to the flight controller");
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
  guarded("on_packet", [&] { agent_->on_packet(*this, p); });
}

void AgentHost::from_flight_controller(std::span<const uint8_t> bytes) {
  // the MCU runs the mission's command, parameter and subscription callbacks
  guarded("an MCU callback", [&] {
    if (!bytes.empty()) mcu_->on_bytes(bytes);  // most ticks bring no frames
    if (!stopped_) mcu_->poll();                // a coroutine may have failed in there
  });
}

agent::TimerId AgentHost::schedule_after(Duration delay, std::function<void()> fn) {
  return events().schedule(services_.now + delay, [this, f = std::move(fn)] {
    if (!finished_) guarded("a timer callback", f);
  });
}

void AgentHost::cancel(agent::TimerId id) { events().cancel(id); }

void AgentHost::finish(std::string_view outcome) {
  if (finished_) return;
  finished_ = true;
  outcome_ = std::string(outcome);
  recorder().event(services_.now, id_, "MISSION_END", outcome_);
}

uint64_t AgentHost::send(MavId dst, std::span<const uint8_t> payload) {
  in_order();
  return services_.send(id_, dst, payload);
}
uint64_t AgentHost::broadcast(std::span<const uint8_t> payload) {
  in_order();
  return services_.send(id_, kBroadcastId, payload);
}

const agent::SensorReadings& AgentHost::readings() const {
  readings_ = agent::sensor_readings(mcu_->telemetry());
  return readings_;
}

void AgentHost::log(std::string_view event, std::string_view detail) {
  recorder().event(services_.now, id_, std::string(event), std::string(detail));
}

void AgentHost::result(std::string_view key, double value) {
  recorder().result(id_, std::string(key), value);
}

void AgentHost::result(std::string_view key, std::string_view text) {
  recorder().result(id_, std::string(key), std::string(text));
}

void AgentHost::write(std::span<const uint8_t> frame) {
  if (!stopped_) to_fc_.append(frame);  // what it wrote before it failed is on the wire already
}

}  // namespace skyweave::engine
