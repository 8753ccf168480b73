#!/usr/bin/env bash
# Adhesion (ppipe/jkr) under `neighbor multi` against `neighbor bin`, side by
# side on the same packings (docs/performance.md, "Adhesion: multi against
# bin"): the 200-particle bidisperse scene of tests/lammps/driver_run_test,
# the same scene at N = 1000, and N = 1000 log-uniform with size ratio 10.
# Each case is compressed once, then adhesion runs alternately under multi
# and bin (REPEATS times) from the same released state.
#
#   tools/bench/adhesion_neighbor_bench.sh [BUILD_DIR]   (default: build/)
# Environment: REPEATS (2).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
repeats=${REPEATS:-2}
cmake --build "$build" -j1 --target adhesion_bench ppipe-lammps >/dev/null
export PPIPE_LAMMPS_DRIVER="$build/ppipe-lammps"
bench="$build/tests/bench/adhesion_bench"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "date: $(date -u +%Y-%m-%d)"
echo "nproc: $(nproc), load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
"$bench" "$work/bi200" bidisperse 200 3 "$repeats"
"$bench" "$work/bi1000" bidisperse 1000 3 "$repeats"
"$bench" "$work/log1000" loguniform 1000 10 "$repeats"
