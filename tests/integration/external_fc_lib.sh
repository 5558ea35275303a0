# Shared by the external flight-controller tests (sourced): a skyweave run that plays a vehicle's flight controller
# (one vehicle, no mission, paced to real time, its ground-station TCP port on a free port), process clean-up and
# events.csv helpers. Expects BIN (the skyweave binary) and WORK (a scratch folder) to be set.

PIDS=()
cleanup() {
  local p
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$WORK"
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# true when something accepts TCP connections on 127.0.0.1:$1
listening() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# writes $WORK/fc.yaml: vehicle 2 alone, no mission, at MAV 2's start in the three-MAV layout (9 m north of its home)
write_fc_scenario() {
  cat >"$WORK/fc.yaml" <<YAML
name: external-fc-peer
duration_s: ${1:-300}
home: {lat_deg: 43.000755, lon_deg: -78.776023, alt_m: 180.0}
vehicles:
  - id: 2
    north_m: 9
YAML
}

# starts the flight-controller run as MAV 2 listening on a free port: sets FC_PID and FC_PORT (MAV 2's ground-station
# port, BASE + 10). A port taken meanwhile makes that run exit; then another is tried.
start_fc() {
  local out=$1 base=${FC_BASE:-} tries
  for tries in 1 2 3 4 5 6 7 8; do
    if [[ -z "$base" ]]; then
      base=$((20000 + (RANDOM % 3900) * 10))
      listening $((base + 10)) && { base=""; continue; }
    fi
    "$BIN" run "$WORK/fc.yaml" --speed 1 --gcs-tcp-port "$base" --quiet --no-tlog --out "$out" >"$out.log" 2>&1 &
    FC_PID=$!
    PIDS+=("$FC_PID")
    local i
    for i in $(seq 100); do
      listening $((base + 10)) && { FC_BASE=$base; FC_PORT=$((base + 10)); return 0; }
      kill -0 "$FC_PID" 2>/dev/null || break
      sleep 0.1
    done
    kill "$FC_PID" 2>/dev/null || true
    [[ -n "${FC_BASE:-}" ]] && fail "the flight-controller run could not listen again on $base: $(cat "$out.log")"
    base=""
  done
  fail "no free port for the flight-controller run"
}

# the flight events (upper-case kinds other than MODE and FC_LINK) of MAV $2 in events.csv $1, one per line
flight_events() { awk -F, -v m="$2" 'NR > 1 && $2 == m && $3 ~ /^[A-Z_]+$/ && $3 != "MODE" && $3 != "FC_LINK" { print $3 }' "$1"; }
# the time of the first event $3 of MAV $2
event_time() { awk -F, -v m="$2" -v k="$3" 'NR > 1 && $2 == m && $3 == k { print $1; exit }' "$1"; }
