# The two-MAV takeoff-loiter-land flown entirely in the emulator: the reference the companion-computer run
# (agent_netns_test.sh: two `skyweave agent`s over a veth pair) is compared with. Same missions, parameters and homes
# as there; MAV 1 messages MAV 2 while it loiters, MAV 2 starts when it first hears it.
name: agent-two-mav-emulated
seed: 1
duration_s: 120
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - id: 1
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 2, loiter_s: 4, notify: 2}
  - id: 2
    north_m: 9
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 2, loiter_s: 4, wait_for_message: true, notify: 0}
