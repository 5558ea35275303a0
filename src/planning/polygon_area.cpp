#include "skyweave/planning/polygon_area.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "skyweave/core/geo.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::planning {
namespace {

struct Planar {
  std::vector<double> north, east;
};

Planar project(const LocalFrame& frame, const std::vector<LatLonDeg>& pts) {
  Planar p;
  for (const auto& v : pts) {
    const Vec3 ned = frame.to_ned({v.lat_deg, v.lon_deg, 0.0});
    p.north.push_back(ned.x());
    p.east.push_back(ned.y());
  }
  return p;
}

}  // namespace

bool point_in_polygon(double x, double y, const std::vector<double>& xs, const std::vector<double>& ys,
                      bool boundary_inside) {
  const size_t n = xs.size();
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = xs[i], yi = ys[i], xj = xs[j], yj = ys[j];
    // on an edge: inside for the area (cells flush with its boundary are kept), outside for an obstacle (cells
    // touching it are kept)
    const double cross = (xj - xi) * (y - yi) - (yj - yi) * (x - xi);
    if (std::abs(cross) < 1e-9 && x >= std::min(xi, xj) - 1e-9 && x <= std::max(xi, xj) + 1e-9 &&
        y >= std::min(yi, yj) - 1e-9 && y <= std::max(yi, yj) + 1e-9)
      return boundary_inside;
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

Grid grid_from_polygon(const std::vector<LatLonDeg>& area, const std::vector<std::vector<LatLonDeg>>& obstacles,
                       double cell_m, const char* source) {
  const std::string where(source);
  if (area.size() < 3) throw ConfigError(where + ": field 'polygon.vertices': needs at least 3 vertices");
  if (!(cell_m > 0.0)) throw ConfigError(where + ": field 'polygon.cell_m': must be positive");
  for (size_t i = 0; i < obstacles.size(); ++i)
    if (obstacles[i].size() < 3)
      throw ConfigError(where + ": field 'polygon.obstacles." + std::to_string(i) + "': needs at least 3 vertices");
  const LocalFrame frame({area[0].lat_deg, area[0].lon_deg, 0.0});
  const Planar a = project(frame, area);
  std::vector<Planar> obs;
  for (const auto& o : obstacles) obs.push_back(project(frame, o));
  const double north_max = *std::max_element(a.north.begin(), a.north.end());
  const double north_min = *std::min_element(a.north.begin(), a.north.end());
  const double east_min = *std::min_element(a.east.begin(), a.east.end());
  const double east_max = *std::max_element(a.east.begin(), a.east.end());
  const int rows = static_cast<int>(std::floor((north_max - north_min) / cell_m + 1e-9));
  const int cols = static_cast<int>(std::floor((east_max - east_min) / cell_m + 1e-9));
  if (rows < 1 || cols < 1 || rows > 2000 || cols > 2000)
    throw ConfigError(where + ": field 'polygon.cell_m': the area is " + std::to_string(rows) + " x " +
                      std::to_string(cols) + " cells of " + std::to_string(cell_m) + " m (need 1..2000 each way)");
  Grid grid(rows, cols, cell_m);
  const GeoPoint nw = frame.to_geo(Vec3(north_max, east_min, 0.0));
  grid.origin_lat_deg = nw.lat_deg;
  grid.origin_lon_deg = nw.lon_deg;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      bool keep = true;
      for (int corner = 0; corner < 4 && keep; ++corner) {
        // each corner moved 1 % of a cell towards the cell's centre, so a corner on an edge does not depend on
        // rounding or on how a parallel of latitude curves in the tangent plane (millimetres over 100 m)
        const double inset_m = 0.01 * cell_m;
        const double n = north_max - cell_m * (r + (corner / 2)) + (corner / 2 ? inset_m : -inset_m);
        const double e = east_min + cell_m * (c + (corner % 2)) + (corner % 2 ? -inset_m : inset_m);
        if (!point_in_polygon(n, e, a.north, a.east, true)) keep = false;
        for (const auto& o : obs)
          if (keep && point_in_polygon(n, e, o.north, o.east, false)) keep = false;
      }
      if (!keep) grid.block({r, c});
    }
  if (grid.free_count() == 0)
    throw ConfigError(where + ": field 'polygon': no cell of " + std::to_string(cell_m) + " m fits inside the area");
  return grid;
}

}  // namespace skyweave::planning
