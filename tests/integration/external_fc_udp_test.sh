#!/usr/bin/env bash
# An external flight controller over UDP: the emulated run listens (`fc: {connect: udpin:127.0.0.1:PORT}`) and the
# flight-controller run (a paced `skyweave run` of vehicle 2, no mission) sends its ground-station UDP link there
# (`--gcs udp:127.0.0.1:PORT`, answered where the replies come from). The one-MAV mission must complete.
# Usage: external_fc_udp_test.sh SKYWEAVE_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1
SRC=$2
WORK=$(mktemp -d)
source "$SRC/tests/integration/external_fc_lib.sh"
trap cleanup EXIT

write_fc_scenario 120
port=$((40000 + RANDOM % 20000))
cat >"$WORK/mission.yaml" <<YAML
name: external-fc-udp
duration_s: 60
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
vehicles:
  - id: 2
    north_m: 9
    fc: {connect: "udpin:127.0.0.1:$port"}
    mission: takeoff-loiter-land
    params: {altitude_m: 2, east_m: 0, loiter_s: 1, notify: 0}
YAML
"$BIN" run "$WORK/mission.yaml" --quiet --out "$WORK/run" >"$WORK/run.log" 2>&1 &
RUN_PID=$!
PIDS+=("$RUN_PID")
sleep 0.5                      # bound before the controller starts sending
"$BIN" run "$WORK/fc.yaml" --speed 1 --gcs-tcp-port 0 --gcs "udp:127.0.0.1:$port" --quiet --no-tlog --out "$WORK/fc" \
  >"$WORK/fc.log" 2>&1 &
PIDS+=("$!")
status=0
wait "$RUN_PID" || status=$?
[[ $status == 0 ]] || fail "the run exited $status: $(cat "$WORK/run.log")"
E=$WORK/run/events.csv
grep -q ",2,FC_LINK,connected to udpin:127.0.0.1:$port" "$E" || fail "no FC_LINK connected event: $(cat "$E")"
got=$(flight_events "$E" 2 | tr '\n' ' ')
[[ "$got" == "ARM TAKEOFF LAND DISARM MISSION_END " ]] || fail "flight events '$got': $(cat "$E")"
grep -q '"outcome": "completed"' "$WORK/run/summary.json" || fail "mission not completed: $(cat "$WORK/run/summary.json")"
echo "ok: one-MAV mission over udpin:127.0.0.1:$port"
