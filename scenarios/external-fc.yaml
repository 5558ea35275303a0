# The three-MAV relay with MAV 2's flight controller outside skyweave: ArduPilot SITL, PX4 SITL, real hardware on a
# serial port, or another skyweave's ground-station port (see README "External flight controllers"). MAVs 1 and 3
# keep the built-in controller. A run with an external controller is paced to real time (--speed 1 is implied).
#
#   ArduPilot SITL for MAV 2 (system id 2, home at MAV 2's start), listening on TCP 5760 (SERIAL0):
#     echo "SYSID_THISMAV 2" > sysid2.parm
#     sim_vehicle.py -v ArduCopter --no-mavproxy -I0 --custom-location=43.00083601,-78.776023,180,0 \
#       --add-param-file=sysid2.parm
#   then:  build/bin/skyweave run scenarios/external-fc.yaml --gcs-tcp-port 5800
#   (--gcs-tcp-port moves the built-in MAVs' ground-station ports off 5760, where SITL listens.)
#   Or another skyweave as the controller: a scenario with one vehicle `id: 2, north_m: 9` and no mission, run with
#   --speed 1 --gcs-tcp-port 5750 (MAV 2 listens on 5760); tests/integration/external_fc_test.sh does exactly this.
name: external-fc
description: three-MAV relay, MAV 2 flown by an external flight controller over MAVLink
seed: 1
duration_s: 600          # real seconds too: the run is paced
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
network:
  model: range
  range_m: 100
  latency_ms: 1.0
vehicles:
  - id: 1
    north_m: 0
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, notify: 2}
  - id: 2
    north_m: 9               # where the network model puts it until its controller reports a position
    # tcp:HOST:PORT (client, reconnects), udp:HOST:PORT, udpin:ADDR:PORT or serial:DEVICE:BAUD (8N1).
    # The controller's system id must be the vehicle id (ArduPilot: SYSID_THISMAV 2).
    fc: {connect: tcp:127.0.0.1:5760}
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, wait_for_message: true, notify: 3}
  - id: 3
    north_m: 18
    fc: builtin              # the default
    mission: takeoff-loiter-land
    params: {altitude_m: 5, east_m: 5, loiter_s: 20, wait_for_message: true, notify: 0}
