#!/bin/sh
# `culture solve` end to end: the ICCMA interface (info, --problems, answers and witnesses in the
# 2023 form, -fo) and malformed input (clear error naming file and line, non-zero exit).
# Usage: solve_cli.sh path/to/culture VERSION (the project's, from CMake)
set -u
CULTURE="$1"
VERSION="$2"
. "$(dirname "$0")/../support/testlib.sh"
failures=0

# expect NAME EXPECTED_EXIT EXPECTED_STDOUT EXPECTED_STDERR_SUBSTRING -- ARGS...
expect() {
    name=$1 code=$2 out=$3 err=$4
    shift 5
    actual_out=$("$CULTURE" solve "$@" 2>"$work/err")
    actual_code=$?
    if [ "$actual_code" != "$code" ] || [ "$actual_out" != "$out" ] ||
        { [ -n "$err" ] && ! grep -qF -- "$err" "$work/err"; }; then
        echo "FAIL $name: exit $actual_code (want $code)"
        echo "  stdout: $actual_out"
        echo "  want:   $out"
        echo "  stderr: $(cat "$work/err")"
        failures=$((failures + 1))
    fi
}

printf 'p af 3\n# 1 and 2 attack each other, 2 attacks 3\n1 2\n2 1\n2 3\n' > "$work/t.af"
printf 'arg(a).\narg(b).\narg(c).\natt(a,b).\natt(b,a).\natt(b,c).\n' > "$work/t.apx"
cp "$work/t.apx" "$work/t.txt"

expect info 0 "culture $VERSION
The culture project (argumentation engine: grounded propagation, directional restriction, CEGAR over CaDiCaL)" "" --
expect problems 0 "[DC-AD,DC-CO,DC-PR,DC-ST,DC-SST,DC-STG,DC-ID,DC-GR,DS-AD,DS-CO,DS-PR,DS-ST,DS-SST,DS-STG,DS-ID,DS-GR,SE-AD,SE-CO,SE-PR,SE-ST,SE-SST,SE-STG,SE-ID,SE-GR,EE-CO,EE-PR,EE-ST,EE-GR]" "" -- --problems
# --version prints the same version.
if [ "$("$CULTURE" --version)" != "culture $VERSION" ]; then
    echo "FAIL --version: got '$("$CULTURE" --version)', want 'culture $VERSION'"
    failures=$((failures + 1))
fi
expect formats 0 "[i23,apx,tgf]" "" -- --formats
expect ds-pr-no 0 "NO
w 2" "" -- -p DS-PR -f "$work/t.af" -a 3
expect dc-pr-yes 0 "YES
w 1 3" "" -- -p DC-PR -f "$work/t.af" -a 3 --check
expect ds-pr-apx 0 "NO
w b" "" -- -p DS-PR -f "$work/t.apx" -a c
expect fo-apx 0 "YES
w a c" "" -- -p DC-ST -f "$work/t.txt" -fo apx -a c
expect se-gr-empty 0 "w" "" -- -p SE-GR -f "$work/t.af"
expect ee-st 0 "w 1 3
w 2" "" -- -p EE-ST -f "$work/t.af"
# 1 <-> 2, 2 -> 3, and 3 attacks itself: the range of {1} is {1, 2}, {2} is stable (it attacks
# 1 and 3), so {2} is the one semi-stable and stage extension; the ideal extension is empty.
printf 'p af 3\n1 2\n2 1\n2 3\n3 3\n' > "$work/s.af"
expect ds-sst 0 "YES" "" -- -p DS-SST -f "$work/s.af" -a 2
expect dc-sst-no 0 "NO" "" -- -p DC-SST -f "$work/s.af" -a 1
expect se-stg 0 "w 2" "" -- -p SE-STG -f "$work/s.af" --check
expect dc-pr-1 0 "YES
w 1" "" -- -p DC-PR -f "$work/s.af" -a 1 --check
expect ds-id 0 "NO
w" "" -- -p DS-ID -f "$work/s.af" -a 2 --check
expect se-id 0 "w" "" -- -p SE-ID -f "$work/s.af"
expect ds-ad 0 "NO
w" "" -- -p DS-AD -f "$work/t.af" -a 1 --check
expect dc-ad 0 "YES
w 1 3" "" -- -p DC-AD -f "$work/t.af" -a 3 --check
expect ee-unsupported 2 "" "unknown problem" -- -p EE-SST -f "$work/t.af"
expect check 0 "NO
w 2" "c check: witness verified" -- -p DS-PR -f "$work/t.af" -a 3 --check

printf 'p af x\n' > "$work/bad-header.af"
expect bad-header 1 "" "bad-header.af:1: error:" -- -p DS-PR -f "$work/bad-header.af" -a 1
printf 'p af 2\n1 3\n' > "$work/range.af"
expect out-of-range 1 "" "range.af:2: error: argument \"3\" is not in 1..2" -- -p DS-PR -f "$work/range.af" -a 1
printf 'p af 2\n1 2\n1 2\n' > "$work/dup.af"
expect duplicate 1 "" "dup.af:3: error: duplicate attack 1 -> 2 (first on line 2)" -- -p SE-PR -f "$work/dup.af"
printf 'p af 2\n1' > "$work/truncated.af"
expect truncated 1 "" "truncated.af:2: error: expected an attack" -- -p SE-PR -f "$work/truncated.af"
head -c 100000 /dev/urandom > "$work/binary.af"
expect binary 1 "" "binary.af:" -- -p SE-PR -f "$work/binary.af"
expect missing 1 "" "cannot open the file" -- -p SE-PR -f "$work/none.af"
expect unknown-task 2 "" "unknown problem" -- -p XX-PR -f "$work/t.af"
expect no-argument 2 "" "needs an argument" -- -p DS-PR -f "$work/t.af"
expect bad-argument 2 "" "no argument \"4\"" -- -p DS-PR -f "$work/t.af" -a 4
expect bad-format 2 "" "unknown format" -- -p SE-PR -f "$work/t.af" -fo xml

if [ "$failures" -ne 0 ]; then
    echo "$failures failure(s)"
    exit 1
fi
echo "culture solve: all cases pass"
