#!/usr/bin/env bash
# Hostile clients on the port a `skyweave agent` listens on (its NCU, `--net udp:ADDR:PORT`) while it flies: 1 MiB
# of garbage, then an endless flood of random datagrams for the whole flight. Two agents fly the same short mission
# side by side on two vehicles of one paced `skyweave run` (their flight controllers); agent 2 is attacked. Agent 2
# must finish its mission (exit 0) with the same mission events in the same order as the undisturbed agent 1, and
# count what it dropped (summary.json ncu.malformed).
# Usage: agent_hostile_ports_test.sh SKYWEAVE_BIN SOURCE_DIR
bin=$1
src=$2
. "$(dirname "$0")/faults_lib.sh"

base=$(free_tcp_base 2) || { echo "no free TCP ports in this test's range (faults_lib.sh)"; exit 1; }
"$bin" run "$src/tests/integration/agent/two-mav-fcs.yaml" --speed 1 --gcs-tcp-port "$base" --quiet --no-tlog \
  --out "$tmp/fcs" >"$tmp/fcs.log" 2>&1 &
pids+=($!)
wait_listening $((base + 10)) || { fail "the flight controllers never listened"; exit 1; }
mission=(--mission takeoff-loiter-land --param altitude_m=3 --param east_m=2 --param loiter_s=4 --param notify=0)
n1=$(free_udp_port)
n2=$(free_udp_port)
"$bin" agent "${mission[@]}" --id 1 --fc "tcp:127.0.0.1:$base" --net "udp:127.0.0.1:$n1" --log "$tmp/agent-1" \
  >"$tmp/agent-1.log" 2>&1 &
a1=$!
"$bin" agent "${mission[@]}" --id 2 --fc "tcp:127.0.0.1:$((base + 10))" --net "udp:127.0.0.1:$n2" --log "$tmp/agent-2" \
  >"$tmp/agent-2.log" 2>&1 &
a2=$!
pids+=("$a1" "$a2")
"$hostile" garbage udp 127.0.0.1 "$n2" --bytes $((1 << 20)) --seed 11
"$hostile" flood udp 127.0.0.1 "$n2" --mb 100000 --seed 12 &
flood=$!
pids+=("$flood")
SECONDS=0
wait "$a1"
rc1=$?
wait "$a2"
rc2=$?
echo "agents done after $SECONDS s of flood (exit $rc1 undisturbed, $rc2 attacked)"
kill "$flood" 2>/dev/null
[ "$rc1" -eq 0 ] || fail "the undisturbed agent exited $rc1 ($(tail -3 "$tmp/agent-1.log"))"
[ "$rc2" -eq 0 ] || fail "the attacked agent exited $rc2 ($(tail -3 "$tmp/agent-2.log"))"
python3 - "$tmp" <<'PY' || fail "the attacked agent's flight differs (above)"
import csv, json, sys
tmp = sys.argv[1]
def mission_events(m):  # the agent's own events and the flight's, in order, without times
    return [e["event"] for e in csv.DictReader(open(f"{tmp}/agent-{m}/events.csv"))
            if not e["event"].startswith(("fc_", "peer_", "ncu"))]
a, b = mission_events(1), mission_events(2)
print("undisturbed:", " ".join(a))
print("attacked:   ", " ".join(b))
n = json.load(open(f"{tmp}/agent-2/summary.json"))["ncu"]
print("attacked agent's NCU:", {k: n[k] for k in ("malformed", "last_malformed") if k in n})
ok = a == b and "MISSION_END" in a and n["malformed"] > 1000
sys.exit(0 if ok else 1)
PY
[ "$failures" -eq 0 ] || exit 1
echo "garbage and an endless flood on an agent's NCU port: it flew its mission as the undisturbed agent did"
