#!/usr/bin/env bash
# Bad input to the view's options: a clear message naming the option, exit 2, and no run folder left behind.
# usage: view_cli_test.sh SKYWEAVE SOURCE_DIR   (port 47100 of the view's test range is held busy by python3)
set -uo pipefail
sw="$1"
cd "$2"
work="$(mktemp -d)"
holder=""
trap '[ -n "$holder" ] && kill "$holder" 2>/dev/null; rm -rf "$work"' EXIT
failures=0
expect() {  # NAME WANT_STATUS WANT_TEXT -- command...
  local name="$1" want="$2" text="$3"
  shift 4
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" != "$want" ] || ! grep -qF -- "$text" "$work/err"; then
    echo "FAIL $name: exit $got (want $want), stderr:"; cat "$work/err"; failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
no_folder() {
  if [ -e "$1" ]; then echo "FAIL $2: left $1 behind"; failures=$((failures + 1)); else echo "ok   $2: no run folder"; fi
}

expect "port not a number" 2 "--view: expected a TCP port" -- "$sw" run scenarios/three-mav.yaml --out "$work/a" --view abc
no_folder "$work/a" "port not a number"
expect "port out of range" 2 "--view: expected a TCP port" -- "$sw" run scenarios/three-mav.yaml --out "$work/b" --view 70000
no_folder "$work/b" "port out of range"

python3 -c "
import socket, time
s = socket.socket(); s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1); s.bind(('127.0.0.1', 47100)); s.listen(1)
open('$work/held', 'w').close(); time.sleep(60)" &
holder=$!
for _ in $(seq 100); do [ -e "$work/held" ] && break; sleep 0.05; done
expect "busy port" 2 "127.0.0.1:47100" -- "$sw" run scenarios/three-mav.yaml --out "$work/c" --view 47100
no_folder "$work/c" "busy port"
"$sw" run scenarios/three-mav.yaml --out "$work/run" --no-tlog --quiet >/dev/null 2>&1
expect "replay busy port" 2 "127.0.0.1:47100" -- "$sw" view "$work/run" --port 47100

expect "replay of no run" 2 "summary.json: cannot open" -- "$sw" view "$work/none"
mkdir -p "$work/half"
echo '{"scenario": "x"}' >"$work/half/summary.json"
printf 'time_s,mav,event,detail\n' >"$work/half/events.csv"
printf 'packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m\n' >"$work/half/packets.csv"
printf 'time_s,mav\n1.0,1\n' >"$work/half/telemetry.csv"
expect "replay of a malformed telemetry.csv" 2 "telemetry.csv:1: missing column 'lat_deg'" -- "$sw" view "$work/half"
expect "replay port not a number" 2 "--port: expected a TCP port" -- "$sw" view "$work/half" --port x

[ "$failures" -eq 0 ] && echo "all view CLI checks passed" || exit 1
