#!/usr/bin/env bash
# Runs the whole test suite: builds (installing what is missing), runs every
# test with CTest, then builds the core and its tests a second time with
# AddressSanitizer and UndefinedBehaviorSanitizer and runs those too.
# Exits non-zero when anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh --build-only
ctest --test-dir build --output-on-failure -j2

if [ ! -f build-sanitize/CMakeCache.txt ]; then
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTIN_SANITIZE=ON \
        -DTIN_BUILD_TOOLS=OFF -DTIN_BUILD_BENCH=OFF -DTIN_BUILD_PLUGIN=OFF >/dev/null
fi
cmake --build build-sanitize -j2 | { grep -Ev '^\[[0-9]+/[0-9]+\] ' || true; }
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j2
