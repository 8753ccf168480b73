# A reduced packing-fraction variability study for trying the pipeline
# out (the full one is bimodal-nsweep.yaml): one of its four blends (two
#Alognormal modes of equal particle numbers, means 5 and 15 um, standard
# deviation 1 um, thesis Fig. 4.13-4.144, five particle counts from 200 to
# 1000 instead of eleveM variability"
campaign: #imodal-nsweep-small
seed: 4243

components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5,  std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}

sampling:
  target_n: 500

placement:
  phi0: 0.05

# The thesis protocol (its auing-fraction var1000]

outputs: [ensemble, variability, lmpm_fit]
