// `square`: take off, fly a square of side_m with the MCU's guided go_to (north, east, south, west), land.
// A mission plug-in: it uses only skyweave's public headers and is loaded by `skyweave run` (see README.md).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/plugin.hpp"

namespace {

using skyweave::agent::AgentContext;
using skyweave::agent::CommandResult;

// ArduCopter ends NAV_TAKEOFF a little below the requested altitude, so the climb counts as done within this.
constexpr double kClimbTolerance_m = 0.25;

std::string metres(const char* what, double value_m) {
  char text[64];
  std::snprintf(text, sizeof text, "%s %.1f m", what, value_m);
  return text;
}

class SquareMission final : public skyweave::agent::Agent {
 public:
  explicit SquareMission(const skyweave::Settings& params)
      : altitude_m_(params.get_double_in("altitude_m", 5.0, 1.0, 100.0)),
        side_m_(params.get_double_in("side_m", 10.0, 1.0, 1000.0)),
        reach_tolerance_m_(params.get_double_in("reach_tolerance_m", 0.5, 0.05, 50.0)) {}

  void on_start(AgentContext& ctx) override {
    ctx.lu().log("square_start", metres("side", side_m_));
    ctx.mcu().set_mode(skyweave::agent::CopterMode::Guided, [this, &ctx](CommandResult r) { check(ctx, "GUIDED", r); });
    ctx.mcu().arm([this, &ctx](CommandResult r) {
      if (!check(ctx, "arm", r)) return;
      ctx.mcu().takeoff(altitude_m_, [this, &ctx](CommandResult r2) {
        if (check(ctx, "takeoff", r2)) phase_ = Phase::Climbing;
      });
    });
  }

  void on_tick(AgentContext& ctx) override {
    const skyweave::agent::Telemetry& t = ctx.mcu().telemetry();
    if (phase_ == Phase::Climbing && t.relative_alt_m >= altitude_m_ - kClimbTolerance_m) {
      origin_ = t.position;
      phase_ = Phase::Square;
      fly_to_corner(ctx);
    } else if (phase_ == Phase::Square && distance_to_target_m(t.position) <= reach_tolerance_m_) {
      ctx.lu().log("corner_reached", std::to_string(corner_ + 1) + " of 4");
      if (++corner_ < 4) return fly_to_corner(ctx);
      phase_ = Phase::Landing;
      ctx.lu().log("square_done");
      ctx.mcu().land([this, &ctx](CommandResult r) { check(ctx, "land", r); });
    } else if (phase_ == Phase::Landing && ctx.mcu().state().connected && !ctx.mcu().state().armed) {
      phase_ = Phase::Done;
      ctx.finish("completed");
    }
  }

 private:
  enum class Phase { Starting, Climbing, Square, Landing, Done };

  // corners in order north, north-east, east, back to the start: offsets from where the climb ended
  void fly_to_corner(AgentContext& ctx) {
    static constexpr double kNorth[4] = {1, 1, 0, 0};
    static constexpr double kEast[4] = {0, 1, 1, 0};
    const double north_m = kNorth[corner_] * side_m_, east_m = kEast[corner_] * side_m_;
    target_ = skyweave::LocalFrame(origin_).to_geo(skyweave::Vec3(north_m, east_m, 0.0));
    ctx.lu().log("corner_go_to", std::to_string(corner_ + 1) + ": " + metres("north", north_m) + " " + metres("east", east_m));
    ctx.mcu().go_to_relative(target_.lat_deg, target_.lon_deg, altitude_m_);
  }

  double distance_to_target_m(const skyweave::GeoPoint& position) const {
    const skyweave::Vec3 d = skyweave::LocalFrame(target_).to_ned({position.lat_deg, position.lon_deg, target_.alt_m});
    return std::hypot(d.x(), d.y());
  }

  // a refused command ends the mission with the command's name and result as its outcome
  bool check(AgentContext& ctx, const char* command, CommandResult r) {
    if (r == CommandResult::Accepted) return true;
    if (phase_ == Phase::Done) return false;
    phase_ = Phase::Done;
    ctx.lu().log("command_failed", std::string(command) + " " + to_string(r));
    ctx.finish(std::string("failed: ") + command + " " + to_string(r));
    return false;
  }

  double altitude_m_, side_m_, reach_tolerance_m_;
  Phase phase_ = Phase::Starting;
  skyweave::GeoPoint origin_, target_;
  int corner_ = 0;
};

void register_square_mission(skyweave::agent::MissionRegistry& registry) {
  registry.add("square", "Take off to altitude_m, fly a square of side_m (north, east, south, west), land",
               [](const skyweave::agent::MissionSetup& setup) { return std::make_unique<SquareMission>(setup.params); });
}

}  // namespace

SKYWEAVE_MISSION_PLUGIN(register_square_mission)
