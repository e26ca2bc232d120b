#!/usr/bin/env python3
"""How much freedom does a 3-channel conversion need to carry the sky's colour?

The engine converts its three channel radiances (680 / 550 / 440 nm) to CIE XYZ with one 3x3
matrix per sun zenith and camera altitude, fitted to CIEDE2000 on the fit set of
tests/data/sky_colour_reference.csv (luts/data/sky_colour_matrix.csv, sky/model/channel_colour.h).
This script fits the conversion with less and with more freedom and reports the eval set's
luminance error and CIEDE2000 (median / p95 / max), with the engine's metric (CIELAB against a
D65 white whose Y is the scene's brightest sky view):

- least squares (per-row, weighted by 1 / Y) per sun zenith; per sun zenith and view-zenith band,
  and also per camera altitude (fitted on the fit set);
- "oracle": fitted on each eval scene's (and band's) own views, the best a least-squares matrix can do.

With --ciede (needs scipy; 5.4 min on 2 cores with a fit set of 3 altitudes, longer with 9): matrices that minimise CIEDE2000 itself instead of
the relative XYZ residual, the p-norm (mean of dE^p)^(1/p) of the fit views' CIEDE2000 by Nelder-Mead
from the least-squares matrix (p = 2: a least-squares fit in CIEDE2000; p = 16: close to the
minimax): per sun zenith, per sun zenith and camera altitude (the engine's; this row reproduces
`sky_model_tests --gtest_filter=ChannelColour.*` to about 0.01, the two Nelder-Mead runs stopping
at slightly different points), and the oracle per eval scene. p95 here is the value at rank
0.95 (n - 1), the tests' the nearest rank: they can differ by one view.

    python3 tests/bench/colour_conversion_fit.py [--ciede] [tests/data/sky_colour_reference.csv]

Needs numpy.
"""
import csv
import math
import sys

import numpy as np

CHANNELS = ("L680", "L550", "L440")


def load(path):
    rows = [r for r in csv.reader(open(path)) if r and not r[0].startswith("#")]
    samples = [dict(zip(rows[0], r)) for r in rows[1:]]
    for s in samples:
        for k in ("altitude", "sun_zenith", "view_zenith", "view_azimuth", "X", "Y", "Z") + CHANNELS:
            s[k] = float(s[k])
    return [s for s in samples if s["kind"] == "sky"]


def lab(xyz, white_y):
    def f(t):
        return t ** (1 / 3) if t > (6 / 29) ** 3 else t / (3 * (6 / 29) ** 2) + 4 / 29

    fx, fy, fz = (f(v / n) for v, n in zip(xyz, (0.95047 * white_y, white_y, 1.08883 * white_y)))
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


def ciede2000(lab1, lab2):
    """Sharma, Wu and Dalal (2005), kL = kC = kH = 1."""
    (l1, a1, b1), (l2, a2, b2) = lab1, lab2
    c_bar = (math.hypot(a1, b1) + math.hypot(a2, b2)) / 2
    g = 0.5 * (1 - math.sqrt(c_bar ** 7 / (c_bar ** 7 + 25 ** 7)))
    a1p, a2p = (1 + g) * a1, (1 + g) * a2
    c1p, c2p = math.hypot(a1p, b1), math.hypot(a2p, b2)
    h1p = math.degrees(math.atan2(b1, a1p)) % 360 if c1p else 0.0
    h2p = math.degrees(math.atan2(b2, a2p)) % 360 if c2p else 0.0
    dhp = 0.0
    if c1p * c2p:
        dhp = h2p - h1p
        dhp -= 360 if dhp > 180 else 0
        dhp += 360 if dhp < -180 else 0
    d_l, d_c = l2 - l1, c2p - c1p
    d_h = 2 * math.sqrt(c1p * c2p) * math.sin(math.radians(dhp / 2))
    l_bar, cp_bar = (l1 + l2) / 2, (c1p + c2p) / 2
    if c1p * c2p == 0:
        h_bar = h1p + h2p
    elif abs(h1p - h2p) <= 180:
        h_bar = (h1p + h2p) / 2
    else:
        h_bar = (h1p + h2p + 360) / 2 if h1p + h2p < 360 else (h1p + h2p - 360) / 2
    t = (1 - 0.17 * math.cos(math.radians(h_bar - 30)) + 0.24 * math.cos(math.radians(2 * h_bar)) +
         0.32 * math.cos(math.radians(3 * h_bar + 6)) - 0.20 * math.cos(math.radians(4 * h_bar - 63)))
    d_theta = 30 * math.exp(-((h_bar - 275) / 25) ** 2)
    r_c = 2 * math.sqrt(cp_bar ** 7 / (cp_bar ** 7 + 25 ** 7))
    s_l = 1 + 0.015 * (l_bar - 50) ** 2 / math.sqrt(20 + (l_bar - 50) ** 2)
    s_c, s_h = 1 + 0.045 * cp_bar, 1 + 0.015 * cp_bar * t
    r_t = -math.sin(math.radians(2 * d_theta)) * r_c
    return math.sqrt((d_l / s_l) ** 2 + (d_c / s_c) ** 2 + (d_h / s_h) ** 2 + r_t * (d_c / s_c) * (d_h / s_h))


def channels(s):
    return np.array([s[k] for k in CHANNELS])


def fit(samples):
    """Per row of M: least squares of (M L - XYZ) / Y."""
    a = np.array([channels(s) / s["Y"] for s in samples])
    return np.array([np.linalg.lstsq(a, np.array([s[k] / s["Y"] for s in samples]), rcond=None)[0] for k in "XYZ"])


def scene_white(samples):
    """The engine's white per scene (camera altitude, sun zenith): its brightest sky view's Y."""
    white = {}
    for s in samples:
        key = (s["altitude"], s["sun_zenith"])
        white[key] = max(white.get(key, 0.0), s["Y"])
    return white


def fit_ciede(samples, p):
    """The 3x3 matrix minimising (mean dE^p)^(1/p) over `samples`, from the least-squares one."""
    from scipy.optimize import minimize

    white = scene_white(samples)
    refs = [lab((s["X"], s["Y"], s["Z"]), white[(s["altitude"], s["sun_zenith"])]) for s in samples]

    def norm(x):
        m = x.reshape(3, 3)
        de = np.array([ciede2000(r, lab(m @ channels(s), white[(s["altitude"], s["sun_zenith"])]))
                       for r, s in zip(refs, samples)])
        return np.mean(de ** p) ** (1 / p)

    start = fit(samples).ravel()
    return minimize(norm, start, method="Nelder-Mead",
                    options={"maxiter": 4000, "xatol": 1e-9, "fatol": 1e-6}).x.reshape(3, 3)


def evaluate(convert, samples):
    scenes = {}
    for s in samples:
        scenes.setdefault((s["altitude"], s["sun_zenith"]), []).append(s)
    de, lum, worst = [], [], (0.0, None)
    for key, views in scenes.items():
        white = max(s["Y"] for s in views)
        for s in views:
            xyz = convert(s)
            e = ciede2000(lab((s["X"], s["Y"], s["Z"]), white), lab(xyz, white))
            de.append(e)
            lum.append(abs(xyz[1] / s["Y"] - 1))
            if e > worst[0]:
                worst = (e, f"{key[0] / 1e3:g} km, sun {key[1]:g}, view {s['view_zenith']:.1f} / {s['view_azimuth']:.1f}")

    def q(v):
        v = np.sort(v)
        return v[len(v) // 2], v[int(0.95 * (len(v) - 1))], v[-1]

    return q(lum), q(de), worst[1]


def held_linear(matrices, suns, sun):
    """Linear in the sun zenith between the fitted angles, held beyond (channelMatrixAt)."""
    if sun <= suns[0]:
        return matrices[0]
    if sun >= suns[-1]:
        return matrices[-1]
    i = int(np.searchsorted(suns, sun)) - 1
    f = (sun - suns[i]) / (suns[i + 1] - suns[i])
    return (1 - f) * matrices[i] + f * matrices[i + 1]


def main(path, ciede):
    sky = load(path)
    fit_set = [s for s in sky if s["set"] == "fit"]
    eval_set = [s for s in sky if s["set"] == "eval"]
    suns = sorted({s["sun_zenith"] for s in fit_set})
    per_sun = [fit([s for s in fit_set if s["sun_zenith"] == z]) for z in suns]
    rows = [("least squares per sun zenith", lambda s: held_linear(per_sun, suns, s["sun_zenith"]) @ channels(s))]

    def banded(bands, by_altitude):
        def band(s):
            return max(i for i in range(len(bands) - 1) if s["view_zenith"] >= bands[i])

        table = {}
        for k, z in enumerate(suns):
            for alt in sorted({s["altitude"] for s in fit_set}) if by_altitude else [None]:
                for b in range(len(bands) - 1):
                    views = [s for s in fit_set if s["sun_zenith"] == z and band(s) == b and
                             (alt is None or s["altitude"] == alt)]
                    table[(k, alt, b)] = fit(views) if len(views) >= 6 else per_sun[k]

        def convert(s):
            alt = s["altitude"] if by_altitude else None
            return held_linear([table[(k, alt, band(s))] for k in range(len(suns))], suns, s["sun_zenith"]) @ channels(s)

        return convert

    bands = [0, 80, 88, 92, 180]
    rows.append((f"least squares per sun zenith and view-zenith band {bands[1:-1]}", banded(bands, False)))
    rows.append((f"least squares per sun zenith, camera altitude and view-zenith band {bands[1:-1]}", banded(bands, True)))

    def oracle(with_bands):
        def key(s):
            b = max(i for i in range(len(bands) - 1) if s["view_zenith"] >= bands[i]) if with_bands else 0
            return s["altitude"], s["sun_zenith"], b

        groups = {}
        for s in eval_set:
            groups.setdefault(key(s), []).append(s)
        table = {k: fit(v) for k, v in groups.items()}
        return lambda s: table[key(s)] @ channels(s)

    rows.append(("oracle: least squares on each eval scene", oracle(False)))
    rows.append((f"oracle: least squares on each eval scene and view-zenith band {bands[1:-1]}", oracle(True)))

    if ciede:
        altitudes = sorted({s["altitude"] for s in fit_set})

        def per_sun_altitude(fitter):
            table = {a: [fitter([s for s in fit_set if s["sun_zenith"] == z and s["altitude"] == a]) for z in suns]
                     for a in altitudes}
            return lambda s: held_linear(table[s["altitude"]], suns, s["sun_zenith"]) @ channels(s)

        ciede_sun = [fit_ciede([s for s in fit_set if s["sun_zenith"] == z], 2) for z in suns]
        rows.append(("CIEDE2000-fitted (p 2) per sun zenith",
                     lambda s: held_linear(ciede_sun, suns, s["sun_zenith"]) @ channels(s)))
        rows.append(("least squares per sun zenith and camera altitude", per_sun_altitude(fit)))
        rows.append(("CIEDE2000-fitted (p 2) per sun zenith and camera altitude (the engine)",
                     per_sun_altitude(lambda v: fit_ciede(v, 2))))
        groups = {}
        for s in eval_set:
            groups.setdefault((s["altitude"], s["sun_zenith"]), []).append(s)
        minimax = {k: fit_ciede(v, 16) for k, v in groups.items()}
        rows.append(("oracle: CIEDE2000-fitted (p 16) on each eval scene",
                     lambda s: minimax[(s["altitude"], s["sun_zenith"])] @ channels(s)))

    print(f"eval set: {len(eval_set)} sky views; fit set: {len(fit_set)} (sun zenith {', '.join(f'{z:g}' for z in suns)})\n")
    print("| conversion | luminance median | p95 | max | CIEDE2000 median | p95 | max | worst view |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for name, convert in rows:
        lum, de, worst = evaluate(convert, eval_set)
        print(f"| {name} | {100 * lum[0]:.2f}% | {100 * lum[1]:.2f}% | {100 * lum[2]:.2f}% | "
              f"{de[0]:.2f} | {de[1]:.2f} | {de[2]:.2f} | {worst} |")


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if a != "--ciede"]
    main(args[0] if args else "tests/data/sky_colour_reference.csv", "--ciede" in sys.argv[1:])
