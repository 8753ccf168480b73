# Packing 0 (thesis Table E.1): the example packing of Sec. 4.1, about 605 000 particles.
# Nominal pharmaceutical drug product composition (thesis Appendix E, after
# its reference [52]). Mass fractions in the table are per cent; here they
# are fractions. Component 2 is drawn with the fixed count of Table E.6
# (2500 particles) and the others are balanced against it to the thesis
# tolerance 1e-3 (Sec. 4.1), which gives a sample of the size in Table E.6.
campaign: packing0
seed: 2023

components:
  - {name: API,            density_kg_m3: 1291, mass_fraction: 0.01, mean_um: 16,  std_um: 4.22}
  - {name: plastic_filler, density_kg_m3: 1562, mass_fraction: 0.47, mean_um: 214, std_um: 2.82, count: 2500}
  - {name: elastic_filler, density_kg_m3: 1539, mass_fraction: 0.47, mean_um: 68,  std_um: 5.65}
  - {name: disintegrant,   density_kg_m3: 1585, mass_fraction: 0.04, mean_um: 41,  std_um: 2.83}
  - {name: lubricant,      density_kg_m3: 1092, mass_fraction: 0.01, mean_um: 12,  std_um: 2.74}

sampling:
  tolerance: 1.0e-3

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

outputs: [sample, place]
