# The coverage mission on a 3 x 4 grid with one obstacle (coverage-3x4.yaml): MAV 1 flies the LKH-D plan, MAV 2
# the boustrophedon plan, each at 5 m/s, from the top-right cell and back. tests/integration/coverage_test.cpp.
name: coverage-small
seed: 1
duration_s: 400
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - id: 1
    mission: coverage
    params: {area: coverage-3x4.yaml, algorithm: lkhd}
  - id: 2
    mission: coverage
    params: {area: coverage-3x4.yaml, algorithm: boustrophedon}
