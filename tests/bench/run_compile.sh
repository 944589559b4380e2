#!/bin/sh
# Compile-time benchmark: boat.culture and a generated 10,000-argument culture, medians in ms.
#   tests/bench/run_compile.sh BUILD_DIR
set -eu
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bench="$build/tests/bench/bench_compile"
[ -x "$bench" ] || { echo "run_compile.sh: $bench not built (cmake --build $build --target bench_compile)" >&2; exit 2; }
big="$build/tests/bench/generated_10000.culture"
python3 "$here/gen_culture.py" --arguments 10000 --seed 1 -o "$big"
"$bench" --reps 21 "$root"/examples/*.culture
"$bench" --reps 7 "$big"
"$bench" --reps 7 --no-warnings "$big"
