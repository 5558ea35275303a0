# The node-to-node link measurement (scenarios/node-to-node.yaml) over IEEE 802.15.4 instead of 802.11b:
# ns-3's lr-wpan (2.4 GHz O-QPSK, 250 kb/s, channel 11, 0 dBm) with ns-3's default log-distance loss
# (n = 3, 46.68 dB at 1 m). The 7-byte probes are unicast MAC data frames with ACK and 3 retries (no IP on
# 802.15.4 here). The stops are 7 m apart (5 ... 138 m) because the link lasts longer than 802.11b's:
# measured, all probes arrive to 103 m (-107 dBm), 69 % at 117 m, 11 % at 124 m, none at 138 m.
# scripts/node-to-node runs it after the 802.11b sweep when ns-3 is built.
name: node-to-node-802154
description: Node-to-node link test over 802.15.4 (ns-3 lr-wpan)
seed: 1
duration_s: 30000
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network:
  model: ns3
  radio: 802.15.4
  channel: 11
  tx_power_dbm: 0
  propagation: log-distance
vehicles:
  - id: 1
    mission: link-receiver
    params: {altitude_m: 5}
  - id: 2
    east_m: 5
    mission: link-sender
    params: {altitude_m: 5, packets_per_stop: 1000, rate_hz: 1, packet_bytes: 7, stops: 20, step_east_m: 7, peer: 1}
