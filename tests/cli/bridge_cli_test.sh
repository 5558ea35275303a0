#!/usr/bin/env bash
# `skyweave run` with network bridges (net: {bridge: ...}) and NCU ports: the scenarios validate, --speed max is
# refused with the field named, a bad bridge address is named, a port that cannot be bound is refused with exit 2
# before a run folder exists.
# Usage: bridge_cli_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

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

bridge=$src/scenarios/leader-follower-bridge.yaml
expect 0 "ok \(5 vehicles, network range\)" "$bin" validate "$src/scenarios/leader-follower.yaml"
expect 0 "ok \(5 vehicles, network range\)" "$bin" validate "$bridge"
expect 2 "leader-follower-bridge.yaml:[0-9]+: field 'vehicles.0.net': MAV 1 talks over a real UDP bridge.*--speed 1" \
  "$bin" run "$bridge" --out "$tmp/max"
[ -e "$tmp/max" ] && { echo "FAIL: a refused run left $tmp/max"; failures=$((failures + 1)); }
expect 2 "field 'vehicles.0.net.bridge': 'udp:127.0.0.1' is not udp:BIND_ADDR:PORT" \
  "$bin" run "$bridge" --speed 1 --no-gcs --out "$tmp/bad" --set vehicles.0.net.bridge=udp:127.0.0.1
expect 2 "field 'vehicles.1.net'.*expected 'simulated'" "$bin" run "$bridge" --speed 1 --no-gcs --out "$tmp/bad" --set vehicles.1.net=real
# both bridges on one port: the second cannot bind
port=$((20000 + $$ % 20000))
expect 2 "field 'vehicles.1.net': cannot bind udp:127.0.0.1:$port" \
  "$bin" run "$bridge" --speed 1 --no-gcs --out "$tmp/taken" \
  --set vehicles.0.net.bridge=udp:127.0.0.1:$port --set vehicles.1.net.bridge=udp:127.0.0.1:$port
[ -e "$tmp/taken" ] && { echo "FAIL: a refused run left $tmp/taken"; failures=$((failures + 1)); }
# an NCU port in use by something else
python3 -c "import socket,sys,time; s=socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(('127.0.0.1', $port)); print('bound', flush=True); time.sleep(5)" > "$tmp/squatter.log" &
squatter=$!
for _ in $(seq 50); do grep -q bound "$tmp/squatter.log" 2>/dev/null && break; sleep 0.1; done
expect 2 "--set vehicles.1.ncu_port=$port: field 'vehicles.1.ncu_port': cannot bind udp:127.0.0.1:$port" \
  "$bin" run "$src/scenarios/external-agent.yaml" --speed 1 --no-gcs --out "$tmp/ncu" --set vehicles.1.ncu_port=$port
kill "$squatter" 2>/dev/null
[ -e "$tmp/ncu" ] && { echo "FAIL: a refused run left $tmp/ncu"; failures=$((failures + 1)); }

[ "$failures" -eq 0 ] && echo "all bridge CLI checks passed"
exit $((failures > 0))
