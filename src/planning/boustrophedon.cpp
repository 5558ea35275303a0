// Boustrophedon (back-and-forth) coverage: sweep lines along rows or along columns, each line flown in the
// opposite direction of the previous one, starting with the line of the start cell and moving away from the
// nearer edge (Choset, "Coverage of known spaces: the boustrophedon cellular decomposition", Autonomous Robots
// 9, 2000; UB-ANC Planner's "rastering" baseline). Obstacle cells in a line are skipped; the gaps are flown by
// the obstacle-aware connections. Both orientations are planned and the lower-energy one is kept.
#include <algorithm>

#include "skyweave/planning/planner.hpp"
#include "skyweave/planning/tour.hpp"

namespace skyweave::planning {
namespace {

// Lines are rows (along_rows) or columns; `lines[i]` are the share's cells of line i in increasing order.
std::vector<int> sweep(const Grid& grid, int start, const std::vector<int>& cells, bool along_rows,
                       bool return_to_start) {
  const int line_count = along_rows ? grid.rows() : grid.cols();
  const int line_len = along_rows ? grid.cols() : grid.rows();
  std::vector<std::vector<int>> lines(static_cast<size_t>(line_count));
  for (int c : cells) {
    const Cell rc = grid.cell(c);
    lines[static_cast<size_t>(along_rows ? rc.row : rc.col)].push_back(c);
  }
  for (auto& l : lines) std::sort(l.begin(), l.end());
  const Cell s = grid.cell(start);
  const int start_line = along_rows ? s.row : s.col;
  const int start_pos = along_rows ? s.col : s.row;
  // the start's line first, then away from the nearer edge, then the lines on the other side
  std::vector<int> line_order{start_line};
  const bool down = start_line < line_count - 1 - start_line;
  for (int k = 1; k < line_count; ++k) {
    const int l = down ? start_line + k : start_line - k;
    if (l >= 0 && l < line_count) line_order.push_back(l);
  }
  for (int k = 1; k < line_count; ++k) {
    const int l = down ? start_line - k : start_line + k;
    if (l >= 0 && l < line_count) line_order.push_back(l);
  }
  std::vector<int> order{start};
  bool forward = start_pos < line_len - 1 - start_pos;  // the first line runs away from the nearer end
  for (int l : line_order) {
    auto line = lines[static_cast<size_t>(l)];
    if (line.empty()) continue;
    if (!forward) std::reverse(line.begin(), line.end());
    for (int c : line)
      if (c != start) order.push_back(c);
    forward = !forward;
  }
  if (return_to_start && order.size() > 1) order.push_back(start);
  return order;
}

}  // namespace

std::vector<int> plan_boustrophedon(Connections& conn, int start, const std::vector<int>& cells,
                                    bool return_to_start) {
  std::vector<int> rows = sweep(conn.grid(), start, cells, true, return_to_start);
  std::vector<int> cols = sweep(conn.grid(), start, cells, false, return_to_start);
  return order_energy_j(conn, cols) < order_energy_j(conn, rows) ? cols : rows;
}

}  // namespace skyweave::planning
