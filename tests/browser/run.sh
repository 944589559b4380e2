#!/bin/sh
# The replay's browser test (ctest browser/replay): writes a trial's replay with `culture sim`,
# installs playwright-core from package-lock.json (npm ci) into a work folder of the build tree,
# and drives Debian's Chromium (.ci/install-deps installs it) through tests/browser/replay_test.mjs.
#   run.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "error: $chromium not found (Debian package chromium; .ci/install-deps installs it)" >&2
  exit 1
fi
mkdir -p "$work/shots"
cp "$src/tests/browser/package.json" "$src/tests/browser/package-lock.json" \
   "$src/tests/browser/replay_test.mjs" "$work/"
cd "$work"
if ! cmp -s package-lock.json node_modules/.installed-lock 2>/dev/null; then
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json node_modules/.installed-lock
fi
"$culture" sim "$src/examples/boat.culture" --seed 7 --strategy defensive --budget 30 \
  --html trial.html
node replay_test.mjs trial.html shots
