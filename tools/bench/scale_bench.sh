#!/usr/bin/env bash
# One LAMMPS stage at scale (docs/performance.md, "Scale: one compression at
# 1e5 and 1e6 particles"): where the wall time of a compression goes when N
# is large, on 1 and 2 MPI ranks.
#
# The scene is a thesis-like three-component blend (Table E.1's API,
# elastic filler and plastic filler, the filler's mean 160 um so that the
# size ratio is 10), placed at phi0 = 0.05 as in Sec. 3.1. A compression to
# jamming at these sizes takes days here, so each case runs a slice of one:
# the thesis protocol's first MAX_STEPS steps (its initial phase, dt at T0
# for 100 000 steps, so every chunk runs at the same dt), with a check every
# CHECK_INTERVAL steps and a checkpoint every second check (far more often
# than the protocol's 25 000 and 100 000, so the driver's share measured
# here is an upper bound). The slice ends as "not converged within
# max_steps", and its driver summary (staging/KEY/checkpoints/outcome.json)
# holds the times: wall (the attempt), LAMMPS's runs, the driver's checks
# (gathering the atoms on rank 0, the contact analysis, the criteria) and
# its checkpoints (write_restart, commit, read back).
#
# Usage: tools/bench/scale_bench.sh [WORK_DIR]   (default /var/tmp/ppipe-scale-bench)
# Environment: SCALE_CASES (default "1e5:1 1e5:2 1e6:2 1e6:1", N:ranks, in
#              the order to run), CHECK_INTERVAL (1000), MAX_STEPS_1e5
#              (10000), MAX_STEPS_1e6 (3000), PROTOCOL (thesis; fast loses
#              the slice at 1e5 to a 0.14 overlap at step 2000), NEIGHBOR_SKIN
#              (0.5, in d_min), NEIGHBOR_SKIN_MAX (0: fixed skin; the
#              collapse skin's cap), PPIPE_BIN_DIR (default build/).
# Each case has its own store (the rank count is not part of the key). A
# case whose summary exists is not run again; delete its folder to rerun.
# Writes WORK_DIR/scale.csv and prints it as a table: wall_s is the
# driver's attempt, stage_wall_s the whole compress stage (with writing the
# start state and reading the result back), peak_rss_mb the largest process
# (rank 0, which gathers the atoms). driver_share_steady is (checks +
# checkpoints) / (LAMMPS + checks + checkpoints), the share a long run
# converges to; driver_share_slice is 1 - LAMMPS / wall of the slice, with
# its one-off start.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
bin_dir=${PPIPE_BIN_DIR:-$here/build}
ppipe="$bin_dir/ppipe"
work=${1:-/var/tmp/ppipe-scale-bench}
cases=${SCALE_CASES:-"1e5:1 1e5:2 1e6:2 1e6:1"}
check_interval=${CHECK_INTERVAL:-1000}
protocol=${PROTOCOL:-thesis}
skin=${NEIGHBOR_SKIN:-0.5}
skin_max=${NEIGHBOR_SKIN_MAX:-0}
[ -x "$ppipe" ] && [ -x "$bin_dir/ppipe-lammps" ] || {
  echo "build ppipe and ppipe-lammps first (tools/build.sh)" >&2
  exit 1
}
command -v python3 > /dev/null || { echo "scale_bench.sh needs python3" >&2; exit 1; }
mkdir -p "$work"

recipe() {  # N MAX_STEPS
  local plastic_count
  # The plastic filler's count fixes N: at these mass fractions it is
  # 0.815 % of the particles (sampling balances the others against it).
  plastic_count=$(python3 -c "print(round(float('$1') * 0.00815))")
  cat <<EOF
campaign: scale-$1
seed: 2023
components:
  - {name: API,            density_kg_m3: 1291, mass_fraction: 0.05, mean_um: 16,  std_um: 4.22}
  - {name: elastic_filler, density_kg_m3: 1539, mass_fraction: 0.50, mean_um: 68,  std_um: 5.65}
  - {name: plastic_filler, density_kg_m3: 1562, mass_fraction: 0.45, mean_um: 160, std_um: 2.82, count: $plastic_count}
sampling: {tolerance: 1.0e-2}
placement: {phi0: 0.05}
compression:
  protocol: $protocol
  neighbor_skin: $skin
  neighbor_skin_max: $skin_max
  check_interval: $check_interval
  checkpoint_interval: $((2 * check_interval))
  max_steps: $2
outputs: [compress]
EOF
}

csv="$work/scale.csv"
echo "n,ranks,steps,wall_s,lammps_s,check_s,checkpoint_s,start_s,driver_share_steady,driver_share_slice,atom_steps_per_s,peak_rss_mb,place_wall_s,stage_wall_s" > "$csv"
for c in $cases; do
  n=${c%%:*}
  ranks=${c##*:}
  case_dir="$work/n$n-r$ranks"
  mkdir -p "$case_dir"
  var="MAX_STEPS_$n"
  max_steps=${!var:-$([ "$n" = 1e6 ] && echo 3000 || echo 10000)}
  recipe "$n" "$max_steps" > "$case_dir/recipe.yaml"
  outcome=$(find "$case_dir/store/staging" -path '*/checkpoints/outcome.json' 2>/dev/null | head -1 || true)
  if [ -z "$outcome" ]; then
    echo "== N = $n on $ranks rank(s): $max_steps steps ($(date -u +%H:%M:%S))" >&2
    # -j as large as the ranks, so that the automatic cap cannot lower them.
    PPIPE_MPI_RANKS=$ranks /usr/bin/time -v -o "$case_dir/time.txt" \
      "$ppipe" run -q -j "$ranks" "$case_dir/recipe.yaml" --store "$case_dir/store" \
      > "$case_dir/run.log" 2>&1 || true
    outcome=$(find "$case_dir/store/staging" -path '*/checkpoints/outcome.json' | head -1)
  fi
  [ -n "$outcome" ] || { echo "N = $n, $ranks rank(s): no driver summary (see $case_dir)" >&2; continue; }
  stage_wall() {
    "$ppipe" query --store "$case_dir/store" --csv \
      "SELECT round(wall_seconds, 2) FROM stage_runs WHERE stage = '$1'" | sed -n 2p
  }
  python3 - "$outcome" "$case_dir/time.txt" "$n" "$ranks" "$(stage_wall place)" \
    "$(stage_wall compress)" >> "$csv" <<'EOF'
import json, re, sys
s = json.load(open(sys.argv[1]))["summary"]
rss = ""
try:
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(sys.argv[2]).read())
    rss = f"{int(m.group(1)) / 1024:.0f}" if m else ""
except OSError:
    pass
wall, loop = s["wall_seconds"], s["loop_seconds"]
check, ckpt = s.get("check_seconds", 0.0), s.get("checkpoint_seconds", 0.0)
start = wall - loop - check - ckpt
# The share that matters for a long run: the checks and checkpoints recur
# with the steps; the start is paid once (and is large only in a slice).
steady = loop + check + ckpt
print(f"{float(sys.argv[3]):.0f},{sys.argv[4]},{s['steps']},{wall:.2f},{loop:.2f},{check:.2f},"
      f"{ckpt:.2f},{start:.2f},{(check + ckpt) / steady:.4f},{(wall - loop) / wall:.4f},"
      f"{s['atom_steps_per_second']:.3e},{rss},{sys.argv[5]},{sys.argv[6]}")
EOF
done
column -s, -t < "$csv"
