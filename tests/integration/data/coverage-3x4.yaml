# A small coverage area for the coverage mission's tests: 3 x 4 cells of 7 m with one obstacle, starting at the
# top-right cell, whose centre is skyweave's default home (43.000755, -78.776023) to within 0.2 m.
grid:
  rows: 3
  cols: 4
  cell_m: 7
  origin: [43.0007865, -78.776322]   # north-west corner of cell (0, 0)
  obstacles: [[1, 1]]
start: [0, 3]
