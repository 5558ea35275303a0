#pragma once
// The emulation engine: the single owner of simulated time. One Simulation holds one MAV object per
// vehicle (flight controller + agent), the network model and the run's recorder.
//
// Tick pipeline at time t = k * loop period (integer nanoseconds), in this order:
//   1. Deliver   network model advanced to t; deliveries queued as events at their receive time
//   2. Agents    events with time <= t run in (time, insertion) order: agent timers, packet deliveries;
//                then each MCU reads the frames its flight controller produced in the previous tick; then the
//                live links (src/io) carry bytes: ground stations, external flight controllers (external_fc.hpp)
//   3. Autopilot each flight controller reads the agent's (and ground stations') frames and steps
//   4. Network   true positions pushed to the model; packets sent during phase 2 submitted with tx time
//                = the agent's send time + one loop period (the NCU-to-radio latency), always after t; a bridged
//                MAV's packets for bridged links go to its PacketPort instead (see attach_bridge)
//   5. Record    telemetry rows, flight events, packet records (read-only)
// MAVs are visited in id order in every phase, so results never depend on container iteration order.
// Phase 3 alone may run on several threads (RunOptions::threads): each MAV writes only its own state. It also does
// the per-MAV read-only work of phases 4 and 5 (node states, telemetry rows formatted, airborne time and path
// sampled) and logs the frames phase 2's agent read to its tlog; the serial phases then only pass those on in id
// order. Phase 2 stays serial: mission code gets packet and timer ids from shared counters as it runs.
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "skyweave/core/rng.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/engine/scenario.hpp"

namespace skyweave::agent {
class Agent;
class MissionRegistry;
}
namespace skyweave::net {
class NetworkRegistry;
class NetworkModel;
}
namespace skyweave::autopilot {
class Copter;
}

namespace skyweave::engine {

class ExternalFlightController;
class RunObserver;

struct RunOptions {
  std::string out_dir;     // run folder; created if missing
  bool write_tlogs = true;
  unsigned threads = 1;    // threads for the autopilot phase (results are identical for any count)
};

/// A snapshot for progress displays.
struct Progress {
  SimTime now;
  std::optional<Duration> duration;
  size_t vehicles = 0;
  size_t airborne = 0;
  size_t armed = 0;
  size_t agents_finished = 0;
  size_t agents_total = 0;
  uint64_t packets_sent = 0;
  uint64_t packets_delivered = 0;
};

/// Something outside the simulation that exchanges MAVLink with flight controllers (ground-station
/// links in src/io). Called once per tick between phases 2 and 3; it must not read the wall clock to
/// make decisions that change the simulation other than passing bytes.
class LiveLink {
 public:
  virtual ~LiveLink() = default;
  virtual void exchange(SimTime now) = 0;
};

/// Where a bridged MAV's packets leave the simulation (progressive emulation, scenario `net: {bridge: ...}`; the
/// UDP socket behind it lives in src/io). Called in phase 4 with the packet's id and tx time; must not block.
class PacketPort {
 public:
  virtual ~PacketPort() = default;
  virtual void send(uint64_t packet_id, MavId src, MavId dst, std::span<const uint8_t> payload, SimTime tx_time) = 0;
};

class MavObject;
class Recorder;
class FollowMetrics;
class WorkerPool;

/// The scenario's network model with its settings checked (ConfigError naming the field otherwise); `out_dir`
/// is the run folder models write traces to (net::ModelContext::run_dir).
std::unique_ptr<net::NetworkModel> make_network_model(const ScenarioConfig& scenario, const net::NetworkRegistry& networks,
                                                      const RngStreams& streams, const std::string& out_dir);
/// The vehicle's mission (null without one); unknown mission names and unread parameters are ConfigErrors.
/// Relative file parameters resolve against the scenario's folder (agent::MissionSetup::scenario_dir).
std::unique_ptr<agent::Agent> make_mission(const ScenarioConfig& scenario, const VehicleConfig& vehicle,
                                           const agent::MissionRegistry& missions);
/// Everything `Simulation` checks before it flies, without flying or writing anything (`skyweave validate`).
/// Reads `scenario` only: each check brings its own KeyUse, so the same scenario can then be run. A mission factory
/// throwing anything but ConfigError is not bad input: the run records it as that MAV's failed mission.
void check_scenario(const ScenarioConfig& scenario, const agent::MissionRegistry& missions,
                    const net::NetworkRegistry& networks);

class Simulation {
 public:
  Simulation(const ScenarioConfig& scenario, const agent::MissionRegistry& missions,
             const net::NetworkRegistry& networks, RunOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one tick. Returns false once the run is over (duration reached or every mission done).
  bool step();
  /// Ends the run: flushes outputs and writes summary.json. `wall_seconds` is reported, never used.
  void finish(double wall_seconds);
  /// Asks the run to end at the next tick; `signal` ("SIGINT", ...) says why in summary.json (`interrupted`,
  /// `signal`), and missions still running are reported `unfinished`.
  void request_stop(std::string signal = "stop requested") {
    stop_requested_ = true;
    if (stop_signal_.empty()) stop_signal_ = std::move(signal);
  }
  bool interrupted() const { return stop_requested_; }

  SimTime now() const { return now_; }
  Duration tick() const { return tick_; }
  Progress progress() const;
  const ScenarioConfig& scenario() const { return scenario_; }
  const std::string& out_dir() const { return options_.out_dir; }
  const std::string& network_name() const;

  /// The vehicles whose mission finished failed (outcome "failed" or "failed: ..."; summary.json `failed_mavs`).
  std::vector<MavId> failed_missions() const;
  /// Every vehicle's id, in order.
  std::vector<MavId> vehicle_ids() const;
  /// The vehicles with the built-in flight controller (ground-station links attach to these).
  std::vector<MavId> builtin_vehicle_ids() const;
  /// The built-in flight controller of vehicle `id` (asserts that it has one).
  autopilot::Copter& copter(MavId id);
  /// The external flight controllers (`fc: {connect: ...}`), in id order, for the io layer that carries their bytes.
  const std::vector<ExternalFlightController*>& external_flight_controllers();
  void add_live_link(LiveLink* link) { live_links_.push_back(link); }
  /// A watcher of the run (run_observer.hpp), asked after every tick whether it wants a snapshot; null detaches.
  /// `observer` must outlive the run or be detached first.
  void set_observer(RunObserver* observer);
  /// Publishes a snapshot to the observer now, asked or not (the run's last state, once it is over).
  void publish_snapshot_now() {
    if (observer_) publish_snapshot(now_);
  }

  /// Progressive emulation: the links between bridged MAVs are real. A bridged MAV's packet to another bridged
  /// MAV or to an id outside the scenario goes to its `port` instead of the network model; its broadcasts go to
  /// both (the model then delivers them to the simulated MAVs only); its packets to simulated MAVs, and theirs to
  /// it, stay in the model. Only for a vehicle whose scenario entry has `net: {bridge: ...}` (asserted); `port`
  /// must outlive the run.
  void attach_bridge(MavId mav, PacketPort* port);
  /// A packet that arrived on `mav`'s bridge (called from a LiveLink's exchange): delivered to its agent at once
  /// (rx time = now()) when addressed to it or broadcast, and recorded in packets.csv with `via` = bridge.
  /// Returns false (and records nothing) when `dst` is neither.
  bool inject(MavId mav, uint64_t packet_id, MavId src, MavId dst, std::vector<uint8_t> payload, SimTime tx_time);

  /// External agents (scenario `ncu_port:`): every packet delivered to `mav` (by the model or a bridge) is also
  /// handed to `port` when its agent gets it. Only for a vehicle with `ncu_port` (asserted).
  void attach_ncu_port(MavId mav, PacketPort* port);
  /// Sends a packet as `mav`'s NCU would (called from a LiveLink's exchange): into the network model, or over the
  /// MAV's bridge, with tx time now() + one tick. Returns the packet id.
  uint64_t send_as(MavId mav, MavId dst, std::span<const uint8_t> payload);

 private:
  // construction
  void add_vehicle(const VehicleConfig& vehicle, const agent::MissionRegistry& missions);
  void add_nodes_and_schedule_starts();  // each vehicle's network node and agent start event, in id order
  uint64_t queue_packet(MavId src, MavId dst, std::span<const uint8_t> payload);

  // the tick's phases, in the order step() runs them (numbers as in the pipeline above)
  void deliver_phase(SimTime t);    // 1
  void agent_phase(SimTime t);      // 2, then the live links
  void autopilot_phase(SimTime t);  // 3
  void network_phase();             // 4
  void record_phase(SimTime t);     // 5
  void record_packets();
  void record_events(SimTime t);
  void record_telemetry(SimTime t);
  void publish_snapshot(SimTime t);

  bool finished_condition() const;
  void write_traffic_counters();
  void write_summary(double wall_seconds);

  ScenarioConfig scenario_;
  RunOptions options_;
  Duration tick_;
  SimTime now_;
  bool stop_requested_ = false;
  std::string stop_signal_;
  struct Core;
  std::unique_ptr<Core> core_;
  std::vector<LiveLink*> live_links_;
  RunObserver* observer_ = nullptr;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace skyweave::engine
