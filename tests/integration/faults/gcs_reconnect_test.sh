#!/usr/bin/env bash
# Ground stations that vanish mid-flight and come back (issue 11, "Faults during a run"). Three MAVs, each flown
# by its own ground station (HEARTBEAT as SYSID_MYGCS 255 at 1 Hz, GUIDED, arm, take off to 5 m); then MAV 1's
# ground station is killed (kill -9), MAV 2's closes its connection, MAV 3's is killed too. MAVs 1 and 2 have
# FS_GCS_ENABLE 1, MAV 3 has 0. As ArduCopter does (ArduCopter/events.cpp failsafe_gcs_check/failsafe_gcs_on_event,
# FS_GCS_ENABLE and FS_GCS_TIMEOUT in ArduCopter/Parameters.cpp): once a ground station's heartbeat has been seen and
# then missed for FS_GCS_TIMEOUT (5 s), an armed vehicle with FS_GCS_ENABLE 1 switches to RTL; with 0 nothing
# happens. skyweave keeps running; reconnected ground stations get telemetry again and the failsafe clears.
# Usage: gcs_reconnect_test.sh SKYWEAVE_BIN SOURCE_DIR
bin=$1
src=$2
. "$(dirname "$0")/faults_lib.sh"

speed=2
base=$(free_tcp_base 3) || { echo "no free TCP ports in this test's range (faults_lib.sh)"; exit 1; }
cat >"$tmp/gcs3.yaml" <<'YAML'
name: gcs3
seed: 1
duration_s: none
vehicles:
  - {id: 1, autopilot: {FS_GCS_ENABLE: 1}}
  - {id: 2, north_m: 9, autopilot: {FS_GCS_ENABLE: 1}}
  - {id: 3, north_m: 18, autopilot: {FS_GCS_ENABLE: 0}}
YAML
"$bin" run "$tmp/gcs3.yaml" --speed $speed --gcs-tcp-port "$base" --quiet --out "$tmp/run" >"$tmp/run.log" 2>&1 &
run=$!
pids+=("$run")
wait_listening "$base" || { fail "the run never listened"; exit 1; }
t_start=$(date +%s.%N)
sim_now() { python3 -c "print(round(($(date +%s.%N) - $t_start) * $speed, 2))"; }  # simulated time, roughly

"$hostile" gcs 127.0.0.1 "$base" --fly --target 1 --seconds 60 >"$tmp/gcs-1" 2>&1 &
g1=$!
"$hostile" gcs 127.0.0.1 $((base + 10)) --fly --target 2 --seconds 14 >"$tmp/gcs-2" 2>&1 &  # closes after 14 s
g2=$!
"$hostile" gcs 127.0.0.1 $((base + 20)) --fly --target 3 --seconds 60 >"$tmp/gcs-3" 2>&1 &
g3=$!
pids+=("$g1" "$g2" "$g3")
# all three are ready once they have flown; MAV 2's client closes 14 s later, the others are killed then
for f in 1 2 3; do
  for _ in $(seq 100); do grep -q ready "$tmp/gcs-$f" && break; sleep 0.2; done
done
wait "$g2"
kill -9 "$g1" "$g3"
t_gone=$(sim_now)
echo "ground stations gone at t~$t_gone s (simulated)"
sleep $(python3 -c "print(8 / $speed)")  # 8 s simulated: beyond FS_GCS_TIMEOUT
for m in 1 2 3; do
  "$hostile" gcs 127.0.0.1 $((base + 10 * (m - 1))) --seconds 3 >"$tmp/again-$m" &
done
wait $(jobs -p | grep -v "^$run$") 2>/dev/null
kill -0 "$run" 2>/dev/null || fail "skyweave stopped while its ground stations came and went ($(cat "$tmp/run.log"))"
kill -INT "$run"
wait "$run"
echo "run: exit $?"

python3 - "$tmp" "$t_gone" <<'PY' || fail "failsafe or reconnection (above)"
import csv, json, sys
tmp, t_gone = sys.argv[1], float(sys.argv[2])
ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond
events = list(csv.DictReader(open(f"{tmp}/run/events.csv")))
for m in (1, 2, 3):
    mine = [(float(e["time_s"]), e["event"], e["detail"]) for e in events if e["mav"] == str(m)]
    print(f"MAV {m}:", ", ".join(f"{t:.1f} {e} {d}" for t, e, d in mine))
    check(any(e == "TAKEOFF" for _, e, _ in mine), f"MAV {m} took off from its ground station's commands")
    rtl = [t for t, e, d in mine if e == "MODE" and d == "RTL"]
    if m in (1, 2):
        check(len(rtl) == 1 and t_gone + 3.0 <= rtl[0] <= t_gone + 8.5,
              f"MAV {m} (FS_GCS_ENABLE 1): RTL {rtl} once, about FS_GCS_TIMEOUT 5 s after its ground station went (t~{t_gone})")
        modes = [d for _, e, d in mine if e == "MODE"]
        check(modes[-1:] == ["RTL"], f"MAV {m} stays in RTL when the failsafe clears (ArduCopter does not switch back)")
    else:
        check(not rtl and not any(e == "LAND" for _, e, _ in mine), f"MAV 3 (FS_GCS_ENABLE 0) flies on in GUIDED: {rtl}")
for m in (1, 2, 3):
    j = json.loads(open(f"{tmp}/again-{m}").read().splitlines()[-1])
    check(j.get("33", 0) >= 10 and j["open"], f"MAV {m}: the reconnected ground station gets telemetry "
          f"({j.get('33', 0)} GLOBAL_POSITION_INT in {j['seconds']} s)")
    if m in (1, 2):
        check("GCS Failsafe Cleared" in j["texts"], f"MAV {m}: its heartbeats clear the failsafe: {j['texts']}")
s = json.load(open(f"{tmp}/run/summary.json"))
check(s["interrupted"] and s["signal"] == "SIGINT", "the run ran on until SIGINT")
sys.exit(0 if ok else 1)
PY
[ "$failures" -eq 0 ] || exit 1
echo "ground stations vanished (kill -9, close) and came back: skyweave ran on, the GCS failsafe acted as ArduCopter's"
