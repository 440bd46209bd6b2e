#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds Release, runs every test; then a
# Debug + AddressSanitizer/UBSan build runs every test not labelled "nosan" (too slow there),
# and a 60 s libFuzzer run checks the ROM loader.
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

bash scripts/setup-debian.sh

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
ctest --test-dir build --output-on-failure -j "$jobs"

# A short libFuzzer run over the ROM loader (clang, runtime only; fuzz/run.sh 3600 for longer).
bash fuzz/run.sh 60

if [ "${1:-}" != "--no-sanitize" ]; then
  # -g1: line tables only (sanitizer reports keep file:line), a cheaper compile and link than -g.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DISOQUAD_SANITIZE=ON -DISOQUAD_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DCMAKE_C_FLAGS_DEBUG=-g1
  cmake --build build-asan -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" -LE nosan
fi
