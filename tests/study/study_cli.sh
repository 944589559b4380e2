#!/bin/sh
# End-to-end checks of `culture study` (small sizes, seconds):
#   bad input is refused before any work, naming the option;
#   the store's content is the same for --threads 1 and 2 and for any shard split (merged);
#   --resume refuses other parameters and completes a partial store to the same content;
#   export-results writes CSV; report writes every figure and the summary;
#   the paper convention, a culture audit and a tournament run end to end.
# Usage: study_cli.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
src=$2
. "$(dirname "$0")/../support/testlib.sh"

# expect_error "message part" command...: the command fails (exit != 0) and says the message.
expect_error() {
    want=$1; shift
    if "$@" >"$work/out" 2>&1; then fail "accepted: $*"; fi
    grep -q -- "$want" "$work/out" || { cat "$work/out" >&2; fail "'$want' not in the error of: $*"; }
    [ ! -e "$work/bad/results.sqlite" ] || fail "a store was written for bad input: $*"
}

small="--trials 6 --agents 8 --budgets 0..12 --seed 3 --quiet"
expect_error "--budgets 5..2: the range is empty" "$culture" study random --budgets 5..2 --out "$work/bad"
expect_error "--agents 0" "$culture" study random --agents 0 --out "$work/bad"
expect_error "--attacks 2000: more attacks than the index order allows" \
    "$culture" study random --convention paper --attacks 2000 --out "$work/bad"
expect_error "unknown strategy 'sneaky' (strategies: random, min_cost" \
    "$culture" study random --strategies random,sneaky --out "$work/bad"
expect_error "--convention 'papers'" "$culture" study random --convention papers --out "$work/bad"
expect_error "--shard '3/2'" "$culture" study random --shard 3/2 --out "$work/bad"
# --trials states each kind's own default.
"$culture" study random --help | grep -q -- "--trials.*default 1900, as the paper ran" ||
    fail "study random --help does not state its --trials default (1900)"
for kind in culture tournament; do
    "$culture" study $kind --help | grep -q -- "--trials.*Trials (default 1)" ||
        fail "study $kind --help does not state its --trials default (1)"
done

# No population block: agents drawn as `play` draws them (uniform over each domain), as the
# simulator does too.
"$culture" study culture "$src/tests/study/no_population.culture" $small --out "$work/nopop" \
    >"$work/out" 2>&1 || { cat "$work/out" >&2; fail "a culture without a population was refused"; }
[ -s "$work/nopop/results.sqlite" ] || fail "no store for a culture without a population"
expect_error "declares no motion" \
    "$culture" study culture "$src/tests/study/no_motion.culture" --out "$work/bad"
expect_error "--budget-pro 'lots'" \
    "$culture" study tournament "$src/examples/seat.culture" --budget-pro lots --out "$work/bad"

digest() { "$culture" export-results "$1" --digest; }

# Threads and shards give the same content.
"$culture" study random $small --threads 1 --out "$work/t1"
"$culture" study random $small --threads 2 --out "$work/t2"
for k in 1 2 3; do
    "$culture" study random $small --threads 2 --shard $k/3 --out "$work/s$k"
done
"$culture" merge "$work/merged" "$work/s3" "$work/s1" "$work/s2" 2>/dev/null
d1=$(digest "$work/t1")
[ "$d1" = "$(digest "$work/t2")" ] || fail "--threads 1 and 2 differ"
[ "$d1" = "$(digest "$work/merged")" ] || fail "the merged shards differ from the whole run"
[ "$d1" != "$(digest "$work/s1")" ] || fail "a shard has the content of the whole run"

# A second run into the same folder is refused; --resume with other parameters names them.
expect_error "already holds a results store" "$culture" study random $small --out "$work/t1"
expect_error "seed (stored 3, now 4)" \
    "$culture" study random --trials 6 --agents 8 --budgets 0..12 --seed 4 --quiet --resume --out "$work/t1"
# --resume of a partial store (shard 1 of 3 holds trials 0-1) completes it... only with the
# same parameters: the shard is one of them.
expect_error "shard (stored 1/3, now 1/1)" "$culture" study random $small --resume --out "$work/s1"
# --resume of a complete store computes nothing and changes nothing.
"$culture" study random $small --resume --out "$work/t1" 2>"$work/log"
grep -q "0 trials computed" "$work/log" || fail "resume of a complete store recomputed trials"
[ "$d1" = "$(digest "$work/t1")" ] || fail "resume of a complete store changed it"
# One trial is "1 trial computed", not "1 trials".
"$culture" study random --trials 1 --agents 4 --budgets 0..2 --quiet --out "$work/one" 2>"$work/log"
grep -q "^study random: 1 trial computed (1 of 1 in the store)" "$work/log" \
    || fail "one trial is not said in the singular: $(head -1 "$work/log")"

# CSV export.
"$culture" export-results "$work/t1" --csv "$work/budgets.csv" --table budgets 2>/dev/null
head -1 "$work/budgets.csv" | grep -q "^trial,strategy,budget,dialogues,conceded,wrong" \
    || fail "CSV header"
# 6 trials x 4 strategies x (13 budgets + unlimited) rows + the header.
[ "$(wc -l <"$work/budgets.csv")" -eq $((6 * 4 * 14 + 1)) ] || fail "CSV row count"

# Report: figures and summary.
"$culture" report "$work/t1" 2>/dev/null
for f in local_global local_objective privacy_efficiency; do
    for ext in png svg; do
        [ -s "$work/t1/report/$f.$ext" ] || fail "report: $f.$ext missing"
    done
done
grep -q "Subjective local loss" "$work/t1/report/summary.md" || fail "summary.md"
# Six trials: means with intervals and Welch tests.
grep -q "Mean over 6 trials ± 99%" "$work/t1/report/summary.md" || fail "summary.md: intervals"
grep -q "Welch's t-test, defensive vs each strategy" "$work/t1/report/summary.md" || fail "Welch"

# The paper's reading of random cultures, and an unrestricted study.
"$culture" study random --convention paper --trials 2 --agents 6 --budgets 0..5 --quiet --out "$work/paper"
"$culture" study random --unrestricted --trials 2 --agents 6 --quiet --out "$work/unres"
"$culture" report "$work/unres" 2>/dev/null
[ -s "$work/unres/report/privacy_efficiency.png" ] || fail "unrestricted report"

# A culture audit and a tournament.
"$culture" study culture "$src/examples/seat.culture" --agents 12 --budgets 0..8 --quiet --out "$work/seat"
"$culture" report "$work/seat" 2>/dev/null
for f in audit flips local_global; do
    [ -s "$work/seat/report/$f.png" ] || fail "culture report: $f.png missing"
done
grep -q "^## Arguments ranked by their share of dialogues" "$work/seat/report/summary.md" || fail "audit summary"
# One trial has no spread: no interval of width 0, no t-test of one value.
grep -q "One trial: its rates, without confidence intervals" "$work/seat/report/summary.md" \
    || fail "one-trial summary says so"
! grep -q "±" "$work/seat/report/summary.md" || fail "one-trial summary shows intervals"
grep -q "needs at least two trials" "$work/seat/report/summary.md" || fail "one-trial Welch"
"$culture" study tournament "$src/examples/seat.culture" --agents 10 --budget-pro 4 \
    --budget-opp unlimited --quiet --out "$work/tour"
"$culture" report "$work/tour" 2>/dev/null
[ -s "$work/tour/report/tournament.png" ] || fail "tournament report"
grep -q "Budgets: proponent 4, opponent unlimited" "$work/tour/report/summary.md" \
    || fail "tournament summary"
# A culture study's identity is the culture's content, not its path: --resume through another
# path (here a copy in another folder) continues; a changed culture is refused.
mkdir -p "$work/elsewhere"
cp "$src/examples/seat.culture" "$work/elsewhere/seat.culture"
"$culture" study culture "$src/examples/seat.culture" --trials 2 --agents 6 --budgets 0..4 --quiet \
    --out "$work/moved"
"$culture" study culture "$work/elsewhere/seat.culture" --trials 2 --agents 6 --budgets 0..4 \
    --quiet --resume --out "$work/moved" 2>"$work/log" || fail "resume through another path refused"
grep -q "0 trials computed" "$work/log" || fail "resume through another path recomputed trials"
sed 's/cost 3/cost 4/' "$work/elsewhere/seat.culture" >"$work/elsewhere/seat2.culture"
cmp -s "$work/elsewhere/seat.culture" "$work/elsewhere/seat2.culture" && fail "the edit changed nothing"
expect_error "culture_hash (stored" "$culture" study culture "$work/elsewhere/seat2.culture" \
    --trials 2 --agents 6 --budgets 0..4 --quiet --resume --out "$work/moved"
echo "study CLI: ok"
