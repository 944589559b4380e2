#!/bin/sh
# `culture sim --trials` killed with kill -9 at random moments, then `--resume`d: the final store
# has the content digest of an uninterrupted run (which ran with one thread, the killed ones with
# two). The loop (tests/support/testlib.sh) kills at moments of progress and insists that at
# least one kill left a partial store. `--resume` with other parameters is refused,
# naming each one that differs. A few seconds. Usage: resume.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
boat=$2/examples/boat.culture
. "$(dirname "$0")/../support/testlib.sh"
# 2 strategies x 40 trials + 2 privacy-experiment units, and kills within a quarter of the
# uninterrupted run's time after progress: so they land mid-run however fast the physics (with
# 24 trials and up to 300 ms the boat-4 physics on an idle machine finished before every kill).
trials=40
units_total=82
args="--trials $trials --strategies min_cost,defensive --budget 30 --seed 5 --privacy-agents 200
  --privacy-dialogues 4000 --quiet"

start=$(date +%s%N)
# shellcheck disable=SC2086
"$culture" sim "$boat" $args --threads 1 --out "$work/whole" > /dev/null
KILL_DELAY_MAX=$(awk -v ns="$(($(date +%s%N) - start))" 'BEGIN { d = ns / 4e9; print d < 0.3 ? d : 0.3 }')
export KILL_DELAY_MAX
want=$("$culture" export-results "$work/whole" --digest)

# Units committed so far: trial rows plus privacy units (their rows carry unit >= 1e9).
units() {
    n=0
    if "$culture" export-results "$work/killed" --table trial --csv "$work/t.csv" 2> /dev/null; then
        n=$(($(wc -l < "$work/t.csv") - 1))
        if "$culture" export-results "$work/killed" --table privacy --csv "$work/p.csv" \
          2> /dev/null; then
            n=$((n + $(tail -n +2 "$work/p.csv" | cut -d, -f1 | sort -u | wc -l)))
        fi
    fi
    echo "$n"
}

# shellcheck disable=SC2086
kill_resume 4 "$units_total" units "$culture" sim "$boat" $args --threads 2 --out "$work/killed"
got=$("$culture" export-results "$work/killed" --digest)
[ "$got" = "$want" ] || fail "resumed store $got differs from the uninterrupted $want"

# Resuming a finished study runs nothing and changes nothing, whatever the name of the culture's
# file (the store keys on its content): here a renamed copy.
cp "$boat" "$work/renamed.culture"
# shellcheck disable=SC2086
"$culture" sim "$work/renamed.culture" $args --resume --out "$work/killed" \
  > /dev/null 2> "$work/again.txt"
grep -q "^sim: 0 units computed (82 of 82 in the store)" "$work/again.txt" ||
  fail "resume of a finished study"
[ "$("$culture" export-results "$work/killed" --digest)" = "$want" ] || fail "digest after resume"

# Other parameters are refused (exit 1), each one named with its stored and new value.
status=0
"$culture" sim "$boat" --trials 42 --strategies min_cost,defensive --budget 20 --seed 5 \
  --privacy-agents 200 --privacy-dialogues 4000 --quiet --resume --out "$work/killed" \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 1 ] || fail "--resume with other parameters exited $status, not 1"
grep -q "trials (stored 40, now 42)" "$work/err.txt" || fail "refusal names trials: $(cat "$work/err.txt")"
grep -q "budget (stored 30, now 20)" "$work/err.txt" || fail "refusal names budget: $(cat "$work/err.txt")"
[ "$("$culture" export-results "$work/killed" --digest)" = "$want" ] || fail "a refused resume wrote"
echo "sim resume after kill -9: ok"
