#!/bin/sh
# Threads the system refuses to start (ulimit -v here; ulimit -u is the same failure, but root is
# exempt from it) are an error message and exit 2, never a hang in the pool's cleanup or an
# abort, and no store is left behind. Not run under the sanitizers, whose shadow memory needs
# more address space than the limit leaves. Usage: threads.sh path/to/culture SOURCE_DIR
set -u
CULTURE="$1"
SRC="$2"
. "$(dirname "$0")/../support/testlib.sh"

run_limited() {
  (ulimit -v 300000 && timeout 120 "$CULTURE" "$@") > /dev/null 2> "$work/err"
}
status=0
run_limited study culture "$SRC/examples/seat.culture" --trials 1 --agents 400 --budgets 0..3 \
  --threads 400 --quiet --out "$work/study" || status=$?
[ "$status" -eq 2 ] || fail "study: exit $status (want 2): $(cat "$work/err")"
grep -q "cannot start 400 threads" "$work/err" || fail "study: $(cat "$work/err")"
[ ! -e "$work/study/results.sqlite" ] || fail "study: a store was left"
status=0
run_limited sim "$SRC/examples/boat.culture" --budget 30 --trials 50 --strategies defensive \
  --privacy-dialogues 0 --threads 100 --quiet --out "$work/sim" || status=$?
[ "$status" -eq 2 ] || fail "sim: exit $status (want 2): $(cat "$work/err")"
grep -q "cannot start 50 threads" "$work/err" || fail "sim (threads capped to its 50 units): $(cat "$work/err")"
[ ! -e "$work/sim/results.sqlite" ] || fail "sim: a store was left"
echo "thread creation failure: an error, exit 2"
