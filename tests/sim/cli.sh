#!/bin/sh
# `culture sim` end to end (ctest sim/cli): one trial with its SVG and replay, a small study and
# its report, and the refusals. Usage: cli.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
. "$(dirname "$0")/../support/testlib.sh"

"$culture" sim "$src/examples/boat.culture" --seed 7 --strategy defensive --budget 30 \
  --html "$work/trial.html" --svg "$work/trial.svg" > "$work/trial.txt"
grep -q "16/16 arrived" "$work/trial.txt" || fail "the trial summary"
[ "$(grep -c ", off the water 0$" "$work/trial.txt")" -eq 3 ] || fail "boats off the water, per run"
grep -q "<polyline" "$work/trial.svg" || fail "the SVG has no paths"
grep -q "window.replay" "$work/trial.html" || fail "the replay page"
# Another culture with a motion and a population drives the boats just as well.
"$culture" sim "$src/examples/corridor.culture" --seed 2 --budget 6 > "$work/corridor.txt"
grep -q "nominal .* 16/16 arrived" "$work/corridor.txt" || fail "the corridor culture's trial"
# examples/drones.culture flies every shipped scenario: all arrive, none collides (seed 1).
for scenario in parade crossing overtaking intersection open_water; do
  "$culture" sim "$src/examples/drones.culture" --scenario "$scenario" > "$work/drones.txt"
  grep -Eq "^nominal +[0-9]+ steps \([0-9]+ s\), ([0-9]+)/\1 arrived, collisions 0," \
    "$work/drones.txt" || fail "drones.culture in $scenario: $(cat "$work/drones.txt")"
done
# Sentences and labels in the replay are clipped (base::kMaxShownChars, 200 characters, the last
# an ellipsis): three 1 MB sentences and a 1 MB label gave a 118 MB page, now about the size of
# boat.culture's (2.6 MB).
python3 - "$src/examples/boat.culture" "$work/long.culture" <<'PY'
import sys
s = open(sys.argv[1]).read()
for old, c in (('"My cargo is more vital than yours."', 'b'), ('"I should have right of way."', 'c'),
               ('"My vessel is older than yours."', 'a'), ('label "vessel age"', 'v')):
    assert old in s, old
    s = s.replace(old, old.split('"')[0] + '"' + c * (1 << 20) + '"')
open(sys.argv[2], 'w').write(s)
PY
"$culture" sim "$work/long.culture" --budget 30 --html "$work/long.html" > /dev/null
[ "$(wc -c < "$work/long.html")" -lt 4000000 ] || fail "the replay of long sentences is not bounded"
python3 - "$work/long.html" <<'PY' || fail "the replay's clipped sentences"
import re, sys
page = open(sys.argv[1], encoding="utf-8").read()
runs = re.findall("(c{150,})(.)", page)
assert runs and all(len(r) == 199 and e == "\u2026" for r, e in runs), runs[:1]
PY

"$culture" sim "$src/examples/boat.culture" --trials 1 --strategies min_cost,defensive \
  --budget 30 --privacy-agents 50 --privacy-dialogues 200 --threads 2 --quiet \
  --out "$work/study" > "$work/study.txt"
"$culture" report "$work/study" > /dev/null 2>&1 || fail "culture report"
for figure in global-results compare-trajec privacy-efficiency; do
  [ -s "$work/study/report/$figure.png" ] || fail "figure $figure.png"
  [ -s "$work/study/report/$figure.svg" ] || fail "figure $figure.svg"
done
summary=$work/study/report/summary.md
grep -q "| defensive | 1 | .* | .* (.*%) |" "$summary" || fail "summary.md: dialogues ended by concession"
grep -q "No run reached the step limit" "$summary" || fail "summary.md: step limits"
grep -q "^| min_cost | 200 | " "$summary" || fail "summary.md: the privacy-efficiency summary"
# Runs that end at the step limit are reported by strategy and trial, not hidden.
"$culture" sim "$src/examples/boat.culture" --trials 1 --strategies offensive --budget 30 \
  --step-limit 3000 --privacy-dialogues 0 --quiet --out "$work/limited" > /dev/null
"$culture" report "$work/limited" > /dev/null 2>&1 || fail "culture report (step limit)"
grep -q "Runs that reached the step limit (3): offensive trial 0 (Nominal run: 0 boats arrived)" \
  "$work/limited/report/summary.md" || fail "summary.md does not name the runs at the step limit"

# The README's fidelity control is boat.culture with the population's distributions removed.
awk '/ ~ \{/ {skip=1} skip { if (/\}$/) skip=0; next } {print}' "$src/examples/boat.culture" |
  sed 's/^culture boat "/culture boat_uniform "/' > "$work/uniform.want"
grep -v '^// control:' "$src/sim/cultures/boat_uniform.culture" | cmp -s - "$work/uniform.want" ||
  fail "sim/cultures/boat_uniform.culture is no longer boat.culture without its distributions"
"$culture" check "$src/sim/cultures/boat_uniform.culture" > /dev/null || fail "the uniform control"

# Refusals: an unknown strategy (exit 2), a study without --out (exit 2), an existing store.
status=0; "$culture" sim "$src/examples/boat.culture" --strategy sneaky --budget 30 \
  2> "$work/err.txt" > /dev/null || status=$?
[ "$status" -eq 2 ] && grep -q "unknown strategy 'sneaky'" "$work/err.txt" || fail "unknown strategy"
status=0; "$culture" sim "$src/examples/boat.culture" --trials 2 --budget 30 2> "$work/err.txt" \
  > /dev/null || status=$?
[ "$status" -eq 2 ] && grep -q "needs --out" "$work/err.txt" || fail "--trials without --out"
status=0; "$culture" sim "$src/examples/boat.culture" --trials 1 --budget 30 --quiet \
  --out "$work/study" 2> "$work/err.txt" > /dev/null || status=$?
[ "$status" -eq 1 ] || fail "a second run into an existing store must be refused"
# Files the user named are written completely or not at all, and a failure is not a success.
if [ -w /dev/full ]; then
  status=0; "$culture" sim "$src/examples/boat.culture" --seed 7 --budget 30 --svg /dev/full \
    > /dev/null 2> "$work/err.txt" || status=$?
  [ "$status" -eq 2 ] && grep -q "No space left" "$work/err.txt" || fail "--svg /dev/full"
  status=0; "$culture" export-results "$work/study" --csv /dev/full 2> "$work/err.txt" \
    || status=$?
  [ "$status" -ne 0 ] && grep -q "No space left" "$work/err.txt" || fail "--csv /dev/full"
fi
status=0; "$culture" export-results "$work/study" --csv "$work/study/results.sqlite" \
  2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "is the results store" "$work/err.txt" || fail "--csv over the store"
"$culture" export-results "$work/study" --digest > /dev/null || fail "the store survives"

# Scenarios: a shipped one by name, a file with an error refused at its line and column (exit 1),
# an unknown name (exit 2), trajectories as CSV (and never over an input).
"$culture" sim "$src/examples/boat.culture" --scenario crossing --seed 3 --budget 30 \
  --trajectories "$work/paths.csv" --svg "$work/crossing.svg" > "$work/crossing.txt"
grep -q "^scenario crossing (crossing streams at 90 degrees, rules colregs)" "$work/crossing.txt" ||
  fail "the crossing scenario's summary"
grep -q "^encounters (nominal): head-on [0-9]*.*; crossing [1-9]" "$work/crossing.txt" ||
  fail "the summary's encounters by type"
head -1 "$work/paths.csv" | grep -qx "strategy,trial,run,boat,fleet,t,x,y,heading,speed" ||
  fail "the trajectories' header"
grep -q "^defensive,0,subjective,7,northbound,[0-9.]*,[0-9.]*,[0-9.-]*," "$work/paths.csv" ||
  fail "a northbound boat's rows"
grep -q "boat: crossing streams at 90 degrees" "$work/crossing.svg" || fail "the SVG's title"
sed 's/^start_spread = \[150.0, 0.0\]/start_spread = [150.0, "wide"]/' \
  "$src/sim/scenarios/crossing.toml" > "$work/bad.toml"
line=$(grep -n '"wide"' "$work/bad.toml" | cut -d: -f1)
status=0; "$culture" sim "$src/examples/boat.culture" --scenario "$work/bad.toml" --budget 30 \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 1 ] && grep -q "^$work/bad.toml:$line:24: error: \`start_spread\` must be a number" \
  "$work/err.txt" || fail "a bad scenario at its line: $(cat "$work/err.txt")"
status=0; "$culture" sim "$src/examples/boat.culture" --scenario atlantis --budget 30 \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "known: .*parade" "$work/err.txt" || fail "an unknown scenario"
status=0; "$culture" sim "$src/examples/boat.culture" --scenario crosing --budget 30 \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "scenario 'crosing': no such file, nor a shipped scenario (known: crossing, .*did you mean \`crossing\`" "$work/err.txt" ||
  fail "a misspelt scenario: $(cat "$work/err.txt")"
status=0; "$culture" sim "$src/examples/boat.culture" --scenario "$work/bad.toml" --budget 30 \
  --trajectories "$work/bad.toml" > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "is the input scenario" "$work/err.txt" ||
  fail "--trajectories over the scenario"
# The paths of a study are bounded up front: 1000 trials x strategies at most (exit 2).
status=0; "$culture" sim "$src/examples/boat.culture" --trials 251 --budget 30 --quiet \
  --out "$work/huge" --trajectories "$work/huge.csv" > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 2 ] && grep -q "would hold 1004 trials' paths .*at most 1000" "$work/err.txt" &&
  [ ! -e "$work/huge" ] && [ ! -e "$work/huge.csv" ] || fail "--trajectories bounded: $(cat "$work/err.txt")"
# A study killed while it runs leaves neither its trajectories nor their spool (which grows by
# 3 MB a trial) behind.
"$culture" sim "$src/examples/boat.culture" --budget 30 --trials 300 --strategies defensive \
  --privacy-dialogues 0 --quiet --threads 1 --out "$work/killed" \
  --trajectories "$work/killed.csv" > /dev/null 2>&1 &
pid=$!
i=0
while [ ! -e "$work/killed/results.sqlite" ] && [ "$i" -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
sleep 0.5
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
[ ! -e "$work/killed.csv" ] && ! ls "$work" | grep -q "^killed.csv." ||
  fail "a killed study left its trajectories: $(ls "$work" | grep killed)"
# A study of a scenario writes every trial's paths; resuming with another scenario is refused.
"$culture" sim "$src/examples/boat.culture" --scenario overtaking --trials 2 \
  --strategies defensive --budget 30 --privacy-dialogues 0 --quiet --out "$work/over" \
  --trajectories "$work/over.csv" > /dev/null
[ "$(cut -d, -f2 "$work/over.csv" | sort -u | tr '\n' ' ')" = "0 1 trial " ] ||
  fail "the study's trajectories hold both trials"
status=0; "$culture" sim "$src/examples/boat.culture" --scenario crossing --trials 2 \
  --strategies defensive --budget 30 --privacy-dialogues 0 --quiet --out "$work/over" --resume \
  > /dev/null 2> "$work/err.txt" || status=$?
[ "$status" -eq 1 ] && grep -q "scenario_digest" "$work/err.txt" || fail "resume with another scenario"
"$culture" report "$work/over" > /dev/null 2>&1 || fail "culture report (overtaking)"
grep -q "overtaking" "$work/over/report/summary.md" || fail "summary.md: the encounters"
# One boat arrives, the other departs after the step limit: "1 boat arrived".
printf '[water]\nx = [0.0, 5000.0]\ny = [0.0, 5000.0]\n[[fleet]]\nstart = [100.0, 2500.0]\ngoal = [4900.0, 2500.0]\n[[fleet]]\nstart = [100.0, 1500.0]\ngoal = [4900.0, 1500.0]\ndepart = 5000.0\n' \
  > "$work/late.toml"
"$culture" sim "$src/examples/boat.culture" --scenario "$work/late.toml" --trials 1 --step-limit 4000 \
  --strategies defensive --privacy-dialogues 0 --quiet --out "$work/late" > /dev/null
"$culture" report "$work/late" > /dev/null 2>&1 || fail "culture report (late)"
grep -q "defensive trial 0 (Nominal run: 1 boat arrived)" "$work/late/report/summary.md" ||
  fail "summary.md: one boat arrived"
# A shard's report says that it is a part of the study, the whole study's does not.
"$culture" sim "$src/examples/drones.culture" --scenario crossing --trials 2 \
  --strategies defensive --privacy-dialogues 0 --quiet --shard 1/2 --out "$work/shard" > /dev/null
"$culture" report "$work/shard" > /dev/null 2>&1 || fail "culture report (a shard)"
head -1 "$work/shard/report/summary.md" | grep -q "2 trials per strategy (1 of the 2 trials x strategies in this store: a shard" &&
  ! grep -q "in this store" "$work/over/report/summary.md" || fail "summary.md of a shard"
# The compare-trajectories figure draws the scenario's water and obstacles (data/water.csv).
head -2 "$work/over/report/data/water.csv" | tr '\n' ' ' | grep -qx "shape,index,name,x,y water,0,,0,-1000 " ||
  fail "the report's water: $(head -2 "$work/over/report/data/water.csv")"
# Means and half-widths are in plain digits: "579.7 ± 450", not "579.7 ± 4.5e+02".
grep -q " ± [0-9.]* |" "$work/over/report/summary.md" &&
  ! grep -h "±" "$work"/*/report/summary.md | grep -q "e[+-]" || fail "summary.md: exponents"
# One vessel: no two boats are ever in the water together, so there is no minimum separation
# (the summary said "inf m", summary.md 1000000000000000000.0).
printf '[water]\nx = [0.0, 5000.0]\ny = [0.0, 5000.0]\n[[fleet]]\nstart = [100.0, 2500.0]\ngoal = [4900.0, 2500.0]\n' \
  > "$work/one.toml"
"$culture" sim "$src/examples/boat.culture" --scenario "$work/one.toml" --svg "$work/one.svg" \
  > "$work/one.txt"
grep -q "^trial 0 (seed 1): 1 boat, .*" "$work/one.txt" &&
  grep -q "^nominal .* 1/1 arrived, collisions 0, min separation - (never two boats in the water), off the water 0$" \
  "$work/one.txt" || fail "one vessel's summary: $(cat "$work/one.txt")"
grep -q "min separation -;" "$work/one.svg" || fail "one vessel's SVG"
"$culture" sim "$src/examples/boat.culture" --scenario "$work/one.toml" --trials 1 \
  --strategies defensive --privacy-dialogues 0 --quiet --out "$work/one" > /dev/null
"$culture" report "$work/one" > /dev/null 2>&1 || fail "culture report (one vessel)"
grep -q "^| defensive | 1 | 0 | .* | 0/0/0 | - | " "$work/one/report/summary.md" ||
  fail "summary.md: one vessel's min separation"
echo "sim cli: ok"
