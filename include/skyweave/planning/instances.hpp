#pragma once
// Planning instances with fixed layouts or fixed seeds, shared by tests, benchmarks and examples.
#include <cstdint>

#include "skyweave/planning/grid.hpp"

namespace skyweave::planning {

/// The UB-ANC Emulator paper's case (IJMAV 2019, Table 3): the UB Stadium field as an 8 x 15 grid with virtual
/// obstacles. The paper publishes neither the obstacle layout nor the cell size, so these are skyweave's: 7 m cells
/// (105 m x 56 m, the field's size) and eight obstacle cells; the top-right cell (0, 14), the start, is centred on
/// the UB-ANC Emulator's default home (43.000755 N, 78.776023 W, jmodares/UB-ANC-Emulator start_emulator.sh).
Grid stadium_grid();
inline constexpr Cell kStadiumStart{0, 14};

/// A rows x cols grid of `cell_m` cells in which each cell is an obstacle with probability `obstacle_fraction`
/// (stream "planning/random-grid" of `seed`), except `keep`; cells then unreachable from `keep` become obstacles
/// too, so every free cell can be covered from there.
Grid random_grid(int rows, int cols, double cell_m, double obstacle_fraction, uint64_t seed, Cell keep);

}  // namespace skyweave::planning
