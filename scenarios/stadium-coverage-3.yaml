# The UB Stadium grid of stadium-coverage.yaml shared among three drones (UB-ANC Planner, Modares, Ghanei,
# Mastronarde, Dantu, ICRA 2017: split the cells so that the largest per-drone energy is smallest, then plan each
# drone's path with LKH-D), as `skyweave plan coverage --area examples/planning/stadium.yaml --drones 3` plans it.
# All three take off together from the top-right cell, each flies its share at 5 m/s and returns there to land.
# summary.json: each MAV's `results` (its share's cells, cells reached, planned energy) and flight time.
#   build/bin/skyweave run scenarios/stadium-coverage-3.yaml
name: stadium-coverage-3
description: UB Stadium coverage shared among three drones (LKH-D, min-max split), flown at once
seed: 1
duration_s: 900
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    mission: coverage
    params: {area: ../examples/planning/stadium.yaml, algorithm: lkhd, drones: 3, drone: 1}
  - id: 2
    mission: coverage
    params: {area: ../examples/planning/stadium.yaml, algorithm: lkhd, drones: 3, drone: 2}
  - id: 3
    mission: coverage
    params: {area: ../examples/planning/stadium.yaml, algorithm: lkhd, drones: 3, drone: 3}
