#pragma once
// A coroutine mission as an Agent: owns the mission's coroutine and drives it from the Agent callbacks (start,
// tick, packet, vehicle state; timers and MCU results wake it through its Scheduler). When the coroutine returns the
// mission finishes with MissionContext::outcome() ("completed" unless set); an escaping CommandError or other exception finishes it "failed: <what>" and logs it.
// Destroying the agent at any point destroys the coroutine frames first; callbacks still queued in the MCU or the
// event queue then find their scheduler gone and do nothing.
#include <functional>
#include <memory>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/mission_context.hpp"
#include "skyweave/agent/task.hpp"

namespace skyweave::agent {

class CoroutineMission final : public Agent {
 public:
  using Body = std::function<Task<void>(MissionContext&)>;
  struct Options {
    Duration tick_period = Duration::ms(100);  // how often waits on vehicle state are judged
  };

  explicit CoroutineMission(Body body) : CoroutineMission(std::move(body), Options{}) {}
  CoroutineMission(Body body, Options options);
  ~CoroutineMission() override;

  void on_start(AgentContext& ctx) override;
  void on_tick(AgentContext& ctx) override;
  Duration tick_period() const override { return options_.tick_period; }
  void on_packet(AgentContext& ctx, const ReceivedPacket& p) override;
  void on_vehicle_state(AgentContext& ctx, const VehicleState& previous, const VehicleState& current) override;

  /// The coroutine has returned or failed.
  bool done() const { return root_.done(); }

 private:
  static Task<void> supervise(MissionContext& m, Task<void> mission);

  Body body_;  // declared before root_: a lambda coroutine's captures outlive its frame
  Options options_;
  std::shared_ptr<Scheduler> scheduler_;
  std::unique_ptr<MissionContext> context_;
  Task<void> root_;  // destroyed first
};

}  // namespace skyweave::agent

namespace skyweave {
using agent::CoroutineMission;
}  // namespace skyweave
