#!/bin/sh
# Two bench_sim binaries side by side in one run (the machine is shared: alternating them exposes
# both to the same load): OLD, NEW, OLD, NEW, ... ROUNDS times, each `--trials 20`; prints each
# round's physics and whole-trial medians, then the medians of the rounds and the ratios.
#   tests/bench/bench_sim_ab.sh OLD_BENCH NEW_BENCH [ROUNDS]   (default 7; run from the source tree)
set -eu
[ $# -ge 2 ] || { echo "usage: $0 OLD_BENCH NEW_BENCH [ROUNDS]" >&2; exit 2; }
old=$1 new=$2 rounds=${3:-7}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
i=0
while [ "$i" -lt "$rounds" ]; do
  for which in old new; do
    if [ "$which" = old ]; then bench=$old; else bench=$new; fi
    "$bench" --trials 20 | awk -v w="$which" '/physics/ { p = $4 } /whole trial/ { t = $3 }
      END { if (p == "" || t == "") exit 1; print w, p, t }' >>"$out"
  done
  i=$((i + 1))
done
cat "$out"
awk '{ n[$1]++; p[$1, n[$1]] = $2; t[$1, n[$1]] = $3 }
  function median(a, w, k,   v, i, j, x) {
    for (i = 1; i <= k; i++) v[i] = a[w, i]
    for (i = 2; i <= k; i++) { x = v[i]; for (j = i - 1; j >= 1 && v[j] > x; j--) v[j + 1] = v[j]; v[j + 1] = x }
    return k % 2 ? v[(k + 1) / 2] : (v[k / 2] + v[k / 2 + 1]) / 2
  }
  END {
    po = median(p, "old", n["old"]); pn = median(p, "new", n["new"])
    to = median(t, "old", n["old"]); tn = median(t, "new", n["new"])
    printf "medians of %d rounds: physics %.1f -> %.1f ms (%.2fx), whole trial %.1f -> %.1f ms (%.2fx)\n",
      n["old"], po, pn, po / pn, to, tn, to / tn
  }' "$out"
