#!/bin/sh
# Regression tests of the results store's defect classes (issue 21), with exact exit codes:
#   a damaged, old or foreign store is refused by report, export-results, merge and --resume with
#     a message naming the table, column, parameter or version, exit 1, never a crash;
#   no silent wrong output: text where an integer belongs, rows of units not marked done, empty
#     stores, bit flips that SQLite's integrity check finds;
#   no command writes over the store's files, a failed report keeps the previous one, a failed
#     merge leaves no output store;
#   recovery: an empty store file is resumed, a folder named results.sqlite is named, a second
#     writer is refused at once, a store on a read-only file system can be read.
# Usage: store_damage.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
src=$2
. "$(dirname "$0")/../support/testlib.sh"

small="--trials 6 --agents 6 --budgets 0..4 --seed 3 --quiet"
"$culture" study random $small --out "$work/good" 2>/dev/null
want=$("$culture" export-results "$work/good" --digest)

# sql STORE SCRIPT: damages a copy of the store (Python's sqlite3, no sqlite3 program needed).
sql() {
    python3 -c 'import sqlite3, sys
c = sqlite3.connect(sys.argv[1]); c.executescript(sys.argv[2]); c.commit(); c.close()' "$1" "$2"
}
# damaged NAME SCRIPT: a copy of the good store, damaged by SCRIPT, in $work/NAME.
damaged() {
    rm -rf "$work/$1"
    cp -r "$work/good" "$work/$1"
    sql "$work/$1/results.sqlite" "$2"
}
# expect CODE "message part" command...: exits with exactly CODE and says the message.
expect() {
    code=$1 want_text=$2
    shift 2
    status=0
    "$@" >"$work/out" 2>&1 || status=$?
    [ "$status" -eq "$code" ] || { cat "$work/out" >&2; fail "exit $status, not $code: $*"; }
    grep -qF -- "$want_text" "$work/out" ||
        { cat "$work/out" >&2; fail "'$want_text' not in the output of: $*"; }
}
# refused_everywhere NAME "message part": report, export-results, merge and --resume refuse it.
refused_everywhere() {
    expect 1 "$2" "$culture" report "$work/$1"
    expect 1 "$2" "$culture" export-results "$work/$1" --digest
    expect 1 "$2" "$culture" export-results "$work/$1" --table budgets --csv "$work/x.csv"
    expect 1 "$2" "$culture" merge "$work/merged-$1" "$work/good" "$work/$1"
    [ ! -e "$work/merged-$1" ] || fail "a refused merge left $work/merged-$1"
    expect 1 "$2" "$culture" study random $small --resume --out "$work/$1"
}

# Damaged, old or foreign stores: named errors, exit 1.
damaged dropped "DROP TABLE privacy"
refused_everywhere dropped "table \`privacy\` is declared but missing (the store is not whole"
damaged renamed "ALTER TABLE budgets RENAME COLUMN c1 TO x"
refused_everywhere renamed "table \`budgets\`: column \`c1\` is missing"
damaged foreign "PRAGMA application_id = 7"
refused_everywhere foreign "not a culture results store (its application_id is 0x00000007"
damaged old "PRAGMA user_version = 1"
refused_everywhere old "results store format version 1; this culture reads version 2"
damaged text "UPDATE budgets SET conceded = 'abc' WHERE trial = 1 AND strategy = 0 AND budget = 2"
refused_everywhere text "table \`budgets\`, column \`conceded\`, unit 1: a text value where an integer belongs"
damaged index "UPDATE budgets SET strategy = 9 WHERE trial = 1 AND strategy = 0 AND budget = 2"
refused_everywhere index "column \`strategy\`, unit 1: index 9, but parameter \`strategies\` names 4"
damaged range "UPDATE budgets SET budget = -7 WHERE trial = 1 AND strategy = 0 AND budget = 2"
refused_everywhere range "column \`budget\`, unit 1: -7 is outside 0..2147483647"
damaged huge "UPDATE budgets SET dialogues = 2199023255552 WHERE trial = 1 AND strategy = 0 AND budget = 2"
refused_everywhere huge "column \`dialogues\`, unit 1: 2199023255552 is outside 0..1099511627776"
damaged no_strategies "DELETE FROM params WHERE name = 'strategies'"
refused_everywhere no_strategies "indexes the parameter \`strategies\`, which the store does not record"
damaged no_tables "DELETE FROM tables"
refused_everywhere no_tables "the store declares no table"
damaged y1 "UPDATE params SET value = 'abc' WHERE name = 'y1'"
expect 1 "parameter \`y1\` = 'abc' is not a number" "$culture" report "$work/y1"
damaged no_y1 "DELETE FROM params WHERE name = 'y1'"
expect 1 "the store records no parameter \`y1\`" "$culture" report "$work/no_y1"
# A grid larger than a study may make (options.h: kMaxReportCells, kMaxAuditCells), in a store
# written otherwise: refused at once, before any output, not a runaway; so are strategies that a
# study would refuse (101 made the tournament's and the boat study's pairs a runaway).
damaged grid "WITH RECURSIVE g(n) AS (SELECT 5 UNION ALL SELECT n + 1 FROM g WHERE n < 3000)
INSERT INTO budgets SELECT trial, strategy, g.n, dialogues, conceded, wrong, pro_wins, c1, c2, c3,
re_arcs, flips, differs_unlimited FROM budgets, g WHERE budget = 4;
UPDATE params SET value = '0..3000' WHERE name = 'budgets'"
expect 1 "the report would have more than 10000 cells (4 strategies x at least 2501 budgets; recorded: budgets = 0..3000)" \
    "$culture" report "$work/grid"
[ ! -e "$work/grid/report" ] || fail "a refused report left $work/grid/report"
"$culture" study tournament "$src/examples/seat.culture" --trials 2 --agents 4 --quiet \
    --out "$work/pairs" 2>/dev/null
sql "$work/pairs/results.sqlite" "UPDATE params SET value = (WITH RECURSIVE g(n) AS (SELECT 1
UNION ALL SELECT n + 1 FROM g WHERE n < 101) SELECT group_concat('s' || n, ',') FROM g)
WHERE name = 'strategies'"
expect 1 "parameter \`strategies\`: unknown strategy 's1'" "$culture" report "$work/pairs"
"$culture" sim "$src/examples/boat.culture" --trials 1 --strategies defensive --budget 30 \
    --privacy-agents 4 --privacy-dialogues 4 --quiet --out "$work/boats" >/dev/null 2>&1
sql "$work/boats/results.sqlite" "UPDATE params SET value = 'defensive,defensive'
WHERE name = 'strategies'"
expect 1 "parameter \`strategies\`: 'defensive' is named twice" "$culture" report "$work/boats"
# The culture report's own inputs: the arguments fact and the audit's argument index.
"$culture" study culture "$src/examples/seat.culture" --trials 2 --agents 6 --budgets 0..4 \
    --quiet --out "$work/audit" 2>/dev/null
cp -r "$work/audit" "$work/audit_fact"
sql "$work/audit_fact/results.sqlite" "UPDATE run SET value = 'garbage' WHERE key = 'arguments'"
expect 1 "the fact \`arguments\`, line 1, is not" "$culture" report "$work/audit_fact"
cp -r "$work/audit" "$work/audit_wide"
sql "$work/audit_wide/results.sqlite" "UPDATE run SET value = (WITH RECURSIVE g(n) AS (SELECT 1
UNION ALL SELECT n + 1 FROM g WHERE n < 20000) SELECT group_concat('a' || n || char(9) || '1' ||
char(9) || '1', char(10)) FROM g) WHERE key = 'arguments'"
expect 1 "the report would have more than 250000 audit rows (4 strategies x 6 budgets x 20000 arguments)" \
    "$culture" report "$work/audit_wide"
sql "$work/audit/results.sqlite" "UPDATE audit SET argument = argument + 1000 WHERE trial = 1"
expect 1 "table \`audit\`, unit 1: argument 100" "$culture" report "$work/audit"
printf 'not a store, just text' >"$work/notdb.sqlite"
expect 1 "not a culture results store" "$culture" export-results "$work/notdb.sqlite" --digest

# Silent wrong output: rows of a unit not marked done are not counted; an empty store says so.
damaged undone "DELETE FROM units WHERE unit = 5"
expect 0 "" "$culture" report "$work/undone"
grep -q "Mean over 5 trials" "$work/undone/report/summary.md" || fail "rows of an undone unit counted"
damaged empty "DELETE FROM units"
expect 0 "holds no finished unit" "$culture" report "$work/empty"
grep -q "no finished unit" "$work/empty/report/summary.md" || fail "empty report"
! grep -q "One trial" "$work/empty/report/summary.md" || fail "an empty store reported as one trial"
# Bit flips: whatever they hit, exit 0 or 1 with a message; a flip SQLite's integrity check
# finds is refused.
size=$(wc -c <"$work/good/results.sqlite")
round=0
while [ $round -lt 15 ]; do
    round=$((round + 1))
    rm -rf "$work/flip"
    cp -r "$work/good" "$work/flip"
    python3 -c 'import random, sys
random.seed(int(sys.argv[2]))
with open(sys.argv[1], "r+b") as f:
    for _ in range(4):
        at = random.randrange(100, int(sys.argv[3]))
        f.seek(at); b = f.read(1); f.seek(at); f.write(bytes([b[0] ^ (1 << random.randrange(8))]))' \
        "$work/flip/results.sqlite" "$round" "$size"
    status=0
    "$culture" export-results "$work/flip" --digest >"$work/out" 2>&1 || status=$?
    [ "$status" -le 1 ] || { cat "$work/out" >&2; fail "bit flip round $round: exit $status"; }
    verdict=$(python3 -c 'import sqlite3, sys
try:
    print(sqlite3.connect(sys.argv[1]).execute("PRAGMA integrity_check").fetchone()[0])
except Exception as e:
    print("error")' "$work/flip/results.sqlite")
    if [ "$verdict" != ok ] && [ "$status" -eq 0 ]; then
        fail "bit flip round $round: integrity check says '$verdict', yet exit 0"
    fi
done

# No command writes over the store's files.
for f in results.sqlite results.sqlite-wal results.sqlite-shm results.sqlite-journal; do
    expect 2 "is the results store or one of its journal files" \
        "$culture" export-results "$work/good" --csv "$work/good/$f"
done
expect 2 "holds the results store" "$culture" report "$work/good" --out "$work/good"
mkdir -p "$work/other"
echo keep >"$work/other/notes.txt"
expect 2 "is not a report (no summary.md)" "$culture" report "$work/good" --out "$work/other"
[ -s "$work/other/notes.txt" ] || fail "report wrote over a folder that was not a report"
[ "$("$culture" export-results "$work/good" --digest)" = "$want" ] || fail "the store changed"
# --csv - is standard output, in names and SI units.
"$culture" export-results "$work/good" --table budgets --csv - >"$work/stdout.csv"
head -1 "$work/stdout.csv" | grep -q "^trial,strategy,budget,dialogues" || fail "CSV to stdout"
grep -q "^0,defensive,unlimited," "$work/stdout.csv" || fail "CSV: strategy names, unlimited"
# A report that fails keeps the previous one, and leaves no temporary folder.
"$culture" report "$work/good" 2>/dev/null
cp "$work/good/report/summary.md" "$work/summary.before"
status=0
CULTURE_PYTHON=/bin/false "$culture" report "$work/good" >"$work/out" 2>&1 || status=$?
[ "$status" -ne 0 ] || fail "a report whose plots failed succeeded"
cmp -s "$work/good/report/summary.md" "$work/summary.before" || fail "a failed report changed the previous one"
[ -z "$(find "$work/good" -name '.report.building-*')" ] || fail "a failed report left its temporary folder"
# A merge that fails on a damaged row leaves no output store.
expect 1 "a text value where an integer belongs" "$culture" merge "$work/m2" "$work/good" "$work/text"
[ ! -e "$work/m2" ] || fail "a failed merge left an output"
# Readers leave nothing beside a finished store.
[ "$(ls "$work/good")" = "$(printf 'report\nresults.sqlite')" ] ||
    fail "files beside the store: $(ls "$work/good")"

# Recovery.
mkdir -p "$work/zero"
: >"$work/zero/results.sqlite"
expect 0 "" "$culture" study random $small --resume --out "$work/zero"
[ "$("$culture" export-results "$work/zero" --digest)" = "$want" ] || fail "resume of an empty file"
mkdir -p "$work/dir/results.sqlite"
expect 1 "results.sqlite is a folder, not a results store file" "$culture" report "$work/dir"
expect 1 "results.sqlite is a folder, not a results store file" \
    "$culture" study random $small --out "$work/dir"
# One writer: a second one is refused at once.
"$culture" study random --trials 100000 --agents 12 --budgets 0..30 --quiet --out "$work/busy" \
    >/dev/null 2>&1 &
writer=$!
tries=0
until [ -s "$work/busy/results.sqlite" ] || [ $tries -gt 100 ]; do
    sleep 0.1
    tries=$((tries + 1))
done
expect 1 "another process is writing this store" \
    "$culture" study random --trials 100000 --agents 12 --budgets 0..30 --quiet --resume \
    --out "$work/busy"
kill "$writer" 2>/dev/null || true
wait "$writer" 2>/dev/null || true
# A store on a read-only file system can be read (a private mount namespace, where allowed).
if unshare -rm sh -c "mount --bind '$work/good' '$work/good' && mount -o remount,ro,bind '$work/good' '$work/good' && ! touch '$work/good/x' 2>/dev/null" 2>/dev/null; then
    got=$(unshare -rm sh -c "mount --bind '$work/good' '$work/good' && mount -o remount,ro,bind '$work/good' '$work/good' && '$culture' export-results '$work/good' --digest")
    [ "$got" = "$want" ] || fail "a store on a read-only file system: '$got'"
else
    echo "skipped: no private mount namespace for the read-only file system case"
fi
echo "store damage: ok"
