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
# The ranking's cells: one decimal everywhere, a zero too (the motion's "at most" was "0%").
grep -q '^| `Seat` (motion) | cost 0 | 0.0% | 0.0% |' "$work/seat/report/summary.md" \
    || fail "the motion's ranking row: $(grep '(motion)' "$work/seat/report/summary.md" | head -1)"
# cut_copy CULTURE OUT ARGUMENT COST: a copy of CULTURE whose ARGUMENT costs COST ("1", or "1/3"
# for hypothesis / fact), as the headline's cut says.
cut_copy() {
    case $4 in
    */*) cost="cost hypothesis ${4%/*}, fact ${4#*/}" ;;
    *) cost="cost $4" ;;
    esac
    sed "s/^\(argument $3 .*\) cost [^{]*{/\1 $cost {/" "$1" >"$2"
    cmp -s "$1" "$2" && fail "the cost of $3 was not changed"
    return 0
}
# The first headline's argument, with the cost the cut gives it, in a copy of the culture.
set -- $("$python" "$check" culture "$culture" "$work/seat" "$work/seat.culture")
[ $# -eq 3 ] || fail "headline_check.py printed no strategy, argument and cost"
cut_copy "$work/seat.culture" "$work/cut.culture" "$2" "$3"
"$culture" study culture "$work/cut.culture" $params --out "$work/cut"
"$python" "$check" culture "$culture" "$work/seat" "$work/seat.culture" "$work/cut" >/dev/null
# Seat's arguments peak at g = 0, where nothing that costs is affordable, cut or not: the cut is
# shown at the first budget affording it (the check recomputes which), and says so.
grep -q "at g = 0 (instead of\|at g = 0 (unchanged)" "$work/seat/report/summary.md" \
    && fail "the cut is measured at a g = 0 peak"
grep -q "At its peak, g = 0, the cut changes nothing" "$work/seat/report/summary.md" \
    || fail "the cut moved off the g = 0 peak without saying why"

# A number the cut does not move reads "(unchanged)", never "(instead of" the same number:
# exam_hall's AccessibleSeating at g = 2 (its cut cost), 13.3% of the dialogues either way.
cp "$src/examples/exam_hall.culture" "$work/exam.culture"
exam="--trials 1 --agents 6 --budgets 0..8 --seed 1 --quiet"
"$culture" study culture "$work/exam.culture" $exam --out "$work/exam"
"$culture" report "$work/exam" 2>/dev/null
grep -q "[0-9]% at g = [0-9]* (unchanged)" "$work/exam/report/summary.md" \
    || fail "no unchanged share at the cut's budget"
set -- $("$python" "$check" culture "$culture" "$work/exam" "$work/exam.culture")
cut_copy "$work/exam.culture" "$work/exam_cut.culture" "$2" "$3"
"$culture" study culture "$work/exam_cut.culture" $exam --out "$work/exam_cut"
"$python" "$check" culture "$culture" "$work/exam" "$work/exam.culture" "$work/exam_cut" \
    >/dev/null

# No budget studied affords the cut cost (WorseHealth at 8, cut to 4, budgets 0..3): the
# headline says the cut changes nothing there rather than quote equal numbers.
sed "s/^\(argument WorseHealth .*\) cost 3/\1 cost 8/" "$work/seat.culture" >"$work/dear.culture"
"$culture" study culture "$work/dear.culture" --trials 3 --agents 12 --budgets 0..3 --seed 5 \
    --quiet --out "$work/dear"
"$culture" report "$work/dear" 2>/dev/null
grep -q "would change nothing the study can show" "$work/dear/report/summary.md" \
    || fail "a cut no budget affords was measured"
"$python" "$check" culture "$culture" "$work/dear" "$work/dear.culture" >/dev/null

# An argument whose forms cost differently (split_costs' B given hypothesis 4, fact 7): the
# headline says "cost 4 / 7 (hypothesis / fact)", the cut halves each form ("2 / 3"), and the
# study of a copy costing that is the cut's; a headline misquoting the cost fails the check.
sed "s/^\(argument B .*\) cost 7/\1 cost hypothesis 4, fact 7/" \
    "$src/tests/golden/good/split_costs.culture" >"$work/split.culture"
split="--trials 3 --agents 12 --budgets 0..8 --seed 5 --quiet"
"$culture" study culture "$work/split.culture" $split --out "$work/split"
"$culture" report "$work/split" 2>/dev/null
grep -q '`B` (cost 4 / 7 (hypothesis / fact))' "$work/split/report/summary.md" \
    || fail "no split cost in the headline"
set -- $("$python" "$check" culture "$culture" "$work/split" "$work/split.culture")
[ "$3" = "2/3" ] || fail "the split cost's cut is '$3', not 2/3"
cut_copy "$work/split.culture" "$work/split_cut.culture" "$2" "$3"
"$culture" study culture "$work/split_cut.culture" $split --out "$work/split_cut"
"$python" "$check" culture "$culture" "$work/split" "$work/split.culture" "$work/split_cut" \
    >/dev/null
cp -r "$work/split" "$work/split_misquoted"
sed -i 's|(cost 4 / 7 (hypothesis|(cost 5 / 7 (hypothesis|' "$work/split_misquoted/report/summary.md"
"$python" "$check" culture "$culture" "$work/split_misquoted" "$work/split.culture" \
    >/dev/null 2>&1 && fail "a misquoted split cost passed the check"

# A larger study is replayed on a sample, its first 200 agents (39,800 ordered pairs): the
# "instead of" numbers are those of the study of those 200 agents, the cut's the same for the
# edited culture.
"$culture" study culture "$work/seat.culture" --trials 1 --agents 202 --budgets 0..8 --seed 5 \
    --quiet --out "$work/big"
"$culture" report "$work/big" 2>/dev/null
sample="--trials 1 --agents 200 --budgets 0..8 --seed 5 --quiet"
"$culture" study culture "$work/seat.culture" $sample --out "$work/sample"
set -- $("$python" "$check" culture "$culture" "$work/big" "$work/seat.culture" "" "$work/sample")
cut_copy "$work/seat.culture" "$work/cut2.culture" "$2" "$3"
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
# Strategies whose names start with a vowel: "an offensive one" (it said "a offensive one").
"$culture" study tournament "$src/examples/boat.culture" --agents 12 --budget 10 \
    --strategies offensive,assured --quiet --out "$work/tour2"
"$culture" report "$work/tour2" 2>/dev/null
"$python" "$check" tournament "$culture" "$work/tour2"
echo "headline: ok"
