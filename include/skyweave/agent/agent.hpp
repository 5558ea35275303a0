#pragma once
// A mission is a class deriving from Agent (the paper's ACU). It sees the vehicle only through the MCU
// (a MAVLink client of its flight controller), the network only through the NCU, and time only through
// its context, so the same class runs in emulation and on a real drone's companion computer.
// All callbacks run on the simulation thread, in the engine's agent phase, at the context's now().
#include <functional>
#include <map>
#include <vector>
#include <memory>
#include <optional>
#include <string>

#include "skyweave/agent/mcu.hpp"
#include "skyweave/agent/mission_params.hpp"
#include "skyweave/agent/units.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/ids.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/core/time.hpp"

namespace skyweave::agent {

using TimerId = uint64_t;

/// What a mission can reach. Implemented by the emulator's runtime and by a real-drone runtime.
class AgentContext {
 public:
  virtual ~AgentContext() = default;
  virtual MavId id() const = 0;
  virtual SimTime now() const = 0;
  virtual Mcu& mcu() = 0;
  virtual Ncu& ncu() = 0;
  virtual const Scu& scu() const = 0;
  virtual Lu& lu() = 0;
  /// Runs `fn` once after `delay` of simulated time (or wall time on a real drone).
  virtual TimerId schedule_after(Duration delay, std::function<void()> fn) = 0;
  virtual void cancel(TimerId id) = 0;
  /// The mission is over (success or not); the run may end once every agent has finished and landed.
  virtual void finish(std::string_view outcome) = 0;
  virtual bool finished() const = 0;
  /// The mission ended by an exception it did not catch (`what` says which). It finishes `failed: <what>`; the
  /// emulator's runtime then also stops being the vehicle's companion computer (no more HEARTBEAT, commands or
  /// callbacks), as a crashed program would, so the flight controller's lost-companion failsafe takes over.
  virtual void fail(std::string_view what) { finish("failed: " + std::string(what)); }
};

class Agent {
 public:
  Agent() = default;
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;
  virtual ~Agent() = default;

  /// Once, at the agent's start time (the vehicle's `start_s` in the scenario).
  virtual void on_start(AgentContext&) {}
  /// Every tick_period() after start.
  virtual void on_tick(AgentContext&) {}
  virtual Duration tick_period() const { return Duration::ms(100); }
  /// A datagram from another MAV arrived.
  virtual void on_packet(AgentContext&, const ReceivedPacket&) {}
  /// The flight controller's armed state, mode or landed state changed (seen in its MAVLink telemetry).
  virtual void on_vehicle_state(AgentContext&, const VehicleState& previous, const VehicleState& current) {
    (void)previous;
    (void)current;
  }
};

/// What a mission factory gets: the vehicle's `params:` and the facts the engine owns (never mixed into params).
struct MissionSetup {
  const Settings& params;    // the vehicle's `params:`; ConfigError on bad values, unread keys are errors
  std::string scenario_dir;  // folder relative file parameters (a mission plan) resolve against; "" = working dir
  MavId id = 0;              // the vehicle the mission runs on
};

/// Missions are registered by name, explicitly (register_builtin_missions), never by static initialisers.
class MissionRegistry {
 public:
  /// The factory reads its parameters from `setup.params` (ConfigError on bad values).
  using Factory = std::function<std::unique_ptr<Agent>(const MissionSetup& setup)>;
  /// `params` declares the mission's parameters: create() rejects undeclared keys naming the declared ones,
  /// and `skyweave list` prints them.
  void add(std::string name, std::string description, ParamSpecs params, Factory factory);
  /// A mission whose parameters are not declared (its factory alone decides which keys it reads).
  void add(std::string name, std::string description, Factory factory);
  /// Throws ConfigError naming the known missions when `name` is unknown.
  std::unique_ptr<Agent> create(const std::string& name, const MissionSetup& setup) const;
  bool has(const std::string& name) const;
  std::vector<std::pair<std::string, std::string>> list() const;  // name, description
  /// The declared parameters of a registered mission; null when undeclared or unknown.
  const ParamSpecs* params(const std::string& name) const;

 private:
  struct Entry {
    std::string description;
    std::optional<ParamSpecs> params;
    Factory factory;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace skyweave::agent
