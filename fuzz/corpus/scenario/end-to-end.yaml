# The UB-ANC paper's end-to-end experiment (Table 5, Figures 11, 13, 14). Seven MAVs take off from a
# column of homes 9 m apart, fly to stations on a line 40 m apart (so MAV 1 reaches MAV 7 only through
# relays), and circle 20 times at 5 m/s on 10 m circles (adjacent circles turn opposite ways, so link
# distances swing between 20 and 60 m). MAV 1 sends 64-byte UDP datagrams to MAV 7 while it circles.
# Run the four cases (1 and 100 packets/s, OLSR and AODV) with scripts/end-to-end, which also writes the
# tables and plots. Needs the ns-3 backend (routing).
#
# Radio: UB-ANC's ns-3 set-up (1 Mb/s, Friis at ns-3's default 5.15 GHz, RxGain -10 dB). With ns-3.37's
# -82 dBm preamble gate that reaches ~117 m: MAV k always hears k+1 and k+2 (20-100 m), sometimes k+3
# (100-140 m), and MAV 1 never hears MAV 7 (>= 220 m). ns-3's default log-distance loss at 11 Mb/s reaches
# only ~51.5 m, so all six 20-60 m links had to be up at once and 2-9 % of the packets arrived.
# Everything else is ns-3.37's default, as in the paper, including ARP's 100 s dead-neighbour timeout that
# black-holes AODV at 100 packets/s in some seeds; docs/end-to-end.md compares it with
# --ns3 ns3::ArpCache::DeadTimeout=1s.
name: end-to-end
description: Paper's seven-MAV relay chain over ns-3 with OLSR or AODV
seed: 1
duration_s: 900
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network:
  model: ns3
  rate: 1                # DSSS Mb/s
  propagation: friis
  rx_gain_db: -10
  routing: olsr          # olsr | aodv | dsdv | none
  pcap: false
vehicles:
  - id: 1
    north_m: 0
    mission: relay-circle
    params: {station_north_m: 0, station_east_m: 0, radius_m: 10, speed_m_s: 5, laps: 20, direction: cw, send_to: 7, rate_hz: 1, packet_bytes: 64}
  - id: 2
    north_m: 9
    mission: relay-circle
    params: {station_north_m: -9, station_east_m: 40, radius_m: 10, speed_m_s: 5, laps: 20, direction: ccw}
  - id: 3
    north_m: 18
    mission: relay-circle
    params: {station_north_m: -18, station_east_m: 80, radius_m: 10, speed_m_s: 5, laps: 20, direction: cw}
  - id: 4
    north_m: 27
    mission: relay-circle
    params: {station_north_m: -27, station_east_m: 120, radius_m: 10, speed_m_s: 5, laps: 20, direction: ccw}
  - id: 5
    north_m: 36
    mission: relay-circle
    params: {station_north_m: -36, station_east_m: 160, radius_m: 10, speed_m_s: 5, laps: 20, direction: cw}
  - id: 6
    north_m: 45
    mission: relay-circle
    params: {station_north_m: -45, station_east_m: 200, radius_m: 10, speed_m_s: 5, laps: 20, direction: ccw}
  - id: 7
    north_m: 54
    mission: relay-circle
    params: {station_north_m: -54, station_east_m: 240, radius_m: 10, speed_m_s: 5, laps: 20, direction: cw}
