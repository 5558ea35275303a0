#!/usr/bin/env bash
# skyweave report on real runs: a three-MAV flight (range model) and a short node-to-node link test (built-in
# 802.11b), then bad input. Checks the page holds the run's data: every MAV's series, the network plots' data
# (RSS bins, node-to-node stops, delay CDF ending at the delivery ratio, losses), and that bad run folders are
# refused with exit 2, naming the file, and leave no report behind. With a build that has no report front end
# (SKYWEAVE_WITH_REPORT off, or no node/npm), checks only that the command says so with exit 2.
# Usage: report_test.sh SKYWEAVE_BIN SOURCE_DIR HAVE_REPORT(ON|OFF)
set -euo pipefail
bin=$1
src=$2
have=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

if [ "$have" != "ON" ]; then
  "$bin" run "$src/scenarios/three-mav.yaml" --quiet --no-tlog --out "$work/three" > /dev/null
  set +e; err=$("$bin" report "$work/three" 2>&1); rc=$?; set -e
  [ $rc -eq 2 ] || fail "report without a front end: exit $rc, expected 2"
  grep -q "this build has no report" <<< "$err" || fail "report without a front end said: $err"
  echo "PASS (build without report: exit 2 with message)"
  exit 0
fi

# the embedded page's data, as JSON, from a report
data_of() { python3 - "$1" <<'PY'
import json, re, sys
html = open(sys.argv[1], encoding="utf-8").read()
m = re.search(r'<script id="skyweave-data" type="application/json">(.*?)</script>', html, re.S)
print(json.dumps(json.loads(m.group(1))))
PY
}

# 1. three MAVs over the range model
"$bin" run "$src/scenarios/three-mav.yaml" --quiet --no-tlog --out "$work/three" > /dev/null
out=$("$bin" report "$work/three")
grep -q "report: $work/three/report.html" <<< "$out" || fail "report printed: $out"
data_of "$work/three/report.html" > "$work/three.json"
python3 - "$work/three.json" "$work/three" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1]))
run = sys.argv[2]
assert d["mavs"] == [1, 2, 3], d["mavs"]
events = list(csv.DictReader(open(run + "/events.csv")))
assert len(d["events"]["t"]) == len(events), "every event is in the timeline"
names = [q["name"] for q in d["quantities"]]
assert names[:2] == ["rel_alt_m", "speed_m_s"], names
alt = d["quantities"][0]
tele = list(csv.DictReader(open(run + "/telemetry.csv")))
for k, mav in enumerate(d["mavs"]):
    true_max = max(float(r["rel_alt_m"]) for r in tele if int(r["mav"]) == mav)
    assert abs(max(alt["mavs"][k]["v"]) - true_max) < 0.01, (mav, true_max)  # thinning keeps the top
    assert len(d["paths"][k]["east"]) > 10
net = d["network"]
assert net["delay_cdf"]["sent"] == len(list(csv.DictReader(open(run + "/packets.csv"))))
assert sum(net["traffic"]["app_sent"]) > 0
print("three-mav report data ok")
PY

# a log line holding markup stays data: the page's data element is not ended early
cp -r "$work/three" "$work/markup" && rm "$work/markup/report.html"
printf '%s\n' '58.0,1,note,"</script><script>alert(1)</script><!--"' >> "$work/markup/events.csv"
"$bin" report "$work/markup" > /dev/null
data_of "$work/markup/report.html" | python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["events"]["detail"][-1] == "</script><script>alert(1)</script><!--", d["events"]["detail"][-1]'

# 2. a short node-to-node link test (built-in 802.11b): RSS, stops, losses
"$bin" run "$src/scenarios/node-to-node.yaml" --quiet --no-tlog --out "$work/n2n" \
  --set vehicles.1.params.packets_per_stop=100 --set vehicles.1.params.rate_hz=20 > /dev/null
"$bin" report "$work/n2n" --out "$work/n2n.html" > /dev/null
[ ! -e "$work/n2n/report.html" ] || fail "--out ignored"
data_of "$work/n2n.html" > "$work/n2n.json"
python3 - "$work/n2n.json" "$work/n2n" <<'PY'
import csv, json, sys
d = json.load(open(sys.argv[1]))
packets = list(csv.DictReader(open(sys.argv[2] + "/packets.csv")))
net = d["network"]
sent, delivered = len(packets), sum(1 for p in packets if p["rx_time_s"])
assert 0 < delivered < sent, (delivered, sent)
cdf = net["delay_cdf"]
assert cdf["sent"] == sent and cdf["delivered"] == delivered
assert abs(cdf["fraction"][-1] - delivered / sent) < 1e-4, "the CDF ends at the delivery ratio (losses are infinite delay)"
assert len(net["stops"]["distance_m"]) == 20 and net["stops"]["received"][0] == 100, net["stops"]
assert net["by_rss"]["x"], "RSS bins"
assert sum(net["by_distance"]["sent"]) == sent
assert sum(net["losses"]["packets"]) == sent - delivered
print("node-to-node report data ok")
PY

# 3. bad input: exit 2, the file named, no report written
expect_refused() {  # dir, text the message must hold
  set +e; err=$("$bin" report "$1" 2>&1); rc=$?; set -e
  [ $rc -eq 2 ] || fail "report $1: exit $rc, expected 2 ($err)"
  grep -qF -- "$2" <<< "$err" || fail "report $1: message '$err' does not name '$2'"
  [ ! -e "$1/report.html" ] || fail "report $1 left a report.html"
}
expect_refused "$work/nowhere" "$work/nowhere: not a directory"
mkdir "$work/empty"
expect_refused "$work/empty" "$work/empty/summary.json: cannot open"
cp -r "$work/three" "$work/bad" && rm "$work/bad/report.html"
head -c 100 "$work/three/summary.json" > "$work/bad/summary.json"
expect_refused "$work/bad" "$work/bad/summary.json: malformed JSON"
cp "$work/three/summary.json" "$work/bad/summary.json"
head -c 5000 "$work/three/telemetry.csv" > "$work/bad/telemetry.csv"   # cut mid-row
expect_refused "$work/bad" "$work/bad/telemetry.csv:"
rm "$work/bad/telemetry.csv"
expect_refused "$work/bad" "$work/bad/telemetry.csv: cannot open"
cp "$work/three/telemetry.csv" "$work/bad/telemetry.csv"
printf '1,1,2,5,8.4\n' >> "$work/bad/packets.csv"
expect_refused "$work/bad" "$work/bad/packets.csv:42: expected 8 columns, got 5"
set +e; err=$("$bin" report "$work/three" --out "$work/no/such/dir/r.html" 2>&1); rc=$?; set -e
[ $rc -eq 2 ] && grep -q "cannot create output file" <<< "$err" || fail "unwritable --out: exit $rc: $err"
echo "PASS"
