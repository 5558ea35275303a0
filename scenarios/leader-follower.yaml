# The UB-ANC paper's leader-follower mission ("Drone emulation evaluation", "Extensibility"): five MAVs in a
# line, 10 m apart. MAV 1 flies a 60 m x 40 m rectangle with rounded corners at 2 m/s; MAV i+1 follows 10 m
# behind MAV i, knowing where MAV i is only from the position beacons MAV i broadcasts (5 per second) over the
# simulated network. When MAV 1 has flown its route it lands, and the landing runs down the chain.
# summary.json's "follow" section says how well each follower kept its 10 m in steady flight.
name: leader-follower
description: Paper's five-MAV leader-follower mission over the range network model
seed: 1
duration_s: 400          # upper bound; the run ends when every mission is done and every MAV disarmed
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range           # the paper's default; 802.11b: --set "network={model: wifi}"
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1                # the route leader: leader 0 flies `route` (corners NORTH,EAST from its start)
    mission: leader-follower
    params: {leader: 0, altitude_m: 10, route: "0,0;0,60;-40,60;-40,0;0,0", speed_m_s: 2, turn_radius_m: 10,
             hold_s: 10}
  - count: 4             # MAVs 2..5, each 10 m west of the one before; each follows the MAV before it (id - 1)
    id: 2
    east_m: -10
    spacing_north_m: 0
    spacing_east_m: -10
    mission: leader-follower
    params: {altitude_m: 10, gap_m: 10}
follow:                  # summary.json "follow": distance of each follower to its leader (ground truth)
  pairs: [[2, 1], [3, 2], [4, 3], [5, 4]]
  steady: {mav: 1, from_event: route_start, to_event: route_end, settle_s: 5}   # MAV 1 on its route
  gap_m: 10
