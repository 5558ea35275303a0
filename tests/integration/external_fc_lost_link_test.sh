#!/usr/bin/env bash
# A lost link to an external flight controller: the flight-controller process (a paced `skyweave run` of vehicle 2) is
# killed mid-flight and started again on the same port. The emulated run must log the loss in events.csv, go on,
# reconnect, and take the vehicle's telemetry from the new controller.
# Usage: external_fc_lost_link_test.sh SKYWEAVE_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1
SRC=$2
WORK=$(mktemp -d)
source "$SRC/tests/integration/external_fc_lib.sh"
trap cleanup EXIT

write_fc_scenario 300
start_fc "$WORK/fc1"
cat >"$WORK/mission.yaml" <<YAML
name: external-fc-lost
duration_s: 14
stop_when_done: false        # the run must outlive whatever the mission makes of the outage
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
vehicles:
  - id: 2
    north_m: 9
    fc: {connect: tcp:127.0.0.1:$FC_PORT}
    mission: takeoff-loiter-land
    params: {altitude_m: 3, east_m: 0, loiter_s: 60, notify: 0}
YAML
"$BIN" run "$WORK/mission.yaml" --no-gcs --quiet --out "$WORK/run" >"$WORK/run.log" 2>&1 &
RUN_PID=$!
PIDS+=("$RUN_PID")
sleep 5                        # airborne by now (take-off at about 2.5 s)
kill -9 "$FC_PID"
wait "$FC_PID" 2>/dev/null || true
sleep 2
start_fc "$WORK/fc2"           # same port (FC_BASE is kept)
status=0
wait "$RUN_PID" || status=$?
[[ $status == 0 ]] || fail "the run exited $status: $(cat "$WORK/run.log")"

E=$WORK/run/events.csv
links=$(awk -F, '$2 == 2 && $3 == "FC_LINK" { print $4 }' "$E" | sed 's/:.*//' | tr '\n' ' ')
[[ "$links" == "connected to tcp lost connected to tcp " ]] || fail "FC_LINK events '$links': $(cat "$E")"
lost_s=$(awk -F, '$2 == 2 && $3 == "FC_LINK" && $4 ~ /^lost/ { print $1; exit }' "$E")
back_s=$(awk -F, '$2 == 2 && $3 == "FC_LINK" { n++; if (n == 3) { print $1; exit } }' "$E")
awk -v l="$lost_s" 'BEGIN { exit !(l > 3 && l < 8) }' || fail "loss logged at $lost_s s, the kill was at about 5 s"
grep -q ",2,TAKEOFF," "$E" || fail "MAV 2 never took off before the outage: $(cat "$E")"
# telemetry resumed from the new controller: rows after the reconnection, and the run reached its end
awk -F, -v b="$back_s" 'NR > 1 && $1 > b + 1 { n++ } END { exit !(n >= 10) }' "$WORK/run/telemetry.csv" ||
  fail "no telemetry after the reconnection at $back_s s"
grep -q '"sim_time_s": 14' "$WORK/run/summary.json" || fail "the run did not reach its duration: $(cat "$WORK/run/summary.json")"
grep -q "MAV 2 flight controller lost" "$WORK/run.log" || fail "the loss was not reported on stderr: $(cat "$WORK/run.log")"
echo "ok: lost at $lost_s s, reconnected at $back_s s"
