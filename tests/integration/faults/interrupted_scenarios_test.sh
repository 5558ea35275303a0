#!/usr/bin/env bash
# Every shipped scenario (scenarios/*.yaml) stopped mid-run by SIGINT, SIGTERM and SIGHUP (issue 11, "How we will
# know"): exit 128 + the signal, and every file in the run folder parses completely: whole CSV rows ending in a
# newline, whole tlog records (skyweave_test_tlog_check), pcap files `tshark -r` reads without complaint, and
# summary.json with "interrupted": true and the signal. Scenarios that are paced or need a peer get what they need:
# free ports instead of the fixed ones, another skyweave as the external flight controller.
# Usage: interrupted_scenarios_test.sh SKYWEAVE_BIN TLOG_CHECK_BIN SOURCE_DIR ns3|plain
#   ns3: only the scenarios that need the ns-3 backend (exit 77 = skipped when the binary has none); plain: the others
bin=$1
tlog_check=$2
src=$3
which=$4
. "$(dirname "$0")/faults_lib.sh"

has_ns3() { "$bin" list | sed -n '/^network models:/,$p' | grep -qx '  ns3'; }
needs_ns3() { grep -qE '^\s*model:\s*ns3' "$1"; }
if [ "$which" = ns3 ]; then
  has_ns3 || { echo "skyweave was built without ns-3: skipped"; exit 77; }
  command -v tshark >/dev/null || { echo "tshark is missing (scripts/install-test-deps installs it)"; exit 1; }
fi

# check_run DIR SIG: every file of an interrupted run folder is whole
check_run() {
  local dir=$1 sig=$2 f r n=0 records skipped invalid
  python3 - "$dir" "SIG$sig" <<'PY' || fail "$dir: see above"
import csv, glob, json, os, sys
d, sig = sys.argv[1:]
bad = []
for f in sorted(glob.glob(d + "/*.csv")):  # whole rows (RFC 4180 quoting: details may hold commas), a final newline
    text = open(f, newline="").read()
    rows = list(csv.reader(text.splitlines()))
    if text and (not text.endswith("\n") or any(len(r) != len(rows[0]) for r in rows)):
        bad.append(f"{f}: a partial row or no final newline")
try:
    j = json.load(open(d + "/summary.json"))
    if not (j["interrupted"] is True and j["signal"] == sig and j["all_missions_finished"] is False):
        bad.append(f"summary.json: interrupted {j['interrupted']}, signal {j['signal']}, want True, {sig}")
except (OSError, ValueError, KeyError) as e:
    bad.append(f"summary.json: {e!r}")
for f in os.listdir(d):
    if not f.endswith((".csv", ".tlog", ".pcap")) and f != "summary.json":
        bad.append(f"{f}: a file of a kind this test does not know how to check")
for b in bad:
    print("FAIL:", b)
sys.exit(1 if bad else 0)
PY
  for f in "$dir"/*.tlog "$dir"/*.pcap; do
    [ -e "$f" ] || continue
    n=$((n + 1))
    case $f in
      *.tlog)
        r=$("$tlog_check" "$f") || fail "$f cannot be read: $r"
        read -r _ records _ skipped _ invalid _ <<<"$r"
        [ "${skipped:-1}" = 0 ] && [ "${invalid:-1}" = 0 ] || fail "$f: $r" ;;
      *.pcap)
        if ! tshark -r "$f" >/dev/null 2>"$tmp/tshark.err"; then
          fail "$f: tshark cannot read it: $(cat "$tmp/tshark.err")"
        elif grep -v 'Running as user' "$tmp/tshark.err" | grep -q .; then  # e.g. "cut short in the middle of a packet"
          fail "$f: tshark: $(cat "$tmp/tshark.err")"
        fi ;;
    esac
  done
  echo "  $(basename "$dir"): $(ls "$dir" | wc -l) files whole ($n tlogs and pcaps read through)"
}

# interrupt NAME DELAY_S ARGS...: three runs of skyweave with ARGS side by side, into $tmp/NAME-{INT,TERM,HUP}; after
# DELAY_S each gets its signal. ARGS may hold @PORT3@ (a free ground-station base port per run) and @UDP1@, @UDP2@
# (free UDP ports per run).
interrupt() {
  local name=$1 delay=$2 sig rc want
  shift 2
  declare -A pid
  for sig in INT TERM HUP; do
    local out=$tmp/$name-$sig u1= u2= b= args=()
    case "$*" in *@UDP*) u1=$(free_udp_port) && u2=$(free_udp_port) ;; esac
    case "$*" in *@PORT3@*) b=$(free_tcp_base 3) ;; esac
    for a in "$@"; do a=${a//@UDP1@/$u1}; a=${a//@UDP2@/$u2}; args+=("${a//@PORT3@/$b}"); done
    "$bin" run "${args[@]}" --quiet --out "$out" >"$out.log" 2>&1 &
    pid[$sig]=$!
    pids+=("${pid[$sig]}")
  done
  sleep "$delay"
  for sig in INT TERM HUP; do
    kill -0 "${pid[$sig]}" 2>/dev/null || fail "$name: the run ended before SIG$sig ($(tail -3 "$tmp/$name-$sig.log"))"
    kill -s "$sig" "${pid[$sig]}"
  done
  for sig in INT TERM HUP; do
    wait "${pid[$sig]}"
    rc=$?
    case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
    if [ "$rc" -eq "$want" ]; then
      check_run "$tmp/$name-$sig" "$sig"
    else
      fail "$name SIG$sig: exit $rc, want $want ($(tail -3 "$tmp/$name-$sig.log"))"
    fi
  done
}

fc_pid=
start_external_fc() {  # another skyweave serving MAV 2 of external-fc.yaml on its ground-station port
  fc_base=$(free_tcp_base 2)
  printf 'name: fc2\nduration_s: none\nvehicles: [{id: 2, north_m: 9}]\n' >"$tmp/fc2.yaml"
  "$bin" run "$tmp/fc2.yaml" --speed 1 --gcs-tcp-port $((fc_base - 10)) --quiet --no-tlog --out "$tmp/fc2" >"$tmp/fc2.log" 2>&1 &
  fc_pid=$!
  pids+=("$fc_pid")
  wait_listening "$fc_base" || fail "the external flight controller never listened on $fc_base"
}

count=0
for scenario in "$src"/scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  if needs_ns3 "$scenario"; then [ "$which" = ns3 ] || continue; else [ "$which" = plain ] || continue; fi
  count=$((count + 1))
  case $name in
    # paced, so the signal finds them flying however fast the machine is (unpaced, end-to-end's 300 s took 2.9 s
    # on an idle machine and ended before its signal at 3 s)
    end-to-end | node-to-node-802154) interrupt "$name" 3 "$scenario" --speed 20 --no-gcs --set network.pcap=true ;;
    node-to-node) interrupt "$name" 1.5 "$scenario" --speed 20 --no-gcs ;;
    gcs) interrupt "$name" 1.5 "$scenario" --speed 10 --gcs-tcp-port @PORT3@ ;;
    external-agent) interrupt "$name" 2 "$scenario" --speed 5 --no-gcs --set "vehicles.1.ncu_port=@UDP1@" ;;
    leader-follower-bridge)
      interrupt "$name" 3 "$scenario" --speed 10 --no-gcs --set "vehicles.0.net.bridge=udp:127.0.0.1:@UDP1@" \
        --set "vehicles.0.net.peer=127.0.0.1:@UDP2@" --set "vehicles.1.net.bridge=udp:127.0.0.1:@UDP2@" \
        --set "vehicles.1.net.peer=127.0.0.1:@UDP1@" ;;
    external-fc)  # all three fly MAV 2 on the one external controller
      start_external_fc
      interrupt "$name" 6 "$scenario" --gcs-tcp-port @PORT3@ --set "vehicles.1.fc.connect=tcp:127.0.0.1:$fc_base" ;;
    stadium-coverage*)  # the stadium's plans take seconds before the run starts (the signal would find no run):
      sets=()           # here each MAV sweeps the 3 x 4 test grid, planned in milliseconds
      for i in $(seq 0 $(($(grep -c 'mission: coverage' "$scenario") - 1))); do
        sets+=(--set "vehicles.$i.params.area=../tests/integration/data/coverage-3x4.yaml")
        sets+=(--set "vehicles.$i.params.algorithm=boustrophedon")
      done
      interrupt "$name" 2 "$scenario" --speed 10 --no-gcs "${sets[@]}" ;;
    *) interrupt "$name" 1.5 "$scenario" --speed 10 --no-gcs ;;  # three-mav, fly-mission, leader-follower, ...
  esac
done
if [ -n "$fc_pid" ]; then  # the flight controller's own run, interrupted too
  kill -HUP "$fc_pid"
  wait "$fc_pid"
  [ $? -eq 129 ] && check_run "$tmp/fc2" HUP || fail "the external flight controller run did not end on SIGHUP"
fi
[ "$count" -gt 0 ] || fail "no scenarios found in $src/scenarios"
[ "$failures" -eq 0 ] || exit 1
echo "$count shipped scenarios ($which) interrupted by SIGINT, SIGTERM and SIGHUP: every file whole"
