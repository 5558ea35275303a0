#pragma once
// What a plan costs and covers: the walk (every cell flown through, in order, connections expanded) and its
// length, turning, turns, predicted energy (energy.hpp) and coverage.
#include <vector>

#include "skyweave/planning/connections.hpp"

namespace skyweave::planning {

struct PathMetrics {
  double length_m = 0.0;
  double turning_deg = 0.0;
  int turns = 0;            // walk cells with a non-zero deflection
  double energy_j = 0.0;    // paper units, see energy.hpp
  int cells_covered = 0;    // distinct free cells in the walk
  int free_cells = 0;       // free cells of the area (or of a drone's share)
  int waypoints = 0;        // cells in the walk
};

/// The order with every connection expanded into its cells (consecutive walk cells are neighbours).
std::vector<int> expand_walk(Connections& conn, const std::vector<int>& order);
/// Metrics of a walk of neighbouring cells; `free_cells` is what coverage is measured against.
PathMetrics walk_metrics(const Grid& grid, const EnergyModel& model, const std::vector<int>& walk, int free_cells);

}  // namespace skyweave::planning
