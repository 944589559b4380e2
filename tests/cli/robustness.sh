#!/bin/sh
# Every subcommand under bad command lines and failing files: a clear error and the documented
# exit code (0 ok, 1 bad input, 2 usage or I/O error), never a silent default or a success for
# output that was not written.
# Usage: robustness.sh path/to/culture path/to/examples
set -u
CULTURE="$1"
EXAMPLES="$2"
. "$(dirname "$0")/../support/testlib.sh"
failures=0

cp "$EXAMPLES/seat.culture" "$work/seat.culture"
SEAT="$work/seat.culture"

# Usage errors are named, not defaulted.
expect unknown-command 2 "unknown command 'bogus'" -- bogus
expect unknown-option 2 "culture play: error: unknown option '--budgett'; did you mean \`--budget\`?" \
    -- play "$SEAT" --pro belle --opp cadence --budgett 3
expect unknown-nested-option 2 "culture study random: error: unknown option '--trails'; did you mean \`--trials\`?" \
    -- study random --trails 3 --out "$work/never"
expect unknown-agent 2 "unknown agent 'cadense' (agents: belle, cadence); did you mean \`cadence\`?" \
    -- play "$SEAT" --pro belle --opp cadense
expect seed-negative 2 "culture play: error: --seed: -1: out of range (give 0..18446744073709551615)" \
    -- play "$SEAT" --pro belle --opp cadence --seed -1
expect export-seed-negative 2 "culture export: error: --seed: -1: out of range" \
    -- export "$SEAT" --pro draw --opp draw --seed -1
expect table-seed-too-large 2 "culture table: error: --seed: 18446744073709551616: out of range" \
    -- table "$SEAT" --draw 3 --seed 18446744073709551616
expect format-unknown 2 "culture export: error: --format: xml not in" -- export "$SEAT" --format xml
expect budget-empty 2 "the value is empty" -- play "$SEAT" --pro belle --opp cadence --budget ''
expect motion-empty 2 "the value is empty" -- play "$SEAT" --pro belle --opp cadence --motion ''
expect output-empty 2 "the value is empty" -- build "$SEAT" -o ''
[ -e "$work/seat.cbin" ] && { echo "FAIL output-empty: wrote seat.cbin"; failures=$((failures + 1)); }

# Inputs that are not readable source.
mkdir "$work/folder"
expect check-directory 1 "is a directory" -- check "$work/folder"
expect check-missing 1 "cannot open" -- check "$work/nope.culture"
expect repl-script-directory 2 "is a directory" -- repl "$SEAT" --script "$work/folder"
expect check-endless 1 "larger than the input limit" -- check /dev/zero
expect agents-endless 2 "larger than the input limit" -- play "$SEAT" --agents /dev/zero --pro belle --opp cadence
expect agents-directory 2 "is a directory" -- play "$SEAT" --agents "$work/folder" --pro belle --opp cadence
expect build-ok 0 "" -- build "$SEAT" -o "$work/seat.cbin"
expect check-cbin 1 "is a compiled culture" -- check "$work/seat.cbin"

# Output: never over the input, never a success for bytes that were not written.
cp "$SEAT" "$work/keep.culture"
expect build-over-input 2 "is the input file" -- build "$work/keep.culture" -o "$work/keep.culture"
expect export-over-input 2 "is the input file" -- export "$work/keep.culture" -o "$work/keep.culture"
cmp -s "$SEAT" "$work/keep.culture" || { echo "FAIL: the input was overwritten"; failures=$((failures + 1)); }
if [ -w /dev/full ]; then
    expect export-dev-full 2 "No space left" -- export "$SEAT" -o /dev/full
    expect build-dev-full 2 "No space left" -- build "$SEAT" -o /dev/full
    for args in "check $SEAT" "dump --af $SEAT" "export $SEAT" \
        "play $SEAT --pro belle --opp cadence" "solve --problems"; do
        # shellcheck disable=SC2086
        "$CULTURE" $args >/dev/full 2>"$work/err"
        code=$?
        if [ "$code" = 0 ]; then
            echo "FAIL stdout-full: \`culture $args >/dev/full\` exited 0"
            failures=$((failures + 1))
        fi
    done
fi
# A failed write leaves the previous file intact (written to a temporary, then renamed).
expect build-first 0 "" -- build "$SEAT" -o "$work/out.cbin"
cp "$work/out.cbin" "$work/before.cbin"
chmod a-w "$work"
if ! touch "$work/probe" 2>/dev/null; then # (root ignores permissions: skip)
    expect build-readonly-dir 2 "temporary" -- build "$SEAT" -o "$work/out.cbin"
    cmp -s "$work/out.cbin" "$work/before.cbin" || { echo "FAIL: partial output"; failures=$((failures + 1)); }
fi
chmod u+w "$work"

# Text that is not UTF-8, or holds terminal controls, is refused at check time, located:
# export --format json used to die on it with nlohmann's type_error.316.
printf 'culture u\nmotion M "bad \377 byte"\n' >"$work/utf8.culture"
expect json-invalid-utf8 1 "utf8.culture:2:15: error[E008]" -- export "$work/utf8.culture" --format json -o -
printf 'culture e\nmotion M "clear \033[2J screen"\n' >"$work/esc.culture"
expect build-escape-in-string 1 "esc.culture:2:17: error[E009]: control character U+001B" -- build "$work/esc.culture" -o "$work/esc.cbin"
[ -e "$work/esc.cbin" ] && { echo "FAIL build-escape-in-string: wrote esc.cbin"; failures=$((failures + 1)); }
# Agent names from --agents files and --pro are quoted with control characters replaced.
printf '{"e\\u001b[2J": {"age": 30, "health": "minor"}}' >"$work/esc.json"
expect agents-json-escape 2 "'e?[2J' is not a valid agent name" -- play "$SEAT" --agents "$work/esc.json" --pro belle --opp cadence
if grep -q "$(printf '\033')" "$work/err"; then echo "FAIL agents-json-escape: ESC on stderr"; failures=$((failures + 1)); fi

if [ "$failures" -ne 0 ]; then
    echo "$failures failures"
    exit 1
fi
echo "all driver robustness checks pass"
