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
# Campaigns run side by side, JOBS at a time with one stage slot each, in the
# order below (the variants of one scene together): whatever else loads the
# machine loads the variants alike, so their wall-time ratios stay fair;
# CPU seconds are recorded beside the wall seconds.
#
# Usage: tools/bench/protocol_bench.sh [--quick] [WORK_DIR]
#   --quick   2 seeds of the bimodal N = 500 scene, the reference, thesis
#             and fast protocols only (about 10 minutes on 2 cores): run it
#             after touching a LAMMPS stage.
#   WORK_DIR  default /var/tmp/ppipe-protocol-bench (kept across sessions)
# Environment: SCENES (names below, in the order to run; default all),
#              VARIANTS (default all), JOBS (campaigns side by side,
#              default 2), PPIPE_BIN_DIR (the folder holding ppipe,
#              ppipe-lammps and protocol_table; default build/, with
#              protocol_table in build/tests/bench). Point it at a frozen
#              copy of the binaries for a run that spans sessions: a
#              rebuilt driver is a new key, and its runs start again.
# Writes WORK_DIR/protocols.csv and WORK_DIR/protocols.md, prints the table,
# and draws WORK_DIR/figures/ (ppipe report --protocols).
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin_dir=${PPIPE_BIN_DIR:-$here/build}
ppipe="$bin_dir/ppipe"
table="$bin_dir/protocol_table"
[ -x "$table" ] || table="$bin_dir/tests/bench/protocol_table"
quick=0
if [ "${1:-}" = "--quick" ]; then quick=1; shift; fi
work=${1:-/var/tmp/ppipe-protocol-bench}
jobs=${JOBS:-2}
[ -x "$ppipe" ] && [ -x "$bin_dir/ppipe-lammps" ] && [ -x "$table" ] || {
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
fast-unstaged-T10|{protocol: fast, precompression_pressure_factor: 1, timestep_fraction: 10}|{protocol: fast}
fast-P3|{protocol: fast, precompression_pressure_factor: 3}|{protocol: fast}
fast-adhW10k|{protocol: fast}|{protocol: fast, change_window: 10000}
fast-adhT5|{protocol: fast}|{protocol: fast, timestep_fraction: 5}
fast-adhT5W10k|{protocol: fast}|{protocol: fast, timestep_fraction: 5, change_window: 10000}
fast-T3|{protocol: fast, timestep_fraction: 3}|{protocol: fast}
fast-T3-adhT5W10k|{protocol: fast, timestep_fraction: 3}|{protocol: fast, timestep_fraction: 5, change_window: 10000}
fast-P30-T3-adhT5W10k|{protocol: fast, precompression_pressure_factor: 30, timestep_fraction: 3}|{protocol: fast, timestep_fraction: 5, change_window: 10000}
fast-G1.149|{protocol: fast, timestep_growth_limit: 1.1487}|{protocol: fast}
fast-T4|{protocol: fast, timestep_fraction: 4}|{protocol: fast}
fast-drag1|{protocol: fast, barostat_drag: 1.0}|{protocol: fast}
fast-settle|{protocol: fast, timestep_growth_limit_unsettled: 1.1487}|{protocol: fast}
fast-skin2|{protocol: fast, neighbor_skin_max: 2}|{protocol: fast}
thesis-skin2|{protocol: thesis, neighbor_skin_max: 2}|{protocol: thesis}
EOF
}

# The target scene of the speed goal first: a session may end before the rest.
all_scenes="bimodal2000 bimodal500 tri2000 mono1000"
[ "$quick" = 1 ] && all_scenes="bimodal500"
scenes=${SCENES:-$all_scenes}
prefix=""
[ "$quick" = 1 ] && prefix="quick-"

mkdir -p "$work/logs"
running=0
for scene in $scenes; do
  while IFS='|' read -r variant compression adhesion; do
    if [ -n "${VARIANTS:-}" ] && ! [[ " $VARIANTS reference thesis " == *" $variant "* ]]; then
      continue
    fi
    name="$prefix$scene-$variant"
    recipe="$work/recipes/$name.yaml"
    {
      echo "campaign: \"$prefix$scene:$variant\""
      echo "seed: 777"
      scene_blend "$scene"
      echo "compression: $compression"
      echo "adhesion: $adhesion"
      echo "sweep: {replicates: $(scene_replicates "$scene")}"
      echo "outputs: [compress, adhere, coordination]"
    } >"$recipe"
    if [ "$running" -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
    echo "== $prefix$scene:$variant, log in $work/logs/$name.log" >&2
    # -k: a physically invalid replicate is recorded and the rest go on.
    "$ppipe" run "$recipe" --store "$store" -j 1 -k >"$work/logs/$name.log" 2>&1 &
    running=$((running + 1))
  done < <(variant_lines)
done
wait || true

"$table" "$store/results.sqlite" "$work/protocols.csv" | tee "$work/protocols.md"
# The run-time-against-error figures, with the report's own plotting
# (docs/report.md); the current build's ppipe draws them (it runs nothing).
report_ppipe=$here/build/ppipe
[ -x "$report_ppipe" ] || report_ppipe=$ppipe
"$report_ppipe" report --protocols "$work/protocols.csv" -o "$work/figures" ||
  echo "the figures need a ppipe with report --protocols (tools/build.sh)" >&2
