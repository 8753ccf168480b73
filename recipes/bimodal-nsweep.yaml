# The packing-fraction variability study (thesis Sec. 4.2, Fig. 4.13-4.15,
# Appendix C.2, Fig. C.10-C.12): bimodal lognormal blends with equal
# numbers of particles in both modes, N from 500 to 10 000, 40 replicates
# per N. Four size distributions: means [5, 15] and [5, 10] um, standard
# deviations 1 and sqrt(2) um (variances 1 and 2).
campaign: bimodal-nsweep
seed: 4242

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

sweep:
  replicates: 40
  grid:
    sampling.target_n: [500, 1000, 2000, 3000, 4000, 5000, 6000, 7000, 8000, 9000, 10000]
  zip:
    components.large.mean_um: [15, 10, 15, 10]
    components.small.std_um:  [1, 1, 1.4142135623730951, 1.4142135623730951]
    components.large.std_um:  [1, 1, 1.4142135623730951, 1.4142135623730951]

# Per N and blend: the ensemble statistics of phi, Z, Z_nr, ... over the 40
# replicates; per blend: sigma_phi(N) of the simulations, the LMPM and the
# master curve, d_n, d* and the exponent (tables ensemble_stats,
# variability, variability_dstar); for the campaign: the common porosity
# n0 of the LMPM (lmpm_fit). docs/database-tables.md lists the columns.
# About 295 CPU hours (docs/performance.md): some 6 days on two cores,
# 4.6 hours on 64. recipes/bimodal-nsweep-small.yaml is a reduced version
# for trying the pipeline out.
outputs: [ensemble, variability, lmpm_fit]
