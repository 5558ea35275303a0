#!/usr/bin/env bash
# A mission that throws mid-flight affects only its MAV (issue 11, item 5): tests/integration/mission-throws.yaml
# flies three MAVs, MAV 2's plug-in mission throws from on_tick at 12 s. Checks: exit status 3 and the MAV named on
# stderr; events.csv logs the error with MAV 2's id; MAV 2's flight controller applies the lost-companion failsafe
# (LAND, and RTL with --set companion_failsafe.action=rtl) within the 5 s timeout and disarms; summary.json names
# MAV 2 in failed_mavs; MAVs 1 and 3 have the same events, telemetry and outcomes as in the run where nothing threw.
# Usage: mission_throws_test.sh SKYWEAVE_BIN PLUGIN_SO SOURCE_DIR
set -u
bin=$1 plugin=$2 src=$3
scenario="$src/tests/integration/mission-throws.yaml"
tmp=$(mktemp -d)
failures=0
trap 'if [ "$failures" -eq 0 ]; then rm -rf "$tmp"; else echo "outputs kept in $tmp"; fi' EXIT
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

run() {  # run NAME [ARGS...]: flies the scenario into $tmp/NAME, status in $tmp/NAME.rc
  local name=$1; shift
  "$bin" run "$scenario" --missions "$plugin" --quiet --no-tlog --out "$tmp/$name" "$@" >"$tmp/$name.log" 2>&1
  echo $? >"$tmp/$name.rc"
}
run ref --set vehicles.1.params.throw_at_s=-1
run land
run rtl --set companion_failsafe.action=rtl

[ "$(cat "$tmp/ref.rc")" = 0 ] || fail "the run where nothing throws exited $(cat "$tmp/ref.rc"): $(cat "$tmp/ref.log")"
first() { awk -F, -v mav="$2" -v ev="$3" -v d="${4-}" '$2 == mav && $3 == ev && (d == "" || $4 == d) { print $1; exit }' "$1"; }
within() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x != "" && x >= lo && x <= hi) }'; }

for case in land rtl; do
  out="$tmp/$case" ev="$tmp/$case/events.csv"
  mode=$([ "$case" = land ] && echo LAND || echo RTL)
  rc=$(cat "$tmp/$case.rc")
  [ "$rc" = 3 ] || fail "$case: exit status $rc, expected 3 (the run completed, a MAV's mission failed): $(cat "$tmp/$case.log")"
  grep -q "MAV 2: mission failed" "$tmp/$case.log" || fail "$case: stderr does not name MAV 2"
  err=$(awk -F, '$2 == 2 && $3 == "mission_error"' "$ev")
  case "$err" in
    12.0*",2,mission_error,on_tick threw: hover-then-throw: deliberate failure at 12.000000 s") ;;
    *) fail "$case: events.csv has no mission_error line for MAV 2 at 12 s (got '$err')" ;;
  esac
  stopped=$(first "$ev" 2 COMPANION_STOPPED)
  failsafe=$(first "$ev" 2 FAILSAFE COMPANION)
  switched=$(first "$ev" 2 MODE "$mode")
  disarm=$(first "$ev" 2 DISARM)
  within "$stopped" 12.0 12.1 || fail "$case: companion stopped at '$stopped', not at the throw (12 s)"
  # the last HEARTBEAT went out up to 1 s before the throw; the failsafe fires 5 s after it
  within "$failsafe" 16.0 17.1 || fail "$case: FAILSAFE,COMPANION at '$failsafe', expected 16..17.1 s"
  within "$switched" "$failsafe" "$failsafe" || fail "$case: MODE $mode at '$switched', not with the failsafe at $failsafe"
  within "$disarm" "${failsafe:-0}" "$(awk -v f="${failsafe:-0}" 'BEGIN { print f + 30 }')" ||
    fail "$case: MAV 2 disarmed at '$disarm', not within 30 s of the failsafe at $failsafe"
  echo "$case: MAV 2 threw at 12.0 s, companion failsafe at $failsafe s ($mode), disarmed at $disarm s"

  # MAVs 1 and 3: every row as in the run where nothing threw; telemetry goes on (parked, disarmed) while the run
  # waits for MAV 2 to come down, which RTL (climb to RTL_ALT first) makes longer than the reference run
  for f in events.csv packets.csv; do
    diff <(awk -F, '$2 != 2' "$tmp/ref/$f") <(awk -F, '$2 != 2' "$out/$f") >/dev/null ||
      fail "$case: $f rows of MAVs 1 and 3 differ from the run where nothing threw"
  done
  ref_rows=$(awk -F, '$2 != 2' "$tmp/ref/telemetry.csv" | wc -l)
  diff <(awk -F, '$2 != 2' "$tmp/ref/telemetry.csv") <(awk -F, '$2 != 2' "$out/telemetry.csv" | head -n "$ref_rows") >/dev/null ||
    fail "$case: telemetry.csv rows of MAVs 1 and 3 differ from the run where nothing threw"
  extra=$(awk -F, '$2 != 2' "$out/telemetry.csv" | tail -n +"$((ref_rows + 1))" | awk -F, '$14 != 0 || $6 > 0.05' | wc -l)
  [ "$extra" -eq 0 ] || fail "$case: MAVs 1 and 3 have $extra rows armed or airborne after the reference run ended"
  python3 - "$tmp/ref/summary.json" "$out/summary.json" <<'PY' || fail "$case: summary.json check failed"
import json, sys
ref, got = (json.load(open(p)) for p in sys.argv[1:])
assert got["failed_mavs"] == [2], got.get("failed_mavs")
assert "failed_mavs" not in ref, "the run where nothing threw lists failed MAVs"
mavs = {m["id"]: m for m in got["mavs"]}
assert mavs[2]["outcome"].startswith("failed: on_tick threw: "), mavs[2]["outcome"]
# energy_j goes on counting the avionics' draw (4 W) on the ground while the longer run lasts; all else is identical
idle_s = got["sim_time_s"] - ref["sim_time_s"]
for m in ref["mavs"]:
    if m["id"] != 2:
        g, r = dict(mavs[m["id"]]), dict(m)
        got_j, ref_j = g.pop("energy_j"), r.pop("energy_j")
        assert m["outcome"] == "completed" and g == r, (m, mavs[m["id"]])
        assert ref_j <= got_j <= ref_j + 5.0 * max(idle_s, 0.0), (ref_j, got_j, idle_s)
assert got["sim_time_s"] < 200, "the run should end once every MAV is done and disarmed"
PY
done

[ "$failures" -eq 0 ] || exit 1
echo "PASS: one MAV's mission threw; it failed safe, the others flew as if nothing happened, exit status 3"
