#!/usr/bin/env bash
# `skyweave sweep` (issue 12, item 4): 2 values x 3 seeds of the three-MAV scenario locally and through a real GNU
# parallel over the emitted command list give the same sweep.csv (wall-time columns excepted) and byte-identical
# run folders; bad input is exit 2 with nothing created; SIGINT stops the running run, starts no other and leaves a
# whole sweep.csv. Usage: sweep_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
# shellcheck source=sweep_lib.sh
. "$(dirname "$0")/sweep_lib.sh"
tmp=$TMP
scenario=$src/scenarios/three-mav.yaml
axis=vehicles.0.params.loiter_s=5,10

# --- locally, two at once
"$bin" sweep "$scenario" --set "$axis" --seeds 1..3 --jobs 2 --out "$tmp/local" >"$tmp/local.log" 2>&1 ||
  fail "local sweep: exit $? ($(cat "$tmp/local.log"))"
grep -q $'\r' "$tmp/local.log" && fail "a progress line was printed although stderr is not a terminal"
python3 - "$tmp/local/sweep.csv" <<'PY' || fail "local sweep.csv is not 6 finished runs of 2 values x 3 seeds"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert len(rows) == 6, len(rows)
assert [r["vehicles.0.params.loiter_s"] for r in rows] == ["5"] * 3 + ["10"] * 3
assert [r["seed"] for r in rows] == ["1", "2", "3"] * 2
assert all(r["outcome"] == "finished" and r["exit_status"] == "0" for r in rows), [r["outcome"] for r in rows]
assert all(r["summary.seed"] == r["seed"] for r in rows)  # each run got its seed
assert all(r["mavs.3.outcome"] == "completed" for r in rows)
assert all(float(r["wall_s"]) > 0 for r in rows)
# the swept value reached the run: MAV 1 loiters 5 or 10 s
for r in rows:
    start, end = float(r["mavs.1.events.loiter_start"]), float(r["mavs.1.events.loiter_end"])
    assert abs((end - start) - float(r["vehicles.0.params.loiter_s"])) < 0.5, (start, end)
PY

# --- the emitted GNU parallel list, then --merge
if command -v parallel >/dev/null; then
  "$bin" sweep "$scenario" --set "$axis" --seeds 1..3 --out "$tmp/par" --emit parallel >"$tmp/emit.log" 2>&1 ||
    fail "--emit parallel: exit $? ($(cat "$tmp/emit.log"))"
  [ "$(wc -l <"$tmp/par/parallel.txt")" -eq 6 ] || fail "parallel.txt does not have 6 commands"
  [ -e "$tmp/par/sweep.csv" ] && fail "--emit ran the sweep"
  parallel --will-cite --jobs 2 <"$tmp/par/parallel.txt" >"$tmp/parallel.log" 2>&1 ||
    fail "GNU parallel: exit $? ($(cat "$tmp/parallel.log"))"
  "$bin" sweep --merge "$tmp/par" >"$tmp/merge.log" 2>&1 || fail "--merge: exit $? ($(cat "$tmp/merge.log"))"
  if ! diff <(without_wall_time "$tmp/local/sweep.csv") <(without_wall_time "$tmp/par/sweep.csv") >"$tmp/diff"; then
    fail "sweep.csv through GNU parallel differs from the local one: $(head -c 2000 "$tmp/diff")"
  fi
  for f in events.csv telemetry.csv packets.csv mav-2.tlog; do
    cmp -s "$tmp/local/runs/004-vehicles.0.params.loiter_s=10-seed2/$f" \
      "$tmp/par/runs/004-vehicles.0.params.loiter_s=10-seed2/$f" || fail "$f differs between the local and the parallel run"
  done
else
  fail "GNU parallel is not installed (scripts/install-test-deps installs Debian's parallel)"
fi

# --- bad input: exit 2, a message, nothing created
expect_refused() {
  local pattern=$1
  shift
  local out rc
  out=$("$bin" sweep "$@" --out "$tmp/bad" 2>&1)
  rc=$?
  [ "$rc" -eq 2 ] && grep -qE -- "$pattern" <<<"$out" || fail "sweep $* -> exit $rc, '$out' (want 2, /$pattern/)"
  [ -e "$tmp/bad" ] && { fail "sweep $* left $tmp/bad behind"; rm -rf "$tmp/bad"; }
}
expect_refused "run 000-bogus=1-seed1 \(--set bogus=1\): .*field 'bogus': unknown field" "$scenario" --set bogus=1,2
expect_refused "--set network.range_m=: empty value list" "$scenario" --set network.range_m=
expect_refused "--set network.range_m=50,,80: empty value" "$scenario" --set network.range_m=50,,80
expect_refused "--seeds 3..1: the range is empty" "$scenario" --set "$axis" --seeds 3..1
expect_refused "--seeds x: expected N or A..B" "$scenario" --set "$axis" --seeds x
expect_refused "--jobs: expected the number of runs at once, 1..1024, got '0'" "$scenario" --set "$axis" --jobs 0
# every combination is checked before any run: the second value is bad
expect_refused "run 001-network.range_m=far-seed1 \(--set network.range_m=far\): .*'range_m'" \
  "$scenario" --set network.range_m=50,far
expect_refused "--set network.range_m: given twice" "$scenario" --set network.range_m=50 --set network.range_m=80
expect_refused "cannot open scenario file" "$tmp/missing.yaml" --set "$axis"
mkdir -p "$tmp/full" && touch "$tmp/full/x"
out=$("$bin" sweep "$scenario" --set "$axis" --out "$tmp/full" 2>&1)
[ $? -eq 2 ] && grep -q "exists and is not empty" <<<"$out" || fail "a non-empty --out was taken: $out"
out=$("$bin" sweep --merge "$tmp/full" 2>&1)
[ $? -eq 2 ] && grep -q "no sweep plan here" <<<"$out" || fail "--merge of a folder without a sweep: $out"
out=$("$bin" sweep --task "$tmp/local" 6 2>&1)
[ $? -eq 2 ] && grep -q "expected a run index 0..5" <<<"$out" || fail "--task with an index out of range: $out"

# --- SIGINT: the running run stops with whole files, no other starts, sweep.csv has every row (a run of
# 400,000 simulated seconds: at several thousand times real time it still outlasts the second before the signal)
"$bin" sweep "$scenario" --set vehicles.0.params.loiter_s=300000,300001 --set duration_s=400000 --seeds 1..2 --jobs 1 \
  --no-tlog --out "$tmp/int" >"$tmp/int.log" 2>&1 &
sweep_pid=$!
PIDS+=("$sweep_pid")
for _ in $(seq 50); do  # until the first run has started (at most 5 s)
  [ -e "$tmp/int/runs/000-vehicles.0.params.loiter_s=300000-duration_s=400000-seed1/run.log" ] && break
  sleep 0.1
done
sleep 1
kill -INT "$sweep_pid"
wait "$sweep_pid"
rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT: sweep exit $rc, want 130 ($(cat "$tmp/int.log"))"
python3 - "$tmp/int/sweep.csv" <<'PY' || fail "SIGINT: sweep.csv is not 1 interrupted run and 3 not run"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert [r["outcome"] for r in rows] == ["interrupted", "not_run", "not_run", "not_run"], [r["outcome"] for r in rows]
assert rows[0]["exit_status"] == "130" and rows[0]["interrupted"] == "true" and rows[0]["signal"] == "SIGINT", rows[0]
PY
[ "$(ls "$tmp/int/runs")" = "000-vehicles.0.params.loiter_s=300000-duration_s=400000-seed1" ] ||
  fail "SIGINT: runs were started after the signal: $(ls "$tmp/int/runs")"

[ "$failures" -eq 0 ] || exit 1
echo "sweep: 6 runs locally and through GNU parallel give the same sweep.csv; bad input refused; SIGINT leaves a whole sweep"
