#pragma once
// A lat/lon polygon area with obstacle polygons, cut into square cells as UB-ANC Planner does (jmodares/
// UB-ANC-Planner, UBPlanner.cpp): the bounding box of the area is divided into cells of side cell_m, and a cell
// is kept only if its four corners are inside the area and none is inside an obstacle (a corner within 1 % of a
// cell side of an edge counts as on the inner side of the edge). Cells are aligned with
// north and east in the local tangent plane at the polygon's first vertex.
#include <vector>

#include "skyweave/planning/grid.hpp"

namespace skyweave::planning {

struct LatLonDeg {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// Throws ConfigError (naming `source`) when the area has fewer than 3 vertices, cell_m is not positive, or no
/// cell survives.
Grid grid_from_polygon(const std::vector<LatLonDeg>& area, const std::vector<std::vector<LatLonDeg>>& obstacles,
                       double cell_m, const char* source);

/// Point-in-polygon by ray crossing; `boundary_inside` says what a point on an edge is. x/y in any planar frame.
bool point_in_polygon(double x, double y, const std::vector<double>& xs, const std::vector<double>& ys,
                      bool boundary_inside);

}  // namespace skyweave::planning
