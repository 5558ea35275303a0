#!/usr/bin/env python3
"""`skyweave bench` in its short mode: tiny swarms, short runs. Checks the table's shape, that every figure is
positive and that the figures agree with each other and with bench.csv (x real time = simulated s / wall s,
vehicle-s per wall s = MAVs x that, medians within the min-max spread), the instruction counts when valgrind is
installed, and that bad options exit 2. Usage: bench_cli_test.py SKYWEAVE_BIN SOURCE_DIR"""
import csv
import shutil
import statistics
import subprocess
import sys
import tempfile

BIN, SRC = sys.argv[1], sys.argv[2]
SCENARIO = SRC + "/scenarios/bench-swarm.yaml"
MAVS, THREADS, REPEAT, DURATION_S = [2, 3], [1, 2], 3, 20.0
COLUMNS = ["MAVs", "threads", "runs", "simulated s", "wall s, median (min–max)", "× real time",
           "vehicle-s per wall s", "peak RSS per MAV", "packets delivered per wall s", "instructions per vehicle-s"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def close(a, b, rel, what):
    if abs(a - b) > rel * max(abs(a), abs(b)):
        fail(f"{what}: {a} vs {b}")


def bench(*args):
    return subprocess.run([BIN, "bench", "--scenario", SCENARIO, *args], capture_output=True, text=True, timeout=600)


def table_rows(stdout):
    lines = [l for l in stdout.splitlines() if l.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    if header != COLUMNS:
        fail(f"table header {header}")
    return [[c.strip() for c in l.strip("|").split("|")] for l in lines[2:]]


def check_row(row, counted, csv_runs):
    mavs, threads, runs = int(row[0]), int(row[1]), int(row[2])
    sim_s = float(row[3])
    wall_med, spread = row[4].split(" ", 1)
    wall_med = float(wall_med)
    wall_min, wall_max = (float(x) for x in spread.strip("()").split("–"))
    xrt, vps = float(row[5]), float(row[6])
    rss_kib = float(row[7].removesuffix(" KiB"))
    pkts = float(row[8])
    if runs != REPEAT or sim_s != DURATION_S:
        fail(f"row {row}: runs {runs}, simulated {sim_s}")
    if not (0 < wall_min <= wall_med <= wall_max) or min(xrt, vps, rss_kib, pkts) <= 0:
        fail(f"row {row}: figures must be positive and the median within its spread")
    # the table prints wall s to 3 decimals: for a run of ~20 ms that rounding alone is 2.5 %, so it widens the 2 %
    close(xrt, sim_s / wall_med, 0.02 + 0.0005 / wall_med, "x real time vs simulated / wall")
    close(vps, mavs * xrt, 0.02, "vehicle-s per wall s vs MAVs x real time")
    mine = [r for r in csv_runs if int(r["mavs"]) == mavs and int(r["threads"]) == threads and r["repetition"] != "instructions"]
    if len(mine) != REPEAT:
        fail(f"bench.csv: {len(mine)} rows for {mavs} MAVs, {threads} threads")
    close(wall_med, statistics.median(float(r["wall_s"]) for r in mine), 0.02, "median wall vs bench.csv")
    close(rss_kib, statistics.median(float(r["peak_rss_kib"]) for r in mine) / mavs, 0.02, "RSS per MAV vs bench.csv")
    if any(float(r["cpu_s"]) <= 0 or int(r["packets_delivered"]) <= 0 for r in mine):
        fail(f"bench.csv: cpu time and delivered packets must be positive: {mine}")
    if counted and threads == THREADS[0]:
        ips = float(row[9].removesuffix(" M")) * 1e6
        rec = [r for r in csv_runs if int(r["mavs"]) == mavs and r["repetition"] == "instructions"]
        if len(rec) != 1:
            fail(f"bench.csv: instruction run for {mavs} MAVs")
        close(ips, int(rec[0]["instructions"]) / (mavs * float(rec[0]["sim_s"])), 0.01, "instructions per vehicle-s")
        if not 1e5 < ips < 1e9:
            fail(f"instructions per vehicle-s {ips} implausible")
    elif row[9] != "—":
        fail(f"row {row}: instructions only in the counted rows")


def main():
    out = tempfile.mkdtemp()
    try:
        counted = shutil.which("valgrind") is not None
        args = ["--mavs", ",".join(map(str, MAVS)), "--threads", ",".join(map(str, THREADS)), "--repeat", str(REPEAT),
                "--duration", str(DURATION_S), "--out", out]
        if counted:
            args += ["--instructions", "--instructions-duration", "1"]
        else:
            print("valgrind not installed: instruction counts not checked")
        r = bench(*args)
        if r.returncode != 0:
            fail(f"bench exit {r.returncode}: {r.stderr}")
        rows = table_rows(r.stdout)
        if [(int(x[0]), int(x[1])) for x in rows] != [(m, t) for m in MAVS for t in THREADS]:
            fail(f"rows {rows}")
        with open(out + "/bench.csv") as f:
            csv_runs = list(csv.DictReader(f))
        if len(csv_runs) != len(rows) * REPEAT + (len(MAVS) if counted else 0):
            fail(f"bench.csv has {len(csv_runs)} rows")
        for row in rows:
            check_row(row, counted, csv_runs)
        for bad in (["--mavs", "0"], ["--threads", "0"], ["--repeat", "0"], ["--scenario", out + "/none.yaml"]):
            r = subprocess.run([BIN, "bench", *bad], capture_output=True, text=True, timeout=60)
            if r.returncode != 2 or not r.stderr:
                fail(f"bench {bad}: want exit 2 with a message, got {r.returncode}: {r.stderr}")
        print("ok:", len(rows), "rows")
    finally:
        shutil.rmtree(out)


main()
