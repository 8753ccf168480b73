#!/usr/bin/env python3
"""Reference values for the linear mixing packing model (LMPM).

A second, deliberately plain implementation of the model, written from the
equations in docs/packing-models.md and not from the C++ in
stages/physics/lmpm.cpp. It differs from the C++ on purpose where that makes
it an independent check:

  * the controlling mixture of class i is the SET of classes whose size ratio
    to i is at least r_c (no sorting, no index ranges n..m);
  * the c and d polynomials are evaluated with Horner's rule reversed
    (explicit powers) instead of nested multiplication.

Run `python3 tests/data/lmpm_reference.py`; the numbers it prints are the
expected values hard-coded in tests/physics/lmpm_test.cpp.
"""

R_C = 0.154       # critical entrance ratio, Yu & Standish (1991)
R_CUTOFF = 0.741  # c and d vanish above this size ratio


def filling(r):      # a(r): small class filling the voids of the skeleton
    return (1 - r) ** 3.3 + 2.8 * r * (1 - r) ** 2.7


def occupation(r):   # b(r): large class embedded in the skeleton
    return (1 - r) ** 2.0 + 0.4 * r * (1 - r) ** 3.7


def c_fun(r, rho0):  # rho0: packing density (1 - porosity) of the mixture
    if r > R_CUTOFF:
        return 0.0
    poly = -1.0002 + 0.1126 * r + 5.8455 * r ** 2 - 7.9488 * r ** 3 + 3.1222 * r ** 4
    return 10.288 * 10 ** (-1.4566 * rho0) * poly


def d_fun(r, rho0):
    if r > R_CUTOFF:
        return 0.0
    dens = -1.3092 + 15.039 * rho0 - 37.453 * rho0 ** 2 + 40.869 * rho0 ** 3 - 17.110 * rho0 ** 4
    poly = -1.0029 + 0.3589 * r + 10.970 * r ** 2 - 22.197 * r ** 3 + 12.434 * r ** 4
    return dens * poly


def ratio(da, db):
    return min(da, db) / max(da, db)


def lmpm(diameters, fractions, porosities, unmixed="class"):
    """Returns (phi, candidate specific volume of every class)."""
    k = len(diameters)
    if isinstance(porosities, float):
        porosities = [porosities] * k
    live = [j for j in range(k) if fractions[j] > 0]
    v = {j: 1.0 / (1.0 - porosities[j]) for j in live}
    candidates = [None] * k
    for i in live:
        mix = [j for j in live if ratio(diameters[i], diameters[j]) >= R_C]
        y = sum(fractions[j] for j in mix)
        x = {j: fractions[j] / y for j in mix}
        v0 = sum(x[j] * v[j] for j in mix)
        rho0 = 1.0 / v0
        v_mix = v0
        for j in mix:
            for h in mix:
                if diameters[j] > diameters[h]:   # each unordered pair once, j coarser
                    r = ratio(diameters[j], diameters[h])
                    v_mix += x[j] * x[h] * (c_fun(r, rho0) + d_fun(r, rho0) * (x[j] - x[h]))
        total = v_mix * y
        for j in live:
            if j in mix:
                continue
            vj = v[j] if unmixed == "class" else v_mix
            r = ratio(diameters[i], diameters[j])
            if diameters[j] > diameters[i]:
                total += (vj - (vj - 1.0) * occupation(r)) * fractions[j]
            else:
                total += vj * (1.0 - filling(r)) * fractions[j]
        candidates[i] = total
    v_total = max(c for c in candidates if c is not None)
    return 1.0 / v_total, candidates


CASES = [
    # name, diameters, volume fractions, initial porosity (common or per class)
    ("binary_unmixed_r0.1", [10.0, 1.0], [0.7, 0.3], 0.4),
    ("binary_mixed_r0.5", [2.0, 1.0], [0.7, 0.3], 0.361),
    ("binary_mixed_r0.5_per_class_n0", [2.0, 1.0], [0.6, 0.4], [0.36, 0.42]),
    ("ternary_10_5_1", [10.0, 5.0, 1.0], [0.5, 0.3, 0.2], 0.4),
    ("ternary_10_5_1_per_class_n0", [10.0, 5.0, 1.0], [0.5, 0.3, 0.2], [0.38, 0.40, 0.45]),
    ("vanishing_bridging_class", [10.0, 3.0, 1.0], [0.7, 1e-12, 0.3 - 1e-12], 0.4),
    ("coarse_pair_with_fines", [10.0, 6.0, 0.5], [0.45, 0.45, 0.10], 0.361),
    ("thesis_packing0_five_classes", [214.0, 68.0, 41.0, 16.0, 12.0],
     [0.47, 0.47, 0.04, 0.01, 0.01], 0.361),
    # Around the critical entrance ratio r_c = 0.154: just below it the fines
    # are outside the coarse class's mixture (filling/occupation terms), at
    # it (ratio >= r_c) and just above they mix with it (c and d terms).
    ("critical_ratio_below_0.152", [1.0, 0.152], [0.7, 0.3], 0.361),
    ("critical_ratio_at_0.154", [1.0, 0.154], [0.7, 0.3], 0.361),
    ("critical_ratio_above_0.156", [1.0, 0.156], [0.7, 0.3], 0.361),
    # tests/unit/lmpm_stage_test.cpp: the sample {10, 12 | 3, 4, 2.5} um by
    # component means and by two equal-count bins (d^3 sums / 2834.625).
    ("stage_sample_components", [11.0, 19.0 / 6.0],
     [2728 / 2834.625, 106.625 / 2834.625], 0.361),
    ("stage_sample_two_bins", [2.75, 26.0 / 3.0], [42.625 / 2834.625, 2792 / 2834.625], 0.361),
    # The same sample in two equal-volume bins with D[4,3] diameters (the
    # stage's default): {2.5, 3, 4, 10} and {12}; D[4,3] of the first is
    # 10376.0625 / 1106.625.
    ("stage_sample_two_volume_bins", [10376.0625 / 1106.625, 12.0],
     [1106.625 / 2834.625, 1728 / 2834.625], 0.361),
]


def main():
    # Table E.1 of the thesis by mass: volume fractions w_i / rho_i, normalised.
    w = [0.47, 0.47, 0.04, 0.01, 0.01]
    rho = [1562.0, 1539.0, 1585.0, 1291.0, 1092.0]
    vol = [a / b for a, b in zip(w, rho)]
    print("thesis_packing0_by_mass volume fractions:",
          ", ".join("%.12f" % (v / sum(vol)) for v in vol))
    by_mass, _ = lmpm([214.0, 68.0, 41.0, 16.0, 12.0], [v / sum(vol) for v in vol], 0.361)
    print("thesis_packing0_by_mass phi=%.12f" % by_mass)
    for name, d, x, n0 in CASES:
        for basis in ("class", "mixture"):
            phi, cand = lmpm(d, x, n0, basis)
            shown = ", ".join("%.12f" % c for c in cand)
            print("%-32s unmixed=%-7s phi=%.12f  V_i=[%s]" % (name, basis, phi, shown))


if __name__ == "__main__":
    main()
