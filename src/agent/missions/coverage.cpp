// "coverage": flies a coverage path as an AUTO mission through the MCU (issue 13). The plan is made when the
// mission is created, by the planning library from an area file (`skyweave plan coverage --area`'s format) and the
// algorithm, start cell, return, seed and drone count given as parameters, or read from a .plan / .waypoints file.
// The mission is home, NAV_TAKEOFF, DO_CHANGE_SPEED (ground speed, param2 m/s: ArduCopter's AUTO takes it as the
// waypoint speed for the rest of the mission, overriding WPNAV_SPEED; MAVLink common.xml MAV_CMD_DO_CHANGE_SPEED),
// a NAV_WAYPOINT at every cell centre of the walk, NAV_LAND. It is uploaded with the mission protocol and flown as
// fly-mission flies a plan (fly_mission.hpp); each MISSION_ITEM_REACHED marks its cell covered, and the summary's
// `results` report the planned figures and the cells reached.
#include "coverage.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fly_mission.hpp"
#include "skyweave/agent/coroutine_mission.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/planning/area_file.hpp"
#include "skyweave/planning/mission_export.hpp"
#include "skyweave/planning/planner.hpp"

namespace skyweave::agent {
namespace {

using mavlink::MavCmd;
using mavlink::to_wire;

/// The flight and what each item covers: cell_of_seq[seq] is the cell a reached item covers (-1: none).
struct CoveragePlan {
  FlyPlan fly;
  std::vector<int> cell_of_seq;
  std::set<int> cells;  // the cells this MAV is to cover
  std::string algorithm;  // "file" for a plan read from a file
  std::optional<planning::PathMetrics> planned;
};

planning::Cell parse_cell(const Settings& p, const std::string& key, const std::string& text) {
  int row = 0, col = 0;
  char comma = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d %c %d %c", &row, &comma, &col, &extra) != 3 || comma != ',')
    p.fail(key, "expected ROW,COL (e.g. 0,14), got '" + text + "'");
  return {row, col};
}

/// Plans of one planning problem, shared by the MAVs that fly its shares (plan_drones once, not once per MAV).
/// Mission factories run on the loading thread; the lock keeps a concurrent load (tests) safe.
std::shared_ptr<const std::vector<planning::Plan>> plans_for(const std::string& key, const planning::Grid& grid,
                                                             int start, int drones,
                                                             const planning::PlanOptions& options) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const std::vector<planning::Plan>>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (!slot)
    slot = std::make_shared<const std::vector<planning::Plan>>(
        drones == 1 ? std::vector<planning::Plan>{planning::plan_path(grid, start, options)}
                    : planning::plan_drones(grid, start, drones, options));
  return slot;
}

/// The walk as a mission with DO_CHANGE_SPEED after the take-off (items: home 0, takeoff 1, speed 2, walk[1..] from
/// 3, land last); the take-off covers the start cell.
CoveragePlan planned_mission(const Settings& p, const planning::Grid& grid, const planning::Plan& plan,
                             double altitude_m, double speed_m_s) {
  mission::MissionPlan m = planning::walk_to_mission(grid, plan.walk, altitude_m, 0.0);
  const uint8_t frame = to_wire(mavlink::MavFrame::Mission);
  m.items.insert(m.items.begin() + 2,
                 mission::make_item(to_wire(MavCmd::DoChangeSpeed), frame, 0.0, 0.0, 0.0,
                                    {1.0f, static_cast<float>(speed_m_s), -1.0f, 0.0f}));  // ground speed, throttle as is
  mission::renumber(m.items);
  CoveragePlan c{make_fly_plan(p, "area", "coverage plan", std::move(m)), {}, {}, {}, plan.metrics};
  c.cell_of_seq.assign(c.fly.plan.items.size(), -1);
  c.cell_of_seq[1] = plan.walk.front();
  for (size_t i = 1; i < plan.walk.size(); ++i) c.cell_of_seq[i + 2] = plan.walk[i];
  c.cells.insert(plan.order.begin(), plan.order.end());
  return c;
}

CoveragePlan plan_area(const Settings& p, const std::string& scenario_dir, double altitude_m, double speed_m_s) {
  const std::string path = resolve_scenario_file(p.get_string("area", ""), scenario_dir);
  const planning::AreaFile area = [&] {
    try {
      return planning::read_area_file(path);
    } catch (const ConfigError& e) {
      p.fail("area", e.what());
    }
  }();
  const std::string start_text = p.get_string("start", "");
  if (start_text.empty() && !area.start) p.fail("start", "no start cell: give start: ROW,COL or `start:` in " + path);
  const planning::Cell start = start_text.empty() ? *area.start : parse_cell(p, "start", start_text);
  if (!area.grid.inside(start)) p.fail("start", "cell " + start_text + " is outside the " + path + " grid");
  planning::PlanOptions o;
  o.algorithm = planning::parse_algorithm(p.get_choice("algorithm", "lkhd", {"dls", "lkhd", "boustrophedon"}), "algorithm");
  o.return_to_start = p.get_bool("return", true);
  o.seed = static_cast<uint64_t>(p.get_int("seed", 1));
  o.lkhd.restarts = static_cast<int>(p.get_int("restarts", o.lkhd.restarts));
  const int drones = static_cast<int>(p.get_int("drones", 1));
  const int drone = static_cast<int>(p.get_int("drone", 1));
  if (drone > drones) p.fail("drone", "drone " + std::to_string(drone) + " of " + std::to_string(drones) + " drones");
  if (area.grid.free_count() - 1 < drones) p.fail("drones", "more drones than free cells besides the start");
  const int start_index = area.grid.index(start);
  const std::string key = path + "|" + std::to_string(start_index) + "|" + planning::to_string(o.algorithm) + "|" +
                          std::to_string(o.return_to_start) + "|" + std::to_string(o.seed) + "|" +
                          std::to_string(o.lkhd.restarts) + "|" + std::to_string(drones);
  std::shared_ptr<const std::vector<planning::Plan>> plans;
  try {
    plans = plans_for(key, area.grid, start_index, drones, o);
  } catch (const ConfigError& e) {  // a start on an obstacle, cells walled off from it
    p.fail("area", e.what());
  }
  CoveragePlan c = planned_mission(p, area.grid, (*plans)[static_cast<size_t>(drone - 1)], altitude_m, speed_m_s);
  c.algorithm = planning::to_string(o.algorithm);
  return c;
}

/// A plan from a file: every distinct waypoint position counts as a cell.
CoveragePlan plan_file(const Settings& p, const std::string& scenario_dir) {
  CoveragePlan c{load_fly_plan_file(p, "file", scenario_dir), {}, {}, "file", std::nullopt};
  std::map<std::pair<int32_t, int32_t>, int> ids;
  c.cell_of_seq.assign(c.fly.plan.items.size(), -1);
  for (size_t seq = 1; seq < c.fly.plan.items.size(); ++seq) {
    const mission::MissionItem& it = c.fly.plan.items[seq];
    if (it.command != to_wire(MavCmd::NavWaypoint) && it.command != to_wire(MavCmd::NavTakeoff)) continue;
    const auto at = ids.emplace(std::make_pair(it.x, it.y), static_cast<int>(ids.size())).first;
    c.cell_of_seq[seq] = at->second;
    c.cells.insert(at->second);
  }
  return c;
}

CoveragePlan load(const Settings& p, const std::string& scenario_dir) {
  const bool has_area = p.has("area"), has_file = p.has("file");
  if (has_area == has_file) p.fail(has_file ? "file" : "area", "give exactly one of `area` (plan it) and `file` (fly it)");
  const double altitude_m = p.get_double_in("altitude_m", 5.0, 1.0, 500.0);
  const double speed_m_s = p.get_double_in("speed_m_s", 5.0, 0.5, 20.0);
  CoveragePlan c = has_area ? plan_area(p, scenario_dir, altitude_m, speed_m_s) : plan_file(p, scenario_dir);
  c.fly.arm_timeout = Duration::from_seconds(p.get_double_in("arm_timeout_s", 60.0, 0.0, 3600.0));
  return c;
}

void report_plan(MissionContext& m, const CoveragePlan& c) {
  m.result("algorithm", c.algorithm);
  m.result("cells", static_cast<double>(c.cells.size()));
  if (!c.planned) return;
  m.result("planned_energy", c.planned->energy_j);
  m.result("planned_length_m", c.planned->length_m);
  m.result("planned_turning_deg", c.planned->turning_deg);
  m.result("planned_turns", c.planned->turns);
  m.log("coverage_plan", c.algorithm + ": " + std::to_string(c.cells.size()) + " cells, " +
                             std::to_string(c.fly.last_seq() + 1) + " items, planned energy " +
                             std::to_string(c.planned->energy_j) + " (paper units)");
}

Task<void> coverage(MissionContext& m, const CoveragePlan& c) {
  report_plan(m, c);
  std::set<int> reached;
  const auto covered = [&](uint16_t seq) {
    const int cell = seq < c.cell_of_seq.size() ? c.cell_of_seq[seq] : -1;
    if (cell < 0 || !c.cells.count(cell) || !reached.insert(cell).second) return;
    m.result("cells_reached", static_cast<double>(reached.size()));
    m.log("cell_covered", std::to_string(reached.size()) + " of " + std::to_string(c.cells.size()));
  };
  m.result("cells_reached", 0.0);
  co_await fly_plan(m, c.fly, covered);
  m.result("coverage", c.cells.empty() ? 0.0 : static_cast<double>(reached.size()) / static_cast<double>(c.cells.size()));
}

}  // namespace

// Declared for `skyweave list` and unknown-key errors; the factory reads them with the same getters.
static const ParamSpecs& coverage_specs() {
  static const ParamSpecs specs{
      ParamSpec::text("area", "", "area file to plan over (skyweave plan coverage --area format), relative to the scenario"),
      ParamSpec::text("file", "", "instead of `area`: a .plan / .waypoints mission to fly, relative to the scenario"),
      ParamSpec::text("start", "", "start cell ROW,COL (default: the area file's `start`)"),
      ParamSpec::choice("algorithm", "lkhd", {"dls", "lkhd", "boustrophedon"}, "planning algorithm (README, Coverage planning)"),
      ParamSpec::flag("return", true, "the path returns to the start cell"),
      ParamSpec::integer("seed", 1, "planning seed (LKH-D restarts)").at_least(0),
      ParamSpec::integer("restarts", 3, "LKH-D restarts").in(1, 100),
      ParamSpec::integer("drones", 1, "split the area among this many drones (UB-ANC Planner, ICRA 2017)").in(1, 64),
      ParamSpec::integer("drone", 1, "which drone's share this MAV flies (1..drones)").in(1, 64),
      ParamSpec::number("altitude_m", 5.0, "flight altitude above home", "m").in(1.0, 500.0),
      ParamSpec::number("speed_m_s", 5.0, "target ground speed (DO_CHANGE_SPEED after take-off)", "m/s").in(0.5, 20.0),
      arm_timeout_spec(),
  };
  return specs;
}

void register_coverage(MissionRegistry& r) {
  r.add("coverage",
        "Plan a minimum-energy coverage path over an `area` file (algorithm dls | lkhd | boustrophedon, start cell, "
        "return, seed; `drones`/`drone` for one share of a multi-drone split) or read one from `file`, upload it as "
        "an AUTO mission with DO_CHANGE_SPEED to `speed_m_s`, arm, take off, fly it and land. Each "
        "MISSION_ITEM_REACHED marks a cell covered; summary.json `results` report the planned energy and cells "
        "reached.",
        coverage_specs(), [](const MissionSetup& s) {
          coverage_specs().read(s.params);  // the declaration's checks, in its order, before planning
          auto plan = std::make_shared<const CoveragePlan>(load(s.params, s.scenario_dir));
          return std::make_unique<CoroutineMission>([plan](MissionContext& m) { return coverage(m, *plan); });
        });
}

}  // namespace skyweave::agent
