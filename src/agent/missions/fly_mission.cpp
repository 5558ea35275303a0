// "fly-mission": flies a QGroundControl .plan or QGC WPL .waypoints mission the way a ground station starts one on
// ArduCopter: upload it, GUIDED, arm, MISSION_START (accepted armed on the ground in GUIDED; the first item after
// home should be NAV_TAKEOFF), or just AUTO when already flying. Each MISSION_ITEM_REACHED is logged. The mission
// is over when the vehicle has landed and disarmed at the mission's end (ArduCopter disarms after a final LAND or
// RTL), or when a plan that does not land reports its last item done; any refusal or early disarm is a failure
// with a reason. With `start: auto` the agent uploads and then waits for someone (a ground station, RC) to switch
// to AUTO, and follows the mission from there.
#include "fly_mission.hpp"

#include <filesystem>
#include <limits>
#include <memory>
#include <string>

#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mission/mission_files.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::to_wire;

constexpr uint32_t kModeAuto = to_wire(CopterMode::Auto);
constexpr Duration kLinkWait = Duration::s(30);
constexpr Duration kArmRetry = Duration::s(2);

FlyPlan load_plan(const Settings& p, const std::string& scenario_dir) {
  FlyPlan f = load_fly_plan_file(p, "file", scenario_dir);
  f.start_auto = p.get_choice("start", "now", {"now", "auto"}) == "auto";
  f.arm_timeout = Duration::from_seconds(p.get_double_in("arm_timeout_s", 60.0, 0.0, 3600.0));
  return f;
}

void finish(MissionContext& m, std::string outcome) {
  m.log("mission_end", outcome);
  m.set_outcome(std::move(outcome));
}

// The vehicle is in AUTO flying the uploaded plan: `start: auto` waits for someone else to switch to AUTO; else
// GUIDED, arm (retrying every 2 s for arm_timeout_s) and MISSION_START, or just AUTO when already flying.
Task<void> begin(MissionContext& m, const FlyPlan& f) {
  Vehicle& v = m.vehicle();
  if (f.start_auto) {
    m.log("waiting", "for the vehicle to be switched to AUTO");
    co_await v.wait([&v] { return v.state().custom_mode == kModeAuto; });
    m.log("mission_started", "vehicle switched to AUTO");
    co_return;
  }
  const bool flying = v.armed() && v.state().landed_state == to_wire(mavlink::MavLandedState::InAir);
  try {
    co_await v.start_mission({.arm_attempts = std::numeric_limits<int>::max(),
                              .arm_retry = kArmRetry,
                              .arm_timeout = f.arm_timeout});
  } catch (const CommandError& e) {
    if (e.command() != "MISSION_START" || f.first_nav_is_takeoff) throw;
    throw CommandError(e.command(), e.result(), "the first item after home is not NAV_TAKEOFF");
  }
  if (!v.armed()) throw MissionError("disarmed before the mission started");
  m.log("mission_started", flying ? "AUTO from the air" : "GUIDED, armed, MISSION_START");
}

// After a disarm: done when ArduCopter disarmed at the plan's end (it keeps a final LAND current and disarms
// once landed), else a failure saying where.
void ended_disarmed(MissionContext& m, const FlyPlan& f, bool last_reached, uint32_t mode) {
  const MissionClient& client = m.vehicle().mcu().missions();
  const auto current = client.current_seq();
  const bool at_end = last_reached || (current && *current == f.last_seq()) ||
                      client.mission_state() == to_wire(mavlink::MissionState::Complete);
  if (at_end && mode == kModeAuto) return finish(m, "completed");
  const std::string where = current ? f.describe(*current) : "an unknown item";
  throw MissionError("disarmed at " + where + " in " + copter_mode_name(mode) +
                     (at_end ? "" : " before the mission's end"));
}

// Logs the flight (mode changes, MISSION_CURRENT, MISSION_ITEM_REACHED) until it ends: a disarm, or the last item
// of a plan that does not land.
Task<void> follow(MissionContext& m, const FlyPlan& f, const std::function<void(uint16_t)>& on_reached) {
  Vehicle& v = m.vehicle();
  bool last_reached = false, holding = false, disarmed = false;
  uint32_t mode = v.state().custom_mode;
  const Subscription modes = v.on_state_change([&](const VehicleState& prev, const VehicleState& cur) {
    if (prev.custom_mode != cur.custom_mode)
      m.log("mode_change", std::string(copter_mode_name(prev.custom_mode)) + " -> " + copter_mode_name(cur.custom_mode));
    mode = cur.custom_mode;
    disarmed = disarmed || (prev.armed && !cur.armed);
  });
  const Subscription current = v.on_mission_current([&](uint16_t seq) { m.log("mission_current", f.describe(seq)); });
  const Subscription reached = v.on_item_reached([&](uint16_t seq) {
    if (seq == 0) return;  // GUIDED arrivals report seq 0
    m.log("item_reached", f.describe(seq));
    if (on_reached) on_reached(seq);
    last_reached = last_reached || seq == f.last_seq();
    holding = holding || (seq == f.last_seq() && !f.ends_on_ground && v.armed());
  });
  co_await v.wait([&] { return disarmed || holding; });
  if (disarmed) {
    ended_disarmed(m, f, last_reached, mode);
    co_return;
  }
  finish(m, "completed (the plan does not land: vehicle holds position in AUTO)");
}

}  // namespace

std::string FlyPlan::describe(uint16_t seq) const {  // appends only: GCC 12 warns falsely on some operator+ chains
  std::string s = "seq ";
  s.append(std::to_string(seq));
  if (seq < plan.items.size()) s.append(" ").append(mission::command_name(plan.items[seq].command));
  s.append(" (of ").append(std::to_string(last_seq())).append(")");
  return s;
}

FlyPlan make_fly_plan(const Settings& params, const std::string& field, std::string label, mission::MissionPlan plan) {
  if (plan.items.size() < 2) params.fail(field, label + ": the mission has no items after home (item 0)");
  FlyPlan f{std::move(label), std::move(plan)};
  for (size_t i = 1; i < f.plan.items.size(); ++i) {
    if (mavlink::is_nav_command(f.plan.items[i].command)) {
      f.first_nav_is_takeoff = f.plan.items[i].command == to_wire(MavCmd::NavTakeoff);
      break;
    }
  }
  const uint16_t last = f.plan.items.back().command;
  f.ends_on_ground = last == to_wire(MavCmd::NavLand) || last == to_wire(MavCmd::NavReturnToLaunch);
  return f;
}

std::string resolve_scenario_file(const std::string& file, const std::string& scenario_dir) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || scenario_dir.empty()) return p.string();
  return (std::filesystem::path(scenario_dir) / p).lexically_normal().string();
}

FlyPlan load_fly_plan_file(const Settings& params, const std::string& field, const std::string& scenario_dir) {
  const std::string path = resolve_scenario_file(params.require_string(field), scenario_dir);
  mission::MissionPlan plan;
  try {
    plan = mission::read_mission_file(path);
  } catch (const ConfigError& e) {
    params.fail(field, e.what());
  }
  return make_fly_plan(params, field, path, std::move(plan));
}

Task<void> fly_plan(MissionContext& m, const FlyPlan& f, std::function<void(uint16_t seq)> on_reached) {
  Vehicle& v = m.vehicle();
  // the autopilot's warnings explain refusals ("Auto: Missing Takeoff Cmd", "PreArm: ...")
  const Subscription warnings = v.on_statustext([&m](uint8_t severity, std::string_view text) {
    if (severity <= to_wire(mavlink::MavSeverity::Warning)) m.log("statustext", text);
  });
  m.log("plan_loaded", f.label + " (" + std::to_string(f.last_seq()) + " items after home)");
  if (!f.first_nav_is_takeoff && !f.start_auto)
    m.log("warning", "the first navigation item is not NAV_TAKEOFF: ArduCopter refuses AUTO on the ground");
  if (!co_await m.wait_until([&v] { return v.state().connected; }, kLinkWait))
    throw MissionError("no heartbeat from the flight controller");
  co_await v.upload_mission(f.plan);
  m.log("plan_uploaded", std::to_string(f.plan.items.size()) + " items incl. home");
  co_await begin(m, f);
  co_await follow(m, f, on_reached);
}

ParamSpec arm_timeout_spec() {
  return ParamSpec::number("arm_timeout_s", 60.0, "give up when the vehicle has not armed by then", "s").in(0.0, 3600.0);
}

// Declared for `skyweave list` and unknown-key errors; FlyMission's constructor reads them with the same getters.
static const ParamSpecs& fly_mission_specs() {
  static const ParamSpecs specs{
      ParamSpec::required_text("file", "QGroundControl .plan or QGC WPL .waypoints file, relative to the scenario"),
      ParamSpec::choice("start", "now", {"now", "auto"},
                        "now: GUIDED, arm, MISSION_START; auto: wait for a ground station to switch to AUTO"),
      arm_timeout_spec(),
  };
  return specs;
}

void register_fly_mission(MissionRegistry& r) {
  r.add("fly-mission",
        "Upload a QGroundControl .plan or QGC WPL .waypoints mission (`file`, relative to the scenario) and fly it "
        "in AUTO: start: now (GUIDED, arm, MISSION_START; default) or auto (wait for a ground station to switch to "
        "AUTO). Ends when the vehicle has landed and disarmed at the mission's end.",
        fly_mission_specs(), [](const MissionSetup& s) {
          fly_mission_specs().read(s.params);  // the declaration's checks, in its order, before the plan is read
          auto plan = std::make_shared<const FlyPlan>(load_plan(s.params, s.scenario_dir));
          return std::make_unique<CoroutineMission>([plan](MissionContext& m) { return fly_plan(m, *plan); });
        });
}

}  // namespace skyweave::agent
