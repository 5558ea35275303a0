#!/usr/bin/env bash
# `skyweave agent`'s contract for bad input: one message naming the option, exit status 2, no log folder made.
# Usage: agent_cli_test.sh SKYWEAVE_BIN
set -u
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

# [MISSION=.. ID=.. FC=.. NET=..] expect PATTERN EXTRA_ARGS...: `skyweave agent` with a valid command line, the
# options named in the environment replaced, plus EXTRA_ARGS
expect() {
  local pattern=$1
  shift
  local out rc
  out=$("$bin" agent --mission "${MISSION:-takeoff-loiter-land}" --id "${ID:-1}" --fc "${FC:-tcp:127.0.0.1:5760}" \
    --net "${NET:-udp:127.0.0.1:14600}" --log "$tmp/never" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: agent ... $* -> exit $rc (want 2), output: $out (want /$pattern/)"
    failures=$((failures + 1))
  fi
  if [ -e "$tmp/never" ]; then
    echo "FAIL: agent ... $* made its log folder although the input was bad"
    failures=$((failures + 1))
    rm -rf "$tmp/never"
  fi
}

expect "--param loitr_s=3: field 'loitr_s' \(mission takeoff-loiter-land\): unknown field.*expected one of: altitude_m" \
  --param loitr_s=3
expect "--signing-key: expected 64 hex digits" --signing-key abc123
expect "--param altitude_m=high: field 'altitude_m'.*expected a number" --param altitude_m=high
expect "--param altitude_m=1000: field 'altitude_m'.*outside \[1, 500\]" --param altitude_m=1000
expect "--param novalue: expected key=value" --param novalue
MISSION=nope expect "--mission: unknown mission 'nope'; known missions: .*takeoff-loiter-land"
FC=tcp:127.0.0.1 expect "--fc: 'tcp:127.0.0.1': no port; expected tcp:HOST:PORT"
FC=serial:/dev/ttyACM0 expect "--fc: 'serial:/dev/ttyACM0': expected a device and a baud rate"
NET=tcp:127.0.0.1:14600 expect "--net: 'tcp:127.0.0.1:14600': expected udp:BIND_ADDR:PORT"
NET=udp:198.51.100.1:14600 expect "--net udp:198.51.100.1:14600: cannot bind"
ID=0 expect "--id 0: expected a MAV id in 1..65534"
ID=300 expect "--sysid 300: expected the flight controller's MAVLink system id"
expect "--peer '2=x:1': 'x' is not an IPv4 address" --peer 2=x:1
expect "--telemetry-rate-hz" --telemetry-rate-hz 0
expect "--missions.*$tmp/no-such-library.so" --missions "$tmp/no-such-library.so"
out=$("$bin" agent --help 2>&1) || { echo "FAIL: agent --help exited $?"; failures=$((failures + 1)); }
grep -q "Exit status: 0 the mission finished" <<<"$out" || { echo "FAIL: agent --help lacks the exit statuses"; failures=$((failures + 1)); }

[ "$failures" -eq 0 ] || exit 1
echo "PASS: skyweave agent rejects bad input with exit 2 naming the option"
