#!/usr/bin/env bash
# `skyweave run` stopped by SIGINT, SIGTERM and SIGHUP mid-flight (issue: reliability and security, defect 5): the
# exit status is 128 + the signal, summary.json says "interrupted": true with the signal, missions still flying are
# "unfinished", every CSV row is whole and every tlog record too.
# Usage: run_signals_test.sh SKYWEAVE_BIN TLOG_CHECK_BIN SOURCE_DIR
set -u
bin=$1
tlog_check=$2
src=$3
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# a CSV file is whole when every row has as many fields as its header (no field holds a comma in these files)
csv_whole() {
  awk -F, 'NR == 1 { n = NF; next } NF != n { bad = 1 } END { exit bad }' "$1"
}

for sig in INT TERM HUP; do
  out=$tmp/run-$sig
  "$bin" run "$src/scenarios/three-mav.yaml" --speed 2 --no-gcs --quiet --out "$out" >"$tmp/$sig.log" 2>&1 &
  pid=$!
  pids+=("$pid")
  sleep 3  # ~6 s of flight: MAV 1 is climbing or flying east
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
  [ "$rc" -eq "$want" ] || fail "SIG$sig: exit $rc, want $want ($(cat "$tmp/$sig.log"))"
  python3 - "$out/summary.json" "SIG$sig" <<'PY' || fail "SIG$sig: summary.json does not say it was interrupted"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["interrupted"] is True and j["signal"] == sys.argv[2], (j["interrupted"], j["signal"])
assert j["all_missions_finished"] is False
assert any(m["outcome"] == "unfinished" for m in j["mavs"]), [m["outcome"] for m in j["mavs"]]
PY
  for f in events.csv telemetry.csv packets.csv; do
    csv_whole "$out/$f" || fail "SIG$sig: $f has a partial row"
  done
  for t in "$out"/mav-*.tlog; do
    r=$("$tlog_check" "$t") || fail "SIG$sig: $t cannot be read"
    read -r _ records _ skipped _ invalid _ <<<"$r"
    [ "${records:-0}" -gt 100 ] && [ "${skipped:-1}" = 0 ] && [ "${invalid:-1}" = 0 ] || fail "SIG$sig: $t: $r"
  done
done

# a signal that arrives while a large swarm is being set up (the run folder exists, the Simulation is being built)
# stops the run at its first step: before the handlers were installed this early, a shell's background job (which
# starts with SIGINT ignored) lost it and flew the whole run, and a terminal's Ctrl-C left header-only files
out=$tmp/run-setup
"$bin" run "$src/scenarios/bench-swarm.yaml" --set vehicles.0.count=1000 --set vehicles.0.columns=32 --quiet \
  --out "$out" >"$tmp/setup.log" 2>&1 &
pid=$!
pids+=("$pid")
for _ in $(seq 2000); do [ -d "$out" ] && break; sleep 0.005; done
kill -s INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT during set-up: exit $rc, want 130 ($(cat "$tmp/setup.log"))"
grep -q '"interrupted": true' "$out/summary.json" 2>/dev/null || fail "SIGINT during set-up: summary.json missing or not interrupted"
for f in events.csv telemetry.csv packets.csv; do
  csv_whole "$out/$f" || fail "SIGINT during set-up: $f has a partial row"
done

# a run that ends by itself says so
"$bin" run "$src/scenarios/three-mav.yaml" --no-tlog --quiet --out "$tmp/done" >/dev/null 2>&1 || fail "an uninterrupted run failed"
grep -q '"interrupted": false' "$tmp/done/summary.json" && grep -q '"signal": null' "$tmp/done/summary.json" ||
  fail "an uninterrupted run's summary.json lacks interrupted: false / signal: null"

[ "$failures" -eq 0 ] || exit 1
echo "SIGINT, SIGTERM and SIGHUP each ended the run with whole files and an interrupted summary"
