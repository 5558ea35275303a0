#!/usr/bin/env bash
# `--view` never changes what a run writes (README "Watching a run"): the benchmark swarm (300 MAVs, 15 s simulated,
# tlogs on) flown without the view, with the view and nobody watching, and with headless Chromium watching
# (watch_view.mjs, paced so that the browser sees it fly) writes byte-identical files, summary.json less its two
# wall-clock fields. The watched run must
# have sent frames (its "view cost" line), so the frame path really ran beside the engine. Skipped (77) without
# chromium.
# usage: view_outputs_test.sh SKYWEAVE SOURCE_DIR NODE_MODULES WORK_DIR
set -euo pipefail
skyweave="$1" source="$2" modules="$3" work="$4"
chromium="${SKYWEAVE_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "skipped: no $chromium (scripts/install-test-deps installs Debian's chromium)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
fly() {  # NAME [--view]
  "$skyweave" run "$source/scenarios/bench-swarm.yaml" --out "$work/$1" --quiet --set vehicles.0.count=300 \
    --set vehicles.0.columns=17 --set duration_s=15 "${@:2}" >/dev/null 2>"$work/$1.err"
}
fly plain
fly unwatched --view
# paced (real time, 15 s, no ground-station ports): unpaced, the run ends before headless Chromium has connected, and
# at 5x (3 s) it ended before a busy machine (load 12) had started Chromium
fly watched --view --speed 1 --no-gcs &
pid=$!
url=""
for _ in $(seq 300); do
  url=$(grep -o 'http://127.0.0.1:[0-9]*/' "$work/watched.err" 2>/dev/null || true)
  [ -n "$url" ] && break
  sleep 0.1
done
[ -n "$url" ] || { echo "FAIL: the watched run printed no view address"; cat "$work/watched.err"; exit 1; }
node "$(dirname "$0")/watch_view.mjs" "$modules" "$url" >"$work/watched.fps"
wait "$pid"
python3 - "$work" <<'PY'
import json, os, re, sys
work = sys.argv[1]
def summary(path):
    j = json.load(open(path))
    for k in ("wall_time_s", "speed_x_real_time"):  # wall-clock fields: never the same twice
        j.pop(k)
    return j
files = sorted(os.listdir(os.path.join(work, "plain")))
assert "telemetry.csv" in files and any(f.endswith(".tlog") for f in files), files
for run in ("unwatched", "watched"):
    assert sorted(os.listdir(os.path.join(work, run))) == files, f"{run}: other files than without --view"
    for f in files:
        a, b = os.path.join(work, "plain", f), os.path.join(work, run, f)
        same = summary(a) == summary(b) if f == "summary.json" else open(a, "rb").read() == open(b, "rb").read()
        if not same:
            sys.exit(f"FAIL: {run}/{f} differs from the run without --view")
    print(f"ok: {run}: {len(files)} files identical to the run without --view")
cost = re.search(r"view cost: (\d+) snapshots.*; (\d+) frames sent", open(os.path.join(work, "watched.err")).read())
assert cost and int(cost.group(2)) >= 5, f"the watched run sent too few frames: {cost and cost.group(0)}"
print(f"ok: the watched run took {cost.group(1)} snapshots and sent {cost.group(2)} frames "
      f"(page: {open(os.path.join(work, 'watched.fps')).read().strip()})")
PY
