#!/usr/bin/env bash
# Hostile or careless input to `skyweave validate` / `skyweave run` (issue: reliability and security): each case
# must exit 2 with a message naming what was wrong, promptly, and leave no run folder behind.
# Usage: hostile_input_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
three=$src/scenarios/three-mav.yaml

# refuse PATTERN CMD...: exit status 2 within 10 s, output matching PATTERN, and no $tmp/never folder
refuse() {
  local pattern=$1
  shift
  local out rc
  out=$(timeout 10 "$@" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ] || ! grep -qE -- "$pattern" <<<"$out" || [ -e "$tmp/never" ]; then
    echo "FAIL: $* -> exit $rc, output: $out (want exit 2 and /$pattern/, no run folder)"
    failures=$((failures + 1))
  fi
  rm -rf "$tmp/never"
}

# seeds: no wrap-around of negative numbers, no saturation of overflowing ones
refuse "--seed: expected an integer in \[0, 18446744073709551615\], got '-1'" "$bin" run "$three" --seed -1 --out "$tmp/never"
refuse "got '18446744073709551616'" "$bin" run "$three" --seed 18446744073709551616 --out "$tmp/never"
sed 's/^seed: .*/seed: 99999999999999999999/' "$three" > "$tmp/seed.yaml"
refuse "seed.yaml:[0-9]+: field 'seed': expected an integer" "$bin" validate "$tmp/seed.yaml"
refuse "seed.yaml:[0-9]+: field 'seed'" "$bin" run "$tmp/seed.yaml" --out "$tmp/never"

# a speed the pacer cannot honour
refuse "--speed: expected 'max' or a factor of real time in \[0.001, 1e\+06\], got '1e-300'" \
  "$bin" run "$three" --speed 1e-300 --out "$tmp/never"

# positions far beyond the local plane
refuse "field 'vehicles.0.north_m': value 1e\+300 is outside \[-100000, 100000\]" \
  "$bin" run "$three" --set vehicles.0.north_m=1e300 --out "$tmp/never"

# --set keys with empty fields
refuse "--set network..range_m=5: empty field name" "$bin" run "$three" --set network..range_m=5 --out "$tmp/never"
refuse "--set .seed=5: empty field name" "$bin" run "$three" --set .seed=5 --out "$tmp/never"

# a second YAML document is not silently dropped
{ cat "$three"; printf -- '---\nname: second\n'; } > "$tmp/two-docs.yaml"
refuse "two-docs.yaml:[0-9]+: a second YAML document" "$bin" validate "$tmp/two-docs.yaml"

# billion laughs: 558 bytes that expand to 10^9 nodes
python3 - "$tmp/bomb.yaml" <<'PY'
import sys
y = 'a0: &a0 ["lol"]\n' + ''.join('a%d: &a%d [%s]\n' % (i, i, ','.join(['*a%d' % (i - 1)] * 9)) for i in range(1, 10))
open(sys.argv[1], 'w').write(y)
PY
refuse "bomb.yaml:[0-9]+: the scenario expands to more than 1000000 YAML nodes" "$bin" validate "$tmp/bomb.yaml"
refuse "bomb.yaml:[0-9]+: the scenario expands" "$bin" run "$tmp/bomb.yaml" --out "$tmp/never"

# endless input and text that is not UTF-8
refuse "/dev/zero: scenario file is larger than 16 MiB" "$bin" validate /dev/zero
printf 'name: "caf\xe9"\n' > "$tmp/latin1.yaml"
sed -n '2,$p' "$three" | grep -v '^name:' >> "$tmp/latin1.yaml"
refuse "latin1.yaml:1: 'caf...' is not valid UTF-8" "$bin" run "$tmp/latin1.yaml" --out "$tmp/never"

# ArduPilot parameters are checked where they are written, before anything runs
sed 's/^vehicles:/autopilot: {WPNAV_SPED: 500}\nvehicles:/' "$three" > "$tmp/ap.yaml"
refuse "ap.yaml:[0-9]+: field 'autopilot.WPNAV_SPED': unknown ArduCopter parameter 'WPNAV_SPED' \(did you mean WPNAV_SPEED\?\)" \
  "$bin" validate "$tmp/ap.yaml"
printf 'NOPE_PARAM 1\n' > "$tmp/bad.parm"
refuse "bad.parm:1: unknown ArduCopter parameter 'NOPE_PARAM'" "$bin" run "$three" --defaults "$tmp/bad.parm" --out "$tmp/never"

# misspelt keys name the key meant: scenario fields, network model settings, mission parameters; a key that came
# from --set is blamed on the option, not on a line of the file
refuse "^skyweave: --set vehicles.0.nrth_m=5: field 'vehicles.0.nrth_m': unknown field \\(did you mean north_m\\?\\)" \
  "$bin" run "$three" --set vehicles.0.nrth_m=5 --out "$tmp/never"
sed 's/^  model: range/  model: range\n  rnage_m: 40/' "$three" > "$tmp/net.yaml"
refuse "net.yaml:13: field 'rnage_m' \\(network\\): unknown field \\(did you mean range_m\\?\\)" "$bin" validate "$tmp/net.yaml"
refuse "^skyweave: --set vehicles.0.params.lotier_s=3: field 'lotier_s' \\(vehicle 1 mission 'takeoff-loiter-land' params\\): unknown field \\(did you mean loiter_s\\?\\)" \
  "$bin" run "$three" --set vehicles.0.params.lotier_s=3 --out "$tmp/never"

# ground-station options that cannot work are refused before the run folder exists
refuse "--gcs-bind notanaddress: not an IP address" "$bin" run "$three" --speed 1 --gcs-bind notanaddress --out "$tmp/never"
refuse "--gcs-tcp-port 65530: the ground-station TCP port of MAV 2 would be 65540" \
  "$bin" run "$three" --speed 1 --gcs-tcp-port 65530 --out "$tmp/never"
refuse "--gcs udp:127.0.0.1:x: bad address" "$bin" run "$three" --speed 1 --gcs udp:127.0.0.1:x --out "$tmp/never"

# signing required per link kind: a kind that does not exist, or no key to require
refuse "--signing-links serial: 'serial' is not a link kind" "$bin" run "$three" --signing-links serial --out "$tmp/never"
refuse "--signing-links tcp: needs a signing key" "$bin" run "$three" --signing-links tcp --out "$tmp/never"

# MAVs above id 255 repeat lower MAVs' MAVLink system ids: the shared UDP link leaves them off, and it is said
# (they shared system ids with lower MAVs there before); their own TCP ports are tested in src/io/gcs_links_test.cpp
printf 'name: many\nduration_s: 1\nvehicles:\n  - count: 260\n    spacing_north_m: 3\n    columns: 20\n' > "$tmp/many.yaml"
# (UDP only, --gcs-tcp-port 0: 260 TCP ports would collide with the port ranges of tests running beside this one)
out=$(timeout 30 "$bin" run "$tmp/many.yaml" --speed 1 --gcs-tcp-port 0 --gcs udp:127.0.0.1:9 --quiet --no-tlog \
  --out "$tmp/many" 2>&1)
grep -q "the shared UDP link carries MAVs 1..255 only; 5 MAVs above 255 (from MAV 256) are left off it" <<<"$out" ||
  { echo "FAIL: MAVs above 255 on the shared UDP link: $out"; failures=$((failures + 1)); }

# run folders that cannot be: an existing file, a path under a file, a dangling symlink (each aborted before)
touch "$tmp/a-file"
refuse "--out $tmp/a-file: exists and is not a folder" "$bin" run "$three" --out "$tmp/a-file"
refuse "--out $tmp/a-file/sub: cannot create the run folder" "$bin" run "$three" --out "$tmp/a-file/sub"
ln -s "$tmp/nowhere" "$tmp/dangling"
refuse "--out $tmp/dangling: a symbolic link to nothing" "$bin" run "$three" --out "$tmp/dangling"

# two runs into one folder at once: the second is refused; a reused folder loses the earlier run's files, saying so
"$bin" run "$three" --speed 1 --no-gcs --quiet --out "$tmp/shared" >/dev/null 2>&1 &
first=$!
for _ in $(seq 50); do [ -f "$tmp/shared/events.csv" ] && break; sleep 0.1; done
out=$(timeout 10 "$bin" run "$three" --quiet --out "$tmp/shared" 2>&1)
rc=$?
kill -INT $first 2>/dev/null
wait $first 2>/dev/null
if [ $rc -ne 2 ] || ! grep -q "another skyweave run is writing into this folder" <<<"$out"; then
  echo "FAIL: a second run into a busy folder -> exit $rc: $out"
  failures=$((failures + 1))
fi
touch "$tmp/shared/mav-9.tlog" "$tmp/shared/notes.txt"
out=$("$bin" run "$three" --quiet --no-tlog --out "$tmp/shared" 2>&1)
if ! grep -q "replacing [0-9]* files of an earlier run" <<<"$out" || [ -e "$tmp/shared/mav-9.tlog" ] || [ ! -e "$tmp/shared/notes.txt" ]; then
  echo "FAIL: a reused run folder: $out; $(ls "$tmp/shared")"
  failures=$((failures + 1))
fi

if [ $failures -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "all hostile-input cases refused with exit 2"
