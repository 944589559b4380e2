#!/bin/sh
# The paper's random study at full size (1900 trials x 50 agents, budgets 0..59, the four
# strategies, ground truth, stored), and at 100 trials for the memory comparison. Prints wall
# and CPU time, peak memory (GNU time) and the study's own phase breakdown.
#   tests/bench/study_paper.sh BUILD_DIR [CONVENTION]
set -eu
build=${1:-build}
convention=${2:-authors}
culture="$build/culture"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for trials in 100 1900; do
    echo "== culture study random --trials $trials --agents 50 --budgets 0..59 --convention $convention"
    /usr/bin/time -f "   wall %e s, user %U s, sys %S s, peak RSS %M KB" \
        "$culture" study random --trials "$trials" --agents 50 --budgets 0..59 --seed 1 \
        --convention "$convention" --quiet --out "$work/t$trials"
    ls -l "$work/t$trials/results.sqlite" | awk '{ printf "   store %.1f MB\n", $5 / 1e6 }'
done
