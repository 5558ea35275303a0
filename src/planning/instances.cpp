#include "skyweave/planning/instances.hpp"

#include "skyweave/core/geo.hpp"
#include "skyweave/core/rng.hpp"
#include "skyweave/planning/connections.hpp"

namespace skyweave::planning {

Grid stadium_grid() {
  Grid grid(8, 15, 7.0);
  const LocalFrame home({43.000755, -78.776023, 0.0});
  const GeoPoint nw = home.to_geo(Vec3(0.5 * grid.cell_m(), -14.5 * grid.cell_m(), 0.0));
  grid.origin_lat_deg = nw.lat_deg;
  grid.origin_lon_deg = nw.lon_deg;
  for (Cell c : {Cell{2, 4}, Cell{2, 5}, Cell{3, 4}, Cell{3, 5}, Cell{5, 9}, Cell{5, 10}, Cell{5, 11}, Cell{6, 2}})
    grid.block(c);
  return grid;
}

Grid random_grid(int rows, int cols, double cell_m, double obstacle_fraction, uint64_t seed, Cell keep) {
  Grid grid(rows, cols, cell_m);
  Rng rng = RngStreams(seed).derive("planning/random-grid");
  for (int i = 0; i < grid.size(); ++i)
    if (rng.bernoulli(obstacle_fraction) && !(grid.cell(i) == keep)) grid.block(grid.cell(i));
  const std::vector<uint8_t> reach = reachable_from(grid, grid.index(keep));
  for (int i = 0; i < grid.size(); ++i)
    if (grid.is_free(i) && !reach[static_cast<size_t>(i)]) grid.block(grid.cell(i));
  return grid;
}

}  // namespace skyweave::planning
