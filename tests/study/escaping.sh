#!/bin/sh
# User text in what the study wing writes (issue 21, "escaping by construction"): a culture file
# and an output folder whose names carry a newline, inline HTML, an HTML comment and Markdown.
# The terminal lines stay one line each (base::printable: the newline shows as `?`), and
# summary.md shows the names as written (base::markdown_text: nothing of them is markup, the
# title stays one line), for a study report and a boat-study report.
#   escaping.sh CULTURE_BINARY SOURCE_DIR
set -eu
culture=$1
src=$2
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
nl='
'
hostile="<!--<script> *x* | [a](b)${nl}line"
escaped='\<\!--\<script\> \*x\* \| \[a\]\(b\)?line'

check_summary() { # SUMMARY TITLE_PREFIX
  first=$(head -n 1 "$1")
  second=$(sed -n 2p "$1")
  case "$first" in
    "$2"*"$escaped"*) ;;
    *) fail "$1: the title does not show the escaped name: $first" ;;
  esac
  [ -z "$second" ] || fail "$1: the title was broken over two lines: $second"
  if grep -q '<script>\|<!--' "$1"; then
    fail "$1: raw markup of the file name: $(grep -n '<script>\|<!--' "$1" | head -2)"
  fi
}

# A study of a culture whose file name is hostile, into a folder whose name is hostile.
cp "$src/examples/seat.culture" "$work/seat $hostile.culture"
out="$work/out${nl}<b>dir"
"$culture" study culture "$work/seat $hostile.culture" --agents 6 --budgets 0..2 --quiet \
  --out "$out" 2>"$work/study.err" || fail "study: $(cat "$work/study.err")"
grep -qF -- "-> $work/out?<b>dir/results.sqlite" "$work/study.err" ||
  fail "study: the store's path is not printed on one line: $(cat "$work/study.err")"
"$culture" report "$out" 2>"$work/report.err" || fail "report: $(cat "$work/report.err")"
[ "$(wc -l <"$work/report.err")" -eq 1 ] || fail "report: more than one line: $(cat "$work/report.err")"
check_summary "$out/report/summary.md" "# Fairness audit of "
# An error naming the folder stays on one line too.
if "$culture" study culture "$work/seat $hostile.culture" --agents 6 --budgets 0..2 --quiet \
  --out "$out" 2>"$work/again.err"; then
  fail "a second study into the same store was accepted"
fi
[ "$(grep -c . "$work/again.err")" -eq 1 ] || fail "the error is not one line: $(cat "$work/again.err")"

# A long name is clipped where a report repeats it (base::kMaxShownChars, 200 characters): an
# argument named with 100,000 letters was on 244 of audit.csv's rows (24 MB from a 600 KB
# culture) and made the audit figure fail (matplotlib: "raster overflow", exit 1).
long=$(python3 -c 'print("Older" + "x" * 100000)')
sed "s/Older/$long/g" "$src/examples/seat.culture" >"$work/long.culture"
"$culture" study culture "$work/long.culture" --agents 6 --budgets 0..59 --quiet \
  --out "$work/long" 2>/dev/null || fail "study of a long name"
"$culture" report "$work/long" 2>/dev/null || fail "report of a long name"
[ "$(wc -c <"$work/long/report/data/audit.csv")" -lt 300000 ] || fail "audit.csv repeats the long name"
grep -q "Olderxxx*…" "$work/long/report/data/audit.csv" || fail "audit.csv: the clipped name"

# A boat study (culture sim ... --trials) of a hostile file name, and its report.
cp "$src/examples/boat.culture" "$work/boat $hostile.culture"
"$culture" sim "$work/boat $hostile.culture" --trials 1 --strategies defensive --budget 30 \
  --out "$work/boats" >"$work/sim.out" 2>&1 || fail "sim: $(cat "$work/sim.out")"
"$culture" report "$work/boats" 2>"$work/sim_report.err" || fail "sim report: $(cat "$work/sim_report.err")"
check_summary "$work/boats/report/summary.md" "# boat: head-on parade ("
echo "escaping: ok"
