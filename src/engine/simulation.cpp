#include "skyweave/engine/simulation.hpp"

#include <cmath>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <thread>
#include <nlohmann/json.hpp>

#include "agent_host.hpp"
#include "builtin_fc.hpp"
#include "follow_metrics.hpp"
#include "path_meter.hpp"
#include "recorder.hpp"
#include "worker_pool.hpp"
#include "skyweave/agent/agent.hpp"
#include "skyweave/autopilot/copter.hpp"
#include "skyweave/core/assert.hpp"
#include "skyweave/core/event_queue.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/engine/external_fc.hpp"
#include "skyweave/mavlink/tlog.hpp"
#include "skyweave/net/registry.hpp"

namespace skyweave::engine {
namespace {
constexpr double kRadToDeg = 180.0 / M_PI;
// below this many MAVs a tick's autopilot work is too small to pay for waking threads
constexpr size_t kParallelMinMavs = 16;

bool any_bridge(const ScenarioConfig& sc) {
  for (const auto& v : sc.vehicles)
    if (v.bridge) return true;
  return false;
}
}

/// Airborne time of one vehicle, from the truth's airborne flag sampled once per tick (summary.json).
class FlightClock {
 public:
  void sample(bool airborne, SimTime t) {
    if (airborne && !airborne_) since_ = t;
    if (!airborne && airborne_) total_s_ += (t - since_).seconds();
    airborne_ = airborne;
  }
  /// Closes a flight still under way at `end`.
  void close(SimTime end) {
    if (airborne_) total_s_ += (end - since_).seconds();
  }
  double total_s() const { return total_s_; }

 private:
  bool airborne_ = false;
  SimTime since_;
  double total_s_ = 0.0;
};

/// The paper's MAV object: one flight controller (built-in or external), one agent, and the MAVLink link between them.
class MavObject {
 public:
  MavObject(const VehicleConfig& cfg, std::unique_ptr<AgentHost> host, const GeoPoint& start,
            std::unique_ptr<FlightController> fc)
      : fc_(std::move(fc)),
        to_agent_(&fc_->to_agent()),
        external_(cfg.fc.external()),
        host_(std::move(host)),
        home_offset_ned_(cfg.north_m, cfg.east_m, 0.0),
        frame_(start),
        config_(cfg) {}

  const VehicleConfig& config() const { return config_; }
  FlightController& fc() { return *fc_; }
  /// fc().to_agent(), looked up once (the same buffer for the flight controller's lifetime): read every tick.
  mavlink::FrameBuffer& to_agent() { return *to_agent_; }
  /// An external flight controller (one that may add frames of its own to the agent's link).
  bool external() const { return external_; }
  const FlightController& fc() const { return *fc_; }
  AgentHost& host() { return *host_; }
  const AgentHost& host() const { return *host_; }
  /// Before an external controller reports a position, this is the vehicle's start (state() is zero there).
  Vec3 position_scenario_ned() const { return scenario_ned(fc_->motion()); }
  /// `motion`'s position (this vehicle's) in the scenario's frame.
  Vec3 scenario_ned(const autopilot::VehicleMotion& motion) const { return home_offset_ned_ + motion.position_ned_m; }
  const LocalFrame& frame() const { return frame_; }
  /// Logs each frame of `frames` to the tlog (when there is one) at sim time `t`.
  void log_frames(const mavlink::FrameBuffer& frames, SimTime t) {
    if (tlog) frames.for_each_frame([&](std::span<const uint8_t> f) { tlog->write(kSimEpochUnixUs + t.micros(), f); });
  }
  // what every tick touches first, the scenario's settings (cold) last
  std::unique_ptr<mavlink::TlogWriter> tlog;
  FlightClock flight;
  PathMeter path;

 private:
  std::unique_ptr<FlightController> fc_;
  mavlink::FrameBuffer* to_agent_;
  bool external_;
  std::unique_ptr<AgentHost> host_;
  Vec3 home_offset_ned_;
  LocalFrame frame_;
  VehicleConfig config_;
};

struct Simulation::Core {
  Core(const ScenarioConfig& sc, const std::string& out_dir)
      : streams(sc.seed),
        frame(sc.home),
        recorder(out_dir, any_bridge(sc)),
        telemetry_period(Duration::from_hz(sc.telemetry_rate_hz)),
        next_telemetry(SimTime() + telemetry_period) {}
  RngStreams streams;
  LocalFrame frame;
  EventQueue events;
  Recorder recorder;
  std::unique_ptr<net::NetworkModel> network;
  std::vector<std::unique_ptr<MavObject>> mavs;  // sorted by id
  // each MAV's motion as its flight controller left it in phase 3, in the order of mavs: copied while the stepped
  // state is still in cache, so phases 4 and 5 read one small array instead of every flight controller's state
  std::vector<autopilot::VehicleMotion> motions;
  // what each MAV's step in the parallel pass leaves for the serial phases, in the order of mavs (each range writes
  // only its own entries): the frames its agent read in phase 2, logged to the tlog in phase 3; its telemetry row
  // (empty when there is none this tick)
  struct TickOutput {
    mavlink::FrameBuffer read_from_fc;
    std::string telemetry_row;
  };
  std::vector<TickOutput> outputs;
  // whether each MAV's flight controller has events to record (phase 3 writes, phase 5 reads): one byte a MAV, so
  // phase 5's scan over every MAV reads a small array
  std::vector<uint8_t> has_events;
  // phase 4's input from phase 3, compact: each MAV's id and its true position and velocity in the scenario's frame
  std::vector<MavId> ids;
  std::vector<net::NodeState> nodes;
  // the stop-when-done check (every tick): indices of the MAVs with a mission, and how many of them, from the
  // first, are known finished (a host never unfinishes), so a tick looks at one host until all have finished
  std::vector<size_t> mission_mavs;
  size_t finished_missions = 0;
  // parallel phase 2: agent_done[i] == agent_tick once MAV i's agent has read its frames this tick; agent_prefix:
  // how many MAVs from the first are known done (only grows within a tick)
  bool agents_parallel = false;
  uint64_t agent_tick = 0;
  std::unique_ptr<std::atomic<uint64_t>[]> agent_done;
  std::atomic<size_t> agent_prefix{0};
  /// Returns once the agents of MAVs 0..i-1 have read their frames this tick (at once outside parallel phase 2).
  void wait_for_agents_before(size_t i);
  std::map<MavId, MavObject*> by_id;
  std::vector<ExternalFlightController*> external_fcs;  // owned by their MAV objects, in id order
  struct Outgoing {
    uint64_t id;
    MavId src, dst;
    net::Payload payload;
    SimTime tx_time;
  };
  std::vector<Outgoing> outgoing;
  std::vector<net::Delivery> deliveries;
  std::vector<net::PacketRecord> records;
  uint64_t next_packet_id = 1;
  uint64_t packets_sent = 0;
  uint64_t packets_delivered = 0;
  Duration telemetry_period;
  SimTime next_telemetry;
  std::string network_name;
  std::unique_ptr<FollowMetrics> follow;
  // progressive emulation: bridge ports by MAV, and bridged packets awaiting their arrival at an in-scenario
  // bridged MAV, by (packet id, receiver), recorded once they arrive (or as lost when the run ends)
  std::map<MavId, PacketPort*> bridges;
  std::map<MavId, PacketPort*> ncu_ports;  // external agents: copies of every delivery
  std::map<std::pair<uint64_t, MavId>, net::PacketRecord> bridged_pending;
  RunSnapshot pending_snapshot;  // what the run observer gets next: events and packets are added as they are recorded

  bool bridged(MavId id) const { return bridges.count(id) != 0; }
  double distance_m(MavId a, MavId b) const;
  void submit_to_model(Outgoing& o);
  void send_over_bridge(PacketPort& port, const Outgoing& o);
  void deliver_to(MavObject& mav, const net::Delivery& d);
};

void Simulation::Core::wait_for_agents_before(size_t i) {
  if (!agents_parallel) return;
  size_t p = agent_prefix.load(std::memory_order_acquire);
  for (int spins = 0; p < i;) {
    if (agent_done[p].load(std::memory_order_acquire) == agent_tick) {
      ++p;
      continue;
    }
    if (++spins > 64) std::this_thread::yield();  // the MAV before may be on a thread the OS has not scheduled
  }
  size_t known = agent_prefix.load(std::memory_order_relaxed);
  while (known < p && !agent_prefix.compare_exchange_weak(known, p, std::memory_order_release)) {
  }
}

void Simulation::Core::deliver_to(MavObject& mav, const net::Delivery& d) {
  mav.host().deliver(d);
  const auto tap = ncu_ports.find(d.dst);
  if (tap != ncu_ports.end() && d.payload) tap->second->send(d.packet_id, d.src, d.dst, *d.payload, d.tx_time);
}

double Simulation::Core::distance_m(MavId a, MavId b) const {
  const auto ia = by_id.find(a), ib = by_id.find(b);
  if (ia == by_id.end() || ib == by_id.end()) return NAN;
  return (ia->second->position_scenario_ned() - ib->second->position_scenario_ned()).norm();
}

void Simulation::Core::submit_to_model(Outgoing& o) {
  net::Packet p;
  p.id = o.id;
  p.src = o.src;
  p.dst = o.dst;
  p.payload = std::move(o.payload);
  p.tx_time = o.tx_time;
  network->submit(p);
}

void Simulation::Core::send_over_bridge(PacketPort& port, const Outgoing& o) {
  port.send(o.id, o.src, o.dst, *o.payload, o.tx_time);
  for (const auto& [id, mav] : by_id) {
    if (id == o.src || !bridged(id) || (o.dst != kBroadcastId && o.dst != id)) continue;
    net::PacketRecord r;
    r.packet_id = o.id;
    r.src = o.src;
    r.dst = id;
    r.size_bytes = o.payload->size();
    r.tx_time = o.tx_time;
    r.distance_m = distance_m(o.src, id);
    bridged_pending[{o.id, id}] = r;
  }
}

namespace {

autopilot::CopterConfig copter_config(const ScenarioConfig& scenario, const LocalFrame& frame, const VehicleConfig& v) {
  autopilot::CopterConfig cc;
  cc.sysid = mavlink_sysid_of(v.id);  // the agent's link and the ground-station ports see this (core/ids.hpp)
  cc.home = frame.to_geo(Vec3(v.north_m, v.east_m, 0.0));
  cc.home.alt_m = scenario.home.alt_m;
  cc.initial_yaw_deg = v.yaw_deg;
  cc.loop_rate_hz = scenario.loop_rate_hz;
  cc.param_overrides = v.autopilot_params;
  cc.signing_key = scenario.signing_key;  // checked on ground-station links only (io/gcs_links.cpp)
  cc.companion_failsafe = v.companion_failsafe;
  cc.ekf_warmup_s = v.ekf_warmup_s;
  cc.battery = v.battery;
  return cc;
}

TelemetryRow telemetry_row(const MavObject& m) {
  const auto& truth = m.fc().state();
  TelemetryRow row;
  row.mav = m.config().id;
  row.position = m.frame().to_geo(truth.position_ned_m);
  row.rel_alt_m = -truth.position_ned_m.z();
  row.velocity_ned_m_s = truth.velocity_ned_m_s;
  row.roll_deg = truth.roll_rad * kRadToDeg;
  row.pitch_deg = truth.pitch_rad * kRadToDeg;
  row.yaw_deg = truth.yaw_rad * kRadToDeg;
  row.mode = truth.mode_name;
  row.armed = truth.armed;
  row.current_a = truth.current_a;
  row.energy_j = truth.energy_j;
  row.pressure_pa = truth.pressure_pa;
  row.speed_m_s = truth.velocity_ned_m_s.head<2>().norm();
  row.battery_v = truth.battery_voltage_v;
  return row;
}

}  // namespace

Simulation::Simulation(const ScenarioConfig& scenario, const agent::MissionRegistry& missions,
                       const net::NetworkRegistry& networks, RunOptions options)
    : scenario_(scenario), options_(std::move(options)), tick_(Duration::from_hz(scenario.loop_rate_hz)) {
  std::filesystem::create_directories(options_.out_dir);
  core_ = std::make_unique<Core>(scenario_, options_.out_dir);
  // network model first: its settings errors should surface before anything flies
  core_->network = make_network_model(scenario_, networks, core_->streams, options_.out_dir);
  core_->network_name = core_->network->name();
  if (scenario_.follow) core_->follow = std::make_unique<FollowMetrics>(*scenario_.follow);
  for (const VehicleConfig& v : scenario_.vehicles) add_vehicle(v, missions);
  if (options_.threads > 1 && core_->mavs.size() >= kParallelMinMavs) pool_ = std::make_unique<WorkerPool>(options_.threads);
  add_nodes_and_schedule_starts();
}

Simulation::~Simulation() = default;

void Simulation::add_vehicle(const VehicleConfig& v, const agent::MissionRegistry& missions) {
  Core& c = *core_;
  std::unique_ptr<agent::Agent> mission;
  std::exception_ptr unbuilt;  // a factory's exception other than bad input fails this MAV's mission, not the run
  try {
    mission = make_mission(scenario_, v, missions);
  } catch (const ConfigError&) {
    throw;
  } catch (...) {
    unbuilt = std::current_exception();
  }
  autopilot::CopterConfig cc = copter_config(scenario_, c.frame, v);
  cc.sensor_seed = c.streams.derive_seed("autopilot/sensors", v.id);  // the barometer's noise
  AgentHost::Services services{c.events, now_,
                               [this](MavId src, MavId dst, std::span<const uint8_t> payload) {
                                 return queue_packet(src, dst, payload);
                               },
                               c.recorder};
  auto host = std::make_unique<AgentHost>(v.id, cc.sysid, std::move(mission), v.start_delay, services, unbuilt);
  host->set_in_order([&c, index = c.mavs.size()] { c.wait_for_agents_before(index); });
  std::unique_ptr<FlightController> fc;
  if (v.fc.external()) {
    auto ext = std::make_unique<ExternalFlightController>(v.id, cc.sysid, v.fc.connect, cc.home);
    c.external_fcs.push_back(ext.get());
    fc = std::move(ext);
  } else {
    fc = std::make_unique<BuiltinFlightController>(cc);
  }
  auto mav = std::make_unique<MavObject>(v, std::move(host), cc.home, std::move(fc));
  if (options_.write_tlogs)
    mav->tlog = std::make_unique<mavlink::TlogWriter>(options_.out_dir + "/mav-" + std::to_string(v.id) + ".tlog");
  c.by_id[v.id] = mav.get();
  c.mavs.push_back(std::move(mav));
}

void Simulation::add_nodes_and_schedule_starts() {
  for (auto& m : core_->mavs) core_->motions.push_back(m->fc().motion());
  core_->outputs.resize(core_->mavs.size());
  core_->has_events.resize(core_->mavs.size());
  core_->nodes.resize(core_->mavs.size());
  core_->agent_done = std::make_unique<std::atomic<uint64_t>[]>(core_->mavs.size());
  for (auto& m : core_->mavs) core_->ids.push_back(m->config().id);
  for (size_t i = 0; i < core_->mavs.size(); ++i)
    if (core_->mavs[i]->host().has_mission()) core_->mission_mavs.push_back(i);
  for (auto& m : core_->mavs) {
    net::NodeState s;
    s.position_ned_m = m->position_scenario_ned();
    core_->network->add_node(m->config().id, s);
    m->host().schedule_start();
  }
}

uint64_t Simulation::queue_packet(MavId src, MavId dst, std::span<const uint8_t> payload) {
  Core& c = *core_;
  const uint64_t id = c.next_packet_id++;
  // the radio sends one loop period after the agent's call: sub-tick send times survive (no artificial
  // same-tick collisions), and the model is always handed a time in its future
  c.outgoing.push_back(
      {id, src, dst, std::make_shared<const std::vector<uint8_t>>(payload.begin(), payload.end()), now_ + tick_});
  return id;
}

std::unique_ptr<net::NetworkModel> make_network_model(const ScenarioConfig& scenario, const net::NetworkRegistry& networks,
                                                      const RngStreams& streams, const std::string& out_dir) {
  return networks.create(scenario.network_model, net::ModelContext{scenario.network, streams, out_dir});
}

std::unique_ptr<agent::Agent> make_mission(const ScenarioConfig& scenario, const VehicleConfig& v,
                                           const agent::MissionRegistry& missions) {
  if (!v.mission.empty() && !missions.has(v.mission)) {
    std::string known;
    for (const auto& [name, description] : missions.list()) known += (known.empty() ? "" : ", ") + name;
    throw ConfigError((v.mission_where.empty() ? v.where : v.mission_where) + ": unknown mission '" + v.mission +
                      "'; known missions: " + known);
  }
  KeyUse use;  // this validation pass over the parameters (all unread without a mission)
  const Settings params = v.mission_params.tracked_by(use);
  std::unique_ptr<agent::Agent> mission;
  if (!v.mission.empty()) mission = missions.create(v.mission, agent::MissionSetup{params, scenario.base_dir, v.id});
  params.reject_unused();
  return mission;
}

void check_scenario(const ScenarioConfig& scenario, const agent::MissionRegistry& missions,
                    const net::NetworkRegistry& networks) {
  const RngStreams streams(scenario.seed);
  (void)make_network_model(scenario, networks, streams, ".");  // models open trace files only once they run
  for (const VehicleConfig& v : scenario.vehicles) {
    try {
      (void)make_mission(scenario, v, missions);
    } catch (const ConfigError&) {
      throw;
    } catch (...) {
      // not bad input but a mission that fails: the run records it as that MAV's failure (Simulation::add_vehicle)
    }
  }
}

const std::string& Simulation::network_name() const { return core_->network_name; }

namespace {
// the outcome convention of docs/missions.md: a mission that threw, or one that said so, starts with "failed"
bool mission_failed(const std::string& outcome) { return outcome == "failed" || outcome.rfind("failed:", 0) == 0; }
}  // namespace

std::vector<MavId> Simulation::failed_missions() const {
  std::vector<MavId> ids;
  for (const auto& m : core_->mavs)
    if (m->host().finished() && mission_failed(m->host().outcome())) ids.push_back(m->config().id);
  return ids;
}

std::vector<MavId> Simulation::vehicle_ids() const {
  std::vector<MavId> ids;
  for (const auto& m : core_->mavs) ids.push_back(m->config().id);
  return ids;
}

std::vector<MavId> Simulation::builtin_vehicle_ids() const {
  std::vector<MavId> ids;
  for (const auto& m : core_->mavs)
    if (m->fc().builtin()) ids.push_back(m->config().id);
  return ids;
}

autopilot::Copter& Simulation::copter(MavId id) {
  auto it = core_->by_id.find(id);
  SKYWEAVE_ASSERT(it != core_->by_id.end(), "unknown vehicle id");
  autopilot::Copter* copter = it->second->fc().builtin();
  SKYWEAVE_ASSERT(copter != nullptr, "vehicle has an external flight controller, not the built-in one");
  return *copter;
}

const std::vector<ExternalFlightController*>& Simulation::external_flight_controllers() { return core_->external_fcs; }

void Simulation::attach_bridge(MavId mav, PacketPort* port) {
  auto it = core_->by_id.find(mav);
  SKYWEAVE_ASSERT(it != core_->by_id.end() && it->second->config().bridge && port != nullptr,
                  "attach_bridge: the vehicle has no net: bridge in the scenario");
  core_->bridges[mav] = port;
}

bool Simulation::inject(MavId mav, uint64_t packet_id, MavId src, MavId dst, std::vector<uint8_t> payload,
                        SimTime tx_time) {
  Core& c = *core_;
  if (dst != mav && dst != kBroadcastId) return false;
  auto it = c.by_id.find(mav);
  SKYWEAVE_ASSERT(it != c.by_id.end(), "inject: unknown vehicle");
  net::PacketRecord r;
  const auto pending = c.bridged_pending.find({packet_id, mav});
  if (pending != c.bridged_pending.end() && pending->second.src == src) {
    r = pending->second;  // sent by a bridged MAV of this run: keeps its send-time distance
    c.bridged_pending.erase(pending);
  } else {
    r.packet_id = packet_id;  // from outside the run: the sender's id and clock, as its header says
    r.src = src;
    r.dst = mav;
    r.size_bytes = payload.size();
    r.tx_time = tx_time;
    r.distance_m = c.distance_m(src, mav);
  }
  r.rx_time = now_;
  c.recorder.packet(r, true);
  ++c.packets_delivered;
  net::Delivery d;
  d.packet_id = packet_id;
  d.src = src;
  d.dst = mav;
  d.payload = std::make_shared<const std::vector<uint8_t>>(std::move(payload));
  d.tx_time = tx_time;
  d.rx_time = now_;
  c.deliver_to(*it->second, d);
  return true;
}

void Simulation::attach_ncu_port(MavId mav, PacketPort* port) {
  auto it = core_->by_id.find(mav);
  SKYWEAVE_ASSERT(it != core_->by_id.end() && it->second->config().ncu_port && port != nullptr,
                  "attach_ncu_port: the vehicle has no ncu_port in the scenario");
  core_->ncu_ports[mav] = port;
}

uint64_t Simulation::send_as(MavId mav, MavId dst, std::span<const uint8_t> payload) {
  SKYWEAVE_ASSERT(core_->by_id.count(mav) != 0, "send_as: unknown vehicle");
  return queue_packet(mav, dst, payload);
}

bool Simulation::finished_condition() const {
  if (stop_requested_) return true;
  if (scenario_.duration && now_ - SimTime() >= *scenario_.duration) return true;
  if (!scenario_.stop_when_done) return false;
  Core& c = *core_;
  for (; c.finished_missions < c.mission_mavs.size(); ++c.finished_missions)
    if (!c.mavs[c.mission_mavs[c.finished_missions]]->host().finished()) return false;
  // every mission finished: done once all their vehicles are disarmed (motions: as phase 3 of the last tick left them)
  for (size_t i : c.mission_mavs)
    if (c.motions[i].armed) return false;
  return !c.mission_mavs.empty();
}

bool Simulation::step() {
  if (finished_condition()) return false;
  const SimTime t = now_ + tick_;
  deliver_phase(t);
  agent_phase(t);
  autopilot_phase(t);
  network_phase();
  record_phase(t);
  if (observer_ && observer_->wants_snapshot()) publish_snapshot(t);
  return true;
}

// 1. everything the network model has due by t becomes an event at its receive time (never before the
// previous tick: a late model cannot make the past happen)
void Simulation::deliver_phase(SimTime t) {
  Core& c = *core_;
  c.deliveries.clear();
  c.records.clear();
  c.network->advance_to(t, c.deliveries, c.records);
  for (const net::Delivery& d : c.deliveries) {
    auto it = c.by_id.find(d.dst);
    if (it == c.by_id.end()) continue;
    if (c.bridged(d.src) && c.bridged(d.dst)) continue;  // a broadcast's copy: that link is the real bridge
    MavObject* mav = it->second;
    c.events.schedule(std::max(d.rx_time, now_), [&c, mav, d] { c.deliver_to(*mav, d); });
  }
  record_packets();
}

// 2. agent timers and deliveries in time order, then each MCU reads last tick's frames; then live links.
// The MCUs read in parallel: each touches its own host, mission and buffers, and whatever is shared (packet and
// timer ids, the event queue, the recorder) only through AgentHost's in_order gate, which waits for every MAV
// before it, so shared effects come in MAV order as on one thread. The frames read are kept for phase 3 to log
// (same tlog order: they precede the frames to the flight controller of this tick).
void Simulation::agent_phase(SimTime t) {
  Core& c = *core_;
  c.events.run_until(t, now_);
  now_ = t;
  auto read_range = [&c](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      try {
        MavObject& m = *c.mavs[i];
        mavlink::FrameBuffer& from_fc = m.to_agent();
        m.host().from_flight_controller(from_fc.bytes());
        // an empty buffer (cleared in phase 3) for the next frames; most ticks bring none, and both are empty
        if (!from_fc.empty()) std::swap(from_fc, c.outputs[i].read_from_fc);
      } catch (...) {
        // the run ends with this error (WorkerPool::run rethrows it); the rest of the range counts as done so that
        // no MAV after it waits forever for its turn
        for (size_t j = i; j < end; ++j) c.agent_done[j].store(c.agent_tick, std::memory_order_release);
        throw;
      }
      c.agent_done[i].store(c.agent_tick, std::memory_order_release);
    }
  };
  if (pool_) {
    ++c.agent_tick;
    c.agent_prefix.store(0, std::memory_order_relaxed);
    c.agents_parallel = true;
    pool_->run(c.mavs.size(), read_range);
    c.agents_parallel = false;
  } else {
    read_range(0, c.mavs.size());
  }
  for (LiveLink* l : live_links_) l->exchange(t);
}

// 3. commands in, one control + physics step; each MAV touches only its own state, so ranges may run in parallel.
// Also the read-only per-MAV work of phases 4 and 5, while the MAV is in cache: nothing between here and there
// changes a flight controller's truth (phase 4 moves packets, phase 5 only reads and clears events).
void Simulation::autopilot_phase(SimTime t) {
  Core& c = *core_;
  const bool telemetry_tick = t >= c.next_telemetry;
  auto step_range = [&](size_t begin, size_t end) {
    CsvLine line;
    for (size_t i = begin; i < end; ++i) {
      MavObject& m = *c.mavs[i];
      Core::TickOutput& out = c.outputs[i];
      if (!out.read_from_fc.empty()) {
        m.log_frames(out.read_from_fc, t);
        out.read_from_fc.clear();
      }
      mavlink::FrameBuffer& to_fc = m.host().to_flight_controller();
      if (m.external()) m.fc().add_own_frames(to_fc);
      if (!to_fc.empty()) m.log_frames(to_fc, t);
      // one call for the frames in, the step and the motion out (the motion written straight into phase 4's array)
      autopilot::VehicleMotion& motion = c.motions[i];
      c.has_events[i] = m.fc().step_and_report(to_fc.bytes(), t, motion);
      if (!to_fc.empty()) to_fc.clear();
      m.flight.sample(motion.airborne, t);
      m.path.sample(motion.position_ned_m, motion.airborne);
      c.nodes[i] = net::NodeState{m.scenario_ned(motion), motion.velocity_ned_m_s};
      if (telemetry_tick) {  // phase 5 reads the rows of telemetry ticks only
        out.telemetry_row.clear();
        if (m.fc().has_position()) {  // no row before an external FC reports one
          format_telemetry(line, t, telemetry_row(m));
          line.move_to(out.telemetry_row);
        }
      }
    }
  };
  if (pool_) {
    pool_->run(c.mavs.size(), step_range);
  } else {
    step_range(0, c.mavs.size());
  }
}

// 4. true positions (from phase 3), then the packets agents sent in phase 2 (tx time = send time + one tick)
void Simulation::network_phase() {
  Core& c = *core_;
  c.network->update_nodes(c.ids, c.nodes);
  for (auto& o : c.outgoing) {
    ++c.packets_sent;
    const auto port = c.bridges.find(o.src);
    if (port == c.bridges.end()) {
      c.submit_to_model(o);
      continue;
    }
    const bool to_simulated = c.by_id.count(o.dst) != 0 && !c.bridged(o.dst);
    if (o.dst == kBroadcastId || !to_simulated) c.send_over_bridge(*port->second, o);
    if (o.dst == kBroadcastId || to_simulated) c.submit_to_model(o);
  }
  c.outgoing.clear();
}

// 5. read-only: flight events, airborne time, telemetry rows at the telemetry rate
void Simulation::record_phase(SimTime t) {
  record_events(t);
  record_telemetry(t);
  core_->recorder.maybe_flush(t);
}

void Simulation::record_packets() {
  Core& c = *core_;
  for (const auto& r : c.records) {
    if (c.bridged(r.src) && c.bridged(r.dst)) continue;  // not delivered by the model (see deliver_phase)
    c.recorder.packet(r);
    if (r.delivered()) ++c.packets_delivered;
  }
}

// the airborne time and path were sampled in phase 3; here only the MAVs with events are visited. Most ticks no MAV
// has any: memchr skips the zero bytes many at a time (a plain loop costs ~9 serial instructions a MAV every tick)
void Simulation::record_events(SimTime) {
  Core& c = *core_;
  const uint8_t* flags = c.has_events.data();
  const size_t n = c.has_events.size();
  for (size_t i = 0; i < n; ++i) {
    const void* next = std::memchr(flags + i, 1, n - i);
    if (next == nullptr) break;
    i = static_cast<size_t>(static_cast<const uint8_t*>(next) - flags);
    MavObject& m = *c.mavs[i];
    auto& events = m.fc().events();
    for (const auto& e : events) c.recorder.event(e.time, m.config().id, e.kind, e.detail);
    events.clear();
  }
}

// the rows were formatted in phase 3; written here in MAV order
void Simulation::record_telemetry(SimTime t) {
  Core& c = *core_;
  if (t < c.next_telemetry) return;
  for (const Core::TickOutput& out : c.outputs) c.recorder.telemetry_rows(out.telemetry_row);
  if (c.follow) c.follow->sample(t.seconds(), [&c](MavId id) { return c.by_id.at(id)->position_scenario_ned(); });
  c.next_telemetry = c.next_telemetry + c.telemetry_period;
}

void Simulation::set_observer(RunObserver* observer) {
  observer_ = observer;
  core_->pending_snapshot = RunSnapshot{};
  core_->recorder.copy_into(observer ? &core_->pending_snapshot : nullptr);
}

// read-only, like the record phase: the MAVs as they are at the end of tick t, and what was recorded since last time.
// The observer swaps the snapshot for its emptied spare, so in a long run this allocates nothing (events aside).
void Simulation::publish_snapshot(SimTime t) {
  Core& c = *core_;
  RunSnapshot& s = c.pending_snapshot;
  s.now = t;
  s.mavs.resize(c.mavs.size());
  for (size_t i = 0; i < c.mavs.size(); ++i) {
    const MavObject& m = *c.mavs[i];
    const autopilot::VehicleTruth& truth = m.fc().state();
    const Vec3 ned = m.position_scenario_ned();
    MavSample& out = s.mavs[i];
    out.id = m.config().id;
    out.north_m = static_cast<float>(ned.x());
    out.east_m = static_cast<float>(ned.y());
    out.alt_m = static_cast<float>(-truth.position_ned_m.z());
    out.speed_m_s = static_cast<float>(truth.velocity_ned_m_s.norm());
    out.battery_v = static_cast<float>(truth.battery_voltage_v);
    out.mode.assign(truth.mode_name);
    out.armed = truth.armed;
    out.airborne = truth.airborne;
  }
  observer_->publish(s);
  s.events.clear();  // the spare should come back empty; what the recorder adds from here on is the next one's
  s.packets.clear();
  s.events_left_out = s.packets_left_out = 0;
}

void Simulation::write_traffic_counters() {
  Core& c = *core_;
  bool any = false;
  for (const auto& m : c.mavs) any = any || c.network->counters(m->config().id).has_value();
  if (!any) return;
  CsvFile f(options_.out_dir + "/traffic.csv", "mav,data_tx_bytes,routing_tx_bytes,data_tx_packets,routing_tx_packets");
  for (const auto& m : c.mavs) {
    const auto k = c.network->counters(m->config().id).value_or(net::TrafficCounters{});
    std::fprintf(f.get(), "%u,%llu,%llu,%llu,%llu\n", static_cast<unsigned>(m->config().id),
                 static_cast<unsigned long long>(k.data_tx_bytes), static_cast<unsigned long long>(k.routing_tx_bytes),
                 static_cast<unsigned long long>(k.data_tx_packets), static_cast<unsigned long long>(k.routing_tx_packets));
  }
}

Progress Simulation::progress() const {
  Progress p;
  p.now = now_;
  p.duration = scenario_.duration;
  p.vehicles = core_->mavs.size();
  for (const auto& m : core_->mavs) {
    const autopilot::VehicleMotion t = m->fc().motion();
    p.airborne += t.airborne ? 1 : 0;
    p.armed += t.armed ? 1 : 0;
    if (m->host().has_mission()) {
      ++p.agents_total;
      p.agents_finished += m->host().finished() ? 1 : 0;
    }
  }
  p.packets_sent = core_->packets_sent;
  p.packets_delivered = core_->packets_delivered;
  return p;
}

void Simulation::finish(double wall_seconds) {
  Core& c = *core_;
  c.records.clear();
  c.network->finish(now_, c.records);
  record_packets();
  for (auto& [key, r] : c.bridged_pending) {
    r.loss = net::LossReason::Unknown;  // sent over UDP and never seen arriving: lost, or still on its way
    c.recorder.packet(r, true);
  }
  c.bridged_pending.clear();
  for (auto& m : c.mavs) {
    m->flight.close(now_);
    if (m->tlog) m->tlog->flush();
  }
  c.recorder.flush_all();
  write_traffic_counters();
  write_summary(wall_seconds);
}

namespace {

nlohmann::ordered_json mav_json(MavObject& m, Recorder::MavSummary& s, const LinearEnergyModel& model) {
  nlohmann::ordered_json mj;
  mj["id"] = m.config().id;
  mj["mission"] = m.config().mission;
  if (m.config().fc.external()) mj["flight_controller"] = m.config().fc.connect;  // only then: built-in runs unchanged
  // a mission the run ended before it did (duration, Ctrl-C) says so instead of an empty outcome
  mj["outcome"] = m.host().has_mission() && !m.host().finished() ? std::string("unfinished") : m.host().outcome();
  mj["mission_finished"] = m.host().finished();
  mj["flight_time_s"] = m.flight.total_s();
  // simulated energy (the battery's, integral of V I) beside the paper's linear model for the path flown
  mj["energy_j"] = m.fc().state().energy_j;
  mj["path_length_m"] = m.path.length_m();
  mj["turning_deg"] = m.path.turning_deg();
  mj["energy_linear_model_j"] = model.energy_j(m.path.length_m(), m.path.turning_deg());
  nlohmann::ordered_json ev = nlohmann::ordered_json::object();
  for (const auto& [kind, times] : s.event_times_s) ev[kind] = times;
  mj["events"] = ev;
  if (!s.results.empty()) {  // only missions that report results: other runs' summaries stay as they were
    nlohmann::ordered_json results = nlohmann::ordered_json::object();
    for (const auto& result : s.results) {  // no structured binding: clang 14 (make fuzz) cannot capture one
      const auto& key = result.first;
      std::visit([&results, &key](const auto& v) { results[key] = v; }, result.second);
    }
    mj["results"] = results;
  }
  return mj;
}

void write_json(const std::string& path, const nlohmann::ordered_json& j) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return;
  const std::string text = j.dump(2);
  std::fputs(text.c_str(), f);
  std::fputc('\n', f);
  std::fclose(f);
}

}  // namespace

void Simulation::write_summary(double wall_seconds) {
  Core& c = *core_;
  nlohmann::ordered_json j;
  j["scenario"] = scenario_.name;
  j["scenario_file"] = scenario_.source_path;
  j["seed"] = scenario_.seed;
  j["network_model"] = c.network_name;
  nlohmann::ordered_json net = nlohmann::ordered_json::object();
  for (const auto& [key, value] : scenario_.network.values()) net[key] = value.text;
  j["network"] = net;
  j["loop_rate_hz"] = scenario_.loop_rate_hz;
  j["sim_time_s"] = now_.seconds();
  j["wall_time_s"] = wall_seconds;
  j["speed_x_real_time"] = wall_seconds > 0 ? now_.seconds() / wall_seconds : 0.0;
  j["packets_sent"] = c.packets_sent;
  j["packet_records"] = c.recorder.packets_recorded();
  j["packet_records_delivered"] = c.recorder.packets_delivered();
  j["packet_losses"] = c.recorder.losses();
  bool all_done = true;
  auto& mavs = j["mavs"];
  for (auto& m : c.mavs) {
    mavs.push_back(mav_json(*m, c.recorder.mav_summaries()[m->config().id], scenario_.energy_model));
    if (m->host().has_mission() && !m->host().finished()) all_done = false;
  }
  j["all_missions_finished"] = all_done && !stop_requested_;
  // only when some mission failed, so the summaries of runs without a failure stay as they were
  if (const std::vector<MavId> failed = failed_missions(); !failed.empty()) j["failed_mavs"] = failed;
  j["interrupted"] = stop_requested_;
  j["signal"] = stop_requested_ ? nlohmann::ordered_json(stop_signal_) : nlohmann::ordered_json(nullptr);
  if (c.follow) j["follow"] = c.follow->summary(c.recorder.mav_summaries()[scenario_.follow->steady_mav].event_times_s);
  write_json(options_.out_dir + "/summary.json", j);
}

}  // namespace skyweave::engine
