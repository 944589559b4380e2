#!/bin/sh
# Installs the package-lock.json of the current folder with `npm ci` (exact versions, no
# audit), again only when the lockfile changed since the last install: the browser tests'
# playwright-core and the playground page's CodeMirror and esbuild, in work folders of the
# build tree.
set -eu
command -v npm >/dev/null || { echo "error: npm is needed (Debian package npm)" >&2; exit 1; }
if ! cmp -s package-lock.json node_modules/.installed-lock 2>/dev/null; then
  npm ci --no-audit --no-fund --loglevel=error
  cp package-lock.json node_modules/.installed-lock
fi
