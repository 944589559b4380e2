#!/bin/sh
# The same study under MPI (2 ranks, rank 0 gathering) gives the store of one process.
# Usage: study_mpi.sh CULTURE_BINARY
set -eu
culture=$1
. "$(dirname "$0")/../support/testlib.sh"
args="--trials 7 --agents 9 --budgets 0..10 --seed 5 --threads 1 --quiet"
"$culture" study random $args --out "$work/single" 2>/dev/null
mpirun -n 2 --allow-run-as-root --oversubscribe "$culture" study random $args --mpi \
    --out "$work/mpi"
a=$("$culture" export-results "$work/single" --digest)
b=$("$culture" export-results "$work/mpi" --digest)
[ "$a" = "$b" ] || { echo "FAIL: MPI store $b differs from single-process $a" >&2; exit 1; }
echo "study under MPI: same store as one process"

# The boat study on the same runner: 2 ranks give the store of one process.
boat=$(dirname "$0")/../../examples/boat.culture
sim_args="--trials 2 --strategies min_cost,defensive --budget 30 --privacy-agents 40
  --privacy-dialogues 200 --threads 1 --quiet"
# shellcheck disable=SC2086
"$culture" sim "$boat" $sim_args --out "$work/sim_single" > /dev/null 2>&1
# shellcheck disable=SC2086
mpirun -n 2 --allow-run-as-root --oversubscribe "$culture" sim "$boat" $sim_args --mpi \
    --out "$work/sim_mpi" > /dev/null
a=$("$culture" export-results "$work/sim_single" --digest)
b=$("$culture" export-results "$work/sim_mpi" --digest)
[ "$a" = "$b" ] || { echo "FAIL: sim under MPI $b differs from single-process $a" >&2; exit 1; }
echo "sim --trials under MPI: same store as one process"

# `culture` runs MPI through culture-mpi beside it; without that file, --mpi is a clear error.
mkdir "$work/alone"
cp "$culture" "$work/alone/culture"
status=0
"$work/alone/culture" study random $args --mpi --out "$work/alone/out" 2>"$work/alone/err" || status=$?
[ "$status" = 2 ] || { echo "FAIL: --mpi without culture-mpi exited $status, not 2" >&2; exit 1; }
grep -q "culture-mpi, which is not beside" "$work/alone/err" ||
    { echo "FAIL: --mpi without culture-mpi said:" >&2; cat "$work/alone/err" >&2; exit 1; }
[ ! -e "$work/alone/out" ] || { echo "FAIL: --mpi without culture-mpi wrote a store" >&2; exit 1; }
echo "study --mpi without culture-mpi: refused"
