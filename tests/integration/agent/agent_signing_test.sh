#!/usr/bin/env bash
# `skyweave agent --signing-key` beside a flight controller that requires MAVLink 2 signing (a paced `skyweave run`
# with --signing-key; ArduPilot with a key loaded behaves the same): the agent that has the key flies its mission
# to the end; one without a key is heard but obeyed by nobody (the vehicle never arms, and the flight controller
# says it drops unsigned frames); one with another key drops the vehicle's frames and says so in events.csv.
# Usage: agent_signing_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
here="$src/tests/integration/agent"
. "$here/agent_test_lib.sh"

tmp=$(mktemp -d)
pids=()
failures=0
cleanup() {
  stop_all "${pids[@]}"
  if [ "$failures" -eq 0 ]; then rm -rf "$tmp"; else echo "logs kept in $tmp"; fi
}
trap cleanup EXIT

base=$(port_base)
key=$(printf %s 'skyweave agent signing test' | sha256sum | cut -c1-64)
wrong=$(printf %s 'not the key' | sha256sum | cut -c1-64)
mission=(--mission takeoff-loiter-land --param altitude_m=3 --param east_m=2 --param loiter_s=1 --param notify=0)

"$bin" run "$here/two-mav-fcs.yaml" --speed 1 --gcs-tcp-port "$base" --signing-key "$key" --out "$tmp/fcs" --quiet \
  --no-tlog >"$tmp/fcs.log" 2>&1 &
pids+=($!)
wait_for_line "MAVLink 2 signing required on tcp" "$tmp/fcs.log" 20 || fail_now "the flight controllers did not start: $(cat "$tmp/fcs.log")"

# MAV 1: the agent with the key flies the whole mission
"$bin" agent "${mission[@]}" --id 1 --fc "tcp:127.0.0.1:$base" --net "udp:127.0.0.1:$((base + 3))" \
  --signing-key "$key" --log "$tmp/signed" >"$tmp/signed.log" 2>&1 &
signed=$!
pids+=($signed)
# MAV 2: first without a key, then with the wrong one
"$bin" agent "${mission[@]}" --id 2 --fc "tcp:127.0.0.1:$((base + 10))" --net "udp:127.0.0.1:$((base + 4))" \
  --log "$tmp/unsigned" >"$tmp/unsigned.log" 2>&1 &
unsigned=$!
pids+=($unsigned)
wait_for_line "MAV 2 TCP client: dropping MAVLink frames that are not signed" "$tmp/fcs.log" 20 ||
  fail "the flight controller of MAV 2 does not say it drops the unsigned agent's frames"
sleep 5
stop_all "$unsigned"
grep -q ',ARM,' "$tmp/unsigned/events.csv" && fail "MAV 2 armed for an agent without the key"
grep -q ',fc_heartbeat,' "$tmp/unsigned/events.csv" || fail "the unsigned agent should still hear its vehicle"

"$bin" agent "${mission[@]}" --id 2 --fc "tcp:127.0.0.1:$((base + 10))" --net "udp:127.0.0.1:$((base + 5))" \
  --signing-key "$wrong" --log "$tmp/wrong" >"$tmp/wrong.log" 2>&1 &
wrong_pid=$!
pids+=($wrong_pid)
wait_for_line ',fc_signing_drops,' "$tmp/wrong/events.csv" 20 ||
  fail "the agent with another key does not say it drops the vehicle's frames"
stop_all "$wrong_pid"
grep -q ',ARM,' "$tmp/wrong/events.csv" && fail "MAV 2 armed for an agent with another key"

wait_for_exit "$signed" 90 || fail_now "the signed agent did not finish within 90 s: $(tail -5 "$tmp/signed/events.csv")"
[ "$waited_rc" = 0 ] || fail "the signed agent exited $waited_rc: $(cat "$tmp/signed.log")"
expect_in_file '"all_missions_finished": true' "$tmp/signed/summary.json" "the signed mission did not finish"
for kind in ARM TAKEOFF LAND DISARM; do
  grep -q ",$kind," "$tmp/signed/events.csv" || fail "the signed flight has no $kind event"
done
python3 - "$tmp/signed/summary.json" <<'PY' || fail "summary.json signing counters"
import json, sys
s = json.load(open(sys.argv[1]))["fc_link"]["signing"]
assert s["signed_sent"] > 20 and s["accepted"] > 100, s
PY

[ "$failures" -eq 0 ] || exit 1
echo "PASS: only the agent with the flight controller's key commands it"
