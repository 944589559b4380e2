#!/bin/sh
# Builds build-wasm/playground.html (CMake target `playground`): copies the page's sources into a
# work folder of the build tree, installs CodeMirror and esbuild there from package-lock.json
# (npm ci, again only when the lockfile changed), and runs build.mjs.
#   build.sh PAGE_DIR WORK_DIR SOURCE_DIR CULTURE_WASM_JS OUT_HTML
set -eu
page=$1 work=$2 src=$3 glue=$4 out=$5
mkdir -p "$work"
cp -r "$page/src" "$page/build.mjs" "$page/template.html" "$page/style.css" \
  "$page/package.json" "$page/package-lock.json" "$work/"
cd "$work"
sh "$src/tests/support/npm_ci.sh"
node build.mjs "$src" "$glue" "$out"
