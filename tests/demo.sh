#!/bin/sh
# A newcomer's first look at culture: compiles the example cultures and prints each one's
# arguments and its alteroceptive expansion, plays dialogues, checks a culture's expectations,
# runs a small study with its figures and a boat trial with its replay. Called by `make demo`:
#   tests/demo.sh build/culture
set -eu
culture=${1:-build/culture}
root=$(cd "$(dirname "$0")/.." && pwd)
[ -x "$culture" ] || { echo "demo.sh: no culture binary at $culture (make build)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "demo.sh: needs python3" >&2; exit 2; }

if [ -t 1 ]; then bold=$(printf '\033[1m'); dim=$(printf '\033[2m'); off=$(printf '\033[0m')
else bold=""; dim=""; off=""; fi
export bold dim off

rule() { printf '%s\n' "${dim}──────────────────────────────────────────────────────────────────────────────${off}"; }
run() { printf '%s\n' "${dim}\$ culture $*${off}"; "$culture" "$@"; }

# The culture as a newcomer wants to see it (tests/demo_view.py reads the JSON export).
view() { python3 "$root/tests/demo_view.py"; }

rule
printf '%s\n' "${bold}culture: privacy-aware, rule-aware conflict resolution${off}"
cat <<'TEXT'
A culture is a set of shared norms: arguments, which ones override which, and verifiers that
check an argument against two agents' private descriptions. The compiler turns it into its
alteroceptive expansion: each argument X becomes a hypothesis X.H ("I may be older: I am 60")
and a verified fact X.F ("I am older"), for the proponent (pro) and the opponent (opp), wired
so that attacks only ever go between adversaries. Uttering one discloses something private and
costs privacy budget; dialogues can end with both sides agreeing to disagree.
TEXT

for example in seat boat icu_triage corridor; do
    file="$root/examples/$example.culture"
    [ -f "$file" ] || continue
    rule
    run check "$file"
    echo
    "$culture" export --format json "$file" | view
done

if "$culture" play --help >/dev/null 2>&1; then
    rule
    printf '%s\n' "${bold}Dialogues: each side reveals only what its next argument needs${off}"
    echo "Belle is older, Cadence more ill. With enough budget the argument runs its course:"
    run play "$root/examples/seat.culture" --pro belle --opp cadence --strategy defensive \
        --budget 10 || true
    echo
    echo "With a budget of 2, Cadence cannot afford to reveal her health: they agree to disagree."
    run play "$root/examples/seat.culture" --pro cadence --opp belle --strategy defensive \
        --budget 2 || true
    echo
    echo "Two boats of the parade: a yacht (secretly on an undercover operation) and a police launch."
    run play "$root/examples/boat.culture" --pro yacht --opp police_launch --strategy defensive \
        --budget 30 || true
fi
rule
printf '%s\n' "${bold}Expectations: what the culture must decide, checked${off}"
run test "$root/examples/seat.culture"

# The outputs below go beside the binary (build/demo/), made afresh at each run.
out="$(cd "$(dirname "$culture")" && pwd)/demo"
rm -rf "$out"
mkdir -p "$out"

rule
printf '%s\n' "${bold}A small fairness study (the paper's section 5) and its figures${off}"
run study random --trials 40 --agents 12 --budgets 0..20 --seed 1 --quiet --out "$out/study"
run report "$out/study"
echo "Figures: $out/study/report/ (local_global.png, ...), summary: $out/study/report/summary.md"

rule
printf '%s\n' "${bold}A boat trial (the paper's section 6) with its replay${off}"
run sim "$root/examples/boat.culture" --seed 7 --strategy defensive --budget 30 \
    --html "$out/trial.html" --svg "$out/trial.svg"
echo "Replay: open $out/trial.html in a browser; paths: $out/trial.svg"

rule
echo "Next: culture --help; the language in grammar/README.md; the examples in examples/."
