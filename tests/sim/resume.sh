#!/bin/sh
# `culture sim --trials` killed with kill -9 at random moments, then `--resume`d: the final store
# has the content digest of an uninterrupted run (which ran with one thread, the killed ones with
# two). The test insists that at least one kill left a partial store (some units committed, not
# all), so it cannot pass by killing finished runs. `--resume` with other parameters is refused,
# naming each one that differs. A few seconds. Usage: resume.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
boat=$2/examples/boat.culture
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
trials=10
# 2 strategies x 10 trials + 2 privacy-experiment units.
units_total=22
args="--trials $trials --strategies min_cost,defensive --budget 30 --seed 5 --privacy-agents 200
  --privacy-dialogues 4000 --quiet"

start=$(date +%s%N)
# shellcheck disable=SC2086
"$culture" sim "$boat" $args --threads 1 --out "$work/whole" > /dev/null
took_ms=$((($(date +%s%N) - start) / 1000000))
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

partial=0
# shellcheck disable=SC2086
"$culture" sim "$boat" $args --threads 2 --out "$work/killed" > /dev/null 2>&1 &
pid=$!
# Kills at random moments, 10..45% of the single-threaded run's time after each (re)start.
for ms in $(awk -v t="$took_ms" 'BEGIN { srand(); for (i = 0; i < 4; i++) printf "%d ", t * (0.1 + 0.35 * rand()) }'); do
    sleep "$(awk "BEGIN { print $ms / 1000 }")"
    kill -9 "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
    n=$(units)
    echo "killed after $ms ms: $n of $units_total units committed"
    if [ "$n" -gt 0 ] && [ "$n" -lt "$units_total" ]; then partial=1; fi
    resume=--resume
    [ -e "$work/killed/results.sqlite" ] || resume= # killed before the store was made
    # shellcheck disable=SC2086
    "$culture" sim "$boat" $args --threads 2 $resume --out "$work/killed" > /dev/null 2>&1 &
    pid=$!
done
wait "$pid" || fail "the last --resume failed"
[ "$partial" -eq 1 ] || fail "no kill interrupted the run mid-way (machine too fast: raise trials)"
got=$("$culture" export-results "$work/killed" --digest)
[ "$got" = "$want" ] || fail "resumed store $got differs from the uninterrupted $want"

# Resuming a finished study runs nothing and changes nothing, whatever the path of the culture.
# shellcheck disable=SC2086
"$culture" sim "$2/examples/../examples/boat.culture" $args --resume --out "$work/killed" \
  > "$work/again.txt"
grep -q "^0 units run (22 already done)" "$work/again.txt" || fail "resume of a finished study"
[ "$("$culture" export-results "$work/killed" --digest)" = "$want" ] || fail "digest after resume"

# Other parameters are refused (exit 1), each one named with its stored and new value.
status=0
"$culture" sim "$boat" --trials 12 --strategies min_cost,defensive --budget 20 --seed 5 \
  --privacy-agents 200 --privacy-dialogues 4000 --quiet --resume --out "$work/killed" \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 1 ] || fail "--resume with other parameters exited $status, not 1"
grep -q "trials (stored 10, now 12)" "$work/err.txt" || fail "refusal names trials: $(cat "$work/err.txt")"
grep -q "budget (stored 30, now 20)" "$work/err.txt" || fail "refusal names budget: $(cat "$work/err.txt")"
[ "$("$culture" export-results "$work/killed" --digest)" = "$want" ] || fail "a refused resume wrote"
echo "sim resume after kill -9: ok"
