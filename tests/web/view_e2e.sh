#!/usr/bin/env bash
# Runs view_e2e.mjs when chromium is there (skipped with 77 otherwise: scripts/install-test-deps installs it).
set -euo pipefail
chromium="${SKYWEAVE_CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "skipped: no $chromium (scripts/install-test-deps installs Debian's chromium)"
  exit 77
fi
exec node "$(dirname "$0")/view_e2e.mjs" "$@"
