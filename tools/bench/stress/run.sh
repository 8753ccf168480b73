#!/usr/bin/env bash
# The numerical stress suite (docs/stability.md, "The numerical stress
# suite"): the real pipeline over a matrix of hard cases, every run put
# into one class by tests/bench/stress_check.cpp:
#   converged  the stages finished and every invariant holds;
#   caught     a stage was recorded as physically invalid, with its reason,
#              or the recipe was refused before planning, with its message;
#   defect     a crash, the wall-time limit, a stage 'failed' rather than
#              'invalid', or a finished result that breaks an invariant.
#
# Every case is one campaign "stress[-quick]:<case>" in one store, run with
# `timeout`, so that a rerun computes only what is missing (a run stopped by
# its limit continues from its checkpoints next time).
#
# Usage: tools/bench/stress/run.sh [--quick] [WORK_DIR]
#   --quick   N = 300, fewer points per axis, the random recipes (measured:
#             23 CPU minutes, 42 minutes of wall time on a loaded 2-core machine)
#   (default) the full matrix: every point of every axis; the size ratios
#             and the compositions at N = 2000 (a wide blend needs many
#             particles to hold its extremes), the other physical axes at
#             N = 300 (FULL_N); the same random recipes (--quick's cases
#             are a subset of these: the same keys)
#   WORK_DIR  default /var/tmp/ppipe-stress (its store/ is shared by both modes)
# Environment:
#   PPIPE_BIN_DIR  folder holding ppipe and ppipe-lammps (default build/).
#                  Point it at a frozen copy for a run that spans sessions:
#                  a rebuilt driver is a new key, and its runs start again.
#   STRESS_CHECK   the classifier (default PPIPE_BIN_DIR/stress_check, else
#                  build/tests/bench/stress_check)
#   PROTOCOLS      protocols each physical case runs under (default "thesis fast")
#   AXES           axes to run (default all: size_ratio timestep initial_timestep
#                  adhesion_timestep restitution stiffness_pressure
#                  surface_energy composition random_place random_lammps)
#   LIMIT_SECONDS  wall-time limit of one campaign (default 420 quick, 10800 full)
#   FULL_N         N of the full matrix's axes other than size ratio and
#                  composition (default 300; 2000 runs everything at N = 2000,
#                  about a day on 2 cores)
# Writes WORK_DIR/<mode>/cases.tsv (one line per case: what ran and how it
# ended), table.md, table.csv, and prints the table.
set -uo pipefail
here=$(cd "$(dirname "$0")/../../.." && pwd)
bin_dir=${PPIPE_BIN_DIR:-$here/build}
ppipe="$bin_dir/ppipe"
check=${STRESS_CHECK:-$bin_dir/stress_check}
[ -x "$check" ] || check="$here/build/tests/bench/stress_check"
quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
work=${1:-/var/tmp/ppipe-stress}
[ -x "$ppipe" ] && [ -x "$bin_dir/ppipe-lammps" ] && [ -x "$check" ] || {
  echo "build ppipe, ppipe-lammps and stress_check first (tools/build.sh)" >&2
  exit 1
}
store="$work/store"
if [ "$quick" = 1 ]; then
  mode=quick; prefix="stress-quick"; n=300; n_wide=300; limit=${LIMIT_SECONDS:-420}
else
  # n: the axes of one parameter on the bimodal blend; n_wide: the size
  # ratios and compositions, whose extremes need many particles to exist.
  mode=full; prefix="stress"; n=${FULL_N:-300}; n_wide=2000; limit=${LIMIT_SECONDS:-10800}
fi
out="$work/$mode"
mkdir -p "$out/recipes" "$out/logs"
cases="$out/cases.tsv"
: >"$cases"
protocols=${PROTOCOLS:-thesis fast}
axes=${AXES:-size_ratio timestep initial_timestep adhesion_timestep restitution stiffness_pressure surface_energy composition random_place random_lammps}
wanted() { [[ " $axes " == *" $1 "* ]]; }
# Every finished case through the analyses that the invariants read.
lammps_outputs="[compress, adhere, tessellation, packing, coordination]"

# The bimodal blend of thesis Sec. 4.2 (equal numbers, means 5 and 15 um).
bimodal() {
  cat <<EOF
components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5,  std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}
sampling: {target_n: $1}
EOF
}

# One lognormal component truncated to [1, lambda] um: median sqrt(lambda),
# ln-spread ln(lambda) / 4, so the interval is +-2 standard deviations in
# ln d. lambda = 1 is a monodisperse blend (diameters agree to 1e-5).
size_ratio_blend() {
  local lambda=$1 count=$2
  if [ "$lambda" = 1 ]; then
    cat <<EOF
components:
  - {name: mono, density_kg_m3: 1000, number_fraction: 1.0, mean_um: 10, std_um: 1.0e-4}
sampling: {target_n: $count}
EOF
    return
  fi
  awk -v l="$lambda" -v n="$count" 'BEGIN {
    s = log(l) / 4; mu = log(sqrt(l))
    mean = exp(mu + s * s / 2); std = mean * sqrt(exp(s * s) - 1)
    printf "components:\n  - {name: powder, density_kg_m3: 1000, number_fraction: 1.0, "
    printf "mean_um: %.6g, std_um: %.6g, truncate_min_um: 1, truncate_max_um: %s}\n", mean, std, l
    printf "sampling: {target_n: %d}\n", n }'
}

# Table E.1's API, elastic filler and lubricant.
tri_blend() {
  local api=$1 filler=$2 lubricant=$3
  cat <<EOF
components:
  - {name: API,            density_kg_m3: 1291, mass_fraction: $api, mean_um: 16, std_um: 4.22}
  - {name: elastic_filler, density_kg_m3: 1539, mass_fraction: $filler, mean_um: 68, std_um: 5.65}
  - {name: lubricant,      density_kg_m3: 1092, mass_fraction: $lubricant, mean_um: 12, std_um: 2.74}
EOF
}

# run_case CASE AXIS VALUE: the recipe is on stdin; runs it under the
# wall-time limit and appends the case's line to cases.tsv.
run_case() {
  local id=$1 axis=$2 value=$3
  local recipe="$out/recipes/$id.yaml" log="$out/logs/$id.log"
  local campaign="$prefix:$id"
  { echo "campaign: \"$campaign\""; echo "seed: 4242"; cat; } >"$recipe"
  echo "== $campaign" >&2
  # SIGINT at the limit: ppipe records the running stage as interrupted and
  # keeps its checkpoints, so the next run resumes it.
  timeout -s INT -k 60 "$limit" "$ppipe" run "$recipe" --store "$store" -j 1 -k >"$log" 2>&1
  local rc=$? note="-"
  if [ "$rc" = 124 ]; then
    note="timeout"
  elif [ "$rc" = 2 ]; then
    note="refused: $(grep -m1 -v '^$' "$log" | tr '\t' ' ')"
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$id" "$axis" "$value" "$campaign" "$rc" "$note" >>"$cases"
}

# A physical case under each protocol: BLEND (YAML lines), compression and
# adhesion extras (flow-mapping entries, may be empty).
physical_case() {
  local id=$1 axis=$2 value=$3 blend=$4 compression=$5 adhesion=$6
  local protocol
  for protocol in $protocols; do
    {
      echo "$blend"
      echo "compression: {protocol: $protocol${compression:+, $compression}}"
      echo "adhesion: {protocol: $protocol${adhesion:+, $adhesion}}"
      echo "outputs: $lammps_outputs"
    } | run_case "$id-$protocol" "$axis" "$value $protocol"
  done
}

pick() { if [ "$quick" = 1 ]; then echo "$1"; else echo "$2"; fi; }

# Random recipes within the documented ranges (docs/recipe-parameters.md),
# drawn by awk from the case number, so the same number is the same recipe.
random_blend() {
  local seed=$1 small=$2
  awk -v seed="$seed" -v small="$small" '
  function u(a, b) { return a + (b - a) * rand() }
  function logu(a, b) { return exp(u(log(a), log(b))) }
  BEGIN {
    srand(seed)
    k = 1 + int(3 * rand())
    by_number = rand() < 0.5
    # small: a blend LAMMPS can compress in seconds (10-150 particles,
    # size ratio within about 5); else sample and place only.
    if (small) { target = int(logu(10, 150)) } else { target = int(logu(1, 5000)) }
    use_target = by_number || small || rand() < 0.6
    rest = 1
    print "components:"
    for (i = 1; i <= k; ++i) {
      # six decimals each, the last one the rest: the sum is 1 exactly
      f = (i == k) ? rest : sprintf("%.6f", rest * u(0.05, 0.95)) + 0
      rest -= f
      if (small) { mean = logu(5, 20); rel = logu(0.02, 0.3) } else { mean = logu(1, 200); rel = logu(0.01, 3) }
      printf "  - {name: c%d, density_kg_m3: %.4g, %s: %.6f, mean_um: %.4g, std_um: %.4g", i,
             u(500, 5000), by_number ? "number_fraction" : "mass_fraction", f, mean, rel * mean
      if (!small && rand() < 0.3) printf ", truncate_min_um: %.4g, truncate_max_um: %.4g", mean * u(0.2, 0.9), mean * u(1.1, 5)
      print "}"
    }
    if (use_target) { printf "sampling: {target_n: %d}\n", target }
    else { printf "sampling: {tolerance: %.3g}\n", logu(1e-2, 1e-1) }
    printf "placement: {phi0: %.3f}\n", small ? u(0.02, 0.3) : u(0.01, 0.6)
  }'
}
if wanted composition; then
  physical_case "minor1e-3" composition "API mass 1e-3" \
    "$(tri_blend 0.001 0.949 0.05; echo "sampling: {target_n: $n_wide}")" "" ""
  physical_case "one-particle" composition "filler count 1" \
    "$(tri_blend 0.7 0.3 0 | sed 's/mass_fraction: 0.3,/mass_fraction: 0.3, count: 1,/' |
       grep -v lubricant; echo "sampling: {tolerance: 2.0e-2}")" "" ""
  for count in 2 10 50; do
    physical_case "N$count" composition "N=$count" "$(bimodal "$count")" "" ""
  done
fi

if wanted random_place; then
  for i in $(seq 1 200); do
    { random_blend "$i" 0; echo "outputs: [place]"; } | run_case "random$i" random_place "seed $i"
  done
fi
if wanted random_lammps; then
  for i in $(seq 1 30); do
    seed=$((1000 + i))
    picked=$(awk -v s="$seed" 'BEGIN { srand(s); rand(); print (rand() < 0.5) ? "thesis" : "fast" }')
    params=$(awk -v s="$seed" 'BEGIN { srand(s * 7)
      printf "youngs_modulus: %.3g, restitution: %.3g", exp(log(1) + (log(50) - log(1)) * rand()), 0.05 + 0.85 * rand() }')
    pressure=$(awk -v s="$seed" 'BEGIN { srand(s * 13); printf "%.3g", exp(log(1e-7) + (log(1e-5) - log(1e-7)) * rand()) }')
    {
      random_blend "$seed" 1
      echo "compression: {protocol: $picked, $params, pressure: $pressure}"
      echo "adhesion: {protocol: $picked, ${params}}"
      echo "outputs: $lammps_outputs"
    } | run_case "random-lammps$i" random_lammps "seed $seed $picked"
  done
fi

if wanted timestep; then
  for t in $(pick "2 5 10 40" "2 5 7 10 15 20 40"); do
    physical_case "T$t" timestep "$t" "$(bimodal "$n")" "timestep_fraction: $t" ""
  done
fi
if wanted stiffness_pressure; then
  for e in $(pick "0.5 5 500" "0.5 5 50 500"); do
    for p in $(pick "1.0e-8 1.0e-6 1.0e-4 1.0e-2" "1.0e-8 1.0e-7 1.0e-6 1.0e-5 1.0e-4 1.0e-3 1.0e-2"); do
      physical_case "E$e-P$p" stiffness_pressure "E=$e P=$p" "$(bimodal "$n")" \
        "youngs_modulus: $e, pressure: $p" "youngs_modulus: $e"
    done
  done
fi
if wanted restitution; then
  for e in $(pick "0.01 0.5 0.9" "0.01 0.1 0.5 0.9"); do
    physical_case "e$e" restitution "$e" "$(bimodal "$n")" "restitution: $e" "restitution: $e"
  done
fi
if wanted surface_energy; then
  # gamma of Eq. A.1 for E = 5 (E* = 2.5, eps = 1e-2): 2.297e-4.
  for factor in 1 10 100; do
    gamma=$(awk -v f="$factor" 'BEGIN { printf "%.4g", f * 2.297e-4 }')
    physical_case "gamma-x$factor" surface_energy "x$factor" "$(bimodal "$n")" "" "surface_energy: $gamma"
  done
fi
if wanted initial_timestep; then
  for t in $(pick "2 10 40" "2 5 7 10 15 20 40"); do
    physical_case "T0-$t" initial_timestep "$t" "$(bimodal "$n")" "initial_timestep_fraction: $t" ""
  done
fi
if wanted adhesion_timestep; then
  for t in $(pick "2 5" "2 5 7 10 15 20 40"); do
    physical_case "adhT$t" adhesion_timestep "$t" "$(bimodal "$n")" "" "timestep_fraction: $t"
  done
fi
if wanted size_ratio; then
  for lambda in $(pick "1 5 20 100" "1 2 5 10 20 50 100"); do
    physical_case "lambda$lambda" size_ratio "$lambda" "$(size_ratio_blend "$lambda" "$n_wide")" "" ""
  done
fi

"$check" "$store" "$cases" "$out/table.md" "$out/table.csv"
status=$?

# Each invariant must be able to fail: with its input broken in memory
# (stress_check --mutate K), no scene it applies to may stay converged.
{
  echo
  echo "Checks against broken inputs (stress_check --mutate K; converged scenes left):"
  for k in 1 2 3 4 5 6; do
    "$check" --mutate "$k" "$store" "$cases" "$out/mutated.md" "$out/mutated.csv" >/dev/null
    echo "  invariant $k: $(grep -c ',converged,' "$out/mutated.csv") of $(grep -c ',converged,' "$out/table.csv")"
  done
  rm -f "$out/mutated.md" "$out/mutated.csv"
} | tee -a "$out/table.md"
exit $status
