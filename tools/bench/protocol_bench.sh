#!/usr/bin/env bash
# Run time against error of the compression and adhesion protocols
# (docs/performance.md, "Protocols: run time against error").
#
# Every benchmark scene is run with every protocol variant below on the
# same placements (one campaign seed, the same replicates), and compared
# with a converged reference: the thesis protocol with the compression
# tolerances 100 times tighter (C < 1e-4, PR < 1e-5) and the adhesion
# criteria 10 times tighter. The error of a variant is the mean of its
# paired differences from the reference (phi, Z, Z_nr and the rattler
# fraction of the compressed packing; phi, Z, Z_nr and the zero-contact
# fraction after adhesion; the coordination matrix's worst pair), with its
# 95 % interval (tests/bench/protocol_table.cpp).
#
# Each (scene, variant) is an ordinary campaign "<scene>:<variant>" in one
# store, so a rerun after an interruption, or on the next day, computes only
# what is missing, and the placements and the reference are computed once.
#
# Usage: tools/bench/protocol_bench.sh [--quick] [WORK_DIR]
#   --quick   2 seeds of the bimodal N = 500 scene, the reference, thesis
#             and fast protocols only (about 10 minutes on 2 cores): run it
#             after touching a LAMMPS stage.
#   WORK_DIR  default /var/tmp/ppipe-protocol-bench (kept across sessions)
# Environment: SCENES (names below, default all), VARIANTS (default all),
#              JOBS (parallel stages, default 2).
# Writes WORK_DIR/protocols.csv and WORK_DIR/protocols.md, and prints the table.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
ppipe="$here/build/ppipe"
table="$here/build/tests/bench/protocol_table"
quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
work=${1:-/var/tmp/ppipe-protocol-bench}
jobs=${JOBS:-2}
[ -x "$ppipe" ] && [ -x "$here/build/ppipe-lammps" ] && [ -x "$table" ] || {
  echo "build ppipe, ppipe-lammps and protocol_table first (tools/build.sh)" >&2
  exit 1
}
mkdir -p "$work/recipes"
store="$work/store"

# The scenes: name, replicates, components and sampling (YAML lines).
scene_blend() {
  case $1 in
    bimodal500 | bimodal2000)  # thesis Sec. 4.2: equal numbers, means 5 and 15 um, std 1
      cat <<EOF
components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5,  std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}
sampling: {target_n: ${1#bimodal}}
EOF
      ;;
    tri2000)  # thesis Table E.1: API, elastic filler, lubricant in its mass proportions 1:47:1
      cat <<EOF
components:
  - {name: API,            density_kg_m3: 1291, mass_fraction: 0.0204, mean_um: 16, std_um: 4.22}
  - {name: elastic_filler, density_kg_m3: 1539, mass_fraction: 0.9592, mean_um: 68, std_um: 5.65}
  - {name: lubricant,      density_kg_m3: 1092, mass_fraction: 0.0204, mean_um: 12, std_um: 2.74}
sampling: {target_n: 2000, tolerance: 1.0e-2}
EOF
      ;;
    mono1000)  # monodisperse: diameters agree to 1e-5; phi_J ~ 0.64, Z_nr = 6
      cat <<EOF
components:
  - {name: mono, density_kg_m3: 1000, number_fraction: 1.0, mean_um: 10, std_um: 1.0e-4}
sampling: {target_n: 1000}
EOF
      ;;
  esac
}
scene_replicates() {
  if [ "$quick" = 1 ]; then echo 2; return; fi
  case $1 in bimodal500) echo 8 ;; *) echo 4 ;; esac
}

# The variants: name|compression section|adhesion section (YAML flow
# mappings). `reference` and `thesis` must exist; the rest are candidates.
variant_lines() {
  cat <<'EOF'
reference|{protocol: thesis, cundall_tolerance: 1.0e-4, pressure_ratio_tolerance: 1.0e-5}|{protocol: thesis, zero_contact_tolerance: 1.0e-3, rattler_change_tolerance: 1.0e-3, coordination_change_tolerance: 1.0e-3}
thesis|{protocol: thesis}|{protocol: thesis}
fast|{protocol: fast}|{protocol: fast}
EOF
  if [ "$quick" = 1 ]; then return; fi
  cat <<'EOF'
checks5k|{protocol: thesis, check_interval: 5000, initial_steps: 20000, timestep_update_interval: 5000}|{protocol: thesis, check_interval: 5000}
fast-P30|{protocol: fast, precompression_pressure_factor: 30}|{protocol: fast}
fast-growth4|{protocol: fast, timestep_growth_limit: 4}|{protocol: fast}
fast-adhesion2500|{protocol: fast}|{protocol: fast, check_interval: 2500}
fast-T10|{protocol: fast, timestep_fraction: 10}|{protocol: fast}
fast-unstaged|{protocol: fast, precompression_pressure_factor: 1}|{protocol: fast}
EOF
}

# The target scene of the speed goal first: a session may end before the rest.
all_scenes="bimodal2000 bimodal500 tri2000 mono1000"
[ "$quick" = 1 ] && all_scenes="bimodal500"
scenes=${SCENES:-$all_scenes}
prefix=""
[ "$quick" = 1 ] && prefix="quick-"

for scene in $scenes; do
  while IFS='|' read -r variant compression adhesion; do
    if [ -n "${VARIANTS:-}" ] && ! [[ " $VARIANTS reference thesis " == *" $variant "* ]]; then
      continue
    fi
    recipe="$work/recipes/$prefix$scene-$variant.yaml"
    {
      echo "campaign: \"$prefix$scene:$variant\""
      echo "seed: 777"
      scene_blend "$scene"
      echo "compression: $compression"
      echo "adhesion: $adhesion"
      echo "sweep: {replicates: $(scene_replicates "$scene")}"
      echo "outputs: [compress, adhere, coordination]"
    } >"$recipe"
    echo "== $prefix$scene:$variant" >&2
    # -k: a physically invalid replicate is recorded and the rest go on.
    "$ppipe" run "$recipe" --store "$store" -j "$jobs" -k >&2 || true
  done < <(variant_lines)
done

"$table" "$store/results.sqlite" "$work/protocols.csv" | tee "$work/protocols.md"
