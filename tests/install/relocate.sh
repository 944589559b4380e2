#!/bin/sh
# The installed toolchain stands alone: `cmake --install` to a temporary prefix, the prefix moved
# to another folder, the source and build trees hidden (a private mount namespace lays an empty
# tmpfs over each, where the system allows it; else they stay visible and only the move is
# tested, said on stderr), then from an unrelated folder the moved `culture` checks and plays an
# example that imports the stdlib, runs a small study and draws its report.
#   relocate.sh BUILD_DIR SOURCE_DIR
set -eu
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/culture-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
case "$work/" in "$source"/* | "$build"/*)
  echo "relocate.sh: the temporary folder $work is inside the trees it must hide" >&2; exit 1 ;;
esac

cmake --install "$build" --prefix "$work/staged" >/dev/null
mv "$work/staged" "$work/moved" # nothing may remember the prefix it was installed to
mkdir "$work/user"
cp "$source/examples/seat.culture" "$work/user/" # a culture of the user's own, outside the prefix

cat >"$work/steps.sh" <<'STEPS'
set -eu
prefix=$1
cd "$2"
unset CULTURE_PATH CULTURE_REPORT_SCRIPTS CULTURE_PYTHON
export PATH="$prefix/bin:/usr/bin:/bin"
test "$(command -v culture)" = "$prefix/bin/culture"
# The stdlib: seat.culture imports std.compare; so does the installed copy of boat.culture.
grep -q '^import std\.' seat.culture
culture check seat.culture
culture check "$prefix/share/culture/examples/boat.culture"
culture check "$prefix/share/culture/stdlib/std/compare.culture"
culture play seat.culture --pro belle --opp cadence --strategy defensive --budget 10 >play.txt
grep -q . play.txt
culture study culture seat.culture --agents 12 --budgets 0..4 --threads 1 --quiet --out study/ >/dev/null
culture report study/ >/dev/null
test -s study/report/summary.md
ls study/report/*.png >/dev/null
ls study/report/*.svg >/dev/null
# The simulator's shipped scenarios (share/culture/scenarios), by name.
culture sim "$prefix/share/culture/examples/boat.culture" --scenario crossing --step-limit 400 >sim.txt
grep -q "^scenario crossing" sim.txt
# Without the data folder the stdlib is missing, and the error says where it was expected.
mkdir -p lone/bin && cp "$prefix/bin/culture" lone/bin/
if lone/bin/culture check seat.culture 2>err.txt; then
  echo "a culture without its share/culture still found the stdlib" >&2; exit 1
fi
grep -q "lone/share/culture/stdlib" err.txt
# CULTURE_PATH brings it back.
CULTURE_PATH="$prefix/share/culture/stdlib" lone/bin/culture check seat.culture
echo "relocated install: check, play, study, report and sim --scenario work"
STEPS

if unshare -m true 2>/dev/null; then
  # Private mounts: the tmpfs layers are seen by this test alone, and vanish with it.
  unshare -m sh -c '
    mount -t tmpfs -o size=1m culture-hidden "$4" && mount -t tmpfs -o size=1m culture-hidden "$3"
    test -z "$(ls -A "$3")" && { test ! -e "$4" || test -z "$(ls -A "$4")"; }
    sh "$5" "$1" "$2"' hide "$work/moved" "$work/user" "$source" "$build" "$work/steps.sh"
else
  echo "relocate.sh: no private mount namespace here: the source and build trees stay visible" >&2
  sh "$work/steps.sh" "$work/moved" "$work/user"
fi
