# A small three-component blend (57 to 98 particles per scene) that runs
# every stage end to end in 15-30 seconds on a two-core machine: an API, a
# filler and a lubricant (after thesis Table E.1, with narrower size ratios
# so that the scenes stay small). Compression and adhesion use the fast
# protocol (docs/lammps-stages.md, "Protocols"); the compression's exit rule
# is ten times tighter than the thesis's, because with C < 0.01 a packing
# of under a hundred particles can pass in a fluctuation before it has
# jammed.
campaign: quickstart
description: three-component blend, two initial packing fractions, three replicates
seed: 20231

components:
  - {name: API,       density_kg_m3: 1291, mass_fraction: 0.10, mean_um: 16, std_um: 4.22}
  - {name: filler,    density_kg_m3: 1539, mass_fraction: 0.85, mean_um: 40, std_um: 5.65}
  - {name: lubricant, density_kg_m3: 1092, mass_fraction: 0.05, mean_um: 12, std_um: 2.74}

sampling:
  tolerance: 1.0e-2     # the authors' scripts' default (Sec. 4.1 uses 1e-3)

placement:
  phi0: 0.05

compression:
  protocol: fast
  cundall_tolerance: 0.001
  pressure_ratio_tolerance: 0.0001
  max_steps: 1000000

adhesion:
  protocol: fast

sweep:
  replicates: 3
  grid:
    placement.phi0: [0.05, 0.10]

outputs: [sample, place, compress, adhere, tessellation, packing, coordination,
          master_curve, uniformity, local_packing, lmpm, ensemble]
