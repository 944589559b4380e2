#!/bin/sh
# kill -9 at random moments of progress, then --resume: the final store has the content of an
# uninterrupted run. A real run (small sizes, a few seconds); the loop (tests/support/testlib.sh)
# insists that at least one kill left a partial store. Usage: study_resume.sh CULTURE_BINARY
set -eu
culture=$1
. "$(dirname "$0")/../support/testlib.sh"
trials=600
args="--trials $trials --agents 16 --budgets 0..30 --seed 11 --threads 2 --quiet"

# shellcheck disable=SC2086
"$culture" study random $args --out "$work/whole" 2>/dev/null
want=$("$culture" export-results "$work/whole" --digest)

units() {
    if "$culture" export-results "$work/killed" --csv "$work/trials.csv" --table trials 2>/dev/null; then
        echo $(($(wc -l <"$work/trials.csv") - 1))
    else
        echo 0
    fi
}
# shellcheck disable=SC2086
kill_resume 4 "$trials" units "$culture" study random $args --out "$work/killed"
got=$("$culture" export-results "$work/killed" --digest)
[ "$got" = "$want" ] || fail "resumed store $got differs from the uninterrupted $want"
echo "study resume after kill -9: ok"
