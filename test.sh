#!/usr/bin/env bash
# Installs what is missing, builds every test with address and undefined-behaviour sanitizers
# (Clang) and runs them all (ctest), replays the fuzz targets' seed corpora and fuzzes each
# briefly (Clang, libFuzzer), builds the Debian package from a Release build (GCC: the compiler
# run.sh uses, so both compilers build everything), unpacks it into a scratch root and checks
# and runs it, with every command of the docs (ctest --preset package), runs ./run.sh as a
# user without a display would, then the Release benchmarks briefly so their throughput is
# printed. Exit status is non-zero when anything fails.
#
# While the sanitizer tests run, the Release and fuzz builds run beside them at the lowest CPU
# priority (nice 19): they take only the CPU the tests leave idle (tests wait on processes,
# timers and the simulated rig), so the tests are not slowed and their timeouts still hold.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
source scripts/install-deps.sh
install_deps

jobs=${TRIAXCAL_JOBS:-$(nproc)}
fuzz_seconds=${TRIAXCAL_FUZZ_SECONDS:-10}
mkdir -p build
background_log=build/test-background-builds.log

echo "== Sanitizer build (Clang; address, undefined)"
cmake --preset asan
cmake --build --preset asan -j "$jobs"

echo "== Release and fuzz builds in the background (nice 19; log: $background_log)"
(
    set -e
    cmake --preset release
    nice -n 19 cmake --build --preset release -j "$jobs" --target benchmarks package_contents
    cmake --preset fuzz -DTRIAXCAL_FUZZ_SECONDS="$fuzz_seconds"
    nice -n 19 cmake --build --preset fuzz -j "$jobs"
) > "$background_log" 2>&1 &
background=$!

echo "== Sanitizer tests"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/lsan.supp}
tests_ok=0
ctest --preset asan -j "$jobs" ${TRIAXCAL_CTEST_ARGS:-} || tests_ok=$?

echo "== Waiting for the background builds"
builds_ok=0
wait "$background" || builds_ok=$?
if [ "$builds_ok" -ne 0 ]; then
    cat "$background_log"
    echo "The Release or fuzz build failed (above)." >&2
    exit "$builds_ok"
fi
tail -n 3 "$background_log"
if [ "$tests_ok" -ne 0 ]; then
    echo "Sanitizer tests failed (above)." >&2
    exit "$tests_ok"
fi

echo "== Fuzz targets (Clang, libFuzzer, address and undefined-behaviour sanitizers):" \
     "seed corpora replayed, then ${fuzz_seconds} s of fuzzing per target"
ctest --preset fuzz -j "$jobs"

echo "== The Debian package: built (CPack), unpacked (dpkg -x), checked and run; the docs' commands"
ctest --preset package -j "$jobs"

echo "== ./run.sh without a display (the headless demo on the Release build)"
run_check=build/run-sh-check
rm -rf "$run_check"
env -u DISPLAY -u WAYLAND_DISPLAY TRIAXCAL_DB="$run_check/lab.sqlite" \
    TRIAXCAL_DEMO_OUT="$run_check/demo" ./run.sh
test -s "$run_check/demo/result.json"

echo "== Benchmarks (Release; throughput only, nothing is asserted on time)"
for bench in build/release/tests/bench/triaxcal_bench_*; do
    [ -f "$bench" ] && [ -x "$bench" ] || continue
    echo "-- $(basename "$bench")"
    "$bench" --benchmark_min_time=0.05
done
