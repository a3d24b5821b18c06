#!/usr/bin/env bash
# Runs the whole test suite: builds (installing what is missing), runs every
# test with CTest, then builds the core and its tests a second time with
# AddressSanitizer and UndefinedBehaviorSanitizer and runs those too, and the
# tests of the code on two threads under ThreadSanitizer.
# Then builds the fuzz targets with clang and runs each for a fixed time
# (fuzz/README.md). Exits non-zero when anything fails.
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

# The code that runs on two threads (the batch in halves, the canonical
# triangle order), under ThreadSanitizer.
if [ ! -f build-tsan/CMakeCache.txt ]; then
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTIN_THREAD_SANITIZE=ON \
        -DTIN_BUILD_TOOLS=OFF -DTIN_BUILD_BENCH=OFF -DTIN_BUILD_PLUGIN=OFF >/dev/null
fi
cmake --build build-tsan -j2 --target test_batch_in_halves test_canonical_triangles \
  | { grep -Ev '^\[[0-9]+/[0-9]+\] ' || true; }
for t in test_batch_in_halves test_canonical_triangles; do
  TSAN_OPTIONS=halt_on_error=1 "build-tsan/bin/$t" --gtest_brief=1
done

# Fuzzing: every reader for TIN_FUZZ_SECONDS (default 15) seconds.
fuzz_targets="xyz pnezd las off ply obj landxml edit_script"
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTIN_FUZZ=ON \
        -DTIN_BUILD_TESTS=OFF -DTIN_BUILD_BENCH=OFF -DTIN_BUILD_PLUGIN=OFF >/dev/null
fi
cmake --build build-fuzz -j2 --target $(for t in $fuzz_targets; do printf 'fuzz_%s ' "$t"; done) \
  | { grep -Ev '^\[[0-9]+/[0-9]+\] ' || true; }
mkdir -p build-fuzz/crashes
for t in $fuzz_targets; do
  mkdir -p "build-fuzz/corpus/$t"
  echo "fuzzing $t for ${TIN_FUZZ_SECONDS:-15} s"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "build-fuzz/bin/fuzz_$t" -max_total_time="${TIN_FUZZ_SECONDS:-15}" -print_final_stats=0 \
      -artifact_prefix="build-fuzz/crashes/$t-" "build-fuzz/corpus/$t" "fuzz/corpus/$t" 2>&1 \
    | grep -E '^(#[0-9]+[[:space:]]+DONE|==[0-9]+==|SUMMARY|fuzz property)' || true
  if ls "build-fuzz/crashes/$t-"* >/dev/null 2>&1; then
    echo "fuzz_$t found a failing input: build-fuzz/crashes/ (see fuzz/README.md)" >&2
    exit 1
  fi
done
