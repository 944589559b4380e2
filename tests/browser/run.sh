#!/bin/sh
# The replay's browser test (ctest browser/replay): writes a trial's replay with `culture sim`
# (the parade, then every other shipped scenario with two cultures),
# installs playwright-core from package-lock.json (npm ci) into a work folder of the build tree,
# and drives Debian's Chromium (.ci/install-deps installs it) through tests/browser/replay_test.mjs:
# on the boat culture, then on a hostile copy whose sentences and labels carry HTML.
#   run.sh CULTURE_BINARY SOURCE_DIR WORK_DIR
set -eu
culture=$1
src=$2
work=$3
sh "$src/tests/support/browser_work.sh" "$src" "$work" "$src/tests/browser/replay_test.mjs"
cd "$work"
"$culture" sim "$src/examples/boat.culture" --seed 7 --strategy defensive --budget 30 \
  --html trial.html
node replay_test.mjs trial.html shots
# Every shipped scenario, with the boat culture and with the four-way stop's (another culture
# with a motion and a population): boats, obstacles and the scenario's title on the page.
for spec in "crossing 12 0 crossing streams" "overtaking 8 0 overtaking" \
            "intersection 16 4 four-way intersection" "open_water 20 1 open water"; do
  set -- $spec
  name=$1 boats=$2 obstacles=$3
  shift 3
  for culture_file in boat four_way_stop; do
    "$culture" sim "$src/examples/$culture_file.culture" --scenario "$name" --seed 7 \
      --html "$name-$culture_file.html" >/dev/null
    phrase="right of way"
    [ "$culture_file" = boat ] || phrase="go first"
    EXPECT_BOATS=$boats EXPECT_OBSTACLES=$obstacles EXPECT_TITLE="$*" EXPECT_PHRASE="$phrase" \
      node replay_test.mjs "$name-$culture_file.html" shots "$name-$culture_file"
  done
done
# A hostile culture: the boat culture whose motion's sentence, a feature's label and its title
# carry `<!--<script>`, `</script>`, `&` and U+2028. The replay must load and show them as text.
payload='<!--<script> </script> &amp;   end'
python3 - "$src/examples/boat.culture" hostile.culture "$payload" <<'PY'
import sys
text = open(sys.argv[1], encoding="utf-8").read()
payload = sys.argv[3].replace("\\u2028", "\u2028")
for old, new in (('"I should have right of way."', f'"I should have right of way {payload}."'),
                 ('label "vessel age"', f'label "vessel {payload} age"'),
                 ('"Right of way between speedboats', f'"Right of way {payload} between speedboats')):
    assert old in text, old
    text = text.replace(old, new, 1)
open(sys.argv[2], "w", encoding="utf-8").write(text)
PY
"$culture" sim hostile.culture --seed 7 --strategy defensive --budget 30 --html hostile.html
HOSTILE_TEXT="right of way <!--<script> </script> &amp;" node replay_test.mjs hostile.html
