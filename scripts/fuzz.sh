#!/usr/bin/env bash
# Fuzz the scene parser with libFuzzer (issue 5, item 7).
#
#   scripts/fuzz.sh [SECONDS]   build fuzz/scene_fuzzer with clang-14 in build-fuzz
#                               and fuzz for SECONDS (default 60) from fuzz/corpus
#
# New interesting inputs go to build-fuzz/fuzz_new/ (the committed corpus is read,
# never written); a crash leaves crash-*/leak-*/timeout-* files in build-fuzz/ and
# exits non-zero. To keep an input in the corpus: copy it into fuzz/corpus/.
# Environment: JOBS (build jobs, default 2), FUZZ_ARGS (extra libFuzzer flags).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"
if ! command -v clang++-14 >/dev/null; then
  echo "fuzz.sh: clang++-14 not found; install clang-14 and libclang-rt-14-dev" >&2
  exit 2
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DMPSFSI_SANITIZE=ON -DMPSFSI_FUZZ=ON -DMPSFSI_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "${JOBS:-2}" --target scene_fuzzer
mkdir -p build-fuzz/fuzz_new
cd build-fuzz
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
# shellcheck disable=SC2086
exec ./tests/scene_fuzzer -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
  ${FUZZ_ARGS:-} fuzz_new ../fuzz/corpus
