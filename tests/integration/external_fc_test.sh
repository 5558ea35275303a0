#!/usr/bin/env bash
# Issue 10's acceptance for external flight controllers: one `skyweave run` (paced, vehicle 2 alone, no mission) is the
# flight controller of MAV 2 in a second `skyweave run` of the three-MAV scenario (MAVs 1 and 3 built in), reached over
# its ground-station TCP port. The three-MAV mission must complete as it does with three built-in controllers: the same
# outcomes, the same flight events per MAV, and the relay order (each MAV starts after the one before it).
# Usage: external_fc_test.sh SKYWEAVE_BINARY SOURCE_DIR
set -euo pipefail
BIN=$1
SRC=$2
WORK=$(mktemp -d)
source "$SRC/tests/integration/external_fc_lib.sh"
trap cleanup EXIT

# the shipped missions shortened (2 m up, 1 m east, 3 s loiter) so that the paced run takes about half a minute
SHORT=()
for i in 0 1 2; do
  SHORT+=(--set "vehicles.$i.params.altitude_m=2" --set "vehicles.$i.params.east_m=1" --set "vehicles.$i.params.loiter_s=3")
done

"$BIN" run "$SRC/scenarios/three-mav.yaml" "${SHORT[@]}" --quiet --no-tlog --out "$WORK/reference" >/dev/null 2>&1 ||
  fail "the all-built-in reference run failed"

write_fc_scenario 300
start_fc "$WORK/fc"
status=0
timeout 120 "$BIN" run "$SRC/scenarios/three-mav.yaml" "${SHORT[@]}" --set "vehicles.1.fc.connect=tcp:127.0.0.1:$FC_PORT" \
  --no-gcs --quiet --out "$WORK/mixed" >"$WORK/mixed.log" 2>&1 || status=$?
[[ $status == 0 ]] || fail "the mixed run exited $status: $(cat "$WORK/mixed.log")"
grep -q "speed 1)" "$WORK/mixed.log" || fail "the mixed run was not paced to real time: $(cat "$WORK/mixed.log")"

E=$WORK/mixed/events.csv
R=$WORK/reference/events.csv
grep -q "^[0-9.]*,2,FC_LINK,connected to tcp:127.0.0.1:$FC_PORT" "$E" || fail "no FC_LINK connected event for MAV 2: $(cat "$E")"
grep -q '"all_missions_finished": true' "$WORK/mixed/summary.json" || fail "missions not all finished: $(cat "$WORK/mixed/summary.json")"
outcomes() { grep '"outcome"' "$1" | tr -d ' ,'; }
[[ "$(outcomes "$WORK/mixed/summary.json")" == "$(outcomes "$WORK/reference/summary.json")" ]] ||
  fail "outcomes differ: $(outcomes "$WORK/mixed/summary.json") vs $(outcomes "$WORK/reference/summary.json")"
for m in 1 2 3; do
  got=$(flight_events "$E" $m | tr '\n' ' ')
  want=$(flight_events "$R" $m | tr '\n' ' ')
  [[ "$got" == "$want" ]] || fail "MAV $m flight events '$got', expected '$want'"
  [[ "$got" == "ARM TAKEOFF LAND DISARM MISSION_END " ]] || fail "MAV $m flight events '$got'"
done
# the relay: MAV 2 arms after MAV 1 took off, MAV 3 after MAV 2; missions end in id order
after() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 > b + 0) }'; }
after "$(event_time "$E" 2 ARM)" "$(event_time "$E" 1 TAKEOFF)" || fail "MAV 2 armed before MAV 1 flew"
after "$(event_time "$E" 3 ARM)" "$(event_time "$E" 2 TAKEOFF)" || fail "MAV 3 armed before MAV 2 flew"
after "$(event_time "$E" 2 MISSION_END)" "$(event_time "$E" 1 MISSION_END)" || fail "MAV 2 finished before MAV 1"
after "$(event_time "$E" 3 MISSION_END)" "$(event_time "$E" 2 MISSION_END)" || fail "MAV 3 finished before MAV 2"
# MAV 2's position came from its controller's telemetry: it climbed in telemetry.csv (rel_alt_m is column 6)
awk -F, '$2 == 2 && $6 > 1.5 { found = 1 } END { exit !found }' "$WORK/mixed/telemetry.csv" ||
  fail "MAV 2 never rose above 1.5 m in telemetry.csv"
# the flight-controller run flew it: its own events.csv has MAV 2's take-off
grep -q ",2,TAKEOFF," "$WORK/fc/events.csv" 2>/dev/null || {
  kill "$FC_PID"; wait "$FC_PID" || true
  grep -q ",2,TAKEOFF," "$WORK/fc/events.csv" || fail "the flight-controller run logged no take-off"
}
echo "ok: three-MAV mission with MAV 2 on an external flight controller (tcp:127.0.0.1:$FC_PORT)"
