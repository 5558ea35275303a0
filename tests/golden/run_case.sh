#!/usr/bin/env bash
# Flies one golden case and checks (or, with --update, rewrites) its digests.
# Usage: run_case.sh SKYWEAVE GOLDEN_TOOL SOURCE_DIR CASE [--update]
set -euo pipefail
skyweave=$1 tool=$2 src=$3 case=$4 mode=${5:-check}
line=$(grep -E "^$case[[:space:]]" "$src/tests/golden/cases.txt") || { echo "golden: no case '$case' in cases.txt" >&2; exit 2; }
read -r -a words <<<"$line"
scenario=${words[2]}
args=("${words[@]:3}")
out=$(mktemp -d "${TMPDIR:-/tmp}/skyweave-golden-$case.XXXXXX")
trap 'rm -rf "$out"' EXIT
cd "$src"
# the relative scenario path is part of summary.json, so every case runs from the source folder
"$skyweave" run "$scenario" --out "$out/run" --speed max --threads 1 "${args[@]}" >"$out/stdout" 2>"$out/stderr" || {
  echo "golden $case: skyweave run failed:" >&2; cat "$out/stderr" >&2; exit 1; }
digest="$src/tests/golden/digests/$case.txt"
if [ "$mode" = "--update" ]; then
  "$tool" write "$digest" "$out/run" "$case: skyweave run $scenario ${args[*]}"
  echo "golden $case: wrote $digest"
else
  "$tool" check "$digest" "$out/run"
fi
