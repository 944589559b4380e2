#!/bin/sh
# A newcomer's first look at culture: compiles the example cultures and prints their
# alteroceptive expansions, then plays one dialogue. Called by `make demo`:
#   tests/demo.sh build/culture
set -eu
culture=${1:-build/culture}
root=$(cd "$(dirname "$0")/.." && pwd)
[ -x "$culture" ] || { echo "demo.sh: no culture binary at $culture (make build)" >&2; exit 2; }

if [ -t 1 ]; then bold=$(printf '\033[1m'); dim=$(printf '\033[2m'); off=$(printf '\033[0m')
else bold=""; dim=""; off=""; fi

rule() { printf '%s\n' "${dim}────────────────────────────────────────────────────────────────────────────${off}"; }
title() { rule; printf '%s\n' "${bold}$1${off}"; [ -z "${2:-}" ] || printf '%s\n' "$2"; rule; }
run() { printf '%s\n' "${dim}\$ culture $*${off}"; "$culture" "$@"; echo; }

title "culture: privacy-aware, rule-aware conflict resolution" \
"A culture is a set of shared norms: arguments, who overrides whom, and verifiers that check an
argument against two agents' private descriptions. The compiler turns it into its alteroceptive
expansion: each argument becomes a hypothesis (\"I may be older; I am 60\") and a verified fact
(\"I am older\"), for the proponent (pro) and the opponent (opp), wired so that attacks only ever
go between adversaries."

for example in seat boat icu_triage corridor; do
    file="$root/examples/$example.culture"
    [ -f "$file" ] || continue
    about=$(sed -n 's/^culture [A-Za-z_0-9]* "\(.*\)"$/\1/p' "$file")
    title "examples/$example.culture" "$about"
    run check "$file"
    run dump --af "$file"
done

if "$culture" play --help >/dev/null 2>&1; then
    title "A dialogue: Belle and Cadence dispute the seat" \
"Each reveals only what her next argument needs; with a budget of 10 the dialogue can end
before every reason is heard (they \"agree to disagree\")."
    run play "$root/examples/seat.culture" --pro belle --opp cadence --strategy defensive --budget 10 || true
fi
rule
echo "Next: culture --help, grammar/README.md (the language), examples/*.culture."
