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
# A framework too large to draw is refused before Graphviz runs (it took minutes on a few
# hundred dense attacks): `attacks below` on 20 arguments is 836 expanded attacks.
{
  echo 'culture dense'
  echo 'feature x: int 0..9'
  echo 'motion A0 "m"'
  for i in $(seq 1 19); do echo "argument A$i \"a\" { fact: self.x > other.x attacks below }"; done
} > "$work/dense.culture"
status=0
"$culture" export "$work/dense.culture" --format svg -o "$work/dense.svg" 2> "$work/err.txt" \
  || status=$?
[ "$status" -eq 1 ] || fail "a framework too large to draw exits 1 (got $status)"
grep -q "78 nodes and 836 attacks, more than --format svg draws (at most 1000 nodes and 500 attacks" \
  "$work/err.txt" || fail "the refusal names the size and the limit: $(cat "$work/err.txt")"
[ ! -e "$work/dense.svg" ] || fail "nothing is written when the drawing is refused"
echo ok
