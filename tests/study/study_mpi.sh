#!/bin/sh
# The same study under MPI (2 ranks, rank 0 gathering) gives the store of one process.
# Usage: study_mpi.sh CULTURE_BINARY
set -eu
culture=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
args="--trials 7 --agents 9 --budgets 0..10 --seed 5 --threads 1 --quiet"
"$culture" study random $args --out "$work/single" 2>/dev/null
mpirun -n 2 --allow-run-as-root --oversubscribe "$culture" study random $args --mpi \
    --out "$work/mpi"
a=$("$culture" export-results "$work/single" --digest)
b=$("$culture" export-results "$work/mpi" --digest)
[ "$a" = "$b" ] || { echo "FAIL: MPI store $b differs from single-process $a" >&2; exit 1; }
echo "study under MPI: ok"
