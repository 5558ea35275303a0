#!/bin/sh
# README.md's mission-parameter tables are exactly what `skyweave list --markdown` prints.
# usage: readme_missions_test.sh SKYWEAVE_BINARY SOURCE_DIR
set -eu
bin=$1
readme=$2/README.md
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" list --markdown > "$tmp/generated.md"
sed -n '/^<!-- begin: skyweave list --markdown/,/^<!-- end: skyweave list --markdown -->/p' "$readme" \
  | sed '1d;$d' > "$tmp/readme.md"
if [ ! -s "$tmp/readme.md" ]; then
  echo "README.md has no 'begin/end: skyweave list --markdown' block" >&2
  exit 1
fi
if ! diff -u "$tmp/readme.md" "$tmp/generated.md"; then
  echo "README.md's mission tables differ from 'skyweave list --markdown' (paste its output between the markers)" >&2
  exit 1
fi
