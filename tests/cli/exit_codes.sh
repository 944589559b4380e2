#!/bin/sh
# The one error contract (runtime/base/include/culture/base/error.h, README "Exit status"), the
# same for every study, store and simulator command: 1 the input is wrong (a culture that cannot
# be studied, a foreign or mismatched store), 2 usage or I/O (a bad option value, a file that
# cannot be written), 3 internal. Each case asserts the exact status and the message.
# Usage: exit_codes.sh path/to/culture SOURCE_DIR
set -u
CULTURE="$1"
SRC="$2"
. "$(dirname "$0")/../support/testlib.sh"
failures=0

# expect NAME EXPECTED_EXIT STDERR_SUBSTRING -- ARGS...
expect() {
    name=$1 code=$2 err=$3
    shift 4
    "$CULTURE" "$@" >"$work/out" 2>"$work/err"
    actual=$?
    if [ "$actual" != "$code" ] || { [ -n "$err" ] && ! grep -qF -- "$err" "$work/err"; }; then
        echo "FAIL $name: exit $actual (want $code), stderr:"
        sed 's/^/  /' "$work/err" | head -5
        failures=$((failures + 1))
    fi
}

BOAT="$SRC/examples/boat.culture"
SEAT="$SRC/examples/seat.culture"
NO_MOTION="$SRC/tests/study/no_motion.culture"
SMALL="--trials 1 --agents 4 --budgets 0..3 --quiet"
SIM="--budget 30 --privacy-agents 20 --privacy-dialogues 20 --quiet"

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

[ "$failures" -eq 0 ] || fail "$failures case(s) of the error contract"
echo "exit codes: all cases as documented"
