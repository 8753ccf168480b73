#!/usr/bin/env bash
# The second command in README.md: installs what is missing, builds, and
# runs the whole test suite (GoogleTest through ctest) on all cores. The
# sanitizer run of the unit, physics and geometry suites is
# tools/sanitize-test.sh (docs/stability.md).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/tools/install-deps.sh"
"$here/tools/build.sh"
cd "$here/build"
# Everything the tests need is installed above: a test that would skip
# for want of it fails instead (tests/support/skip_policy.h).
export PPIPE_TESTS_MUST_RUN=1
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 600
