# Shared by the sweep tests (sourced): a scratch folder, the processes to stop at the end, failure counting, and
# sweep.csv without its wall-clock columns. Expects nothing; sets TMP and PIDS.

TMP=$(mktemp -d)
PIDS=()
failures=0
# stops what the test started (politely, then for good) and removes the scratch folder
cleanup() {
  local p
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null
  done
  rm -rf "$TMP"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# sweep.csv of 2 x 3 runs without its last three columns (wall_s, wall_time_s, speed_x_real_time: the wall clock's)
without_wall_time() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
assert rows[0][-3:] == ["wall_s", "wall_time_s", "speed_x_real_time"], rows[0][-3:]
assert len(rows) == 7, len(rows)
for r in rows:
    print(",".join(r[:-3]))
PY
}
