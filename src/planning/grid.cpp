#include "skyweave/planning/grid.hpp"

#include <cmath>
#include <cstdlib>

#include "skyweave/core/assert.hpp"

namespace skyweave::planning {

double deflection_deg(int from_dir, int to_dir) {
  if (from_dir == kNoDir || to_dir == kNoDir) return 0.0;
  const int d = std::abs(from_dir - to_dir) % kDirCount;
  return 45.0 * (d > 4 ? kDirCount - d : d);
}

Grid::Grid(int rows, int cols, double cell_m)
    : rows_(rows), cols_(cols), cell_m_(cell_m), diagonal_m_(cell_m * std::sqrt(2.0)),
      blocked_(static_cast<size_t>(rows) * static_cast<size_t>(cols), 0) {
  SKYWEAVE_ASSERT(rows > 0 && cols > 0 && cell_m > 0.0, "grid dimensions must be positive");
  update_steps();
}

void Grid::block(Cell c) {
  SKYWEAVE_ASSERT(inside(c), "obstacle outside the grid");
  blocked_[static_cast<size_t>(index(c))] = 1;
  update_steps();
}

int Grid::free_count() const {
  int n = 0;
  for (auto b : blocked_) n += b ? 0 : 1;
  return n;
}

std::vector<int> Grid::free_cells() const {
  std::vector<int> out;
  for (int i = 0; i < size(); ++i)
    if (is_free(i)) out.push_back(i);
  return out;
}

void Grid::update_steps() {
  steps_.assign(blocked_.size() * kDirCount, -1);
  for (int from = 0; from < size(); ++from)
    for (int dir = 0; dir < kDirCount; ++dir) {
      const Cell c = cell(from);
      const Cell to{c.row + kDirRow[dir], c.col + kDirCol[dir]};
      if (!is_free(from) || !inside(to) || !is_free(index(to))) continue;
      // diagonal: the two cells beside it must be free as well
      if (dir % 2 == 1 &&
          (!is_free(index({c.row + kDirRow[dir], c.col})) || !is_free(index({c.row, c.col + kDirCol[dir]}))))
        continue;
      steps_[static_cast<size_t>(from) * kDirCount + static_cast<size_t>(dir)] = index(to);
    }
}

int Grid::direction(int from, int to) const {
  const int* steps = &steps_[static_cast<size_t>(from) * kDirCount];
  for (int d = 0; d < kDirCount; ++d)
    if (steps[d] == to) return d;
  return kNoDir;
}

double Grid::distance_m(int a, int b) const {
  const Cell ca = cell(a), cb = cell(b);
  return cell_m_ * std::hypot(ca.row - cb.row, ca.col - cb.col);
}

std::string Grid::describe(int i) const {
  const Cell c = cell(i);
  return "row " + std::to_string(c.row) + " col " + std::to_string(c.col);
}

}  // namespace skyweave::planning
