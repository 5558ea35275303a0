#include "skyweave/agent/coroutine_mission.hpp"

#include <optional>
#include <string>

namespace skyweave::agent {

CoroutineMission::CoroutineMission(Body body, Options options) : body_(std::move(body)), options_(options) {}

CoroutineMission::~CoroutineMission() {
  root_ = Task<void>();  // frames first: their awaiters withdraw their waits from the live scheduler
  context_.reset();
  scheduler_.reset();    // now every queued callback's weak token is expired
}

void CoroutineMission::on_start(AgentContext& ctx) {
  scheduler_ = std::make_shared<Scheduler>();
  context_ = std::make_unique<MissionContext>(ctx, *scheduler_);
  root_ = supervise(*context_, body_(*context_));
  root_.start();
}

void CoroutineMission::on_tick(AgentContext&) {
  if (scheduler_ && !root_.done()) scheduler_->tick();
}

void CoroutineMission::on_packet(AgentContext&, const ReceivedPacket& p) {
  if (context_ && !root_.done()) context_->net().deliver(p);
}

void CoroutineMission::on_vehicle_state(AgentContext&, const VehicleState& previous, const VehicleState& current) {
  if (context_ && !root_.done()) context_->vehicle().state_changed(previous, current);
}

Task<void> CoroutineMission::supervise(MissionContext& m, Task<void> mission) {
  std::optional<std::string> failure;  // set when the mission threw (what() may be empty)
  try {
    co_await std::move(mission);
  } catch (const CommandError& e) {
    m.log("command_failed", e.what());
    failure = e.what();
  } catch (const std::exception& e) {
    m.log("mission_error", e.what());
    failure = e.what();
  } catch (...) {
    m.log("mission_error", "unknown exception");
    failure = "unknown exception";
  }
  if (failure) {
    m.agent().fail(*failure);
  } else {
    m.agent().finish(m.outcome());
  }
}

}  // namespace skyweave::agent
