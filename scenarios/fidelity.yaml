# MAV 1 of the paper's three-MAV mission alone: take off to 5 m, fly 5 m east, hold 20 s, LAND. scripts/fidelity
# flies it and measures every segment against ArduCopter 4.7.0-dev SITL flying the same mission (docs/fidelity.md);
# telemetry at 50 Hz so each crossing is timed to 20 ms or better (interpolated between samples).
name: fidelity
description: Single-MAV take-off, 5 m step east, hold and LAND, measured against ArduCopter SITL
seed: 1
duration_s: 120          # upper bound; the run ends when the mission is done and the MAV disarmed
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 50
network:
  model: range
  range_m: 100
vehicles:
  - id: 1
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, notify: 0}
