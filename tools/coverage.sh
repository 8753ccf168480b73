#!/usr/bin/env bash
# Line and branch coverage of pipeline/, store/ and stages/ by the test
# suites: configures build-coverage/ with PPIPE_COVERAGE=ON (gcc
# --coverage, -O0), builds, runs ctest, and prints gcovr's summary.
#
#   tools/coverage.sh            # -j1 build, ctest -j2
#   JOBS=4 tools/coverage.sh     # more build jobs
#   BUILD_DIR=/tmp/cov tools/coverage.sh
#
# Needs gcovr (Debian package gcovr). The instrumented build runs the
# LAMMPS suites several times slower than a Release build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-coverage}
jobs=${JOBS:-1}
command -v gcovr >/dev/null || { echo "coverage.sh: gcovr not found (apt-get install gcovr)" >&2; exit 2; }

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DPPIPE_COVERAGE=ON >/dev/null
cmake --build "$build" -j"$jobs"
find "$build" -name '*.gcda' -delete
status=0
(cd "$build" && ctest -j2 --timeout 1800 --output-on-failure) || status=$?

# The summary (lines and branches) on stdout, the per-file line report in
# coverage.txt.
gcovr --root "$root" --object-directory "$build" \
  --filter "$root/pipeline/" --filter "$root/store/" --filter "$root/stages/" \
  --exclude-unreachable-branches --exclude-throw-branches \
  --print-summary --output "$build/coverage.txt" "$build"
echo "per-file report: $build/coverage.txt"
exit $status
