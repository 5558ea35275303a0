#!/usr/bin/env bash
# `skyweave run --threads 2`: the engine's parallel phase (flight controllers stepped on a worker pool) through the
# program itself, so `make tsan` sees the worker threads next to the pacer, a ground-station link and the signal
# handler. Unpaced, two threads give the same bytes as one; paced with a UDP ground-station link, every MAV's
# HEARTBEAT reaches the ground station and SIGINT ends the run promptly with exit 130 and an interrupted summary.
# Usage: threaded_run_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
BIN=$1
src=$2
WORK=$(mktemp -d)
tmp=$WORK
source "$(dirname "$0")/external_fc_lib.sh"  # cleanup (kills PIDS, removes WORK) and fail (exits 1)
trap cleanup EXIT

# 16 MAVs: the engine steps flight controllers on the worker pool only from 16 MAVs on (kParallelMinMavs in
# src/engine/simulation.cpp); fewer would leave --threads 2 on one thread
cat >"$tmp/swarm.yaml" <<'YAML'
name: threads
seed: 3
duration_s: 40
network: {model: range, range_m: 30}
vehicles:
  - count: 16
    spacing_north_m: 6
    spacing_east_m: 6
    columns: 4
    mission: takeoff-loiter-land
    params: {altitude_m: 4, east_m: 3, loiter_s: 5}
YAML

# 1. unpaced: the same output bytes for one and two threads
for n in 1 2; do
  "$BIN" run "$tmp/swarm.yaml" --threads "$n" --quiet --out "$tmp/t$n" >"$tmp/t$n.log" 2>&1 ||
    fail "--threads $n: exit $? ($(cat "$tmp/t$n.log"))"
done
for f in events.csv telemetry.csv packets.csv traffic.csv $(seq -f "mav-%g.tlog" 1 16); do
  [ -s "$tmp/t1/$f" ] || fail "--threads 1 wrote no $f"
  cmp -s "$tmp/t1/$f" "$tmp/t2/$f" || fail "$f differs between --threads 1 and --threads 2"
done

# 2. paced with a UDP ground-station link: a listener on a port the system chose counts HEARTBEATs per system id
python3 - "$tmp/port" "$tmp/heartbeats" <<'PY' &
import socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", 0))
open(sys.argv[1] + ".tmp", "w").write(str(s.getsockname()[1]))
import os; os.rename(sys.argv[1] + ".tmp", sys.argv[1])
s.settimeout(1.0)
seen = {}
deadline = time.monotonic() + 90
while time.monotonic() < deadline and not (len(seen) == 16 and min(seen.values()) >= 3):
    try:
        data = s.recv(65536)
    except socket.timeout:
        continue
    i = 0
    while i + 10 <= len(data):  # MAVLink 2 frames: 0xFD, len, incompat, compat, seq, sysid, compid, msgid (3 bytes)
        if data[i] != 0xFD:
            i += 1
            continue
        length, incompat = data[i + 1], data[i + 2]
        msgid = data[i + 7] | data[i + 8] << 8 | data[i + 9] << 16
        if msgid == 0:
            seen[data[i + 5]] = seen.get(data[i + 5], 0) + 1
        i += 10 + length + 2 + (13 if incompat & 1 else 0)
open(sys.argv[2], "w").write(" ".join(f"{k}:{v}" for k, v in sorted(seen.items())))
sys.exit(0 if sorted(seen) == list(range(1, 17)) else 1)
PY
listener=$!
PIDS+=("$listener")
for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
[ -s "$tmp/port" ] || fail "the UDP listener did not start"

"$BIN" run "$tmp/swarm.yaml" --threads 2 --speed 4 --gcs "udp:127.0.0.1:$(cat "$tmp/port")" \
  --gcs-tcp-port 0 --quiet --out "$tmp/paced" >"$tmp/paced.log" 2>&1 &
run=$!
PIDS+=("$run")
sleep 1
threads=$(ls "/proc/$run/task" 2>/dev/null | wc -l)
[ "$threads" -ge 2 ] || fail "the paced --threads 2 run has $threads thread(s): the worker pool is not running"
wait "$listener" || fail "the ground station did not hear every MAV ($(cat "$tmp/heartbeats" 2>/dev/null))"
kill -0 "$run" 2>/dev/null || fail "the paced run ended before SIGINT ($(cat "$tmp/paced.log"))"
kill -s INT "$run"
start=$(date +%s%N)
wait "$run"
rc=$?
ms=$((($(date +%s%N) - start) / 1000000))
[ "$rc" -eq 130 ] || fail "SIGINT: exit $rc, want 130 ($(cat "$tmp/paced.log"))"
[ "$ms" -le 5000 ] || fail "SIGINT took $ms ms to end the run"
grep -q '"interrupted": true' "$tmp/paced/summary.json" || fail "the paced run's summary.json does not say interrupted"

echo "--threads 2 (16 MAVs): same bytes as one thread; paced on $threads threads, heartbeats $(cat "$tmp/heartbeats"), SIGINT ended it in $ms ms"
