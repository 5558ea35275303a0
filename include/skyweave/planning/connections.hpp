#pragma once
// Obstacle-aware connections between any two free cells: the cheapest grid path on the 8-neighbourhood under the
// energy model (metres and turning both count), found by Dijkstra over (cell, heading) states and cached per
// unordered pair. The path from b to a is the path from a to b reversed, so a visiting order and its reverse cost
// the same, which the local search relies on (a reversed segment keeps every interior deflection angle).
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "skyweave/planning/energy.hpp"
#include "skyweave/planning/grid.hpp"

namespace skyweave::planning {

struct Connection {
  double length_m = 0.0;
  double turning_deg = 0.0;   // at the intermediate cells only
  int turns = 0;              // intermediate cells with a non-zero deflection
  int first_dir = kNoDir;     // direction of the first and last steps, from the lower to the higher cell index
  int last_dir = kNoDir;
  std::vector<int> cells;     // from the lower to the higher cell index, both included
  double energy_j = 0.0;      // a * length + b * turning
};

class Connections {
 public:
  Connections(const Grid& grid, const EnergyModel& model);
  const Grid& grid() const { return grid_; }
  const EnergyModel& model() const { return model_; }

  /// The connection between free cells a != b (computed on first use). Aborts if b is unreachable from a:
  /// callers check reachability first (reachable_from).
  const Connection& get(int a, int b);
  bool cached(int a, int b) const;
  /// Direction of the first step leaving `from` towards `to`, and of the last step arriving at `to`.
  int leave_dir(int from, int to);
  int arrive_dir(int from, int to);
  /// The cells from `from` to `to` in flying order.
  std::vector<int> cells(int from, int to);
  /// A lower bound on get(a, b).energy_j without computing it: the octile distance, no turns.
  double energy_lower_bound(int a, int b) const;

 private:
  static uint64_t key(int a, int b);
  const Connection* find(int a, int b) const;
  Connection search(int from, int to) const;
  const Grid& grid_;
  EnergyModel model_;
  // computed connections: indexed by a * size + b (a < b) in a dense table on grids of up to kDenseCells cells
  // (at most 36 MB), else hashed
  static constexpr int kDenseCells = 3000;
  std::vector<int32_t> dense_;
  std::unordered_map<uint64_t, int32_t> sparse_;
  std::deque<Connection> store_;  // a deque: get() hands out references that must survive later insertions
};

/// The free cells reachable from `start` by allowed steps (Grid::step), as a mask over all cells.
std::vector<uint8_t> reachable_from(const Grid& grid, int start);
/// Grid distance labels (steps on the 8-neighbourhood) from `goal`; -1 where unreachable.
std::vector<int> wavefront(const Grid& grid, int goal);

}  // namespace skyweave::planning
