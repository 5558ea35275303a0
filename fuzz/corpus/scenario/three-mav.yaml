# The UB-ANC paper's first experiment: three networked MAVs fly "take off, loiter and land" one after the other.
# MAV 1 starts at once; while it loiters it messages MAV 2 once a second; MAV 2 starts when it first hears
# MAV 1, and so on. Homes are 9 m apart (north).
name: three-mav
description: Paper's three-MAV takeoff-loiter-land relay over the range network model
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
    north_m: 0
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, notify: 2}
  - id: 2
    north_m: 9
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, wait_for_message: true, notify: 3}
  - id: 3
    north_m: 18
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, wait_for_message: true, notify: 0}   # the last MAV tells no one
