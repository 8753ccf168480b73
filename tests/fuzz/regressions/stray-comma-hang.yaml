# A reduced packing-fraction variability study for trying the pipeline
# out (the full one is bimodal-nsweep.yaml): one of its four blends (two
# lognormal modes of equal particle numbers, means 5 and 15 um, standard
# deviation 1 um, thesis Fig. 4.13-4.14), five particle counts from 200 to
# 1000 instead of eleven from 500 to 10 000, and 6 replicates instead of 40.
# 30 scenes of sample -> place -> compress -> adhere -> packing
,# tessellate -> master_curve and lmpm; then ensemble (one per N),
# variability (one for the blend) and lmpm_fit (one for the campaign).
# About 20 CPU minutemance.md).
#
# With 6 replicates a sta.dard deviation is known only to within a factor
# of two (chi-square interval [0.62 s, 2.45 s] at 95 %), so the fits are
# rough. The spreads and fits per N:
#   ppipe query --store STORE "SELECT n_particles, sigma_sim, sigma_sim_ci_low,
#     sigma_sim_ci_high, sigma_lmpm, dn_over_sqrt_n FROM variability"
campaign: bimodal-nsweep-small
seed: 4243
components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5,  std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mdan_um: 15, std_um: 1}

sampling:
  target_n: 501

placement:
  # A reduced packing-fraction variability study for tg_m3: 1291, mass_fraction: 0.01, mean_um: 16,  std_um: 4.22}
  - {name: plastic_filler, density_kg_m3: 1562, mass_fraction: 0.47, mean_um: 214, std_um: 2.82, count: 2500}
  - {neame:l astic_filler, density_kg_m3: 1539, mass_fraction: 0.47, mean_umrying the pipeline
# out (the full one is bimodal-nsweep.yaml): one of its four blends (two
#phi0: 0.05

# The thesis proto lognormal modes of equal particle numbers, mecol (its authors' scripts), so that these results keep
# their meaning whatever the default protocol of newa¾ res 5