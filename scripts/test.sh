#!/usr/bin/env bash
# Quick start 2: install the dependencies, build, and run the whole test suite.
# STRATA_SANITIZE=1 also builds with ASan+UBSan into build-asan/ and runs the suite there.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
build_dir=${STRATA_BUILD_DIR:-$root/build}
ctest --test-dir "$build_dir" --output-on-failure -j "${STRATA_TEST_JOBS:-2}" ${STRATA_CTEST_ARGS:-}
if [ "${STRATA_SANITIZE:-0}" = "1" ]; then
  STRATA_BUILD_DIR="$root/build-asan" STRATA_BUILD_TYPE=RelWithDebInfo "$root/scripts/build.sh" \
    -DSTRATA_SANITIZE=ON -DSTRATA_WITH_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$root/build-asan" --output-on-failure -j "${STRATA_TEST_JOBS:-2}" ${STRATA_SANITIZE_CTEST_ARGS:-}
fi
