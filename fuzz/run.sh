#!/usr/bin/env bash
# Short libFuzzer run over the ROM loader. CI budget: `fuzz/run.sh 60` (seconds).
# A longer run (documented in formats/README.md): `fuzz/run.sh 3600`.
# FUZZ_TARGET=step fuzz/run.sh SECONDS: the STEP reader instead (docs/step.md; not run in CI).
# Builds with clang in build-fuzz/, seeds the corpus with the analytic test ROMs, and fails
# on any crash, sanitizer report or leak. Crash inputs are left in build-fuzz/crashes/.
set -euo pipefail
seconds=${1:-60}
cd "$(dirname "$0")/.."
build=build-fuzz
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DISOQUAD_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DISOQUAD_BUILD_BUILDER=OFF -DISOQUAD_BUILD_TESTS=OFF -DISOQUAD_BUILD_BENCH=OFF >/dev/null
if [ "${FUZZ_TARGET:-rom}" = step ]; then
  cmake --build "$build" --target iq_fuzz_step iq_fuzz_step_seeds -j "$(nproc)"
  mkdir -p "$build/step_corpus" "$build/crashes"
  (cd "$build/step_corpus" && ../fuzz/iq_fuzz_step_seeds >/dev/null)
  exec "$build/fuzz/iq_fuzz_step" "$build/step_corpus" -max_total_time="$seconds" -max_len=65536 \
    -timeout=30 -rss_limit_mb=2048 -artifact_prefix="$build/crashes/" -print_final_stats=1
fi
cmake --build "$build" --target iq_fuzz_load iq_fuzz_seeds -j "$(nproc)"
mkdir -p "$build/corpus" "$build/crashes"
"$build/fuzz/iq_fuzz_seeds" "$build/corpus"
"$build/fuzz/iq_fuzz_load" "$build/corpus" -max_total_time="$seconds" -max_len=65536 \
  -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/crashes/" -print_final_stats=1
