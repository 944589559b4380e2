#!/bin/sh
# The playground's browser test (ctest playground/page): installs playwright-core from
# tests/browser's package-lock.json (npm ci) into a work folder and drives Debian's Chromium
# through page_test.mjs; screenshots go to WORK_DIR/shots.
#   run.sh PLAYGROUND_HTML NATIVE_CULTURE SOURCE_DIR WORK_DIR
set -eu
page=$1 native=$2 src=$3 work=$4
sh "$src/tests/support/browser_work.sh" "$src" "$work" "$src/tests/playground/page_test.mjs"
cd "$work"
node page_test.mjs "$page" shots "$native" "$src"
