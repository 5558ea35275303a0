#include "skyweave/planning/metrics.hpp"

#include <cmath>

#include "skyweave/core/assert.hpp"

namespace skyweave::planning {
namespace {

int step_dir(const Grid& grid, int from, int to) {
  const int d = grid.direction(from, to);
  SKYWEAVE_ASSERT(d != kNoDir, "walk step between cells that are not allowed neighbours");
  return d;
}

}  // namespace

std::vector<int> expand_walk(Connections& conn, const std::vector<int>& order) {
  std::vector<int> walk;
  if (order.empty()) return walk;
  walk.push_back(order.front());
  for (size_t i = 0; i + 1 < order.size(); ++i) {
    const std::vector<int> cells = conn.cells(order[i], order[i + 1]);
    walk.insert(walk.end(), cells.begin() + 1, cells.end());
  }
  return walk;
}

PathMetrics walk_metrics(const Grid& grid, const EnergyModel& model, const std::vector<int>& walk, int free_cells) {
  PathMetrics m;
  m.free_cells = free_cells;
  m.waypoints = static_cast<int>(walk.size());
  std::vector<uint8_t> seen(static_cast<size_t>(grid.size()), 0);
  int prev_dir = kNoDir;
  for (size_t i = 0; i < walk.size(); ++i) {
    if (!seen[static_cast<size_t>(walk[i])]) ++m.cells_covered;
    seen[static_cast<size_t>(walk[i])] = 1;
    if (i == 0) continue;
    const int dir = step_dir(grid, walk[i - 1], walk[i]);
    m.length_m += grid.step_m(dir);
    const double turn = deflection_deg(prev_dir, dir);
    m.turning_deg += turn;
    m.turns += turn > 0.0 ? 1 : 0;
    prev_dir = dir;
  }
  m.energy_j = model.energy_j(m.length_m, m.turning_deg);
  return m;
}

}  // namespace skyweave::planning
