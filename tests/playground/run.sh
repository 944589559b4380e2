#!/bin/sh
# The playground's browser test (ctest playground/page): installs playwright-core from
# tests/browser's package-lock.json (npm ci) into a work folder and drives Debian's Chromium
# through page_test.mjs; screenshots go to WORK_DIR/shots.
#   run.sh PLAYGROUND_HTML NATIVE_CULTURE SOURCE_DIR WORK_DIR
set -eu
page=$1 native=$2 src=$3 work=$4
chromium=${CHROMIUM:-/usr/bin/chromium}
if [ ! -x "$chromium" ]; then
  echo "error: $chromium not found (Debian package chromium; .ci/install-deps installs it)" >&2
  exit 1
fi
mkdir -p "$work/shots"
cp "$src/tests/browser/package.json" "$src/tests/browser/package-lock.json" \
   "$src/tests/playground/page_test.mjs" "$work/"
cd "$work"
sh "$src/tests/support/npm_ci.sh"
node page_test.mjs "$page" shots "$native" "$src"
