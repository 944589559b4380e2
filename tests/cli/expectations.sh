#!/bin/sh
# `culture test`: every example culture's expectations hold (exit 0 with a summary line), and a
# deliberately broken rule in a copy of an example fails them (exit 1), naming the expected and
# the actual winner and the argument that decided it.
#   expectations.sh CULTURE REPO
set -eu
culture=$1
repo=$2
. "$repo/tests/support/testlib.sh"

for f in "$repo"/examples/*.culture "$repo"/sim/cultures/*.culture; do
    "$culture" test "$f" > "$work/out.txt" 2>&1 || { cat "$work/out.txt"; fail "culture test $f"; }
    grep -q "expectations, \([0-9]*\) passed, 0 failed" "$work/out.txt" ||
        fail "$f: no summary line, or no expectations: $(cat "$work/out.txt")"
done

# Seat with its health rule inverted: WorseHealth now verifies for the healthier speaker, so
# Belle (older, and now "worse" in health) should win, and the expectations of Cadence fail.
sed 's/fact: higher(health)/fact: lower(health)/' "$repo/examples/seat.culture" > "$work/broken.culture"
! cmp -s "$repo/examples/seat.culture" "$work/broken.culture" || fail "the rule to break was not found"
status=0
"$culture" test "$work/broken.culture" > "$work/broken.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] || { cat "$work/broken.txt"; fail "a broken rule: exit $status, expected 1"; }
grep -q "error\[E074\]: expectation fails: expected Cadence (opp) wins by WorseHealth; Belle (opp) wins\|error\[E074\]: expectation fails: expected Cadence (pro) wins by WorseHealth; Belle (opp) wins by " "$work/broken.txt" ||
    { cat "$work/broken.txt"; fail "the failure does not say what was expected and what happened"; }
grep -q "note: \`[A-Za-z]*\` decided it" "$work/broken.txt" ||
    { cat "$work/broken.txt"; fail "the deciding argument is not named"; }
grep -q "why, under full information:" "$work/broken.txt" || fail "no explanation of why"
grep -q "expectations, [0-9]* passed, [1-9][0-9]* failed" "$work/broken.txt" || fail "no summary of the failures"

# exam_hall's rule order is pinned: without accessibility before resits, History's resit
# decides against Chemistry, and the expectation says so.
sed 's/attacks Hall, Resit, LargerCohort, BookedEarlier/attacks Hall, LargerCohort, BookedEarlier/' \
    "$repo/examples/exam_hall.culture" > "$work/hall.culture"
! cmp -s "$repo/examples/exam_hall.culture" "$work/hall.culture" || fail "exam_hall's rule was not found"
status=0
"$culture" test "$work/hall.culture" > "$work/hall.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] || { cat "$work/hall.txt"; fail "exam_hall without accessibility before resits: exit $status"; }
grep -q "expected Chemistry (pro) wins by AccessibleSeating; History (opp) wins by Resit instead" \
    "$work/hall.txt" || { cat "$work/hall.txt"; fail "the resit gap is not named"; }

# A culture without expectations passes and says so; one that does not compile exits 1.
printf 'culture bare\nmotion M "I go."\n' > "$work/bare.culture"
"$culture" test "$work/bare.culture" | grep -q "no expectations" || fail "a culture without expectations"
printf 'culture bad\nmotion M "I go."\nexpect nobody vs nobody: pro wins\n' > "$work/bad.culture"
status=0
"$culture" test "$work/bad.culture" > "$work/bad.txt" 2>&1 || status=$?
[ "$status" -eq 1 ] && grep -q "error\[E070\]" "$work/bad.txt" || fail "an unknown agent: exit $status"
# `culture table`: omega of every ordered pair with the same witness as `by`.
"$culture" table "$repo/examples/seat.culture" > "$work/table.txt"
grep -q "^belle  *cadence  *cadence (opp)  *WorseHealth (WorseHealth.H.opp)" "$work/table.txt" ||
    { cat "$work/table.txt"; fail "table: belle vs cadence"; }
"$culture" table "$repo/examples/four_way_stop.culture" --csv > "$work/table.csv"
[ "$(head -1 "$work/table.csv")" = "pro,opp,winner,winner_role,by,by_node" ] || fail "table --csv header"
[ "$(wc -l < "$work/table.csv")" -eq 13 ] || fail "table --csv: 4 agents make 12 ordered pairs"
grep -q "^ambulance,robotaxi,ambulance,pro,Emergency,Emergency" "$work/table.csv" || fail "table --csv row"
"$culture" table "$repo/examples/seat.culture" --draw 5 --seed 3 --json > "$work/table.json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['agents']) == 5 and len(d['pairs']) == 20, d" "$work/table.json" ||
    fail "table --draw 5 --json"
"$culture" table "$repo/examples/seat.culture" --draw 5 --seed 3 --json | cmp -s - "$work/table.json" || fail "table --draw is not deterministic"
status=0
"$culture" table "$repo/examples/seat.culture" --motion Older > /dev/null 2>&1 || status=$?
[ "$status" -eq 2 ] || fail "table --motion of a non-motion: exit $status, expected 2"
# `play --quiet` does not reprint the culture's warnings (here W003, an unread feature).
printf 'culture warned\nfeature unused: int 0..3 default 0\nfeature age: int 0..9\nmotion M "I go."\nargument A "I am older." { fact: self.age > other.age attacks M }\nagent a { age = 3 }\nagent b { age = 5 }\n' > "$work/warned.culture"
"$culture" play "$work/warned.culture" --pro a --opp b 2> "$work/warned.err" > /dev/null
grep -q "warning\[W003\]" "$work/warned.err" || fail "play without --quiet shows the warnings"
"$culture" play "$work/warned.culture" --pro a --opp b --quiet 2> "$work/quiet.err" > /dev/null
[ ! -s "$work/quiet.err" ] || fail "play --quiet printed: $(cat "$work/quiet.err")"
echo "ok"
