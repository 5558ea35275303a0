# One MAV flies a QGroundControl mission file in AUTO, as a ground station would start it on ArduCopter: the
# agent uploads scenarios/missions/square.plan (take off to 10 m, a 40 m square north-east of home, land),
# switches to GUIDED, arms and sends MISSION_START, logs each MISSION_ITEM_REACHED, and is done when the
# vehicle has landed and disarmed. missions/square.waypoints is the same mission as a QGC WPL 110 file.
# `file` is relative to this scenario; `start: auto` would upload and wait for a ground station to switch to AUTO.
# Watch it in QGroundControl: build/bin/skyweave run scenarios/fly-mission.yaml --speed 1 (TCP 127.0.0.1:5760).
name: fly-mission
description: One MAV flies square.plan (QGroundControl plan file) in AUTO
seed: 1
duration_s: 300          # upper bound; the run ends when the mission is done and the MAV disarmed
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
loop_rate_hz: 400
telemetry_rate_hz: 10
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    north_m: 0
    mission: fly-mission
    params: {file: missions/square.plan, start: now}
