# A reduced packing-fraction variability study for trying the pipeline
# out (the full one is bimodal-nsweep.yaml): one of its four blends (two
# lognormal modes of equal particle numbers, means 5 and 15 um, standard
# deviation 1 um, thesis Fig. 4.13-4.14), five particle counts from 200 to
# 1000 instead of eleven from 500 to 10 000, and 6 replicates instead of 40.
# 30 scenes of sample -> place -> compress -> adhere -> packing,
# tessellate -> master_curve and lmpm; then ensemble (one per N),
# variability (one for the blend) and lmpm_fit (one for the campaign).
# About 20 CPU minutes: 10 minutes on two free cores, about twice that on
# two shared ones (docs/performance.md).
#
# With 6 replicates a standard deviation is known only to within a factor
# of two (chi-square interval [0.62 s, 2.45 s] at 95 %), so the fits are
# rough. The spreads and fits per N:
#   ppipe query --store STORE "SELECT n_particles, sigma_sim, sigma_sim_ci_low,
#     sigma_sim_ci_high, sigma_lmpm, dn_over_sqrt_n FROM variability"
campaign: bimodal-nsweep-small
seed: 4243

components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5,  std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}

sampling:
  target_n: 500

placement:
  phi0: 0.05

# The thesis protocol (its authors' scripts), so that these results keep
# their meaning whatever the default protocol of new recipes is.
compression:
  protocol: thesis
adhesion:
  protocol: thesis
  # The scripts' surface energy (Eq. A.1 with E, twice the derived value;
  # the default, E*, keeps the design overlap of 1e-2: docs/contact-models.md).
  surface_energy_modulus: youngs

# Fewer particles than the full study: 50 bins keep at least 4 particles in
# each bin at N = 200 (the full study uses the thesis's 200).
master_curve:
  bins: 50
lmpm:
  bins: 50

sweep:
  replicates: 6
  grid:
    sampling.target_n: [200, 300, 500, 700, 1000]

outputs: [ensemble, variability, lmpm_fit]
