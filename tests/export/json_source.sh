#!/bin/sh
# `culture export --format json` (ctest export/json_source): compiled from source, each chunk
# carries its verifier's source text; loaded from a .cbin (which keeps no source), none does.
# Usage: json_source.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
. "$(dirname "$0")/../support/testlib.sh"

"$culture" export "$src/examples/seat.culture" --format json -o "$work/from_source.json"
grep -q '"source": "higher(age)"' "$work/from_source.json" || fail "Older.fact's source"
grep -q '"source": "self.health > healthy"' "$work/from_source.json" || fail "a hypothesis' source"
"$culture" build "$src/examples/seat.culture" -o "$work/seat.cbin"
"$culture" export "$work/seat.cbin" --format json -o "$work/from_cbin.json"
grep -q '"label": "Older.fact"' "$work/from_cbin.json" || fail "chunks exported from the .cbin"
if grep -q '"source": "higher' "$work/from_cbin.json"; then
  fail "a .cbin has no verifier source"
fi
echo ok
