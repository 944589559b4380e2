#!/bin/sh
# The study runner's thread pool (runtime/study/src/pool.cpp) as a fairness study and the boat
# study use it: several threads give the digest of one thread. Labelled `threaded`, so that
# `make test-tsan` runs it under ThreadSanitizer (small enough for seconds there).
# Usage: threaded.sh CULTURE_BINARY SOURCE_DIR random|boat
set -eu
culture=$1
src=$2
kind=$3
. "$(dirname "$0")/../support/testlib.sh"

run() { # THREADS: the study of $kind with that many threads, into $work/THREADS
    case $kind in
    random) # a trial's pairs on the whole pool (Engine), rows added in thread order
        "$culture" study random --trials 3 --agents 12 --budgets 0..6 --seed 5 --threads "$1" \
            --quiet --out "$work/$1" 2>/dev/null ;;
    boat) # units one per thread (ParallelWork), delivered by the calling thread
        "$culture" sim "$src/examples/boat.culture" --trials 2 --strategies defensive,min_cost \
            --budget 30 --privacy-agents 8 --privacy-dialogues 16 --threads "$1" --quiet \
            --out "$work/$1" >/dev/null 2>&1 ;;
    *) fail "unknown kind $kind" ;;
    esac
    "$culture" export-results "$work/$1" --digest
}
one=$(run 1)
several=$(run 3)
[ "$one" = "$several" ] || fail "$kind study: --threads 3 gives $several, --threads 1 $one"
echo "threaded $kind study: the digest of one thread ($one)"
