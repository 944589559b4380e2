#!/bin/sh
# The reports lead with what they measured: every number of a culture report's headline is the
# store's (recomputed from `export-results` CSV by headline_check.py), its counterfactual ("cutting
# its cost to C would ...") is what a study of the culture with that one cost changed gives, it
# says why when the culture cannot be replayed, and a tournament's takeaway names the best reply
# the matches table gives. Seconds.
# Usage: headline.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
src=$2
. "$(dirname "$0")/../support/testlib.sh"
check="$src/tests/study/headline_check.py"
python=${CULTURE_PYTHON:-python3}

cp "$src/examples/seat.culture" "$work/seat.culture"
params="--trials 3 --agents 12 --budgets 0..8 --seed 5 --quiet"
"$culture" study culture "$work/seat.culture" $params --out "$work/seat"
"$culture" report "$work/seat" 2>/dev/null
grep -q "^## Headline" "$work/seat/report/summary.md" || fail "no headline section"
# The first headline's argument, with the cost the cut gives it, in a copy of the culture.
set -- $("$python" "$check" culture "$culture" "$work/seat" "$work/seat.culture")
[ $# -eq 3 ] || fail "headline_check.py printed no strategy, argument and cost"
sed "s/^\(argument $2 .*\) cost [0-9][0-9]*/\1 cost $3/" "$work/seat.culture" >"$work/cut.culture"
cmp -s "$work/seat.culture" "$work/cut.culture" && fail "the cost of $2 was not changed"
"$culture" study culture "$work/cut.culture" $params --out "$work/cut"
"$python" "$check" culture "$culture" "$work/seat" "$work/seat.culture" "$work/cut" >/dev/null

# A larger study is replayed on a sample, its first 200 agents (39,800 ordered pairs): the
# "instead of" numbers are those of the study of those 200 agents, the cut's the same for the
# edited culture.
"$culture" study culture "$work/seat.culture" --trials 1 --agents 202 --budgets 0..8 --seed 5 \
    --quiet --out "$work/big"
"$culture" report "$work/big" 2>/dev/null
sample="--trials 1 --agents 200 --budgets 0..8 --seed 5 --quiet"
"$culture" study culture "$work/seat.culture" $sample --out "$work/sample"
set -- $("$python" "$check" culture "$culture" "$work/big" "$work/seat.culture" "" "$work/sample")
sed "s/^\(argument $2 .*\) cost [0-9][0-9]*/\1 cost $3/" "$work/seat.culture" >"$work/cut2.culture"
"$culture" study culture "$work/cut2.culture" $sample --out "$work/sample_cut"
"$python" "$check" culture "$culture" "$work/big" "$work/seat.culture" "$work/sample_cut" \
    "$work/sample" >/dev/null

# Without the culture (moved away after the study), the report says why nothing is measured.
mv "$work/seat.culture" "$work/seat.moved"
"$culture" report "$work/seat" 2>/dev/null
grep -q "What cutting its cost would do is not measured: the culture file" \
    "$work/seat/report/summary.md" || fail "no reason given for the missing counterfactual"
# Changed since the study: not replayed either.
sed 's/cost 3/cost 4/' "$work/seat.moved" >"$work/seat.culture"
"$culture" report "$work/seat" 2>/dev/null
grep -q "has changed since the study" "$work/seat/report/summary.md" \
    || fail "a changed culture was replayed"

"$culture" study tournament "$src/examples/boat.culture" --agents 12 --trials 2 --budget 10 \
    --quiet --out "$work/tour"
"$culture" report "$work/tour" 2>/dev/null
[ -s "$work/tour/report/data/takeaway.txt" ] || fail "no takeaway for the figure"
"$python" "$check" tournament "$culture" "$work/tour"
echo "headline: ok"
