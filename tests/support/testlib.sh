# Sourced by the shell tests (`. "$(dirname "$0")/../support/testlib.sh"`): one scratch folder
# removed at exit, fail, expect (a command's exact exit status and message), and the kill -9 /
# --resume loop of the store tests.

# $work: a fresh scratch folder, removed (made writable first) when the test exits; or, when the
# test set $work before sourcing this (a folder of the build tree, kept to look at), that folder
# emptied.
if [ -n "${work:-}" ]; then
    rm -rf "$work"
    mkdir -p "$work"
else
    work=$(mktemp -d)
    trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
fi

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# expect NAME EXPECTED_EXIT STDERR_SUBSTRING -- ARGS...: runs "$CULTURE" ARGS (output in
# $work/out, $work/err) and counts a failure in $failures unless it exits EXPECTED_EXIT with
# STDERR_SUBSTRING (if not empty) in its standard error.
expect() {
    name=$1 code=$2 err=$3
    shift 4
    "$CULTURE" "$@" >"$work/out" 2>"$work/err"
    actual=$?
    if [ "$actual" != "$code" ] || { [ -n "$err" ] && ! grep -qF -- "$err" "$work/err"; }; then
        echo "FAIL $name: exit $actual (want $code), stderr:"
        sed 's/^/  /' "$work/err" | head -5
        failures=$((failures + 1))
    fi
}

# kill_resume ROUNDS TOTAL UNITS COMMAND...: runs COMMAND (its output discarded), later COMMAND
# --resume, in the background; UNITS prints how many of its TOTAL units the store holds. Each round waits until the (re)started run
# has committed new units, then a random 0..KILL_DELAY_MAX s (default 0.3), kills it with -9 and
# resumes it; waiting for progress rather than for a fixed time keeps the kills mid-run on a
# machine of any speed (a caller whose run is short sets KILL_DELAY_MAX from its length). Fails
# unless some kill left a partial store (so it cannot pass by killing finished runs) and the
# last resume succeeds.
kill_resume() {
    rounds=$1 total=$2 units_fn=$3
    shift 3
    partial=0
    "$@" >/dev/null 2>&1 &
    pid=$!
    round=1
    while [ "$round" -le "$rounds" ]; do
        before=$($units_fn)
        while kill -0 "$pid" 2>/dev/null && [ "$($units_fn)" -le "$before" ]; do
            sleep 0.05
        done
        sleep "$(awk -v r="$round" -v m="${KILL_DELAY_MAX:-0.3}" \
          'BEGIN { srand(); for (i = 0; i < r; i++) x = rand(); print m * x }')"
        kill -9 "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
        n=$($units_fn)
        echo "kill $round: $n of $total units committed"
        if [ "$n" -gt 0 ] && [ "$n" -lt "$total" ]; then partial=1; fi
        "$@" --resume >/dev/null 2>&1 &
        pid=$!
        round=$((round + 1))
    done
    wait "$pid" || fail "the last --resume failed"
    [ "$partial" -eq 1 ] || fail "no kill interrupted the run mid-way (machine too fast: raise the sizes)"
}
