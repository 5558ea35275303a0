// `hover-then-throw`, a mission plug-in for mission_throws_test.sh: take off to altitude_m in GUIDED, hover
// loiter_s, land. With throw_at_s it throws from on_tick at that time instead, as a mission with a bug would: the
// exception leaves the plug-in's code and skyweave must keep it to this one MAV.
#include <memory>
#include <stdexcept>
#include <string>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/plugin.hpp"

namespace {

using skyweave::agent::AgentContext;
using skyweave::agent::CommandResult;

constexpr double kClimbTolerance_m = 0.25;  // ArduCopter ends NAV_TAKEOFF a little below the target

class HoverThenThrow final : public skyweave::agent::Agent {
 public:
  explicit HoverThenThrow(const skyweave::Settings& params)
      : altitude_m_(params.get_double_in("altitude_m", 5.0, 1.0, 50.0)),
        loiter_s_(params.get_double_in("loiter_s", 10.0, 0.0, 600.0)),
        throw_at_s_(params.get_double_in("throw_at_s", -1.0, -1.0, 1e6)) {}  // -1: never

  void on_start(AgentContext& ctx) override {
    ctx.mcu().set_mode(skyweave::agent::CopterMode::Guided);
    ctx.mcu().arm([this, &ctx](CommandResult r) {
      if (r != CommandResult::Accepted) return ctx.finish("failed: arm");
      ctx.mcu().takeoff(altitude_m_, [this](CommandResult r2) {
        if (r2 == CommandResult::Accepted) phase_ = Phase::Climbing;
      });
    });
  }

  void on_tick(AgentContext& ctx) override {
    const double now_s = ctx.now().seconds();
    if (throw_at_s_ >= 0.0 && now_s >= throw_at_s_)
      throw std::runtime_error("hover-then-throw: deliberate failure at " + std::to_string(throw_at_s_) + " s");
    if (phase_ == Phase::Climbing && ctx.mcu().telemetry().relative_alt_m >= altitude_m_ - kClimbTolerance_m) {
      phase_ = Phase::Hovering;
      hover_end_s_ = now_s + loiter_s_;
      ctx.lu().log("hover_start", "");
    } else if (phase_ == Phase::Hovering && now_s >= hover_end_s_) {
      phase_ = Phase::Landing;
      ctx.lu().log("hover_end", "");
      ctx.mcu().land();
    } else if (phase_ == Phase::Landing && ctx.mcu().state().connected && !ctx.mcu().state().armed) {
      phase_ = Phase::Done;
      ctx.finish("completed");
    }
  }

 private:
  enum class Phase { Starting, Climbing, Hovering, Landing, Done };
  double altitude_m_, loiter_s_, throw_at_s_;
  Phase phase_ = Phase::Starting;
  double hover_end_s_ = 0.0;
};

void register_hover_then_throw(skyweave::agent::MissionRegistry& r) {
  r.add("hover-then-throw", "take off, hover loiter_s, land; or throw from on_tick at throw_at_s (tests)",
        [](const skyweave::agent::MissionSetup& s) { return std::make_unique<HoverThenThrow>(s.params); });
}

}  // namespace

SKYWEAVE_MISSION_PLUGIN(register_hover_then_throw)
