# The leader-follower mission with progressive emulation of the network, as in the UB-ANC paper's
# "Extensibility" experiment (MAV 1 and MAV 2 over two USRP radios, the others in simulation): MAV 1 and MAV 2
# exchange their packets over real UDP sockets (here two sockets on 127.0.0.1 pointing at each other; put a real
# network or radios between two machines' addresses instead) while MAVs 3-5 use the simulated network. MAV 2
# still reaches MAV 3 through the simulation. A bridged run is paced to real time: skyweave run --speed 1.
# packets.csv gets a last column `via`: bridge for the packets that travelled over UDP, sim for the others.
name: leader-follower-bridge
description: Leader-follower with MAV 1 <-> MAV 2 over a real UDP bridge, MAVs 3-5 simulated
seed: 1
duration_s: 400
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    mission: leader-follower
    params: {leader: 0, altitude_m: 10, route: "0,0;0,60;-40,60;-40,0;0,0", speed_m_s: 2, turn_radius_m: 10,
             hold_s: 10}
    net: {bridge: "udp:127.0.0.1:14601", peer: "127.0.0.1:14602"}   # MAV 1's NCU socket and where MAV 2's is
  - id: 2
    east_m: -10
    mission: leader-follower
    params: {altitude_m: 10, gap_m: 10}
    net: {bridge: "udp:127.0.0.1:14602", peer: "127.0.0.1:14601"}
  - count: 3             # MAVs 3..5: simulated network only
    id: 3
    east_m: -20
    spacing_north_m: 0
    spacing_east_m: -10
    mission: leader-follower
    params: {altitude_m: 10, gap_m: 10}
follow:
  pairs: [[2, 1], [3, 2], [4, 3], [5, 4]]
  steady: {mav: 1, from_event: route_start, to_event: route_end, settle_s: 5}
  gap_m: 10
