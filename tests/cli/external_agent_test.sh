#!/usr/bin/env bash
# An external agent (examples/external-agent/ncu_agent.py, plain python3) takes part in a paced run through MAV 2's
# NCU port: its packet starts MAV 1's mission, MAV 1's messages reach it, packets.csv and events.csv show both ways;
# and ncu_port is refused with --speed max. Usage: external_agent_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
port=$((21000 + $$ % 20000))
run_pid=""
cleanup() {
  [ -n "$run_pid" ] && kill "$run_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}

out=$("$bin" run "$src/scenarios/external-agent.yaml" --out "$tmp/max" 2>&1)
[ $? -eq 2 ] || fail "--speed max with ncu_port: want exit 2, got: $out"
grep -qE "external-agent.yaml:[0-9]+: field 'vehicles.1.ncu_port': MAV 2's NCU is open.*--speed 1" <<<"$out" || fail "message: $out"

"$bin" run "$src/scenarios/external-agent.yaml" --speed 1 --no-gcs --no-tlog --quiet --out "$tmp/run" \
  --set vehicles.1.ncu_port=$port > "$tmp/run.log" 2>&1 &
run_pid=$!
python3 "$src/examples/external-agent/ncu_agent.py" --id 2 --port $port --to 1 --expect "hello from MAV 1" --count 3 \
  --timeout 60 > "$tmp/agent.log" 2>&1 || fail "the agent did not get MAV 1's messages: $(cat "$tmp/agent.log") / $(cat "$tmp/run.log")"
wait "$run_pid" || fail "skyweave run failed: $(cat "$tmp/run.log")"
run_pid=""
grep -q "got packet .* from MAV 1 .*: hello from MAV 1" "$tmp/agent.log" || fail "agent log: $(cat "$tmp/agent.log")"
grep -q "^[0-9.]*,1,mission_start,message from MAV 2$" "$tmp/run/events.csv" || fail "MAV 1 did not start on MAV 2's packet"
grep -q "^[0-9.]*,1,MISSION_END,completed$" "$tmp/run/events.csv" || fail "MAV 1's mission did not complete"
# both directions through the simulated network: 2 -> 1 (from the agent) and 1 -> 2 (to it), delivered
awk -F, '$2 == 2 && $3 == 1 && $7 == 1 { a++ } $2 == 1 && $3 == 2 && $7 == 1 { b++ } END { exit !(a >= 1 && b >= 3) }' \
  "$tmp/run/packets.csv" || fail "packets.csv lacks delivered 2->1 / 1->2 rows"
grep -q "NCU port MAV 2: udp:127.0.0.1:$port: sent in [1-9]" "$tmp/run.log" || fail "no counters: $(cat "$tmp/run.log")"
echo "external agent took part: $(grep -c 'got packet' "$tmp/agent.log") packets received"
