#!/usr/bin/env bash
# The unit, physics and geometry suites built with AddressSanitizer and
# UndefinedBehaviorSanitizer (CMake option PPIPE_SANITIZE) in build-asan/.
# Any finding fails the test that made it. Leak
# detection is off: Open MPI and HDF5 keep allocations to the end of the
# process on purpose, and would report them from every test.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
build="$here/build-asan"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPPIPE_SANITIZE=ON >/dev/null
cmake --build "$build" -j"$jobs" --target ppipe ppipe-lammps \
  ppipe_unit_tests ppipe_physics_tests ppipe_geometry_tests
cd "$build"
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --output-on-failure -j"$jobs" --timeout 900 -L 'unit|physics|geometry'
