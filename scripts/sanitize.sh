#!/usr/bin/env bash
# The sanitizer job: one clang build in build-asan/ — Debug (asserts on) at -O1, AddressSanitizer
# + UndefinedBehaviorSanitizer (every report fatal), libFuzzer instrumentation — that runs the
# whole default suite again and then each fuzz harness for SECONDS (scripts/fuzz.sh). -O1 keeps
# the conformance sweeps inside their timeouts (at -O0 the path sweeps take > 10 min each).
#
#   scripts/sanitize.sh [FUZZ_SECONDS]     (default 60; 0 skips the fuzz smoke)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
seconds="${1:-60}"
MSK_SETUP_NO_BUILD=1 MSK_EXTRA_PACKAGES="clang libclang-rt-14-dev ${MSK_EXTRA_PACKAGES:-}" scripts/setup.sh
if [ ! -f build-asan/CMakeCache.txt ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" -DMSK_FUZZ=ON -DMSK_BUILD_BENCHMARKS=OFF >/dev/null
fi
start=$(date +%s)
cmake --build build-asan --parallel "$(nproc)"
echo "sanitize: built in $(($(date +%s) - start)) s" >&2
# Errors stop the process (non-zero exit: the test fails); leaks are errors too.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
start=$(date +%s)
(cd build-asan && ctest --output-on-failure --no-tests=error --parallel "$(nproc)" -LE "benchmark|long")
echo "sanitize: suite in $(($(date +%s) - start)) s" >&2
if [ "$seconds" != 0 ]; then
  MSK_FUZZ_BUILD=build-asan scripts/fuzz.sh "$seconds"
fi
