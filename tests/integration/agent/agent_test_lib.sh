# Shared by the `skyweave agent` script tests (sourced). Every wait is bounded; callers keep `failures` and `pids`.

skip() {
  echo "SKIP: $*"
  exit 77
}

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

fail_now() {
  fail "$@"
  exit 1
}

# stop_all PID...: TERM, then KILL whatever is still there after 3 s; reaps them
stop_all() {
  local p
  for p in "$@"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 30); do
    local alive=0
    for p in "$@"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for p in "$@"; do kill -KILL "$p" 2>/dev/null; done
  for p in "$@"; do wait "$p" 2>/dev/null; done
}

# wait_for_exit PID SECONDS: true when PID (a child of this shell) exited in time; its status in $waited_rc
wait_for_exit() {
  local pid=$1 limit=$(($2 * 10))
  for _ in $(seq "$limit"); do
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid"
      waited_rc=$?
      return 0
    fi
    sleep 0.1
  done
  waited_rc=
  return 1
}

# wait_for_line PATTERN FILE SECONDS: true once FILE has a line matching PATTERN (grep -E)
wait_for_line() {
  local limit=$(($3 * 10))
  for _ in $(seq "$limit"); do
    grep -qE -- "$1" "$2" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

expect_in_file() {
  grep -qF -- "$1" "$2" 2>/dev/null || fail "$3 ($2 lacks '$1')"
}

# event_order EVENTS_CSV MAV: the MAV's events as "KIND" (MODE as "MODE:<mode>"), one a line, without the companion
# runtime's own link, network and interruption events, which an emulated run does not have
event_order() {
  awk -F, -v mav="$2" 'NR > 1 && $2 == mav {
      kind = $3
      if (kind ~ /^(fc_|peer_)/ || kind == "ncu" || kind == "interrupted") next
      print (kind == "MODE" ? kind ":" $4 : kind)
    }' "$1"
}

# check_csv_whole DIR: every row of DIR's CSV files has its header's number of fields (no quoted commas in the
# columns counted here) and each file ends with a newline: nothing was cut off
check_csv_whole() {
  local f
  for f in telemetry.csv packets.csv; do
    [ -s "$1/$f" ] || { fail "$1/$f missing or empty"; continue; }
    local bad
    bad=$(awk -F, 'NR == 1 { n = NF } NF != n { print NR ": " $0 }' "$1/$f" | head -3)
    [ -z "$bad" ] || fail "$1/$f has broken rows: $bad"
    [ "$(tail -c 1 "$1/$f" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1/$f does not end with a whole line"
  done
  [ "$(tail -c 1 "$1/events.csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1/events.csv does not end with a whole line"
  local short
  short=$(awk -F, 'NF < 4 { print NR ": " $0 }' "$1/events.csv" | head -3)
  [ -z "$short" ] || fail "$1/events.csv has broken rows: $short"
}

# a base for TCP/UDP ports that other tests on this machine are unlikely to use at the same moment: below the
# kernel's ephemeral range (32768..), 20 apart for neighbouring process ids (a test uses base .. base + 10)
port_base() {
  echo $((20000 + ($$ % 600) * 20))
}
