#pragma once
// The area file of `skyweave plan coverage --area FILE` (YAML or JSON), one of two forms:
//   grid:    {rows: 8, cols: 15, cell_m: 7, origin: [43.0008, -78.7772], obstacles: [[2, 4], [2, 5]]}
//   polygon: {cell_m: 10, vertices: [[lat, lon], ...], obstacles: [[[lat, lon], ...], ...]}
// plus an optional `start: [row, col]`. Also read by the `coverage` mission (its `area` parameter).
// Unknown fields and bad values are ConfigErrors naming file, line and field.
#include <optional>
#include <string>

#include "skyweave/planning/grid.hpp"

namespace skyweave::planning {

struct AreaFile {
  Grid grid;
  std::optional<Cell> start;
};

AreaFile read_area_file(const std::string& path);

}  // namespace skyweave::planning
