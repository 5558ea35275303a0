# Shared by the fault tests: temp folder, failure counting, free ports, the hostile client, whole-file checks.
# Source after setting bin=SKYWEAVE_BIN src=SOURCE_DIR.
set -u
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
hostile=$here/hostile_client.py  # executable, so that $! of "$hostile ... &" is the client itself (kill -9 reaches it)

# free_udp_port: a UDP port the kernel had free just now
free_udp_port() { python3 -c 'import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
# free_tcp_base N: a base port with BASE + 10*i free for i < N, in the calling script's own part of 30000-31999
# (this family's range). The scripts run in parallel under ctest: drawing from one shared range, two could pick
# overlapping bases, and one's run bind a port between the other's check and its run's listen ("Address already in
# use", seen in make test).
source "$(dirname "${BASH_SOURCE[0]}")/../../lib/ports.sh"
free_tcp_base() {
  local first size=400
  # interrupted_scenarios_test.sh runs twice at once (its ns3 and plain halves, the script's $which): 200 ports each
  case "$(basename "$0"):${which:-}" in
    hostile_ports_test.sh:) first=30000 ;;
    agent_hostile_ports_test.sh:) first=30400 ;;
    gcs_reconnect_test.sh:) first=30800 ;;
    never_reading_client_test.sh:) first=31200 ;;
    interrupted_scenarios_test.sh:plain) first=31600 size=200 ;;
    interrupted_scenarios_test.sh:ns3) first=31800 size=200 ;;
    *) echo "faults_lib.sh: no TCP port range for $(basename "$0") ${which:-}: give it one in free_tcp_base" >&2
       return 1 ;;
  esac
  free_tcp_base_in "$first" $((first + size)) "$1"
}

# wait_listening PORT: until a TCP port accepts (the run has opened its ground-station ports), at most 10 s
wait_listening() {
  python3 - "$1" <<'PY'
import socket, sys, time
end = time.monotonic() + 10
while time.monotonic() < end:
    try:
        socket.create_connection(("127.0.0.1", int(sys.argv[1])), timeout=1).close(); sys.exit(0)
    except OSError:
        time.sleep(0.05)
sys.exit(1)
PY
}

# same_outputs A B: the flown mission's outputs are byte-identical (summary.json without its wall-clock fields)
same_outputs() {
  local a=$1 b=$2 f ok=0
  for f in events.csv telemetry.csv packets.csv traffic.csv; do
    [ -e "$a/$f" ] || [ -e "$b/$f" ] || continue
    cmp -s "$a/$f" "$b/$f" || { echo "  $f differs"; ok=1; }
  done
  for f in "$a"/mav-*.tlog; do
    [ -e "$f" ] || continue
    cmp -s "$f" "$b/$(basename "$f")" || { echo "  $(basename "$f") differs"; ok=1; }
  done
  python3 - "$a/summary.json" "$b/summary.json" <<'PY' || ok=1
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
for j in (a, b):
    for k in ("wall_time_s", "speed_x_real_time"):
        j.pop(k)
if a != b:
    print("  summary.json differs:", {k: (a.get(k), b.get(k)) for k in set(a) | set(b) if a.get(k) != b.get(k)})
    sys.exit(1)
PY
  return $ok
}

# a CSV file is whole when it ends with a newline and every row (RFC 4180 quoting: events.csv details may hold commas)
# has as many fields as its header
csv_whole() {
  python3 - "$1" <<'PY'
import csv, sys
text = open(sys.argv[1], newline="").read()
rows = list(csv.reader(text.splitlines()))
sys.exit(0 if not text or (text.endswith("\n") and all(len(r) == len(rows[0]) for r in rows)) else 1)
PY
}
