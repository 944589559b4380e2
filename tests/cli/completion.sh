#!/bin/bash
# `culture completion bash`: the generated script completes subcommands, nested subcommands,
# options, IsMember choices and strategy names (lists too); `culture completion man` writes a
# page per command. Driven as bash drives it: COMP_WORDS/COMP_CWORD, then _culture.
#   completion.sh CULTURE WORK_DIR
set -eu
culture=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
"$culture" completion bash >"$work/culture.bash"
source "$work/culture.bash"
fail() { echo "completion: FAIL: $*" >&2; exit 1; }
# complete WORD... : the replies for the last word.
complete_words() {
  COMP_WORDS=(culture "$@"); COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 )); COMPREPLY=()
  _culture
  echo "${COMPREPLY[*]}"
}
[[ " $(complete_words ch) " == *" check "* ]] || fail "culture ch -> check"
[[ " $(complete_words stu) " == " study " ]] || fail "culture stu -> study"
[[ " $(complete_words study "") " == *" random "*" tournament "* ]] || fail "study subcommands"
[[ " $(complete_words study random --thr) " == " --threads " ]] || fail "study random --thr"
[[ " $(complete_words play x.culture --strategy min) " == " min_cost " ]] || fail "--strategy min"
[[ " $(complete_words study random --strategies random,def) " == " random,defensive " ]] ||
  fail "--strategies random,def"
[[ " $(complete_words export --format graph) " == " graphml " ]] || fail "--format graph"
[[ " $(complete_words -I dir pl) " == " play " ]] || fail "-I dir pl"
"$culture" completion man "$work/man"
for page in culture culture-check culture-study-random culture-serve culture-export; do
  [ -s "$work/man/$page.1" ] || fail "no man page $page.1"
done
grep -q -- '\\-\\-strategies' "$work/man/culture-study-random.1" || fail "study random's page lacks --strategies"
if command -v man >/dev/null; then
  man -l "$work/man/culture-export.1" 2>/dev/null | grep -q "node-link" || fail "man cannot read culture-export.1"
fi
echo "completion: subcommands, options, choices and strategies complete; man pages written"
