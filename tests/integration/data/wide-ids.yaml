# 300 MAVs, ids 1..300 (issue 12, item 3): MAVs above 255 repeat lower MAVs' 8-bit MAVLink system ids on their
# private agent <-> flight-controller links while every output names them by their own id. Short flights, so the
# test stays fast: climb 3 m, 2 m east, loiter 1 s messaging the next MAV, land.
name: wide-ids
seed: 1
duration_s: 60
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network: {model: range, range_m: 30}
vehicles:
  - count: 300
    id: 1
    columns: 20
    spacing_north_m: 6
    spacing_east_m: 6
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 2, loiter_s: 1}
