#!/bin/sh
# Runs every libFuzzer target for SECONDS each (`make fuzz`, FUZZ_SECONDS), from corpora seeded
# with the repository's own inputs, and prints per target its run time, executions and coverage.
# A finding stops the run with the crashing input under BUILD/artifacts/TARGET/.
# Usage: tests/fuzz/run.sh BUILD SECONDS (FUZZ_TARGETS="scenario store" runs only those)
set -eu
build=$1
seconds=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
fuzz="$build/tests/fuzz"
corpus="$build/corpus"
mkdir -p "$corpus"

# Seeds: the corpus folders persist, so a longer run continues where the last one stopped.
seed() { # TARGET FILE...
    dir="$corpus/$1"
    shift
    mkdir -p "$dir"
    for f in "$@"; do
        [ -f "$f" ] && cp "$f" "$dir/" 2>/dev/null || true
    done
}
seed compile "$root"/examples/*.culture "$root"/stdlib/std/*.culture "$root"/tests/golden/*/*.culture
seed agents "$root"/tests/play/*.json
printf 'x:age=60,health=minor' >"$corpus/agents/spec"
seed repl "$root"/tests/repl/cases/*.repl
seed scenario "$root"/sim/scenarios/*.toml
mkdir -p "$corpus/iccma" "$corpus/load"
for f in "$root"/tests/conformance/data/small/*.apx; do
    # The first byte picks the format (fuzz_iccma.cpp): 1 is apx.
    { printf '\001'; cat "$f"; } >"$corpus/iccma/$(basename "$f")"
done
printf '\000p af 3\n1 2\n2 3\n3 1\n' >"$corpus/iccma/cycle.i23"
printf '\002a\nb\n#\na b\n' >"$corpus/iccma/pair.tgf"
# fuzz_load appends the checksum itself: its seeds are the examples' .cbin files without theirs.
for f in "$root"/examples/*.culture; do
    cbin="$corpus/load/$(basename "$f" .culture).cbin"
    if "$build/culture" build "$f" -o "$cbin.full" >/dev/null 2>&1; then
        head -c -8 "$cbin.full" >"$cbin"
        rm -f "$cbin.full"
    fi
done

# fuzz_store damages a store it writes at start: byte patches (first byte 0) or SQL value
# updates (first byte 1) of it (fuzz_store.cpp).
mkdir -p "$corpus/store"
printf '\000\000\020\001' >"$corpus/store/header"
printf '\001\000\000\002abc' >"$corpus/store/text_strategy"
printf '\001\014\000\000\011' >"$corpus/store/column_type"

export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The timeout is 30 s because the compiler's work limits admit a culture that takes about a
# second in Release (E060_culture_operations, at 2^21 verifier operations) and 8-15 s in this
# ASan + coverage build on a loaded machine; a hang still shows as one.
for target in ${FUZZ_TARGETS:-compile load agents iccma repl store scenario}; do
    dict=""
    [ "$target" = compile ] && dict="-dict=$root/tests/fuzz/culture.dict"
    [ "$target" = scenario ] && dict="-dict=$root/tests/fuzz/scenario.dict"
    mkdir -p "$build/artifacts/$target"
    log="$build/fuzz_$target.log"
    start=$(date +%s)
    if ! "$fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=4096 -timeout=30 \
        -rss_limit_mb=2048 $dict -artifact_prefix="$build/artifacts/$target/" \
        "$corpus/$target" >"$log" 2>&1; then
        echo "fuzz_$target: FINDING after $(($(date +%s) - start)) s (log $log):" >&2
        grep -E "ERROR|SUMMARY|Test unit written" "$log" >&2 || tail -20 "$log" >&2
        exit 1
    fi
    stats=$(grep -E "^#[0-9]+.*(DONE|pulse)" "$log" | tail -1)
    echo "fuzz_$target: $(($(date +%s) - start)) s, no finding; $stats"
done
