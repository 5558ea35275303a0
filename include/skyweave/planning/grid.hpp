#pragma once
// The area to cover as a grid of square cells (UB-ANC Planner, Modares et al., ICRA 2017: the area is cut into
// cells and a cell is covered when the drone flies through its centre). Row 0 is the northern edge, column 0 the
// western edge; the origin is the north-west corner of cell (0, 0). Cells are numbered row-major.
#include <cstdint>
#include <string>
#include <vector>

namespace skyweave::planning {

struct Cell {
  int row = 0;
  int col = 0;
  bool operator==(const Cell&) const = default;
};

/// The eight grid directions, clockwise from north; a step in direction d moves by (kDirRow[d], kDirCol[d]).
inline constexpr int kDirCount = 8;
inline constexpr int kDirRow[kDirCount] = {-1, -1, 0, 1, 1, 1, 0, -1};
inline constexpr int kDirCol[kDirCount] = {0, 1, 1, 1, 0, -1, -1, -1};
inline constexpr int kNoDir = -1;

/// Deflection angle in degrees between two steps (0 straight on, 180 a U-turn); 0 when either is kNoDir.
double deflection_deg(int from_dir, int to_dir);

class Grid {
 public:
  Grid(int rows, int cols, double cell_m);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int size() const { return rows_ * cols_; }
  double cell_m() const { return cell_m_; }
  double origin_lat_deg = 0.0;  // north-west corner of cell (0, 0)
  double origin_lon_deg = 0.0;

  int index(Cell c) const { return c.row * cols_ + c.col; }
  Cell cell(int index) const { return {index / cols_, index % cols_}; }
  bool inside(Cell c) const { return c.row >= 0 && c.row < rows_ && c.col >= 0 && c.col < cols_; }
  bool is_free(int index) const { return !blocked_[static_cast<size_t>(index)]; }
  void block(Cell c);
  int free_count() const;
  std::vector<int> free_cells() const;

  /// The neighbour of `index` in direction `dir` that a drone may fly to, or -1: the target is free and, for a
  /// diagonal step, both cells beside the diagonal are free too (the step never touches an obstacle cell).
  int step(int index, int dir) const { return steps_[static_cast<size_t>(index) * kDirCount + static_cast<size_t>(dir)]; }
  /// The direction of the allowed step from `from` to `to`, or kNoDir when they are not allowed neighbours.
  int direction(int from, int to) const;
  /// Length of one step in direction `dir`.
  double step_m(int dir) const { return dir % 2 == 1 ? diagonal_m_ : cell_m_; }
  /// Straight-line distance between cell centres in metres.
  double distance_m(int a, int b) const;
  /// "row R col C" for messages.
  std::string describe(int index) const;

 private:
  int rows_, cols_;
  double cell_m_;
  void update_steps();
  double diagonal_m_;
  std::vector<uint8_t> blocked_;
  std::vector<int> steps_;  // step() for every cell and direction, kept current by block()
};

}  // namespace skyweave::planning
