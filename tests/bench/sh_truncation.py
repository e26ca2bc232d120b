#!/usr/bin/env python3
"""How well the directional multiple-scattering model's SH represent the twilight source.

The engine's `directional` model stores the radiance arriving at a point as real SH of degree
<= 3 and scatters it towards the viewer by Funk-Hecke (shaders/atmosphere/sh_source.glsl):
J_i(d) = sigma_s,i sum_l lambda_i,l B_l(d). That is exact for Rayleigh (lambda_l = 0 above
l = 2) but not for Mie, whose moments decay slowly (Cornette-Shanks g 0.8: 1, 0.84, 0.71, 0.58,
0.47, ...). This script takes the all-orders reference field at one point (sky-ref radiance on a
quadrature of directions), and reports the error of the source of orders >= 2 towards given view
directions, sigma_s,R J_R + sigma_s,M J_M, when the field is cut at degree L, against the same
integral done by quadrature with the true phase functions; and the error of a direction table
of the Mie-scattered field (ln J_M on n_cos x n_phi view directions, bilinear), baked from the
field on a bake's coarse directions by point quadrature of the phase or per azimuthal Fourier mode
(the engine's Mie table, shaders/atmosphere/ms_directions.glsl).

    python3 tests/bench/sh_truncation.py queries q.csv          # the 64 x 72 directions
    build/luts/sky-ref radiance --queries q.csv --out field.csv  # ~2 min on 2 cores
    python3 tests/bench/sh_truncation.py analyse field.csv

Point: camera 1 km, sun zenith 102 deg, the earth preset (luts/atmospheres/earth.json: Rayleigh
1.24062e-6 (lambda / 1 um)^-4 m^-1, H 8 km; Mie extinction 4.44e-6 m^-1, albedo 0.9, H 1.2 km).
Needs numpy.
"""
import csv
import math
import sys

import numpy as np

R, H = 6360e3, 1000.0
SUN_ZENITH = 102.0
WAVELENGTHS = (680.0, 550.0, 440.0)
N_COS, N_PHI = 32, 72  # Gauss-Legendre nodes per side of the horizon; azimuths on [0, 180]
G = 0.8


def horizon_cosine():
    r = R + H
    return -math.sqrt(H * (2 * R + H)) / r


def nodes():
    """cos(theta) dense at the horizon on each side (cos = mu_h -+ span v^2), azimuths on [0, pi];
    weights for the whole sphere (the field is even in azimuth)."""
    mu_h = horizon_cosine()
    x, w = np.polynomial.legendre.leggauss(N_COS)
    cos_t, wt = [], []
    for side in (0, 1):
        span = 1 + mu_h if side == 0 else 1 - mu_h
        for xg, wg in zip(x, w):
            v = 0.5 * (1 + xg)
            cos_t.append(mu_h - span * v * v if side == 0 else mu_h + span * v * v)
            wt.append(span * v * wg)
    order = np.argsort(cos_t)
    cos_t, wt = np.array(cos_t)[order], np.array(wt)[order]
    phi = np.pi * (np.arange(N_PHI) + 0.5) / N_PHI
    return cos_t, wt * 2 * np.pi / N_PHI, phi


def write_queries(path):
    cos_t, _, phi = nodes()
    with open(path, "w") as f:
        f.write("altitude,sun_zenith,view_zenith,view_azimuth\n")
        for c in cos_t:
            for p in phi:
                f.write(f"{H},{SUN_ZENITH},{math.degrees(math.acos(c)):.10f},{math.degrees(p):.10f}\n")


def read_field(path):
    """Radiance [cos index, phi index, channel] in the order write_queries wrote the queries."""
    rows = list(csv.reader(open(path)))
    header, rows = rows[0], rows[1:]
    iw, ir = header.index("wavelength_nm"), header.index("radiance")
    L = np.zeros((2 * N_COS * N_PHI, 3))
    for n, r in enumerate(rows):
        L[n // 3, WAVELENGTHS.index(float(r[iw]))] = float(r[ir])
    return L.reshape(2 * N_COS, N_PHI, 3)


def assoc_legendre(l, m, x):
    """P_l^m(x) without the Condon-Shortley phase (it cancels between projection and sum)."""
    pmm = np.ones_like(x)
    s = np.sqrt(np.maximum(1 - x * x, 0))
    for i in range(1, m + 1):
        pmm = pmm * (2 * i - 1) * s
    if l == m:
        return pmm
    pm1 = x * (2 * m + 1) * pmm
    for ll in range(m + 2, l + 1):
        pmm, pm1 = pm1, ((2 * ll - 1) * x * pm1 - (ll + m - 1) * pmm) / (ll - m)
    return pm1


def sh(l, m, cos_t, phi):
    k = math.sqrt((2 * l + 1) / (4 * math.pi) * math.factorial(l - m) / math.factorial(l + m))
    return (math.sqrt(2) if m > 0 else 1) * k * assoc_legendre(l, m, cos_t) * np.cos(m * phi)


def cornette_shanks(mu):
    return 3 / (8 * math.pi) * (1 - G * G) * (1 + mu * mu) / ((2 + G * G) * (1 + G * G - 2 * G * mu) ** 1.5)


def rayleigh(mu):
    return 3 / (16 * math.pi) * (1 + mu * mu)


def moments(phase, lmax):
    x, w = np.polynomial.legendre.leggauss(400)
    return [2 * math.pi * np.sum(w * phase(x) * np.polynomial.legendre.legval(x, [0] * l + [1])) for l in range(lmax + 1)]


def unit(cos_t, phi):
    s = math.sqrt(max(1 - cos_t * cos_t, 0))
    return np.array([s * math.cos(phi), s * math.sin(phi), cos_t])


def analyse(path):
    field = read_field(path)
    cos_t, wt, phi = nodes()
    C, P = np.meshgrid(cos_t, phi, indexing="ij")
    Wt = np.repeat(wt[:, None], N_PHI, 1)
    S = np.sqrt(np.maximum(1 - C * C, 0))
    dirs = np.stack([S * np.cos(P), S * np.sin(P), C], -1).reshape(-1, 3)
    mirror = dirs * np.array([1, -1, 1])
    Lf, Wf = field.reshape(-1, 3), Wt.reshape(-1)
    sigma_r = np.array([1.24062e-6 * (w / 1000) ** -4 for w in WAVELENGTHS]) * math.exp(-H / 8000)
    sigma_m = 0.9 * 4.44e-6 * math.exp(-H / 1200) * np.ones(3)
    lam_m, lam_r = moments(cornette_shanks, 11), moments(rayleigh, 11)
    coeff = {(l, m): np.sum((Wf * sh(l, m, C, P).reshape(-1))[:, None] * Lf, 0) for l in range(12) for m in range(l + 1)}

    def exact(d, phase):  # int p(d . w) L(w) dw over the sphere, the mirrored half included
        p = 0.5 * (phase(dirs @ d) + phase(mirror @ d))
        return np.sum((Wf * p)[:, None] * Lf, 0)

    def truncated(c, ph, lam, lmax):
        return sum(lam[l] * coeff[(l, m)] * sh(l, m, np.array(c), np.array(ph)) for l in range(lmax + 1) for m in range(l + 1))

    views = [(92.5, a) for a in (5, 25, 45, 90, 135, 175)] + [(112.5, a) for a in (5, 45, 175)] + [(87.5, a) for a in (5, 45, 175)]
    print(f"Camera {H / 1e3:g} km, sun zenith {SUN_ZENITH:g} deg: the source of orders >= 2, (SH or table) / quadrature - 1,")
    print("per channel 680 / 550 / 440 nm. Mie share = sigma_s,M J_M / total at 680 nm.\n")
    print("| view zenith, azimuth from the sun | Mie share | degree 3 (the engine) | degree 5 | degree 7 | degree 11 |")
    print("|---|---:|---|---|---|---|")
    for vz, az in views:
        c, ph = math.cos(math.radians(vz)), math.radians(az)
        d = unit(c, ph)
        jm, jr = exact(d, cornette_shanks), exact(d, rayleigh)
        total = sigma_r * jr + sigma_m * jm
        cells = []
        for lmax in (3, 5, 7, 11):
            approx = sigma_r * truncated(c, ph, lam_r, lmax) + sigma_m * np.maximum(truncated(c, ph, lam_m, lmax), 0)
            cells.append(" / ".join(f"{100 * e:+.1f}" for e in approx / total - 1) + "%")
        print(f"| {vz:g}, {az:g} | {sigma_m[0] * jm[0] / total[0]:.2f} | " + " | ".join(cells) + " |")

    # The alternative: ln J_M tabulated on view directions (n_cos per side of the horizon, dense at
    # it as above, and n_phi azimuths on [0, pi] with both ends), bilinear; J_M from the field on the
    # coarse quadrature a bake would march (n_gl x panels per side, n_field_phi azimuths), taken
    # from the fine field by bilinear interpolation; Rayleigh stays SH (exact).
    mu_h = horizon_cosine()

    def field_at(c, p):
        i = np.interp(c, cos_t, np.arange(len(cos_t)))
        j = np.interp(p, phi, np.arange(N_PHI))
        i0, j0 = min(int(i), len(cos_t) - 2), min(int(j), N_PHI - 2)
        fi, fj = i - i0, j - j0
        return (1 - fi) * ((1 - fj) * field[i0, j0] + fj * field[i0, j0 + 1]) + fi * ((1 - fj) * field[i0 + 1, j0] + fj * field[i0 + 1, j0 + 1])

    x8, w8 = np.polynomial.legendre.leggauss(8)

    def bake_cosines(panels):
        """The bake's field cosines (8 Gauss-Legendre points per panel, `panels` per side of the
        horizon, dense at it: mu_h -+ span v^2) and their weights in d cos."""
        fc, fw = [], []
        for side in (0, 1):
            span = 1 + mu_h if side == 0 else 1 - mu_h
            for pnl in range(panels):
                for xg, wg in zip(x8, w8):
                    v = (pnl + 0.5 * (1 + xg)) / panels
                    fc.append(mu_h - span * v * v if side == 0 else mu_h + span * v * v)
                    fw.append(span * 2 * v * wg / (2 * panels))
        return np.array(fc), np.array(fw)

    def table_rows(n_tcos, power):
        """View cosines per side of the horizon, mu_h -+ span u^power (1: equal steps, the engine's)."""
        u = np.arange(n_tcos // 2) / (n_tcos // 2 - 1)
        return mu_h - (1 + mu_h) * u[::-1] ** power, mu_h + (1 - mu_h) * u ** power

    def table_errors(fill, n_tcos, n_tphi, power):
        """Tabulates ln J_M = ln fill(mu, phi) on the rows and azimuths, looks it up bilinearly
        within each half of the horizon, and returns the source errors over the test views."""
        below, above = table_rows(n_tcos, power)
        tphi = np.linspace(0, np.pi, n_tphi)
        tables = [np.log(np.maximum(np.array([fill(c, tphi) for c in half]), 1e-30)) for half in (below, above)]

        def lookup(c, p):
            if c < mu_h:
                tab, i = tables[0], (1 - min((mu_h - c) / (1 + mu_h), 1) ** (1 / power)) * (len(below) - 1)
            else:
                tab, i = tables[1], min((c - mu_h) / (1 - mu_h), 1) ** (1 / power) * (len(above) - 1)
            j = p / np.pi * (n_tphi - 1)
            i0, j0 = min(int(i), tab.shape[0] - 2), min(int(j), n_tphi - 2)
            fi, fj = i - i0, j - j0
            return np.exp((1 - fi) * ((1 - fj) * tab[i0, j0] + fj * tab[i0, j0 + 1]) + fi * ((1 - fj) * tab[i0 + 1, j0] + fj * tab[i0 + 1, j0 + 1]))

        errs = []
        for vz in (87.5, 92.5, 97.5, 112.5, 130.0, 160.0):
            c = math.cos(math.radians(vz))
            for az in range(5, 180, 10):
                d = unit(c, math.radians(az))
                jm, jr = exact(d, cornette_shanks), exact(d, rayleigh)
                got = sigma_r * jr + sigma_m * lookup(c, math.radians(az))
                errs.append(np.max(np.abs(got / (sigma_r * jr + sigma_m * jm) - 1)))
        errs = np.array(errs)
        return f"{100 * np.median(errs):.2f}% | {100 * np.percentile(errs, 95):.2f}% | {100 * errs.max():.2f}%"

    print("\nDirection table of the Mie-scattered field, max over the views above and view zenith 130 / 160 deg")
    print("at azimuths 5-175 deg by 10, of |source / quadrature - 1| over the channels; the phase")
    print("point-sampled at the field's directions, rows u^2:\n")
    print("| field directions a bake marches (cos x azimuth) | table (cos x azimuth) | median | p95 | max |")
    print("|---|---|---:|---:|---:|")
    for panels, n_fphi, n_tcos, n_tphi in ((2, 8, 16, 8), (2, 16, 16, 8), (2, 16, 16, 16), (2, 24, 32, 16)):
        fc, fw = bake_cosines(panels)
        fphi = np.pi * (np.arange(n_fphi) + 0.5) / n_fphi
        fdirs = np.array([unit(c, p) for c in fc for p in fphi])
        fweights = np.array([w * 2 * np.pi / n_fphi for w in fw for _ in fphi])
        fvals = np.array([field_at(c, p) for c in fc for p in fphi])
        fmirror = fdirs * np.array([1, -1, 1])

        def point_sampled(c, tphi):
            rows = []
            for p in tphi:
                d = unit(c, p)
                ph = 0.5 * (cornette_shanks(fdirs @ d) + cornette_shanks(fmirror @ d))
                rows.append(np.sum((fweights * ph)[:, None] * fvals, 0))
            return np.array(rows)

        print(f"| {16 * panels} x {n_fphi} | {n_tcos} x {n_tphi} | {table_errors(point_sampled, n_tcos, n_tphi, 2)} |")

    # The same table baked per azimuthal Fourier mode: the field on the coarse quadrature is
    # interpolated in azimuth by its cosine series L(mu_i, phi) = sum_m a_m(mu_i) cos(m phi) (m <
    # n_field_phi), and the azimuth integral of the phase is done exactly per mode,
    #   J_M(mu_o, phi_o) = sum_i w_i sum_m a_m(mu_i) K_m(mu_o, mu_i) cos(m phi_o),
    #   K_m(mu_o, mu_i) = int_0^2pi p(mu_o mu_i + s_o s_i cos psi) cos(m psi) dpsi,
    # so only the cosine axis is point-sampled (what directional_ms_lut.comp does).
    print("\nThe same, baked per azimuthal Fourier mode (the phase's azimuth integral exact per mode):\n")
    print("| field directions a bake marches (cos x azimuth) | table (cos x azimuth) | rows | kernel azimuth nodes | median | p95 | max |")
    print("|---|---|---|---:|---:|---:|---:|")
    for panels, n_fphi, n_tcos, n_tphi, n_psi, power in (
            (2, 4, 24, 16, 64, 1), (2, 6, 24, 16, 64, 1), (2, 8, 24, 16, 64, 1), (2, 12, 24, 16, 64, 1),
            (2, 6, 16, 16, 64, 1), (2, 6, 16, 16, 64, 2), (2, 6, 24, 8, 64, 1), (2, 6, 24, 16, 32, 1),
            (2, 6, 24, 16, 128, 1), (1, 6, 24, 16, 64, 1)):
        fc, fw = bake_cosines(panels)
        fphi = np.pi * (np.arange(n_fphi) + 0.5) / n_fphi
        modes = np.arange(n_fphi)
        vals = np.array([[field_at(c, p) for p in fphi] for c in fc])  # [i, j, channel]
        basis = np.cos(np.outer(modes, fphi)) * np.where(modes == 0, 1.0, 2.0)[:, None] / n_fphi  # [m, j]
        a = np.einsum("mj,ijc->imc", basis, vals)
        psi = np.pi * (np.arange(n_psi) + 0.5) / n_psi  # midpoints on [0, pi], doubled below

        def per_mode(c, tphi):
            s_o, s_i = math.sqrt(max(1 - c * c, 0)), np.sqrt(np.maximum(1 - fc * fc, 0))
            p = cornette_shanks(np.clip(c * fc[:, None] + s_o * s_i[:, None] * np.cos(psi)[None, :], -1, 1))
            kernel = 2 * np.pi / n_psi * p @ np.cos(np.outer(psi, modes))  # [i, m]
            return np.cos(np.outer(tphi, modes)) @ np.einsum("i,imc,im->mc", fw, a, kernel)

        rows = "equal steps" if power == 1 else f"u^{power}"
        print(f"| {16 * panels} x {n_fphi} | {n_tcos} x {n_tphi} | {rows} | {n_psi} | {table_errors(per_mode, n_tcos, n_tphi, power)} |")

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("queries", "analyse"):
        sys.exit(__doc__)
    write_queries(sys.argv[2]) if sys.argv[1] == "queries" else analyse(sys.argv[2])
