#!/usr/bin/env bash
# The run report in a browser: flies a three-MAV run, a short node-to-node link test and a 1000-MAV benchmark
# swarm, writes each one's report, and opens them from disk in Debian's headless Chromium through Playwright
# (tests/web/report_test.js): no page error, nothing fetched, every plot with data, the plots each run must have,
# screenshots saved; the 1000-MAV report under 20 MB and ready in under 5 s.
# Usage: report_web_test.sh SKYWEAVE_BIN SOURCE_DIR ARTIFACT_DIR
# Needs /usr/bin/chromium and tests/web/node_modules (scripts/install-test-deps installs both).
set -euo pipefail
bin=$1
src=$2
artifacts=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -x /usr/bin/chromium ] || { echo "FAIL: /usr/bin/chromium missing: run scripts/install-test-deps" >&2; exit 1; }
[ -d "$src/tests/web/node_modules/playwright-core" ] ||
  { echo "FAIL: tests/web/node_modules missing: run scripts/install-test-deps" >&2; exit 1; }
mkdir -p "$artifacts"
run() { "$bin" run "$@" --quiet --no-tlog > /dev/null 2>&1; }

run "$src/scenarios/three-mav.yaml" --out "$work/three-mav"
run "$src/scenarios/node-to-node.yaml" --out "$work/node-to-node" \
  --set vehicles.1.params.packets_per_stop=100 --set vehicles.1.params.rate_hz=20
# the benchmark swarm at 1000 MAVs (scenarios/bench-swarm.yaml, as `skyweave bench` sizes it), loitering 10 s
run "$src/scenarios/bench-swarm.yaml" --out "$work/swarm-1000" --threads 2 \
  --set vehicles.0.count=1000 --set vehicles.0.columns=32 --set vehicles.0.params.loiter_s=10
for r in three-mav node-to-node swarm-1000; do
  "$bin" report "$work/$r" --out "$work/$r/report.html" > /dev/null
  cp "$work/$r/report.html" "$artifacts/$r-report.html"
done

node "$src/tests/web/report_test.js" --artifacts "$artifacts" \
  --expect timeline,q-rel_alt_m,q-speed_m_s,paths,by-distance,over-time,app-traffic,delay-cdf,col-current_a,col-energy_j \
  "$work/three-mav/report.html"
node "$src/tests/web/report_test.js" --artifacts "$artifacts" \
  --expect timeline,q-rel_alt_m,paths,by-distance,by-rss,stops,over-time,app-traffic,air-traffic,delay-cdf,losses \
  "$work/node-to-node/report.html"
node "$src/tests/web/report_test.js" --artifacts "$artifacts" --max-bytes 20000000 --max-load-ms 5000 \
  --expect timeline,q-rel_alt_m,q-speed_m_s,paths,by-distance,app-traffic,delay-cdf \
  "$work/swarm-1000/report.html"
