#!/usr/bin/env bash
# Hostile clients on every kind of port a run listens on, while a mission flies (issue 11, "Faults during a run"):
# garbage (random bytes and truncated MAVLink frames), floods of tens of MiB, a never-reading client with every
# stream at 1 ms, and a storm of 200 connections, on the ground-station TCP ports, the shared ground-station UDP
# link, an external agent's NCU port (`ncu_port`) and a network bridge's UDP port (`net: bridge`). The flown
# mission's outputs (events.csv, telemetry.csv, packets.csv, traffic.csv, every tlog, summary.json without its
# wall-clock fields) must be byte-identical to the undisturbed run with the same seed.
# Usage: hostile_ports_test.sh SKYWEAVE_BIN SOURCE_DIR
bin=$1
src=$2
. "$(dirname "$0")/faults_lib.sh"

base=$(free_tcp_base 5) || { echo "no free TCP ports in this test's range (faults_lib.sh)"; exit 1; }
ncu=$(free_udp_port)
bridge=$(free_udp_port)
bridge_peer=$(free_udp_port)
gcs_udp=$(free_udp_port)
# the three-MAV relay, shortened, and two MAVs on the ground that only listen: MAV 4 with an external agent's NCU
# port, MAV 5 bridged over UDP (to a peer nobody runs)
cat >"$tmp/hostile.yaml" <<YAML
name: hostile
seed: 7
duration_s: 200
network: {model: range, range_m: 100, latency_ms: 1.0}
vehicles:
  - {id: 1, mission: takeoff-loiter-land, params: {altitude_m: 4, east_m: 3, loiter_s: 4, notify: 2}}
  - {id: 2, north_m: 9, mission: takeoff-loiter-land, params: {altitude_m: 4, east_m: 3, loiter_s: 4, wait_for_message: true, notify: 3}}
  - {id: 3, north_m: 18, mission: takeoff-loiter-land, params: {altitude_m: 4, east_m: 3, loiter_s: 4, wait_for_message: true, notify: 0}}
  - {id: 4, north_m: 27, ncu_port: $ncu}
  - {id: 5, north_m: 36, net: {bridge: "udp:127.0.0.1:$bridge", peer: "127.0.0.1:$bridge_peer"}}
YAML
# paced at 2x (about 21 s a run): at 4x a machine at load 12 started the attackers and the listening client only after
# the run had ended (connection refused)
speed=2
start_run() {  # OUT: a paced run with every port open
  "$bin" run "$tmp/hostile.yaml" --speed $speed --gcs-tcp-port "$base" --gcs "udp:127.0.0.1:$gcs_udp" --quiet \
    --out "$1" >"$1.log" 2>&1 &
  run=$!
  pids+=("$run")
  wait_listening "$base" || fail "the run never listened on $base"
}

SECONDS=0
start_run "$tmp/calm"
wait "$run" || fail "the undisturbed run failed ($(cat "$tmp/calm.log"))"
calm_s=$SECONDS

"$hostile" udp-peer "$gcs_udp" --seconds 20 >"$tmp/udp-peer" &
peer=$!
start_run "$tmp/hostile"
wait "$peer"
read -r _ gcs_udp_port <"$tmp/udp-peer"  # the run's end of the shared UDP link
attackers=()
attack() {
  "$hostile" "$@" >>"$tmp/attack.log" 2>&1 &
  attackers+=($!)
}
attack slow 127.0.0.1 "$base" --seconds 30 --target 1
attack garbage tcp 127.0.0.1 $((base + 10)) --bytes $((1 << 20)) --seed 2
attack flood tcp 127.0.0.1 $((base + 10)) --mb 20 --seed 3
attack storm 127.0.0.1 $((base + 20)) --count 200
attack flood tcp 127.0.0.1 $((base + 30)) --mb 30 --seed 4
attack slow 127.0.0.1 $((base + 40)) --seconds 30 --target 5
attack garbage udp 127.0.0.1 "${gcs_udp_port:-1}" --bytes $((1 << 20)) --seed 5
attack flood udp 127.0.0.1 "${gcs_udp_port:-1}" --mb 20 --seed 6
attack garbage udp 127.0.0.1 "$ncu" --bytes $((1 << 20)) --seed 7
attack flood udp 127.0.0.1 "$ncu" --mb 20 --seed 8
attack garbage udp 127.0.0.1 "$bridge" --bytes $((1 << 20)) --seed 9
attack flood udp 127.0.0.1 "$bridge" --mb 20 --seed 10
"$hostile" listen 127.0.0.1 $((base + 20)) --seconds 3 >"$tmp/listen-3"  # a well-behaved client amid the storm
SECONDS=0
wait "$run"
rc=$?
hostile_s=$SECONDS
for p in "${attackers[@]}"; do kill "$p" 2>/dev/null; done
[ "$rc" -eq 0 ] || fail "the attacked run exited $rc ($(cat "$tmp/hostile.log"))"
python3 - "$tmp" <<'PY'
import json, sys
for run in ("calm", "hostile"):
    s = json.load(open(f"{sys.argv[1]}/{run}/summary.json"))
    print(f"{run} run: {s['sim_time_s']:.1f} s simulated in {s['wall_time_s']:.1f} s wall ({s['speed_x_real_time']:.2f}x real time)")
PY
grep -E "malformed|not reading|disconnected" "$tmp/hostile.log" | sed 's/^/  run said: /'
# alive amid the storm (its rate is measured in never_reading_client_test.sh: twelve attackers on a 2-core machine
# take CPU the paced run then lacks, so here it is only checked that telemetry flows)
python3 -c "import json,sys; j = json.load(open('$tmp/listen-3')); print('  a well-behaved client on MAV 3 amid the attack:', j.get('33', 0), 'GLOBAL_POSITION_INT in', j['seconds'], 's'); sys.exit(0 if j.get('33', 0) >= 5 and j['open'] else 1)" ||
  fail "the well-behaved client on MAV 3 got no telemetry during the attack: $(cat "$tmp/listen-3")"
grep -q "malformed" "$tmp/hostile.log" || fail "the run did not count the malformed datagrams"
same_outputs "$tmp/calm" "$tmp/hostile" || fail "the attacked run's outputs differ from the undisturbed run's"
python3 - "$tmp/hostile/summary.json" <<'PY' || fail "the attacked mission did not complete"
import json, sys
s = json.load(open(sys.argv[1]))
sys.exit(0 if s["all_missions_finished"] and not s["interrupted"] else 1)
PY
[ "$failures" -eq 0 ] || exit 1
echo "garbage, floods, never-reading clients and a connection storm on every port: outputs byte-identical"
