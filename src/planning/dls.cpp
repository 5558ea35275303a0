// DLS: depth-limited search with backtracking (Barrientos et al., "Aerial remote sensing in agriculture: a
// practical approach to area coverage and path planning for fleets of mini aerial robots", J. Field Robotics
// 28(5):667-689, 2011). Cells carry wavefront labels (grid distance to the goal: the start when the path returns,
// else the free cell farthest from it, as in Zelinsky's coverage path transform). From the current cell and
// heading, every sequence of up to `depth` steps over unvisited cells is searched; the best one wins by, in order:
// more new cells (a sequence that does not run into a dead end), fewer turns, less total deflection, a first step
// to a higher wavefront label (cover far cells first and finish near the goal), the lower direction number. Its
// first step is taken, and the search repeats. At a dead end (no unvisited neighbour) it backtracks: to the most
// recent cell of its history that still has an unvisited neighbour, flying the cheapest obstacle-free path
// (connections.hpp) to the neighbour the same search picks from there.
#include <algorithm>

#include "skyweave/core/assert.hpp"
#include "skyweave/planning/planner.hpp"

namespace skyweave::planning {
namespace {

struct Score {
  int new_cells = 0;
  int turns = 0;
  double deflection_deg = 0.0;
  int first_label = -1;
  int first_dir = kNoDir;
  // lexicographic "better than"
  bool better(const Score& o) const {
    if (new_cells != o.new_cells) return new_cells > o.new_cells;
    if (turns != o.turns) return turns < o.turns;
    if (deflection_deg != o.deflection_deg) return deflection_deg < o.deflection_deg;
    if (first_label != o.first_label) return first_label > o.first_label;
    return first_dir < o.first_dir;
  }
};

class Search {
 public:
  Search(const Grid& grid, std::vector<uint8_t>& open, const std::vector<int>& label, int depth)
      : grid_(grid), open_(open), label_(label), depth_(depth) {}

  /// The best first step from `cell` arriving with heading `dir`, or kNoDir at a dead end.
  int best_first_step(int cell, int dir) {
    best_ = Score{};
    found_ = false;
    for (int d = 0; d < kDirCount; ++d) {
      const int next = grid_.step(cell, d);
      if (next < 0 || !open_[static_cast<size_t>(next)]) continue;
      Score s;
      s.first_dir = d;
      s.first_label = label_[static_cast<size_t>(next)];
      extend(next, d, dir, 1, s);
    }
    return found_ ? best_.first_dir : kNoDir;
  }

 private:
  void extend(int cell, int dir, int prev_dir, int steps, Score s) {
    const double turn = deflection_deg(prev_dir, dir);
    s.new_cells = steps;
    s.turns += turn > 0.0 ? 1 : 0;
    s.deflection_deg += turn;
    open_[static_cast<size_t>(cell)] = 0;
    bool leaf = true;
    if (steps < depth_) {
      for (int d = 0; d < kDirCount; ++d) {
        const int next = grid_.step(cell, d);
        if (next < 0 || !open_[static_cast<size_t>(next)]) continue;
        leaf = false;
        extend(next, d, dir, steps + 1, s);
      }
    }
    open_[static_cast<size_t>(cell)] = 1;
    if (leaf && (!found_ || s.better(best_))) {
      best_ = s;
      found_ = true;
    }
  }

  const Grid& grid_;
  std::vector<uint8_t>& open_;  // unvisited cells of the share; restored after each search
  const std::vector<int>& label_;
  int depth_;
  Score best_;
  bool found_ = false;
};

bool has_open_neighbour(const Grid& grid, const std::vector<uint8_t>& open, int cell) {
  for (int d = 0; d < kDirCount; ++d) {
    const int n = grid.step(cell, d);
    if (n >= 0 && open[static_cast<size_t>(n)]) return true;
  }
  return false;
}

}  // namespace

std::vector<int> plan_dls(Connections& conn, int start, const std::vector<int>& cells, bool return_to_start,
                          const DlsOptions& options) {
  const Grid& grid = conn.grid();
  SKYWEAVE_ASSERT(options.depth >= 1, "DLS depth must be at least 1");
  std::vector<uint8_t> open(static_cast<size_t>(grid.size()), 0);
  for (int c : cells) open[static_cast<size_t>(c)] = 1;
  int goal = start;
  if (!return_to_start) {  // the share's cell farthest from the start (lowest index on ties)
    const std::vector<int> from_start = wavefront(grid, start);
    for (int c : cells)
      if (from_start[static_cast<size_t>(c)] > from_start[static_cast<size_t>(goal)]) goal = c;
  }
  const std::vector<int> label = wavefront(grid, goal);
  Search search(grid, open, label, options.depth);

  std::vector<int> order{start};
  open[static_cast<size_t>(start)] = 0;
  int cell = start, dir = kNoDir;
  while (order.size() < cells.size()) {
    int step = search.best_first_step(cell, dir);
    int next = step == kNoDir ? -1 : grid.step(cell, step);
    if (step == kNoDir) {  // dead end: back to the latest cell in the history with an unvisited neighbour
      auto it = std::find_if(order.rbegin(), order.rend(),
                             [&](int c) { return has_open_neighbour(grid, open, c); });
      if (it == order.rend()) {  // the rest of the share is only reachable through other cells
        for (int c : cells)
          if (open[static_cast<size_t>(c)]) {
            next = c;
            break;
          }
      } else {
        next = grid.step(*it, search.best_first_step(*it, kNoDir));
      }
    }
    SKYWEAVE_ASSERT(next >= 0, "DLS found no next cell");
    dir = conn.arrive_dir(cell, next);
    order.push_back(next);
    open[static_cast<size_t>(next)] = 0;
    cell = next;
  }
  if (return_to_start && order.size() > 1) order.push_back(start);
  return order;
}

}  // namespace skyweave::planning
