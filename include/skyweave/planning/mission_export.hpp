#pragma once
// A planned walk as an ArduCopter AUTO mission: home at the start cell, NAV_TAKEOFF to the altitude, a NAV_WAYPOINT
// at each walk cell's centre (relative altitude), NAV_LAND at the last one (the start when the plan returns).
// Written with the mission component's .plan / .waypoints writers.
#include "skyweave/mission/mission_plan.hpp"
#include "skyweave/planning/grid.hpp"

namespace skyweave::planning {

/// Latitude/longitude of a cell's centre (local tangent plane at the grid origin).
void cell_centre_deg(const Grid& grid, int index, double& lat_deg, double& lon_deg);
mission::MissionPlan walk_to_mission(const Grid& grid, const std::vector<int>& walk, double altitude_m,
                                     double home_alt_amsl_m);

}  // namespace skyweave::planning
