#!/usr/bin/env bash
# `skyweave plan coverage`: the files it writes (missions that read back through `skyweave`'s own readers are
# checked by the mission component; here: present, well-formed, one per drone, metrics consistent) and bad input
# (exit 2, a message naming the option or the file, line and field, nothing written).
# Usage: plan_cli_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect() {  # expect STATUS PATTERN CMD...
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    fail "$* -> exit $rc (want $want), output: $out (want /$pattern/)"
  fi
}

# the stadium case with each algorithm: every free cell covered, LKH-D cheapest
for a in dls lkhd boustrophedon; do
  expect 0 "112/112" "$bin" plan coverage --area "$src/examples/planning/stadium.yaml" --algorithm "$a" --out "$tmp/$a"
  for f in drone-1.waypoints drone-1.plan metrics.json metrics.csv; do
    [ -s "$tmp/$a/$f" ] || fail "$a: $f missing"
  done
  head -1 "$tmp/$a/drone-1.waypoints" | grep -q "^QGC WPL 110" || fail "$a: .waypoints header"
  # take-off first, land last, every waypoint at 5 m
  awk -F'\t' 'NR==3 && $4!=22 {exit 1} NR>3 && $4==16 && $11!=5 {exit 1}' "$tmp/$a/drone-1.waypoints" ||
    fail "$a: take-off or altitude wrong"
  tail -1 "$tmp/$a/drone-1.waypoints" | awk -F'\t' '$4!=21 {exit 1}' || fail "$a: last item is not NAV_LAND"
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['mission']['items'][0]['command']==22" \
    "$tmp/$a/drone-1.plan" || fail "$a: .plan does not start with NAV_TAKEOFF"
done
energy() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['drones'][0]['energy_j'])" "$1"; }
python3 -c "import sys; d,l,b=map(float,sys.argv[1:]); sys.exit(0 if l <= 0.8*d and l < b else 1)" \
  "$(energy "$tmp/dls/metrics.json")" "$(energy "$tmp/lkhd/metrics.json")" "$(energy "$tmp/boustrophedon/metrics.json")" ||
  fail "LKH-D is not at least 20 % below DLS and below boustrophedon"

# same seed, same files
"$bin" plan coverage --area "$src/examples/planning/stadium.yaml" --seed 7 --out "$tmp/s1" >/dev/null
"$bin" plan coverage --area "$src/examples/planning/stadium.yaml" --seed 7 --out "$tmp/s2" >/dev/null
cmp -s "$tmp/s1/drone-1.plan" "$tmp/s2/drone-1.plan" || fail "same seed gave different plans"

# polygon form, two drones: one mission per drone, the shares cover every free cell once
expect 0 "^2 " "$bin" plan coverage --area "$src/examples/planning/field-polygon.yaml" --drones 2 --no-return \
  --algorithm boustrophedon --out "$tmp/poly"
[ -s "$tmp/poly/drone-2.plan" ] && [ ! -e "$tmp/poly/drone-3.plan" ] || fail "polygon: not exactly two drones"
[ "$(grep -c '^[12],' "$tmp/poly/metrics.csv")" = 2 ] || fail "polygon: metrics.csv rows"

# grid from flags
expect 0 "15/15" "$bin" plan coverage --rows 4 --cols 4 --obstacle 1,1 --start 3,3 --out "$tmp/flags"

# bad input: exit 2, the option or file:line:field named, no output folder
expect 2 "--algorithm: unknown algorithm 'lkh'" "$bin" plan coverage --rows 3 --cols 3 --algorithm lkh --out "$tmp/b1"
expect 2 "--start: 9,9 is outside the grid" "$bin" plan coverage --rows 3 --cols 3 --start 9,9 --out "$tmp/b2"
expect 2 "--start: 'x' is not ROW,COL" "$bin" plan coverage --rows 3 --cols 3 --start x --out "$tmp/b3"
expect 2 "--start: row 1 col 1 is an obstacle" "$bin" plan coverage --rows 3 --cols 3 --obstacle 1,1 --start 1,1 --out "$tmp/b4"
expect 2 "--rows: must be 1..2000" "$bin" plan coverage --out "$tmp/b5"
expect 2 "--drones: must be 1..8" "$bin" plan coverage --rows 3 --cols 3 --drones 9 --out "$tmp/b6"
expect 2 "cannot be reached" "$bin" plan coverage --rows 3 --cols 3 --obstacle 0,1 --obstacle 1,1 --obstacle 1,0 --start 2,2 --out "$tmp/b7"
printf 'grid: {rows: 3, colz: 4}\n' > "$tmp/typo.yaml"
expect 2 "typo.yaml:1: field 'grid.colz': unknown field" "$bin" plan coverage --area "$tmp/typo.yaml" --out "$tmp/b8"
printf 'grid:\n  rows: 3\n  cols: 4\n  obstacles: [[1, 9]]\n' > "$tmp/outside.yaml"
expect 2 "outside.yaml:4: field 'grid.obstacles.0': cell outside" "$bin" plan coverage --area "$tmp/outside.yaml" --out "$tmp/b9"
printf 'polygon: {vertices: [[43, -78], [43.001, -78]]}\n' > "$tmp/poly2.yaml"
expect 2 "poly2.yaml:1: field 'polygon.vertices'" "$bin" plan coverage --area "$tmp/poly2.yaml" --out "$tmp/b10"
expect 2 "cannot open area file|area file" "$bin" plan coverage --area "$tmp/missing.yaml" --out "$tmp/b11"
for k in 1 2 3 4 5 6 7 8 9 10 11; do [ ! -e "$tmp/b$k" ] || fail "bad input $k created its output folder"; done

[ "$failures" -eq 0 ] && echo "plan CLI: all checks passed"
exit $((failures > 0))
