# The UB-ANC Emulator paper's coverage experiment (Modares, Mastronarde, Dantu, IJMAV 2019, section "Minimum energy
# path planning", Table 3): the UB Stadium as an 8 x 15 grid of 7 m cells with virtual obstacles
# (../examples/planning/stadium.yaml, the same grid as planning::stadium_grid()), covered from the top-right cell and
# back to it at a target speed of 5 m/s, once with DLS and once with LKH-D. Both flights are in this one run: MAV 1
# flies the DLS plan and MAV 2 the LKH-D plan, over the same field at the same time. skyweave has no collision model
# and these missions send no packets, so the two flights do not interact; each MAV is its own emulated drone.
# summary.json compares them per MAV: `results` (algorithm, planned_energy in paper units, cells, cells_reached,
# coverage), flight_time_s, and the simulated energy the MAV used.
#   build/bin/skyweave run scenarios/stadium-coverage.yaml
name: stadium-coverage
description: UB Stadium coverage, 8 x 15 cells, DLS (MAV 1) against LKH-D (MAV 2), planned and flown
seed: 1
duration_s: 1200         # upper bound; the run ends when both MAVs have landed and disarmed
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}   # the top-right cell's centre
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    mission: coverage
    params: {area: ../examples/planning/stadium.yaml, algorithm: dls, altitude_m: 5, speed_m_s: 5}
  - id: 2
    mission: coverage
    params: {area: ../examples/planning/stadium.yaml, algorithm: lkhd, altitude_m: 5, speed_m_s: 5}
