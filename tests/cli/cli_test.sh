#!/usr/bin/env bash
# The command line's contract for bad input: a message naming the file, line and field on stderr, exit
# status 2, nothing written. Usage: cli_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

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

expect 0 "ok \(3 vehicles, network range\)" "$bin" validate "$src/scenarios/three-mav.yaml"
expect 2 "cannot open scenario file" "$bin" validate "$tmp/missing.yaml"

sed 's/^  range_m: 100/  range_m: far/' "$src/scenarios/three-mav.yaml" > "$tmp/bad-range.yaml"
grep -q "range_m: far" "$tmp/bad-range.yaml" || { echo "FAIL: could not build bad-range.yaml"; exit 1; }
expect 2 "bad-range.yaml:[0-9]+: field 'range_m'" "$bin" validate "$tmp/bad-range.yaml"
sed 's/^  model: range/  model: range\n  range_m: 80/' "$src/scenarios/three-mav.yaml" > "$tmp/twice.yaml"
expect 2 "twice.yaml:[0-9]+: field 'network.range_m': given twice" "$bin" validate "$tmp/twice.yaml"

sed 's/mission: takeoff-loiter-land/mission: no-such-mission/' "$src/scenarios/three-mav.yaml" > "$tmp/bad-mission.yaml"
expect 2 "bad-mission.yaml:[0-9]+: field 'vehicles.0.mission': unknown mission 'no-such-mission'" "$bin" validate "$tmp/bad-mission.yaml"

# a mission parameter the mission does not declare: file, line, field and the declared names
sed 's/params: {altitude_m: 5, east_m: 5, loiter_s: 20, notify: 2}/params: {altitude_m: 5, east_m: 5, loitr_s: 20, notify: 2}/' \
  "$src/scenarios/three-mav.yaml" > "$tmp/bad-param.yaml"
grep -q "loitr_s" "$tmp/bad-param.yaml" || { echo "FAIL: could not build bad-param.yaml"; exit 1; }
expect 2 "bad-param.yaml:[0-9]+: field 'loitr_s'.*unknown field \(did you mean loiter_s\?\); expected one of: altitude_m, east_m, north_m, loiter_s" \
  "$bin" validate "$tmp/bad-param.yaml"
# a declared parameter's bad value keeps the getter's message
sed 's/notify: 2}/notify: two}/' "$src/scenarios/three-mav.yaml" > "$tmp/bad-notify.yaml"
expect 2 "bad-notify.yaml:[0-9]+: field 'notify'" "$bin" validate "$tmp/bad-notify.yaml"
expect 0 "altitude_m +number +5 m \[1\.\.500\]" "$bin" list

if "$bin" list | grep -qx "  ns3"; then
  # settings only the ns-3 model itself checks must fail validate too, not only run
  sed 's/^  pcap: false/  pcap: false\n  attributes:\n    "ns3::WifiPhy::TxGain": loud/' "$src/scenarios/end-to-end.yaml" > "$tmp/bad-ns3.yaml"
  expect 2 "bad-ns3.yaml:[0-9]+.*ns3::WifiPhy::TxGain.*not a valid DoubleValue" "$bin" validate "$tmp/bad-ns3.yaml"
  expect 0 "ok \(7 vehicles, network ns3\)" "$bin" validate "$src/scenarios/end-to-end.yaml"
  # --ns3 NAME=VALUE reaches ns-3 (a value ns-3 would reject is caught with the attribute's name)
  expect 2 "ns3::WifiPhy::TxGain.*not a valid DoubleValue" "$bin" run "$src/scenarios/end-to-end.yaml" \
    --ns3 ns3::WifiPhy::TxGain=loud --out "$tmp/never"
  expect 2 "--ns3 RxGain=1: expected NAME=VALUE" "$bin" run "$src/scenarios/end-to-end.yaml" --ns3 RxGain=1 --out "$tmp/never"
  expect 0 "delivered" "$bin" run "$src/scenarios/end-to-end.yaml" --ns3 ns3::ArpCache::DeadTimeout=1s \
    --set vehicles.0.params.laps=1 --set duration_s=60 --no-tlog --quiet --out "$tmp/ok-ns3"
  grep -q '"attributes.ns3::ArpCache::DeadTimeout": *"1s"' "$tmp/ok-ns3/summary.json" ||
    { echo "FAIL: --ns3 attribute not in summary.json network settings"; failures=$((failures + 1)); }
fi

expect 2 "--speed" "$bin" run "$src/scenarios/three-mav.yaml" --speed abc --out "$tmp/never"
expect 2 "no_such_key|not a field|unknown" "$bin" run "$src/scenarios/three-mav.yaml" --set network.no_such_key=1 --out "$tmp/never"
[ ! -e "$tmp/never" ] || { echo "FAIL: a rejected run created its run folder"; failures=$((failures + 1)); }
expect 2 "is this a finished skyweave run folder" "$bin" analyze end-to-end "$tmp"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
