# The UB-ANC paper's node-to-node link measurement (Figure 10). MAV 1 hovers at 5 m and receives; MAV 2
# hovers at 20 stops 5 m apart (5 m ... 100 m from MAV 1) and sends 1000 probes of 7 bytes at 1 packet/s
# from each. Run it for every DSSS rate and both radio models with scripts/node-to-node, which also writes
# link.csv (rate, stop, distance, mean RSS, sent, received) and plots.
#
# Radio: ns-3.37's default 802.11b set-up (log-distance n = 3, 46.68 dB at 1 m, 16.02 dBm) with a -10 dB
# receive gain as in UB-ANC and the preamble-detection gate off, so that reception is decided by the
# DSSS error model alone (Pei & Henderson) and all four rates fade out within the 100 m sweep.
name: node-to-node
description: Paper's node-to-node link test (success vs distance and RSS per DSSS rate)
seed: 1
duration_s: 30000
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network:
  model: wifi            # or ns3 (--set network.model=ns3)
  rate: 1                # DSSS Mb/s: 1, 2, 5.5, 11
  propagation: log-distance
  rx_gain_db: -10
  preamble_detection: false
vehicles:
  - id: 1
    mission: link-receiver
    params: {altitude_m: 5}
  - id: 2
    east_m: 5
    mission: link-sender
    params: {altitude_m: 5, packets_per_stop: 1000, rate_hz: 1, packet_bytes: 7, stops: 20, step_east_m: 5, peer: 1}
