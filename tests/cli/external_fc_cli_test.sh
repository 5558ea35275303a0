#!/usr/bin/env bash
# The command line's rules for external flight controllers (`fc: {connect: ...}`): bad endpoints and unpaced runs are
# refused with exit 2 before any run folder exists; without --speed the run is paced to real time, and a controller
# that never answers does not stop the run. Usage: external_fc_cli_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
scenario=$src/scenarios/external-fc.yaml

# expect STATUS PATTERN CMD...: runs CMD, checks its exit status and that stderr+stdout match PATTERN
expect() {
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: $* -> exit $rc (want $want), output: $out (want /$pattern/)"
    failures=$((failures + 1))
  fi
}
no_folder() {
  if [ -e "$1" ]; then
    echo "FAIL: $1 was created"
    failures=$((failures + 1))
  fi
}

expect 0 "ok \(3 vehicles" "$bin" validate "$scenario"
expect 2 "^skyweave: --speed max: vehicle 2 has an external flight controller \(tcp:127.0.0.1:5760\).*give --speed 1" \
  "$bin" run "$scenario" --speed max --out "$tmp/max"
no_folder "$tmp/max"
expect 2 "^skyweave: --speed 4: vehicle 2 has an external flight controller" "$bin" run "$scenario" --speed 4 --out "$tmp/four"
no_folder "$tmp/four"

sed 's|fc: {connect: tcp:127.0.0.1:5760}|fc: {connect: tcp:127.0.0.1}|' "$scenario" >"$tmp/bad-endpoint.yaml"
grep -q "connect: tcp:127.0.0.1}" "$tmp/bad-endpoint.yaml" || { echo "FAIL: could not build bad-endpoint.yaml"; exit 1; }
expect 2 "bad-endpoint.yaml:[0-9]+: field 'vehicles.1.fc.connect': .*expected tcp:HOST:PORT" "$bin" validate "$tmp/bad-endpoint.yaml"
expect 2 "bad-endpoint.yaml:[0-9]+: field 'vehicles.1.fc.connect': " "$bin" run "$tmp/bad-endpoint.yaml" --out "$tmp/bad"
no_folder "$tmp/bad"
sed 's|fc: {connect: tcp:127.0.0.1:5760}|fc: sitl|' "$scenario" >"$tmp/bad-fc.yaml"
expect 2 "bad-fc.yaml:[0-9]+: field 'vehicles.1.fc': 'sitl': expected builtin or \{connect: ENDPOINT\}" \
  "$bin" validate "$tmp/bad-fc.yaml"

# no --speed: paced at 1 (implied); nobody listens on port 1, so the run just goes on without MAV 2's controller
start=$(date +%s.%N)
expect 0 "finished at t=1.5 s" "$bin" run "$scenario" --set vehicles.1.fc.connect=tcp:127.0.0.1:1 --set duration_s=1.5 \
  --no-gcs --quiet --out "$tmp/paced"
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
awk -v e="$elapsed" 'BEGIN { exit !(e >= 1.4) }' || { echo "FAIL: the run took $elapsed s, not paced"; failures=$((failures + 1)); }
if grep -q ",2,FC_LINK," "$tmp/paced/events.csv" || ! grep -q "^[0-9.]*,1,ARM," "$tmp/paced/events.csv"; then
  echo "FAIL: events of the run without a controller: $(cat "$tmp/paced/events.csv")"
  failures=$((failures + 1))
fi
if awk -F, '$2 == 2' "$tmp/paced/telemetry.csv" | grep -q .; then
  echo "FAIL: telemetry rows for MAV 2 before its controller reported a position"
  failures=$((failures + 1))
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "ok"
