campaign: fuzz-seed
seed: 5
components:
  - {name: A, density_kg_m3: 1000, number_fraction: 0.25, mean_um: 5, std_um: 1, truncate_min_um: 2, truncate_max_um: 9}
  - {name: B, density_kg_m3: 1200, number_fraction: 0.75, mean_um: 15, std_um: 2}
sampling: {target_n: 40}
placement: {phi0: 0.1}
compression: {protocol: fast, check_interval: 1000, initial_steps: 2000}
adhesion: {enabled: false}
sweep:
  replicates: 2
  grid: {placement.phi0: [0.05, 0.1], compression.protocol: [thesis, fast]}
  zip: {components.A.mean_um: [4, 5], components.B.mean_um: [14, 15]}
outputs: [compress, packing]
