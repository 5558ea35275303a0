# An agent written outside skyweave takes part in an emulated run (the NCU side of issue "external agents"):
# MAV 2 has no built-in mission; its NCU is open on UDP 127.0.0.1:14700 in the framing of docs/ncu-protocol.md.
# MAV 1 waits on the ground until it hears from another MAV, then flies takeoff-loiter-land and messages MAV 2
# each second while it loiters. Run it paced and start the external agent beside it:
#   build/bin/skyweave run scenarios/external-agent.yaml --speed 1 &
#   python3 examples/external-agent/ncu_agent.py --id 2 --port 14700 --to 1 --expect hello --count 3
# The agent's "start" packets reach MAV 1 through the simulated network; MAV 1's replies reach the agent.
# MAV 2's flight controller is on tcp:127.0.0.1:5770 for the agent's MAVLink side (pymavlink, MAVSDK).
name: external-agent
description: MAV 2's NCU on a UDP port for an agent outside skyweave; MAV 1 flies when it hears from it
seed: 1
duration_s: 300
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - id: 1
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 3, loiter_s: 5, wait_for_message: true, notify: 2, message: "hello from MAV 1"}
  - id: 2
    north_m: 9
    ncu_port: 14700      # MAV 2's NCU for the external agent (no mission: the agent is outside)
