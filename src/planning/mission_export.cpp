#include "skyweave/planning/mission_export.hpp"

#include "skyweave/core/geo.hpp"

namespace skyweave::planning {

void cell_centre_deg(const Grid& grid, int index, double& lat_deg, double& lon_deg) {
  const LocalFrame frame({grid.origin_lat_deg, grid.origin_lon_deg, 0.0});
  const Cell c = grid.cell(index);
  const GeoPoint p = frame.to_geo(Vec3(-(c.row + 0.5) * grid.cell_m(), (c.col + 0.5) * grid.cell_m(), 0.0));
  lat_deg = p.lat_deg;
  lon_deg = p.lon_deg;
}

mission::MissionPlan walk_to_mission(const Grid& grid, const std::vector<int>& walk, double altitude_m,
                                     double home_alt_amsl_m) {
  using mavlink::MavCmd;
  const uint8_t frame = mavlink::to_wire(mavlink::MavFrame::GlobalRelativeAlt);
  mission::MissionPlan plan;
  double lat = 0, lon = 0;
  cell_centre_deg(grid, walk.front(), lat, lon);
  plan.items.push_back(mission::make_home_item(lat, lon, home_alt_amsl_m));
  plan.items.push_back(mission::make_item(mavlink::to_wire(MavCmd::NavTakeoff), frame, lat, lon, altitude_m));
  for (size_t i = 1; i < walk.size(); ++i) {
    cell_centre_deg(grid, walk[i], lat, lon);
    plan.items.push_back(mission::make_item(mavlink::to_wire(MavCmd::NavWaypoint), frame, lat, lon, altitude_m));
  }
  plan.items.push_back(mission::make_item(mavlink::to_wire(MavCmd::NavLand), frame, lat, lon, 0.0));
  mission::renumber(plan.items);
  return plan;
}

}  // namespace skyweave::planning
