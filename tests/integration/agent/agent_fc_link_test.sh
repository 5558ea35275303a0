#!/usr/bin/env bash
# The flight-controller link of `skyweave agent` cut mid-flight and restored: a paced `skyweave run` is the flight
# controller, a TCP proxy sits between it and the agent, and while MAV 1 loiters the proxy is killed (the connection
# breaks and nothing accepts, as with a pulled cable) and started again 2.5 s later. Checks: events.csv reports the
# loss and the restored link, telemetry.csv stops during the outage and resumes after it, every CSV row is whole, and
# the mission still completes. Usage: agent_fc_link_test.sh SKYWEAVE_BIN PROXY_BIN SOURCE_DIR
set -u
bin=$1
proxy=$2
src=$3
here="$src/tests/integration/agent"
. "$here/agent_test_lib.sh"

tmp=$(mktemp -d)
pids=()
failures=0
cleanup() {
  stop_all "${pids[@]}"
  if [ "$failures" -eq 0 ]; then rm -rf "$tmp"; else echo "logs kept in $tmp"; fi
}
trap cleanup EXIT

base=$(port_base)
fc_port=$base            # MAV 1's ground-station port
proxy_port=$((base + 5))
net_port=$((base + 7))

"$bin" run "$here/two-mav-fcs.yaml" --speed 1 --gcs-tcp-port "$fc_port" --out "$tmp/fcs" --quiet --no-tlog \
  >"$tmp/fcs.log" 2>&1 &
pids+=($!)
# the flight controllers must listen before the proxy forwards to them: on a loaded machine the agent otherwise
# connects first, the proxy finds nothing behind it, and that early loss is taken for the one this test makes
wait_for_line 'ground stations: MAV 1 on tcp' "$tmp/fcs.log" 30 || fail_now "the flight controllers did not start: $(cat "$tmp/fcs.log")"
start_proxy() {
  "$proxy" "$proxy_port" "$fc_port" >"$tmp/proxy.log" 2>&1 &
  proxy_pid=$!
  pids+=($proxy_pid)
  wait_for_line listening "$tmp/proxy.log" 10 || fail_now "the proxy did not start: $(cat "$tmp/proxy.log")"
}
start_proxy

"$bin" agent --mission takeoff-loiter-land --param altitude_m=3 --param east_m=2 --param loiter_s=10 --param notify=0 \
  --id 1 --fc "tcp:127.0.0.1:$proxy_port" --net "udp:127.0.0.1:$net_port" --log "$tmp/a1" >"$tmp/a1.log" 2>&1 &
agent=$!
pids+=($agent)

wait_for_line ',loiter_start,' "$tmp/a1/events.csv" 60 || fail_now "MAV 1 never loitered: $(cat "$tmp/a1.log")"
sleep 1
kill -KILL "$proxy_pid"
wait "$proxy_pid" 2>/dev/null
sleep 2.5
start_proxy

wait_for_exit "$agent" 90 || fail_now "the agent did not finish within 90 s of the reconnection"
[ "$waited_rc" = 0 ] || fail "the agent exited $waited_rc: $(cat "$tmp/a1.log")"

ev="$tmp/a1/events.csv"
lost_s=$(awk -F, '$3 == "fc_link_lost" { print $1; exit }' "$ev")
restored_s=$(awk -F, '$3 == "fc_link_restored" { print $1; exit }' "$ev")
[ -n "$lost_s" ] || fail "events.csv does not report the lost link"
[ -n "$restored_s" ] || fail "events.csv does not report the restored link"
if [ -n "$lost_s" ] && [ -n "$restored_s" ]; then
  awk -v a="$lost_s" -v b="$restored_s" 'BEGIN { exit !(b - a >= 2.0) }' ||
    fail "the outage lasted $lost_s..$restored_s s, not the 2.5 s the proxy was away"
  tel="$tmp/a1/telemetry.csv"
  during=$(awk -F, -v a="$lost_s" -v b="$restored_s" 'NR > 1 && $1 > a + 0.2 && $1 < b - 0.2' "$tel" | wc -l)
  after=$(awk -F, -v b="$restored_s" 'NR > 1 && $1 > b + 1.0' "$tel" | wc -l)
  [ "$during" -eq 0 ] || fail "telemetry.csv has $during rows while the link was down"
  [ "$after" -ge 10 ] || fail "telemetry did not resume after the reconnection ($after rows)"
  echo "link lost at $lost_s s, restored at $restored_s s; $after telemetry rows after it"
fi
expect_in_file "MISSION_END,completed" "$ev" "the mission did not complete after the reconnection"
expect_in_file '"losses": 1' "$tmp/a1/summary.json" "summary.json does not count the loss"
expect_in_file '"connections": 2' "$tmp/a1/summary.json" "summary.json does not count the reconnection"
check_csv_whole "$tmp/a1"

[ "$failures" -eq 0 ] || exit 1
echo "PASS: the lost flight-controller link was reported, telemetry resumed, the mission completed"
