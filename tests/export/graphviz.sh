#!/bin/sh
# `culture export --format svg|png` (ctest export/graphviz): the DOT drawing rendered by
# Graphviz, with the motion, hypotheses, facts and both roles drawn apart; a failed render is
# an error, never a success. Usage: graphviz.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
. "$(dirname "$0")/../support/testlib.sh"

"$culture" export "$src/examples/seat.culture" --format svg -o "$work/seat.svg"
grep -q "<svg" "$work/seat.svg" || fail "no SVG written"
grep -q "1: Seat.H.pro" "$work/seat.svg" || fail "node labels carry ids and names"
grep -q "I am older than you." "$work/seat.svg" || fail "node labels carry sentences"
grep -q 'stroke-dasharray' "$work/seat.svg" || fail "hypotheses are dashed"
grep -q '#c6dbef' "$work/seat.svg" || fail "the proponent's facts and motion are filled blue"
grep -q '#fdd0a2' "$work/seat.svg" || fail "the opponent's facts and motion are filled orange"
"$culture" export "$src/examples/boat.culture" --format png -o "$work/boat.png"
head -c 4 "$work/boat.png" | od -c | grep -q "P   N   G" || fail "no PNG written"
"$culture" export "$src/examples/seat.culture" --format svg > "$work/stdout.svg"
grep -q "<svg" "$work/stdout.svg" || fail "SVG to standard output"
status=0
"$culture" export "$src/examples/seat.culture" --format svg -o "$work/missing/x.svg" \
  2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "failed to write" "$work/err.txt" || fail "an unwritable output"
echo ok
