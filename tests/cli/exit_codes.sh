#!/bin/sh
# The one error contract (runtime/base/include/culture/base/error.h, README "Exit status"), the
# same for every study, store and simulator command: 1 the input is wrong (a culture that cannot
# be studied, a foreign or mismatched store), 2 usage or I/O (a bad option value, a file that
# cannot be written), 3 internal. Each case asserts the exact status and the message.
# Usage: exit_codes.sh path/to/culture SOURCE_DIR [strict]: `strict` runs only the options read
# strictly and the limits (seconds even under ASan and UBSan, which CI runs them under).
set -u
CULTURE="$1"
SRC="$2"
MODE="${3:-all}"
. "$(dirname "$0")/../support/testlib.sh"
failures=0

BOAT="$SRC/examples/boat.culture"
SEAT="$SRC/examples/seat.culture"
NO_MOTION="$SRC/tests/study/no_motion.culture"
SMALL="--trials 1 --agents 4 --budgets 0..3 --quiet"
SIM="--budget 30 --privacy-agents 20 --privacy-dialogues 20 --quiet"

if [ "$MODE" = all ]; then
# 2: usage. The same kind of mistake gives the same status in study and sim.
expect study-unknown-strategy 2 "culture study: error: --strategies: unknown strategy 'sneaky'" -- \
  study culture "$SEAT" $SMALL --strategies sneaky --out "$work/s0"
expect sim-unknown-strategy 2 "culture sim: error: unknown strategy 'sneaky'" -- \
  sim "$BOAT" --strategy sneaky --budget 30
expect sim-study-unknown-strategy 2 "unknown strategy 'sneaky'" -- \
  sim "$BOAT" --trials 1 $SIM --strategies sneaky --out "$work/s1"
expect study-bad-shard 2 "--shard '3/2'" -- study culture "$SEAT" $SMALL --shard 3/2 --out "$work/s2"
expect sim-trials-without-out 2 "needs --out" -- sim "$BOAT" --trials 2 --budget 30
expect export-nothing-asked 2 "give --csv FILE or --digest" -- export-results "$work"

# 1: the input is wrong.
expect study-no-motion 1 "declares no motion" -- study culture "$NO_MOTION" $SMALL --out "$work/s3"
expect report-no-store 1 "no results store here" -- report "$work/none"
expect export-no-store 1 "no results store here" -- export-results "$work/none" --digest

# A store to work on.
"$CULTURE" study culture "$SEAT" $SMALL --out "$work/seat" 2>/dev/null ||
  fail "a small study of seat.culture"
expect study-twice 1 "already holds a results store" -- study culture "$SEAT" $SMALL --out "$work/seat"
expect resume-other-params 1 "parameters differ" -- \
  study culture "$SEAT" --trials 2 --agents 4 --budgets 0..3 --quiet --resume --out "$work/seat"
"$CULTURE" sim "$BOAT" --trials 1 $SIM --strategies defensive --out "$work/sim" >/dev/null 2>&1 ||
  fail "a small boat study"
expect merge-other-kind 1 'holds a `sim` study' -- merge "$work/merged" "$work/seat" "$work/sim"
# A --table the store does not have is a name on the command line (it was exit 1, a bad store).
expect export-unknown-table 2 "--table audits: the culture study's store has no such table (tables: trials, budgets, privacy, audit); did you mean \`audit\`?" -- \
  export-results "$work/seat" --csv - --table audits

# 2: every "cannot write", whichever command and output.
if [ -w /dev/full ]; then
  expect sim-svg-full 2 "No space left" -- sim "$BOAT" --budget 30 --svg /dev/full
  expect sim-html-full 2 "No space left" -- sim "$BOAT" --budget 30 --html /dev/full
  expect export-csv-full 2 "No space left" -- export-results "$work/seat" --csv /dev/full
fi
mkdir -p "$work/ro"
touch "$work/ro/file"
chmod a-w "$work/ro"
if ! touch "$work/ro/probe" 2>/dev/null; then # not root
  expect sim-svg-readonly 2 "" -- sim "$BOAT" --budget 30 --svg "$work/ro/t.svg"
  expect export-csv-readonly 2 "" -- export-results "$work/seat" --csv "$work/ro/t.csv"
  expect study-out-readonly 2 "" -- study culture "$SEAT" $SMALL --out "$work/ro/study"
  expect sim-out-readonly 2 "" -- sim "$BOAT" --trials 1 $SIM --strategies defensive --out "$work/ro/sim"
  expect report-out-readonly 2 "" -- report "$work/seat" --out "$work/ro/report"
fi
chmod u+w "$work/ro"
fi

# Options read strictly (issue 21): never saturated, no empty list items, nothing ignored. These
# also run under UBSan in CI (the 2g of the largest budget is computed without overflow).
expect seed-negative 2 "--seed: -1: out of range (give 0..18446744073709551615)" -- study culture "$SEAT" $SMALL --seed -1 --out "$work/o1"
expect seed-not-integer 2 "--seed: 1x: not an integer" -- sim "$BOAT" --budget 30 --seed 1x
expect seed-2-64 2 "out of range" -- study culture "$SEAT" $SMALL --seed 18446744073709551616 --out "$work/o2"
expect seed-huge 2 "out of range" -- sim "$BOAT" --budget 30 --seed 99999999999999999999999
expect trials-2-63 2 "out of range" -- study culture "$SEAT" --trials 9223372036854775808 --out "$work/o3"
expect study-trials-limit 2 "--trials 2000000: at most 1000000" -- study culture "$SEAT" --trials 2000000 --out "$work/o4"
expect sim-trials-2-63 2 "out of range" -- sim "$BOAT" --budget 30 --trials 9223372036854775808 --out "$work/o5"
expect study-empty-item 2 "empty item" -- study culture "$SEAT" $SMALL --strategies defensive, --out "$work/o6"
expect sim-empty-item 2 "empty item" -- sim "$BOAT" $SIM --trials 1 --strategies defensive, --out "$work/o7"
expect sim-trajectories-stdout 2 "--trajectories -: standard output carries the summary" -- sim "$BOAT" --budget 30 --trajectories -
expect sim-out-without-trials 2 "--out is an option of the study" -- sim "$BOAT" --budget 30 --out "$work/o8"
expect sim-resume-without-trials 2 "--resume is an option of the study" -- sim "$BOAT" --budget 30 --resume
expect sim-strategies-without-trials 2 "--strategies is an option of the study" -- sim "$BOAT" --budget 30 --strategies bogus
expect sim-privacy-without-trials 2 "--privacy-agents is an option of the study" -- sim "$BOAT" --budget 30 --privacy-agents 5
expect sim-html-with-trials 2 "--html shows one trial" -- sim "$BOAT" $SIM --trials 1 --html "$work/x.html" --out "$work/o9"
expect sim-budget-zero 2 "--budget" -- sim "$BOAT" --budget 0
expect sim-budget-int-max 2 "out of range" -- sim "$BOAT" --budget 2147483646
expect sim-budget-largest 0 "" -- sim "$BOAT" --budget 1000000000
grep -q "2g = 2000000000" "$work/out" || { echo "FAIL: 2g of the largest budget"; failures=$((failures + 1)); }

# Limits up front, with the figure named, before any store exists.
expect study-threads 2 "--threads" -- study culture "$SEAT" $SMALL --threads 5000 --out "$work/l1"
expect sim-threads 2 "--threads" -- sim "$BOAT" $SIM --trials 1 --threads 5000 --out "$work/l2"
expect study-agents-memory 2 "GiB" -- study culture "$SEAT" --agents 100000 --out "$work/l3"
expect sim-privacy-dialogues 2 "--privacy-dialogues" -- sim "$BOAT" --budget 30 --trials 1 --privacy-dialogues 4000000000 --out "$work/l4"
expect sim-privacy-agents 2 "--privacy-agents" -- sim "$BOAT" --budget 30 --trials 1 --privacy-agents 4000000000 --out "$work/l5"
# What a study's results would hold (options.h: report cells, audit rows, store rows).
expect study-report-cells 2 "--budgets 0..100000 --strategies random,min_cost,offensive,defensive: the report would summarise 400008 cells (4 strategies x 100002 budgets, the unlimited one included), at most 10000" -- \
  study random --trials 1 --agents 4 --budgets 0..100000 --quiet --out "$work/l6"
expect study-store-rows 2 "--trials 1000000: the store would hold 244000000 rows (1000000 trials x 4 strategies x 61 budgets, the unlimited one included), at most 100000000" -- \
  study random --trials 1000000 --agents 4 --quiet --out "$work/l7"
expect study-report-cells-edge 0 "" -- study random --trials 1 --agents 4 --budgets 0..2498 --quiet --out "$work/l8"
# 43 arguments x 4 strategies x 2002 budgets: the audit of a culture study.
cp "$SEAT" "$work/wide.culture"
i=0
while [ $i -lt 40 ]; do
  i=$((i + 1))
  printf 'argument Older%s "I am older than you." cost 2 {\n    fact: higher(age)\n    attacks Seat\n}\n' $i >>"$work/wide.culture"
done
expect study-audit-rows 2 "--budgets 0..2000: the audit would have 344344 rows (4 strategies x 2002 budgets x 43 arguments), at most 250000" -- \
  study culture "$work/wide.culture" --trials 1 --agents 4 --budgets 0..2000 --quiet --out "$work/l9"
rm -rf "$work/l8"
for d in l1 l2 l3 l4 l5 l6 l7 l9; do
  [ ! -e "$work/$d" ] || { echo "FAIL: a refused run created $d"; failures=$((failures + 1)); }
done

if [ "$MODE" = all ]; then
# A population that cannot be drawn (a constraint almost never met) is refused before a store
# exists, by the study and by the simulator.
sed -e 's/^feature age: int 0..120 cost 2 unit "year", "years"$/&\nfeature code: int 0..2000000000 cost 1/' \
  -e 's/^    health ~ { healthy: 6, minor: 3, chronic: 2, serious: 1 }$/&\n    require self.code == 7/' \
  -e 's/^agent belle   { age = 60, health = minor }$/agent belle { age = 60, health = minor, code = 7 }/' \
  -e 's/^agent cadence { age = 45, health = serious }$/agent cadence { age = 45, health = serious, code = 7 }/' \
  -e 's/{ age = \([0-9]*\), health = \([a-z]*\) }/{ age = \1, health = \2, code = 7 }/g' \
  "$SEAT" > "$work/rare.culture"
expect study-undrawable 1 "the population cannot be drawn" -- study culture "$work/rare.culture" $SMALL --out "$work/u1"
[ ! -e "$work/u1" ] || { echo "FAIL: an undrawable study created its store"; failures=$((failures + 1)); }

# Privacy costs near the largest a culture may have (2^31 - 1 in all): the histograms of the
# dialogues' privacy costs are sparse (a dense one up to the largest cost took gigabytes, exit 3
# under ulimit -v). Release only: the sanitizers' shadow memory needs more than the limit.
sed 's/^argument Older "I am older than you." cost 2 {$/argument Older "I am older than you." cost 400000000 {/' \
  "$SEAT" >"$work/costly.culture"
sed 's/^argument UndercoverOps "I am on an undercover operation." cost 20 /argument UndercoverOps "I am on an undercover operation." cost 400000000 /' \
  "$BOAT" >"$work/costly_boat.culture"
grep -q 400000000 "$work/costly.culture" && grep -q 400000000 "$work/costly_boat.culture" ||
  { echo "FAIL: the costly cultures were not made"; failures=$((failures + 1)); }
for run in "study culture $work/costly.culture --trials 1 --agents 10 --budgets 0..3 --quiet --out $work/c1" \
           "sim $work/costly_boat.culture --trials 1 --strategies defensive $SIM --out $work/c2"; do
  status=0
  (ulimit -v 1500000 && $CULTURE $run) >/dev/null 2>"$work/err" || status=$?
  [ "$status" -eq 0 ] || { echo "FAIL costly privacy: exit $status: $run"; sed 's/^/  /' "$work/err" | head -3; failures=$((failures + 1)); }
done

# No output over the input, nor over another output; both outputs or neither.
cp "$SRC/examples/corridor.culture" "$work/corridor.culture"
expect sim-html-over-input 2 "is the input culture" -- sim "$work/corridor.culture" --budget 6 --html "$work/corridor.culture"
expect sim-svg-over-input 2 "is the input culture" -- sim "$work/corridor.culture" --budget 6 --svg "$work/corridor.culture"
cmp -s "$work/corridor.culture" "$SRC/examples/corridor.culture" || { echo "FAIL: the input was written"; failures=$((failures + 1)); }
expect sim-html-is-svg 2 "the same file" -- sim "$BOAT" --budget 30 --html "$work/same" --svg "$work/same"
if [ -w /dev/full ]; then
  expect sim-svg-ok-html-full 2 "No space left" -- sim "$BOAT" --budget 30 --svg "$work/kept.svg" --html /dev/full
  [ ! -e "$work/kept.svg" ] || { echo "FAIL: --svg written though --html failed"; failures=$((failures + 1)); }
fi

fi

[ "$failures" -eq 0 ] || fail "$failures case(s) of the error contract"
echo "exit codes: all cases as documented"
