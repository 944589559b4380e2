#!/bin/sh
# Rebuilds every figure the README shows, from full runs, and the summaries its tables quote
# (`make figures`). Each step prints its wall and CPU time; the last line the total.
#
#   tests/bench/figures.sh [--quick] [BUILD_DIR [WORK_DIR]]   (default build, build/figures)
#
# --quick runs every step on a few trials and agents and writes the figures under
# WORK_DIR/figures instead of the source tree: a check of the pipeline in about a minute.
#
# Writes, in the source tree (review `git diff --stat` before committing):
#   examples/figures/local_global_authors.png, privacy_efficiency_authors.png
#       culture study random --trials 1900 --agents 50 --budgets 0..59 --seed 1
#   examples/figures/local_global_paper.png         the same with --convention paper
#   examples/figures/audit_boat.png                 culture study culture examples/boat.culture --agents 1600 --budgets 0..60
#   examples/figures/tournament_boat.png            culture study tournament examples/boat.culture --agents 400 --trials 5 --budget 15
#   sim/figures/global-results.png, compare-trajec.png, privacy-efficiency.png
#       culture sim examples/boat.culture --trials 100 --strategies random,min_cost,offensive,defensive --budget 30 --seed 1
#   sim/figures/replay.png                          the replay of trial seed 7 in headless Chromium (tests/browser)
#   sim/figures/replay-intersection.png             the same of the intersection scenario
# and under WORK_DIR each run's store and report; the README's tables quote these summary.md
# files (listed at the end): the study fidelity tables, the boat study and its uniform control.
# By the README's own figures the full runs take about 5 minutes of CPU (the two random studies
# 2 x 60-75 s, the audit 50 s, the boat study and its control 2 x 35 s, the reports and the
# screenshot the rest); every step runs on all cores. Not yet timed end to end: the script
# prints each step's wall and CPU time, so the next full run says.
set -eu
quick=
if [ "${1:-}" = "--quick" ]; then
  quick=1
  shift
fi
build=${1:-build}
work=${2:-$build/figures}
culture=$(cd "$build" && pwd)/culture
src=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$work"
work=$(cd "$work" && pwd)
cd "$src"
# Where the figures go, and the sizes of the runs (--quick: small ones).
dest_examples=examples/figures
dest_sim=sim/figures
trials=1900 agents=50 budgets=0..59 audit_agents=1600 audit_budgets=0..60
tour_agents=400 tour_trials=5 sim_trials=100
if [ -n "$quick" ]; then
  dest_examples=$work/figures/examples
  dest_sim=$work/figures/sim
  mkdir -p "$dest_examples" "$dest_sim"
  trials=4 agents=12 budgets=0..20 audit_agents=20 audit_budgets=0..20
  tour_agents=12 tour_trials=2 sim_trials=2
fi
[ -x "$culture" ] || { echo "figures.sh: $culture not found: build first (make build)" >&2; exit 2; }

# User + system CPU seconds of this shell's children so far. `times` runs in this shell (a
# command substitution would be a subshell, which has no children of its own).
cpu_total() {
  times >"$work/.times"
  awk 'NR == 2 { split($1, u, "m"); split($2, s, "m"); sub("s", "", u[2]); sub("s", "", s[2]);
    print u[1] * 60 + u[2] + s[1] * 60 + s[2] }' "$work/.times"
}
start_all=$(date +%s)
step() { # step NAME COMMAND...: runs it, prints its wall and CPU time
  name=$1
  shift
  t0=$(date +%s)
  cpu_total >"$work/.c0"
  "$@" 2>>"$work/figures.log"
  cpu_total >"$work/.c1"
  c0=$(cat "$work/.c0")
  c1=$(cat "$work/.c1")
  t1=$(date +%s)
  awk -v n="$name" -v w=$((t1 - t0)) -v c0="$c0" -v c1="$c1" \
    'BEGIN { printf "figures: %-28s %5d s wall %8.1f s cpu\n", n, w, c1 - c0 }'
}
fresh() { rm -rf "$work/$1"; }

study_and_report() { # RUN ARGS...: a study into WORK/RUN, then its report
  run=$1
  shift
  fresh "$run"
  "$culture" study "$@" --quiet --out "$work/$run"
  "$culture" report "$work/$run" >/dev/null
}

step "random, authors" study_and_report random_authors random --trials $trials \
  --agents $agents --budgets $budgets --seed 1
cp "$work/random_authors/report/local_global.png" "$dest_examples/local_global_authors.png"
cp "$work/random_authors/report/privacy_efficiency.png" \
  "$dest_examples/privacy_efficiency_authors.png"

step "random, paper convention" study_and_report random_paper random --convention paper \
  --trials $trials --agents $agents --budgets $budgets --seed 1
cp "$work/random_paper/report/local_global.png" "$dest_examples/local_global_paper.png"

step "audit of boat.culture" study_and_report audit_boat culture examples/boat.culture \
  --agents $audit_agents --budgets $audit_budgets
cp "$work/audit_boat/report/audit.png" "$dest_examples/audit_boat.png"

step "tournament on boat.culture" study_and_report tournament_boat tournament \
  examples/boat.culture --agents $tour_agents --trials $tour_trials --budget 15
cp "$work/tournament_boat/report/tournament.png" "$dest_examples/tournament_boat.png"

sim_study() { # NAME CULTURE: the boat study of the README, then its report
  fresh "$1"
  "$culture" sim "$2" --trials $sim_trials --strategies random,min_cost,offensive,defensive \
    --budget 30 --seed 1 --out "$work/$1" >/dev/null
  "$culture" report "$work/$1" >/dev/null
}
step "boat study" sim_study boats examples/boat.culture
for f in global-results compare-trajec privacy-efficiency; do
  cp "$work/boats/report/$f.png" "$dest_sim/$f.png"
done
step "boat study, uniform control" sim_study boats_uniform sim/cultures/boat_uniform.culture

replay_shot() {
  # The replay test's own work folder (Chromium, playwright-core, tests/support/browser.mjs).
  sh "$src/tests/support/browser_work.sh" "$src" "$work/replay" "$src/tests/browser/replay_test.mjs"
  (
    cd "$work/replay"
    "$culture" sim "$src/examples/boat.culture" --seed 7 --strategy defensive --budget 30 \
      --html trial.html >/dev/null
    node replay_test.mjs trial.html shots >/dev/null
    "$culture" sim "$src/examples/boat.culture" --scenario intersection --seed 7 \
      --html intersection.html >/dev/null
    EXPECT_OBSTACLES=4 node replay_test.mjs intersection.html shots intersection >/dev/null
  )
  cp "$work/replay/shots/replay-dialogue.png" "$dest_sim/replay.png"
  cp "$work/replay/shots/intersection-dialogue.png" "$dest_sim/replay-intersection.png"
}
step "replay screenshot" replay_shot

cpu_total >"$work/.c1"
echo "figures: done in $(($(date +%s) - start_all)) s wall, $(cat "$work/.c1") s cpu in all" \
  "(load now: $(cut -d' ' -f1-3 /proc/loadavg)); the commands' messages are in $work/figures.log"
echo "figures: the README's tables quote"
for d in random_authors random_paper audit_boat tournament_boat boats boats_uniform; do
  echo "  $work/$d/report/summary.md"
done
