#!/usr/bin/env bash
# Adhesion (ppipe/jkr, `neighbor multi`) with this build's driver against a
# baseline build of ppipe-lammps, side by side on the scenes of
# adhesion_neighbor_bench.sh (docs/performance.md, "Adhesion: the cost of
# ppipe/jkr"). Each scene is compressed once, then adhesion runs from the
# same released state alternately with the baseline and this driver.
#
#   tools/bench/adhesion_speed_bench.sh BASELINE_DRIVER [BUILD_DIR]
# BASELINE_DRIVER: a ppipe-lammps built from the commit to compare with
# (copy it out of a build dir before rebuilding). Environment: REPEATS (2).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
baseline=${1:?usage: adhesion_speed_bench.sh BASELINE_DRIVER [BUILD_DIR]}
build=${2:-$here/build}
repeats=${REPEATS:-2}
cmake --build "$build" -j1 --target adhesion_bench ppipe-lammps >/dev/null
export PPIPE_LAMMPS_DRIVER="$build/ppipe-lammps"
export ADHESION_BENCH_BASELINE_DRIVER="$baseline"
bench="$build/tests/bench/adhesion_bench"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "date: $(date -u +%Y-%m-%d)"
echo "nproc: $(nproc), load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
for scene in "bi200 bidisperse 200 3" "bi1000 bidisperse 1000 3" "log1000 loguniform 1000 10"; do
  set -- $scene
  "$bench" "$work/$1" "$2" "$3" "$4" "$repeats"
  # The MD loop alone (LAMMPS's "Loop time"), without start-up and output.
  for run in "$work/$1"/adhere-*; do
    awk -v run="$(basename "$run")" '/^Loop time of/ {s += $4; n += $9}
      END {printf "  %s: loop seconds %.3f for %d steps\n", run, s, n}' "$run/lammps.log"
  done
done
