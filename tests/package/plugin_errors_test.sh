#!/usr/bin/env bash
# The loader's contract for bad mission libraries: a message naming the library (and the scenario line when the
# scenario named it) on stderr, exit status 2, no run folder.
# Usage: plugin_errors_test.sh SKYWEAVE_BIN SOURCE_DIR WRONG_VERSION.so NO_ENTRY.so THROWING.so CLASHING.so
set -u
bin=$1
src=$2
wrong_version=$3
no_entry=$4
throwing=$5
clashing=$6
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

# expect STATUS PATTERN CMD...: runs CMD, checks its exit status and that stderr+stdout match PATTERN
expect() {
  local want=$1 pattern=$2
  shift 2
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$want" ] || ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: $* -> exit $rc (want $want), output: $out (want /$pattern/)"
    failures=$((failures + 1))
  fi
}

scenario=$src/scenarios/three-mav.yaml
expect 2 "--missions: mission library $tmp/missing.so: no such file" "$bin" run "$scenario" --missions "$tmp/missing.so" --out "$tmp/never"
printf 'not an ELF file\n' > "$tmp/text.so"
expect 2 "--missions: mission library $tmp/text.so: cannot be loaded: .*text.so" "$bin" validate "$scenario" --missions "$tmp/text.so"
expect 2 "mission library .*: not a skyweave mission plug-in \(no skyweave_register_missions_v1 entry point" \
  "$bin" run "$scenario" --missions "$no_entry" --out "$tmp/never"
expect 2 "mission library .*: built against skyweave 0.0.0-other, but this is skyweave [0-9]+\.[0-9]+\.[0-9]+; rebuild it" \
  "$bin" run "$scenario" --missions "$wrong_version" --out "$tmp/never"
expect 2 "mission library .*: registering its missions failed \(status 2\): this plug-in refuses to register \(test\)" \
  "$bin" list --missions "$throwing"
expect 2 "mission library .*: registers mission 'takeoff-loiter-land', which is already registered" \
  "$bin" validate "$scenario" --missions "$clashing"
[ ! -e "$tmp/never" ] || { echo "FAIL: a rejected run created its run folder"; failures=$((failures + 1)); }

# from the scenario: paths relative to its folder, errors name its line and the list entry
mkdir -p "$tmp/scn"
{ sed -n '/^name:/,/^network:/p' "$scenario" | grep -v '^network:'
  echo "missions:"
  echo "  - libmissing.so"
  sed -n '/^network:/,$p' "$scenario"; } > "$tmp/scn/with-missions.yaml"
line=$(grep -n "libmissing.so" "$tmp/scn/with-missions.yaml" | cut -d: -f1)
expect 2 "with-missions.yaml:$line: field 'missions.0': mission library $tmp/scn/libmissing.so: no such file" \
  "$bin" validate "$tmp/scn/with-missions.yaml"
expect 2 "with-missions.yaml:$line: field 'missions.0': mission library .*: no such file" \
  "$bin" run "$tmp/scn/with-missions.yaml" --out "$tmp/never"
cp "$wrong_version" "$tmp/scn/libmissing.so"
expect 2 "with-missions.yaml:$line: field 'missions.0': mission library $tmp/scn/libmissing.so: built against skyweave 0.0.0-other" \
  "$bin" validate "$tmp/scn/with-missions.yaml"
sed 's/^  - libmissing.so/  lib: x.so/' "$tmp/scn/with-missions.yaml" > "$tmp/scn/not-a-list.yaml"
expect 2 "not-a-list.yaml:[0-9]+: field 'missions': expected a list of mission library files" "$bin" validate "$tmp/scn/not-a-list.yaml"
[ ! -e "$tmp/never" ] || { echo "FAIL: a rejected run created its run folder"; failures=$((failures + 1)); }

if [ "$failures" -ne 0 ]; then
  echo "$failures mission plug-in check(s) failed"
  exit 1
fi
echo "all mission plug-in checks passed"
