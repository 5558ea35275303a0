#pragma once
// The emulator's implementation of an agent's world: AgentContext plus the NCU, SCU, LU and the MAVLink
// transport behind the MCU. A real-drone runtime implements the same interfaces over sockets and a
// serial port, so missions do not know which one they run in.
#include <exception>
#include <functional>
#include <memory>
#include <vector>

#include "skyweave/agent/agent.hpp"
#include "skyweave/core/event_queue.hpp"
#include "skyweave/mavlink/frame.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::engine {

class Recorder;

class AgentHost final : public agent::AgentContext,
                        private agent::Ncu,
                        private agent::Scu,
                        private agent::Lu,
                        private agent::MavlinkTransport {
 public:
  /// What the engine lends a host. `send` queues a packet for the network phase and returns its id.
  struct Services {
    EventQueue& events;
    const SimTime& now;
    std::function<uint64_t(MavId src, MavId dst, std::span<const uint8_t> payload)> send;
    Recorder& recorder;
  };

  /// `unbuilt`: the exception the mission's factory threw (no `agent` then); the mission fails as the run starts.
  AgentHost(MavId id, uint8_t sysid, std::unique_ptr<agent::Agent> agent, Duration start_delay, Services services,
            std::exception_ptr unbuilt = nullptr);
  ~AgentHost() override;

  /// `wait` runs before each use of what this host shares with the others (event queue, packet ids, recorder): the
  /// engine's parallel phase 2 waits there for every MAV before this one, so shared effects keep the serial order.
  void set_in_order(std::function<void()> wait) { in_order_ = std::move(wait); }
  /// Schedules on_start at the configured start time.
  void schedule_start();
  /// A network delivery for this MAV (runs in the event phase).
  void deliver(const net::Delivery& d);
  /// Frames from the flight controller (phase 2).
  void from_flight_controller(std::span<const uint8_t> bytes);
  /// Frames the MCU wrote since the last call; the engine moves them to the flight controller.
  mavlink::FrameBuffer& to_flight_controller() { return to_fc_; }
  bool has_mission() const { return agent_ != nullptr || unbuilt_ != nullptr; }
  /// The mission threw: this host stopped being the vehicle's companion (no MAVLink to or from the flight
  /// controller, no more mission callbacks).
  bool companion_stopped() const { return stopped_; }
  const std::string& outcome() const { return outcome_; }

  // AgentContext
  MavId id() const override { return id_; }
  SimTime now() const override { return services_.now; }
  agent::Mcu& mcu() override { return *mcu_; }
  agent::Ncu& ncu() override { return *this; }
  const agent::Scu& scu() const override { return *this; }
  agent::Lu& lu() override { return *this; }
  agent::TimerId schedule_after(Duration delay, std::function<void()> fn) override;
  void cancel(agent::TimerId id) override;
  void finish(std::string_view outcome) override;
  bool finished() const override { return finished_; }
  void fail(std::string_view what) override;

 private:
  // Ncu
  uint64_t send(MavId dst, std::span<const uint8_t> payload) override;
  uint64_t broadcast(std::span<const uint8_t> payload) override;
  // Scu
  const agent::SensorReadings& readings() const override;
  // Lu
  void log(std::string_view event, std::string_view detail) override;
  void result(std::string_view key, double value) override;
  void result(std::string_view key, std::string_view text) override;
  // MavlinkTransport
  void write(std::span<const uint8_t> frame) override;

  void start();
  void tick();
  void schedule_tick();
  /// Runs mission code: an exception it lets out fails this MAV's mission (naming `callback`), never the run.
  template <class F>
  void guarded(const char* callback, F&& mission_code);
  void crashed(const char* callback, std::string_view what);
  // the shared services, reached only through these
  void in_order() {
    if (in_order_) in_order_();
  }
  EventQueue& events() {
    in_order();
    return services_.events;
  }
  Recorder& recorder() {
    in_order();
    return services_.recorder;
  }

  MavId id_;
  std::unique_ptr<agent::Agent> agent_;
  Duration start_delay_;
  Services services_;
  std::function<void()> in_order_;
  std::unique_ptr<agent::Mcu> mcu_;
  mavlink::FrameBuffer to_fc_;
  mutable agent::SensorReadings readings_;
  std::exception_ptr unbuilt_;
  bool finished_ = false;
  bool stopped_ = false;
  std::string outcome_;
};

}  // namespace skyweave::engine
