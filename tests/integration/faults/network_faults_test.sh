#!/usr/bin/env bash
# Network faults (`network: faults:`, docs/scenario-format.md#network-faults) in a flown leader-follower run: a
# partition that cuts the route leader (MAV 1) off for 8 s while it turns makes its follower (MAV 2) drift from its
# 10 m gap, and the follower is back within its usual error once the window ends; packets.csv names every loss
# `partition` and has none outside the window. A total-loss window longer than the followers' lost_timeout_s makes
# them give up (failed outcome). Bad fault settings are exit 2 with file:line:field and no run folder.
# Usage: network_faults_test.sh SKYWEAVE_BIN SOURCE_DIR
bin=$1
src=$2
. "$(dirname "$0")/faults_lib.sh"
lf=$src/scenarios/leader-follower.yaml
run() { "$bin" run "$lf" --quiet --no-tlog --out "$@" >"$tmp/log" 2>&1 || fail "run $*: exit $? ($(cat "$tmp/log"))"; }

run "$tmp/clean"
run "$tmp/partition" --set 'network.faults=[{from_s: 48, to_s: 56, partition: [[1]]}]'
# the followers give up (checked below), so the run ends with exit 3: a MAV's mission failed
"$bin" run "$lf" --quiet --no-tlog --out "$tmp/blackout" --set 'network.faults=[{from_s: 48, to_s: 62, loss: total}]' \
  >"$tmp/log" 2>&1
rc=$?
[ "$rc" -eq 3 ] || fail "run with 14 s of total loss: exit $rc, want 3 ($(cat "$tmp/log"))"

python3 - "$tmp" <<'PY' || fail "the runs do not show the faults as expected (above)"
import csv, json, math, sys
tmp = sys.argv[1]

def gap_error(run):  # |distance(MAV 1, MAV 2) - 10 m| by telemetry time, from telemetry.csv
    pos = {}
    for r in csv.DictReader(open(f"{tmp}/{run}/telemetry.csv")):
        pos.setdefault(r["time_s"], {})[r["mav"]] = (float(r["lat_deg"]), float(r["lon_deg"]))
    err = {}
    for t, p in pos.items():
        if "1" in p and "2" in p:
            (la1, lo1), (la2, lo2) = p["1"], p["2"]
            dn = (la1 - la2) * 111320.0
            de = (lo1 - lo2) * 111320.0 * math.cos(math.radians(la1))
            err[float(t)] = abs(math.hypot(dn, de) - 10.0)
    return err

def worst(err, lo, hi):
    return max(e for t, e in err.items() if lo <= t < hi)

ok = True
def check(cond, what):
    global ok
    print(("ok   " if cond else "FAIL ") + what)
    ok = ok and cond

clean, part = gap_error("clean"), gap_error("partition")
for lo, hi in [(48, 64), (64, 100)]:
    print(f"MAV 2's gap error {lo}-{hi} s: worst {worst(clean, lo, hi):.2f} m undisturbed, {worst(part, lo, hi):.2f} m partitioned")
check(worst(clean, 48, 64) < 0.6, "undisturbed follower keeps its gap within 0.6 m at 48-64 s")
check(worst(part, 48, 64) > 2.0, "partitioned follower drifts more than 2 m from its gap during and just after the window")
check(worst(part, 64, 100) < 0.6, "partitioned follower is back within 0.6 m of its gap from 64 s on")

rows = list(csv.DictReader(open(f"{tmp}/partition/packets.csv")))
cut = [r for r in rows if r["loss"] == "partition"]
check(len(cut) > 100, f"{len(cut)} packet records lost to the partition")
check(all(48 <= float(r["tx_time_s"]) < 56 and r["delivered"] == "0" and r["rx_time_s"] == "" for r in cut),
      "every partition loss was sent inside the window and has no receive time")
check(all((r["src"] == "1") != (r["dst"] == "1") for r in cut), "every partition loss crosses the cut (MAV 1 <-> others)")
check(not any(r["delivered"] == "1" and 48 <= float(r["tx_time_s"]) < 56 and (r["src"] == "1") != (r["dst"] == "1")
              for r in rows), "nothing crossed the cut during the window")
inside = [r for r in rows if 48 <= float(r["tx_time_s"]) < 56 and r["src"] != "1" and r["dst"] != "1"]
check(inside and all(r["delivered"] == "1" for r in inside), f"{len(inside)} records inside MAV 2-5's group all delivered")
s = json.load(open(f"{tmp}/partition/summary.json"))
check(s["packet_losses"] == {"partition": len(cut)}, f"summary.json packet_losses {s['packet_losses']}")
check(all(m["outcome"] == "completed" for m in s["mavs"]), "every mission completes after the partition")

b = json.load(open(f"{tmp}/blackout/summary.json"))
outcomes = {m["id"]: m["outcome"] for m in b["mavs"]}
check(b["packet_losses"].get("total_loss", 0) > 0, f"total-loss window: packet_losses {b['packet_losses']}")
check(all(outcomes[i].startswith("failed") for i in (2, 3, 4, 5)),
      f"14 s of total loss (> lost_timeout_s 10 s): the followers give up {outcomes}")
sys.exit(0 if ok else 1)
PY

# bad fault settings: exit 2 naming file, line and field, no run folder
refuse() {
  local pattern=$1
  shift
  local out rc
  out=$(timeout 10 "$bin" run "$lf" --quiet --out "$tmp/never" "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qE -- "$pattern" <<<"$out" || [ -e "$tmp/never" ]; then
    fail "$* -> exit $rc, output: $out (want exit 2 and /$pattern/, no run folder)"
  fi
  rm -rf "$tmp/never"
}
refuse "field 'faults.0.to_s' \(network\): must be later than from_s \(50\)" --set 'network.faults=[{from_s: 50, to_s: 40, loss: total}]'
refuse "field 'faults.0.partition.0.0' \(network\): MAV 9 is not in the scenario" --set 'network.faults=[{from_s: 1, to_s: 2, partition: [[9]]}]'
refuse "field 'faults.0.partition.1.0' \(network\): MAV 1 is in two groups" --set 'network.faults=[{from_s: 1, to_s: 2, partition: [[1], [1]]}]'
refuse "field 'faults.0.lose' \(network\): unknown field" --set 'network.faults=[{from_s: 1, to_s: 2, loss: total, lose: 1}]'
sed 's/^  latency_ms: 1.0/  latency_ms: 1.0\n  faults:\n    - {from_s: 10, to_s: 20, loss: some}/' "$lf" >"$tmp/bad.yaml"
out=$("$bin" validate "$tmp/bad.yaml" 2>&1)
[ $? -eq 2 ] && grep -q "bad.yaml:[0-9]*: field 'faults.0.loss' (network): 'some' is not one of: total" <<<"$out" ||
  fail "validate of a bad loss kind: $out"

[ "$failures" -eq 0 ] || exit 1
echo "network faults: the partition and the total loss show in the flight and in packets.csv; bad settings refused"
