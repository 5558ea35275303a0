# The whole-run benchmark (`skyweave bench`, README "Benchmarks"): a grid of MAVs 6 m apart, each flying the
# paper's takeoff-loiter-land mission (10 m up, 5 m east, 60 s loiter messaging the next MAV once a second, land)
# over the range model, with telemetry at 10 Hz and every output written (tlogs included).
# `skyweave bench` sets the count (and a square grid's columns) with --set vehicles.0.count=N.
name: bench-swarm
description: Benchmark swarm, N MAVs on a 6 m grid flying takeoff-loiter-land with messages to the next MAV
seed: 1
duration_s: 400          # upper bound; the run ends when every mission is done and every MAV disarmed
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    count: 10
    columns: 4
    spacing_north_m: 6
    spacing_east_m: 6
    mission: takeoff-loiter-land
    params: {altitude_m: 10, east_m: 5, loiter_s: 60}   # notify: the next MAV id (the mission's default)
