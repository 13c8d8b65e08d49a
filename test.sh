#!/usr/bin/env bash
# Installs what is missing, builds every test with address and undefined-behaviour sanitizers
# and runs them all (ctest), replays the fuzz targets' seed corpora and fuzzes each briefly
# (Clang, libFuzzer), then builds the benchmarks in Release and runs them briefly so their
# throughput is printed. Exit status is non-zero when anything fails.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
source scripts/install-deps.sh
install_deps

jobs=${TRIAXCAL_JOBS:-$(nproc)}

echo "== Sanitizer build (address, undefined) and tests"
cmake --preset asan
cmake --build --preset asan -j "$jobs"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp}
ctest --preset asan -j "$jobs" ${TRIAXCAL_CTEST_ARGS:-}

fuzz_seconds=${TRIAXCAL_FUZZ_SECONDS:-10}
echo "== Fuzz targets (Clang, libFuzzer, address and undefined-behaviour sanitizers):" \
     "seed corpora replayed, then ${fuzz_seconds} s of fuzzing per target"
cmake --preset fuzz -DTRIAXCAL_FUZZ_SECONDS="$fuzz_seconds"
cmake --build --preset fuzz -j "$jobs"
ctest --preset fuzz -j "$jobs"

echo "== Release build and benchmarks (throughput only; nothing is asserted on time)"
cmake --preset release
cmake --build --preset release -j "$jobs" --target benchmarks
for bench in build/release/tests/bench/triaxcal_bench_*; do
    [ -f "$bench" ] && [ -x "$bench" ] || continue
    echo "-- $(basename "$bench")"
    "$bench" --benchmark_min_time=0.05
done
