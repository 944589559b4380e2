#!/bin/sh
# kill -9 at random moments of progress, then --resume: the final store has the content of an uninterrupted
# run. A real run (small sizes, a few seconds); the test insists that at least one kill left a
# partial store (some trials committed, not all), so it cannot pass by killing finished runs.
# Usage: study_resume.sh CULTURE_BINARY
set -eu
culture=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
trials=600
args="--trials $trials --agents 16 --budgets 0..30 --seed 11 --threads 2 --quiet"

"$culture" study random $args --out "$work/whole" 2>/dev/null
want=$("$culture" export-results "$work/whole" --digest)

units() {
    if "$culture" export-results "$work/killed" --csv "$work/trials.csv" --table trials 2>/dev/null; then
        echo $(($(wc -l <"$work/trials.csv") - 1))
    else
        echo 0
    fi
}

partial=0
"$culture" study random $args --out "$work/killed" 2>/dev/null &
pid=$!
# Four kills, each at a random moment (0..300 ms) after the (re)started run has committed new
# trials: waiting for progress rather than for a fixed time keeps the test meaningful on a
# machine of any speed (units commit at least every half second).
for round in 1 2 3 4; do
    before=$(units)
    while kill -0 "$pid" 2>/dev/null && [ "$(units)" -le "$before" ]; do
        sleep 0.05
    done
    sleep "$(awk -v r="$round" 'BEGIN { srand(); print 0.3 * rand() }')"
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    n=$(units)
    echo "kill $round: $n of $trials trials committed"
    if [ "$n" -gt 0 ] && [ "$n" -lt "$trials" ]; then partial=1; fi
    "$culture" study random $args --resume --out "$work/killed" 2>/dev/null &
    pid=$!
done
wait "$pid"
[ "$partial" -eq 1 ] || fail "no kill interrupted the run mid-way (machine too fast: raise trials)"
got=$("$culture" export-results "$work/killed" --digest)
[ "$got" = "$want" ] || fail "resumed store $got differs from the uninterrupted $want"
echo "study resume after kill -9: ok"
