#!/usr/bin/env bash
# The never-reading ground station (issue 11, "How we will know"): while the three-MAV mission flies paced to real
# time, a client on MAV 1's ground-station port asks for every stream at 1 ms with a 1 KiB receive buffer and never
# reads; beside it an endless TCP flood hits MAV 3's port and an endless UDP flood the shared UDP link. MAV 2's and
# MAV 3's ground-station links must keep their telemetry rates (measured before and during), the mission's outputs
# must match an undisturbed run row for row, and SIGINT must end the run within 2 s.
# Usage: never_reading_client_test.sh SKYWEAVE_BIN SOURCE_DIR
bin=$1
src=$2
. "$(dirname "$0")/faults_lib.sh"

base=$(free_tcp_base 3) || { echo "no free TCP ports in this test's range (faults_lib.sh)"; exit 1; }
uport=$(free_udp_port)
"$hostile" udp-peer "$uport" --seconds 15 >"$tmp/udp-peer" &
peer_pid=$!
"$bin" run "$src/scenarios/three-mav.yaml" --speed 1 --gcs-tcp-port "$base" --gcs "udp:127.0.0.1:$uport" --quiet \
  --out "$tmp/run" >"$tmp/run.log" 2>&1 &
run=$!
pids+=("$run")
wait_listening "$base" || { fail "the run never listened on $base"; exit 1; }
wait "$peer_pid"
read -r _ udp_port <"$tmp/udp-peer"

# 1. undisturbed rates on MAV 2 and MAV 3 (5 s)
"$hostile" listen 127.0.0.1 $((base + 10)) --seconds 5 >"$tmp/before-2" &
"$hostile" listen 127.0.0.1 $((base + 20)) --seconds 5 >"$tmp/before-3"
wait $!
# 2. the frozen client and the floods, then the same measurement for 16 s (the issue saw the freeze after ~15 s;
#    here it came after 9.7 s, from the floods: each tick read until the socket was empty)
"$hostile" slow 127.0.0.1 "$base" --seconds 60 --target 1 >"$tmp/slow" &
pids+=($!)
"$hostile" flood tcp 127.0.0.1 $((base + 20)) --mb 100000 &
pids+=($!)
"$hostile" flood udp 127.0.0.1 "${udp_port:-1}" --mb 100000 &
pids+=($!)
"$hostile" listen 127.0.0.1 $((base + 10)) --seconds 16 >"$tmp/during-2" &
"$hostile" listen 127.0.0.1 $((base + 20)) --seconds 16 >"$tmp/during-3"
wait $!
sleep 0.2
# 3. Ctrl-C with the frozen client and the floods still at it
t0=$(date +%s.%N)
kill -INT "$run"
wait "$run"
rc=$?
t1=$(date +%s.%N)
stop_s=$(python3 -c "print(round($t1 - $t0, 3))")
echo "SIGINT to exit: $stop_s s (exit $rc)"
[ "$rc" -eq 130 ] || fail "exit $rc after SIGINT, want 130 ($(cat "$tmp/run.log"))"
python3 -c "import sys; sys.exit(0 if $stop_s <= 2.0 else 1)" || fail "SIGINT took $stop_s s to end the run (limit 2 s)"

python3 - "$tmp" <<'PY' || fail "telemetry rates or simulated time (above)"
import json, sys
tmp = sys.argv[1]
ok = True
for mav in (2, 3):
    rates, counts = {}, {}
    for phase in ("before", "during"):
        j = json.loads(open(f"{tmp}/{phase}-{mav}").read())
        counts[phase] = j
        rates[phase] = {m: j.get(str(m), 0) / j["seconds"] for m in (0, 30, 33)}
        rates[phase]["open"] = j["open"]
    print(f"MAV {mav}: HEARTBEAT {rates['before'][0]:.2f} -> {rates['during'][0]:.2f} Hz, ATTITUDE "
          f"{rates['before'][30]:.2f} -> {rates['during'][30]:.2f} Hz, GLOBAL_POSITION_INT {rates['before'][33]:.2f} -> "
          f"{rates['during'][33]:.2f} Hz (before -> during the frozen client)")
    for m, want in ((0, 1.0), (30, 10.0), (33, 10.0)):
        for phase in ("before", "during"):
            expected = want * counts[phase]["seconds"]  # frames; a window may catch one more or less at its edges
            got = counts[phase].get(str(m), 0)
            # HEARTBEAT: also sent at once on a mode or arming change, so at least its rate
            if got < expected - max(1.5, 0.1 * expected) or (m != 0 and got > expected + max(1.5, 0.1 * expected)):
                print(f"FAIL MAV {mav} message {m} at {rates[phase][m]:.2f} Hz {phase}, want {want} Hz +-10 %")
                ok = False
    ok = ok and rates["during"]["open"]
s = json.load(open(f"{tmp}/run/summary.json"))
print(f"simulated {s['sim_time_s']:.1f} s in {s['wall_time_s']:.1f} s wall; interrupted {s['interrupted']} {s['signal']}")
if not (s["interrupted"] and s["signal"] == "SIGINT" and s["sim_time_s"] > 0.95 * s["wall_time_s"]):
    print("FAIL simulated time fell behind the wall clock or the summary is not interrupted"); ok = False
sys.exit(0 if ok else 1)
PY
grep -q "MAV 1 TCP client is not reading fast enough" "$tmp/run.log" || fail "the frozen client's drops were not reported"

# the mission's outputs: row for row those of an undisturbed unpaced run, up to where the interrupted one stopped
"$bin" run "$src/scenarios/three-mav.yaml" --quiet --no-tlog --out "$tmp/ref" >/dev/null 2>&1 || fail "reference run"
python3 - "$tmp/run" "$tmp/ref" <<'PY' || fail "the disturbed run's outputs differ from the undisturbed run's"
import json, sys
run, ref = sys.argv[1:]
stop = json.load(open(f"{run}/summary.json"))["sim_time_s"] - 1.0
for f in ("events.csv", "telemetry.csv"):
    a = [l for l in open(f"{run}/{f}") if l[0].isalpha() or float(l.split(",")[0]) < stop]
    b = [l for l in open(f"{ref}/{f}") if l[0].isalpha() or float(l.split(",")[0]) < stop]
    print(f"{f}: {len(a)} rows up to t={stop:.1f} s, {'identical' if a == b else 'DIFFERENT'}")
    if a != b:
        sys.exit(1)
PY
[ "$failures" -eq 0 ] || exit 1
echo "a never-reading client on MAV 1 and floods beside it: other links kept their rates, outputs unchanged, SIGINT in ${stop_s} s"
