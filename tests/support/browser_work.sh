#!/bin/sh
# Prepares the work folder of a browser test: Debian's Chromium present, WORK_DIR/shots, the
# test script with tests/support/browser.mjs and tests/browser's package-lock.json beside it,
# playwright-core installed (npm_ci.sh).
#   browser_work.sh SOURCE_DIR WORK_DIR TEST_SCRIPT
set -eu
src=$1 work=$2 script=$3
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "error: $chromium not found (Debian package chromium; .ci/install-deps installs it)" >&2
  exit 1
fi
mkdir -p "$work/shots" "$work/support"
cp "$src/tests/browser/package.json" "$src/tests/browser/package-lock.json" "$script" "$work/"
cp "$src/tests/support/browser.mjs" "$work/support/"
cd "$work"
sh "$src/tests/support/npm_ci.sh"
