#!/usr/bin/env bash
# The second command in README.md: installs what is missing, builds, and
# runs the whole test suite (GoogleTest through ctest) on all cores; then
# the unit, physics and geometry suites once more, built with
# AddressSanitizer and UndefinedBehaviorSanitizer (tools/sanitize-test.sh,
# docs/stability.md). PPIPE_SKIP_SANITIZE=1 leaves that second part out,
# for a quicker loop while working; CI runs both.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/tools/install-deps.sh"
"$here/tools/build.sh"
(
  cd "$here/build"
  # Everything the tests need is installed above: a test that would skip
  # for want of it fails instead (tests/support/skip_policy.h).
  export PPIPE_TESTS_MUST_RUN=1
  ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" --timeout 600
)
if [ "${PPIPE_SKIP_SANITIZE:-0}" != 1 ]; then
  "$here/tools/sanitize-test.sh"
fi
