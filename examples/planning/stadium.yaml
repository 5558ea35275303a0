# The UB-ANC Emulator paper's coverage case (IJMAV 2019, Table 3) as skyweave lays it out: the UB Stadium field as
# 8 x 15 cells of 7 m with eight virtual obstacle cells, starting (and ending) at the top-right cell, whose centre is
# the emulator's default home. The same grid as planning::stadium_grid() (include/skyweave/planning/instances.hpp).
#   skyweave plan coverage --area examples/planning/stadium.yaml --algorithm lkhd --out plans/stadium
grid:
  rows: 8
  cols: 15
  cell_m: 7
  origin: [43.0007865, -78.7772678]   # north-west corner of cell (0, 0)
  obstacles: [[2, 4], [2, 5], [3, 4], [3, 5], [5, 9], [5, 10], [5, 11], [6, 2]]
start: [0, 14]
