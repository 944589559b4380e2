#!/bin/sh
# All benchmarks, Release build, run from the repository root:   tests/bench/run.sh BUILD_DIR
# Each prints medians; figures in the README come from here.
set -eu
build=${1:-build}
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
cmake --build "$build" --target bench_argu bench_dialogue bench_compile bench_sim -j "$(nproc)"
echo "== argumentation engine";  "$build/tests/bench/bench_argu"
echo "== dialogues";             "$build/tests/bench/bench_dialogue"
echo "== compile time";          "$root/tests/bench/run_compile.sh" "$build"
echo "== boat simulator";        "$build/tests/bench/bench_sim"
