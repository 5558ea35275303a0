#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "skyweave/agent/agent.hpp"
#include "skyweave/agent/mission_context.hpp"
#include "skyweave/agent/task.hpp"
#include "skyweave/mission/mission_plan.hpp"

namespace skyweave::agent {
/// "fly-mission": upload a .plan / .waypoints mission and fly it in AUTO.
void register_fly_mission(MissionRegistry& r);

/// `arm_timeout_s`, declared alike by the missions that fly a plan.
ParamSpec arm_timeout_spec();

/// A mission plan to fly in AUTO and how to start it (shared by fly-mission and coverage).
struct FlyPlan {
  std::string label;  // where the plan came from, for the log: a file name, "coverage plan (lkhd)"
  mission::MissionPlan plan;
  bool start_auto = false;  // wait for someone else to switch to AUTO instead of starting it
  Duration arm_timeout = Duration::s(60);
  bool first_nav_is_takeoff = false;
  bool ends_on_ground = false;  // the last item is NAV_LAND or NAV_RETURN_TO_LAUNCH

  uint16_t last_seq() const { return static_cast<uint16_t>(plan.items.size() - 1); }
  /// "seq 3 NAV_WAYPOINT (of 6)"
  std::string describe(uint16_t seq) const;
};

/// Checks `plan` (ConfigError naming `field` of `params` when it has no item after home) and works out how it
/// starts and ends.
FlyPlan make_fly_plan(const Settings& params, const std::string& field, std::string label, mission::MissionPlan plan);

/// `file` relative to the scenario's folder (unchanged when absolute or when there is no folder).
std::string resolve_scenario_file(const std::string& file, const std::string& scenario_dir);

/// Reads the .plan / .waypoints file named by `field` (relative to `scenario_dir`); ConfigError naming the field.
FlyPlan load_fly_plan_file(const Settings& params, const std::string& field, const std::string& scenario_dir);

/// Uploads the plan and flies it in AUTO to its end; `on_reached` sees every MISSION_ITEM_REACHED after home.
/// Sets the outcome; a refusal or an early disarm throws (MissionError / CommandError).
Task<void> fly_plan(MissionContext& m, const FlyPlan& f, std::function<void(uint16_t seq)> on_reached = {});
}  // namespace skyweave::agent
