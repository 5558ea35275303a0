# The flight controllers of the companion-computer test: the same two vehicles as two-mav-emulated.yaml, with no
# mission, paced to real time; each `skyweave agent` reaches its vehicle over the ground-station TCP port
# (MAV 1 on 5760, MAV 2 on 5770 unless --gcs-tcp-port moves them).
name: agent-two-mav-fcs
seed: 1
duration_s: none
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - id: 1
  - id: 2
    north_m: 9
