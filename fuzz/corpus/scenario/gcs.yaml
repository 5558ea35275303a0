# Ground-station scenario: three MAVs wait on the ground, disarmed, with no mission and no time limit, for a
# ground station (QGroundControl, MAVProxy, MAVSDK, pymavlink) or a script to fly them. Needs a paced run:
#   build/bin/skyweave run scenarios/gcs.yaml --speed 1
# MAV i listens on TCP 127.0.0.1:5760 + 10*(i-1) (5760, 5770, 5780); --gcs udp:127.0.0.1:14550 adds QGC's UDP port.
# Homes are 9 m apart (north), as in the paper's three-MAV experiment. Stop with Ctrl-C.
name: gcs
description: Three MAVs on the ground, no mission, no time limit, flown from a ground station
seed: 1
duration_s: none
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - count: 3             # MAVs 1, 2, 3 (MAVLink system ids 1..3), homes 0, 9 and 18 m north of home
    id: 1
    north_m: 0
    spacing_north_m: 9
