#!/usr/bin/env bash
# Fuzzes the recipe reader for a bounded time with clang's libFuzzer, from
# the seed corpus tests/fuzz/corpus (docs/testing.md). A crash, a hang or a
# sanitizer finding is written to WORK_DIR/artifacts; each one found becomes
# a case of tests/unit/recipe_fuzz_regression_test.cpp.
#
# Usage: tools/bench/fuzz_recipe.sh [SECONDS] [WORK_DIR]   (default 300 s,
#        /var/tmp/ppipe-fuzz); installs clang and libFuzzer if missing.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-300}
work=${2:-/var/tmp/ppipe-fuzz}
"$here/tools/install-deps.sh" --fuzz
build="$here/build-fuzz"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPPIPE_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
cmake --build "$build" -j"$(nproc 2>/dev/null || echo 2)" --target recipe_fuzzer
mkdir -p "$work/corpus" "$work/artifacts"
cp -n "$here"/tests/fuzz/corpus/* "$work/corpus/" 2>/dev/null || true
# A recipe larger than 64 KiB teaches the reader nothing new; 5 s per input
# is a hang for a reader that answers in milliseconds.
ASAN_OPTIONS=detect_leaks=0 "$build/tests/fuzz/recipe_fuzzer" "$work/corpus" \
  -max_total_time="$seconds" -max_len=65536 -timeout=5 -rss_limit_mb=4096 \
  -artifact_prefix="$work/artifacts/" -print_final_stats=1
