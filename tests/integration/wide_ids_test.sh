#!/usr/bin/env bash
# More than 255 MAVs (issue 12, item 3): tests/integration/data/wide-ids.yaml flies 300 MAVs (ids 1..300) to the end:
# every MAV lands and disarms; events.csv, telemetry.csv and packets.csv name MAVs above 255 by their own ids; each
# MAV has its mav-<id>.tlog, whose frames all carry that MAV's 8-bit system id (1 + (id - 1) mod 255: MAV 300 is
# system 45, MAV 256 system 1). Usage: wide_ids_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run "$src/tests/integration/data/wide-ids.yaml" --out "$tmp/run" --quiet >"$tmp/run.log" 2>&1 ||
  { echo "FAIL: the 300-MAV run exited $? ($(cat "$tmp/run.log"))"; exit 1; }
grep "finished at" "$tmp/run.log"
python3 - "$tmp/run" <<'PY'
import csv, json, os, struct, sys
run = sys.argv[1]
problems = []
j = json.load(open(f"{run}/summary.json"))
mavs = {m["id"]: m for m in j["mavs"]}
if sorted(mavs) != list(range(1, 301)):
    problems.append(f"summary.json has MAVs {min(mavs)}..{max(mavs)} ({len(mavs)}), want 1..300")
if not j["all_missions_finished"]:
    problems.append("not every mission finished")
for i, m in mavs.items():
    ev = m["events"]
    if m["outcome"] != "completed" or not ev.get("LAND") or not ev.get("DISARM") or ev["DISARM"][-1] < ev["LAND"][-1]:
        problems.append(f"MAV {i}: outcome {m['outcome']}, LAND {ev.get('LAND')}, DISARM {ev.get('DISARM')}")

events = list(csv.DictReader(open(f"{run}/events.csv")))
for i in (256, 300):
    kinds = [e["event"] for e in events if e["mav"] == str(i)]
    if not {"ARM", "TAKEOFF", "LAND", "DISARM"} <= set(kinds):
        problems.append(f"events.csv: MAV {i} has {kinds}")
last = {}
for row in csv.DictReader(open(f"{run}/telemetry.csv")):
    last[row["mav"]] = row
if len(last) != 300 or last.get("300", {}).get("armed") != "0":
    problems.append(f"telemetry.csv: {len(last)} MAVs, MAV 300 last row {last.get('300')}")
packets = list(csv.DictReader(open(f"{run}/packets.csv")))
if not any(p["src"] == "299" and p["dst"] == "300" and p["delivered"] == "1" for p in packets):
    problems.append("packets.csv: no delivered packet from MAV 299 to MAV 300")

def tlog_sysids(path):
    data, ids, at = open(path, "rb").read(), set(), 0
    while at < len(data):
        at += 8  # big-endian microseconds
        if data[at] != 0xFD:
            raise ValueError(f"{path}: not a MAVLink 2 frame at byte {at}")
        length, incompat = data[at + 1], data[at + 2]
        ids.add(data[at + 5])
        at += 10 + length + 2 + (13 if incompat & 1 else 0)
    return ids

for i in (1, 255, 256, 300):
    path = f"{run}/mav-{i}.tlog"
    want = i if i <= 255 else 1 + (i - 1) % 255
    if not os.path.exists(path):
        problems.append(f"no {path}")
    elif tlog_sysids(path) != {want}:
        problems.append(f"{path}: system ids {tlog_sysids(path)}, want {{{want}}}")
if len([f for f in os.listdir(run) if f.endswith(".tlog")]) != 300:
    problems.append("not 300 tlogs")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
PY
rc=$?
[ "$rc" -eq 0 ] && echo "300 MAVs landed and disarmed; outputs name them by their ids; tlogs carry their 8-bit system ids"
exit "$rc"
