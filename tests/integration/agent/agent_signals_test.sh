#!/usr/bin/env bash
# `skyweave agent` ended by a signal: SIGINT and SIGHUP while it waits for a flight controller that is not there, and
# SIGTERM mid-flight (started before its flight controller, which it waits for). Each time: exit status 128 + signal,
# every CSV row whole, events.csv ending with the interruption, summary.json saying "interrupted": true and the signal.
# The flight's mav-1.tlog is read back as MAVProxy would: whole records both ways, real time, never backwards.
# Usage: agent_signals_test.sh SKYWEAVE_BIN TLOG_CHECK_BIN SOURCE_DIR
set -u
bin=$1
tlog_check=$2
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
mission=(--mission takeoff-loiter-land --param altitude_m=3 --param east_m=2 --param notify=0 --id 1)

# check_interrupted DIR SIGNAL STATUS RC
check_interrupted() {
  [ "$4" = "$3" ] || fail "$2: exit status $4, want $3"
  expect_in_file '"interrupted": true' "$1/summary.json" "$2: summary.json not interrupted"
  expect_in_file "\"signal\": \"$2\"" "$1/summary.json" "$2: summary.json does not name the signal"
  [ "$(tail -n 1 "$1/events.csv" | cut -d, -f3-)" = "interrupted,$2" ] ||
    fail "$2: events.csv does not end with the interruption: $(tail -n 1 "$1/events.csv")"
  check_csv_whole "$1"
}

# 1, 2: nothing listens on the flight controller's port; the agent waits, then is stopped
i=0
for sig in INT HUP; do
  i=$((i + 1))
  "$bin" agent "${mission[@]}" --fc "tcp:127.0.0.1:$((base + 8))" --net "udp:127.0.0.1:$((base + i))" \
    --log "$tmp/wait-$sig" >"$tmp/wait-$sig.log" 2>&1 &
  pid=$!
  pids+=($pid)
  wait_for_line 'fc_waiting,for the flight controller at tcp:127.0.0.1' "$tmp/wait-$sig/events.csv" 10 ||
    fail "SIG$sig: the agent does not say it waits for its flight controller"
  sleep 1
  kill -"$sig" "$pid"
  wait_for_exit "$pid" 10 || fail_now "SIG$sig: the agent did not exit within 10 s"
  want=130
  [ "$sig" = HUP ] && want=129
  check_interrupted "$tmp/wait-$sig" "SIG$sig" "$want" "$waited_rc"
  expect_in_file '"all_missions_finished": false' "$tmp/wait-$sig/summary.json" "SIG$sig: a mission that never started finished"
done

# 3: the agent first, its flight controller 2 s later; SIGTERM while it loiters
"$bin" agent "${mission[@]}" --param loiter_s=60 --fc "tcp:127.0.0.1:$base" --net "udp:127.0.0.1:$((base + 3))" \
  --log "$tmp/flight" >"$tmp/flight.log" 2>&1 &
agent=$!
pids+=($agent)
sleep 2
"$bin" run "$here/two-mav-fcs.yaml" --speed 1 --gcs-tcp-port "$base" --out "$tmp/fcs" --quiet --no-tlog \
  >"$tmp/fcs.log" 2>&1 &
pids+=($!)
wait_for_line ',loiter_start,' "$tmp/flight/events.csv" 60 || fail_now "MAV 1 never loitered: $(cat "$tmp/flight.log")"
sleep 1
# no busy loop: the agent sleeps in poll(2) between what is due (a spinning loop would use a whole core)
cpu_ticks=$(awk '{ print $14 + $15 }' "/proc/$agent/stat")
hz=$(getconf CLK_TCK)
age_ticks=$(($(awk -v hz="$hz" '{ print int($1 * hz) }' /proc/uptime) - $(awk '{ print $22 }' "/proc/$agent/stat")))
echo "agent CPU: $cpu_ticks ticks in $age_ticks ticks of life"
[ $((cpu_ticks * 100)) -le $((age_ticks * 20)) ] || fail "the agent used $cpu_ticks of $age_ticks ticks (> 20 % of a core)"
kill -TERM "$agent"
wait_for_exit "$agent" 10 || fail_now "SIGTERM: the agent did not exit within 10 s"
check_interrupted "$tmp/flight" SIGTERM 143 "$waited_rc"
connected_s=$(awk -F, '$3 == "fc_link" { print $1; exit }' "$tmp/flight/events.csv")
awk -v t="${connected_s:-0}" 'BEGIN { exit !(t >= 1.5) }' ||
  fail "the agent should have waited ~2 s for its flight controller (connected at '${connected_s}' s)"
rows=$(($(wc -l <"$tmp/flight/telemetry.csv") - 1))
[ "$rows" -ge 50 ] || fail "telemetry.csv has only $rows rows after ~10 s of flight"
tlog=$("$tlog_check" "$tmp/flight/mav-1.tlog") || fail "mav-1.tlog cannot be read"
echo "mav-1.tlog: $tlog"
read -r _ records _ skipped _ invalid _ from_fc _ from_agent _ first_us _ last_us _ backwards <<<"$tlog"
[ "${skipped:-1}" = 0 ] && [ "${invalid:-1}" = 0 ] || fail "mav-1.tlog has damaged records: $tlog"
[ "${from_fc:-0}" -ge 100 ] && [ "${from_agent:-0}" -ge 10 ] || fail "mav-1.tlog lacks one direction: $tlog"
[ "${backwards:-1}" = 0 ] || fail "mav-1.tlog goes back in time: $tlog"
now_us=$(($(date +%s) * 1000000))
[ "$((now_us - ${first_us:-0}))" -lt 600000000 ] && [ "$((${last_us:-0} - now_us))" -lt 60000000 ] ||
  fail "mav-1.tlog is not stamped with the real time: $tlog"

[ "$failures" -eq 0 ] || exit 1
echo "PASS: SIGINT, SIGHUP and SIGTERM end the agent with whole logs and an interrupted summary"
