#!/usr/bin/env python3
"""Shear-band morphology from the high-rotation grains (triaxial runs).

Used by tools/triaxial_analysis.py; needs numpy only (no matplotlib), so the
unit test (unittest/triaxial/test_morphology.py) imports it directly.

Band grains: the fraction `frac` of the grains with the highest rotational
energy.  Two models are fitted to their centres (coordinates with the sample
axis along z through x = y = 0):

plane   one plane z = c + a x + b y, least squares in z; inclination = angle
        of the plane from the horizontal, 0..90 degrees; dip azimuth = the
        azimuth of the horizontal part of its normal.  Least squares in z
        rather than in the normal distance: a band cut by the vertical
        membrane is a full slab along every vertical line, so E[z | x, y]
        is the mid-plane, while the normal-distance fit of a thick band is
        biased by the oblique cut at the wall (about 2 degrees for a 6 d band
        at 60 degrees in the paper's sample).
cones   a pair of coaxial cones about the sample axis, in the (rho, z)
        half-plane two lines z = z_k + t_k rho (k = 1, 2; each slope of
        either sign, so apex up or down); every grain belongs to the nearer
        cone (perpendicular distance |z - z_k - t_k rho| / sqrt(1 + t_k^2)),
        fitted by alternating assignment and least squares in z from
        108 starts (ranked by the median distance), the 6 best of them
        trimmed (below) and the best kept; |t_k| <= tan(MAX_CONE_DEG = 75 degrees) (steeper
        "cones" are coaxial cylinders, which fit any band grains as well as
        they fit noise); inclination of cone k = atan|t_k| from the
        horizontal.

Both fits are trimmed: after a fit to all band grains, the model is fitted
again to the fraction KEEP (85 %) of them nearest to it (TRIM_PASSES passes),
so that isolated high-rotation grains away from the band (near the membrane
or the platens) do not tilt it.  For each model: median_all, the median
perpendicular distance of ALL band grains (robust, the same set for both
models), rms_kept, and the thickness 4 median_all in mean grain diameters
(the full width of a uniform slab with that median distance).  Also given:
plane_over_cones = median_plane / median_cones (> 1: the cones lie closer).

Band contrast: median_all of each model divided by the median_all of the
same model fitted to as many points spread uniformly over the sample (one
fixed-seed draw): about 1 without a band (a pair of steep cones fits random
points in a cylinder 2.3 diameters tall per radius surprisingly well, so the
thickness alone does not say whether there is a band); band_found when the
better contrast is <= BAND_CONTRAST (0.6).  `better` is the model with the
lower contrast: each model is measured against its own fit to no band, so
the cones' extra parameter (4 against the plane's 3) and their knack for
fitting noise do not favour them.

Axisymmetry index S = 1 - R^2 of the linear regression z = c + a x + b y over
the band grains (those kept by the trimmed plane fit): the fraction of the band's height variation that is NOT
explained by a dependence on the azimuth (a tilted plane z - c = tan(theta)
rho cos(phi - alpha) is all azimuthal dependence, S -> 0; coaxial cones, or
horizontal bands, have no first azimuthal harmonic, S -> 1).  Also given:
one_sidedness = |sum exp(i phi)| / n of the band grains' azimuths (0: spread
around the axis, 1: all on one side).
"""
import math

import numpy as np

KEEP = 0.85
CONE_STARTS = 6
BAND_CONTRAST = 0.6
MAX_CONE_DEG = 75.0
TRIM_PASSES = 4


def fit_plane(p, w=None):
    """plane z = c + a x + b y by least squares in z (see module doc)"""
    w = np.ones(len(p)) if w is None else w
    A = np.column_stack([np.ones(len(p)), p[:, 0], p[:, 1]])
    sw = np.sqrt(w)
    (c0, a, b), *_ = np.linalg.lstsq(A * sw[:, None], p[:, 2] * sw, rcond=None)
    n = np.array([-a, -b, 1.0]) / math.sqrt(1.0 + a * a + b * b)
    c = np.array([0.0, 0.0, c0])
    d = (p - c) @ n
    rms = math.sqrt(np.average(d ** 2, weights=w))
    incl = math.degrees(math.acos(min(1.0, abs(n[2]))))
    azim = math.degrees(math.atan2(n[1], n[0])) if math.hypot(n[0], n[1]) > 1e-12 else 0.0
    return {"normal": [float(v) for v in n], "centre": [float(v) for v in c],
            "inclination_deg": incl, "dip_azimuth_deg": azim, "rms": rms}


def plane_dist(p, pl):
    return (p - np.array(pl["centre"])) @ np.array(pl["normal"])


def cone_dist(p, co):
    rho = np.hypot(p[:, 0], p[:, 1])
    d1 = _cone_dist(rho, p[:, 2], co["z1"], co["t1"])
    d2 = _cone_dist(rho, p[:, 2], co["z2"], co["t2"])
    return np.where(np.abs(d1) <= np.abs(d2), d1, d2)


def trimmed(fit, dist, p, w, res=None):
    """fit all band grains (or start from res), then refit to the KEEP
    fraction nearest to the model (TRIM_PASSES passes; fit(q, w, prev)
    starts from prev)"""
    res = fit(p, w, None) if res is None else res
    keep = np.ones(len(p), dtype=bool)
    for _ in range(TRIM_PASSES):
        d = np.abs(dist(p, res))
        new = d <= np.quantile(d, KEEP)
        if np.array_equal(new, keep):
            break
        keep = new
        res = fit(p[keep], w[keep], res)
    d = dist(p, res)
    res["rms_kept"] = math.sqrt(np.average(d[keep] ** 2, weights=w[keep]))
    res["median_all"] = float(np.median(np.abs(d)))
    return res


def _cone_dist(rho, z, z0, t):
    return (z - z0 - t * rho) / math.sqrt(1.0 + t * t)


def fit_cones(p, w=None, H=None, iters=40, init=None, top=1):
    """pair of coaxial cones (lines in the rho-z half-plane), see module doc;
    init: a previous result to start from (one start instead of the grid);
    the starts are ranked by the median distance of all points; top > 1
    returns the list of the best `top` (distinct) solutions"""
    w = np.ones(len(p)) if w is None else w
    rho = np.hypot(p[:, 0], p[:, 1])
    z = p[:, 2]
    H = float(z.max() - z.min()) if H is None else H
    zmin = float(z.min())
    sols = []
    if init is not None:
        starts = [(init["z1"], init["t1"], init["z2"], init["t2"])]
    else:
        slopes = np.tan(np.radians([-70, -50, -30, 30, 50, 70]))
        starts = [(zmin + f1 * H, t1s, zmin + f2 * H, t2s) for t1s in slopes for t2s in slopes
                  for f1, f2 in ((0.25, 0.75), (0.1, 0.9), (0.5, 0.5))]
    for z1, t1, z2, t2 in starts:
        m_old = None
        for _ in range(iters):
            d1 = _cone_dist(rho, z, z1, t1)
            d2 = _cone_dist(rho, z, z2, t2)
            m = np.abs(d1) <= np.abs(d2)
            if m.sum() < 3 or (~m).sum() < 3:
                break
            if m_old is not None and np.array_equal(m, m_old):
                break
            m_old = m
            # least squares in z per cone (see fit_plane)
            z1, t1 = _line(rho[m], z[m], w[m])
            z2, t2 = _line(rho[~m], z[~m], w[~m])
        d1 = _cone_dist(rho, z, z1, t1)
        d2 = _cone_dist(rho, z, z2, t2)
        m = np.abs(d1) <= np.abs(d2)
        d = np.where(m, d1, d2)
        sols.append({"z1": float(z1), "t1": float(t1), "z2": float(z2), "t2": float(t2),
                     "rms": math.sqrt(np.average(d ** 2, weights=w)),
                     "median": float(np.median(np.abs(d))), "fraction_cone1": float(np.mean(m))})
    sols.sort(key=lambda c: c["median"])
    out = []
    for c in sols:
        if all(abs(c["median"] - o["median"]) > 1e-12 for o in out):
            out.append(_cone_finish(c, rho))
        if len(out) == top:
            break
    return out if top > 1 else out[0]


def _cone_finish(best, rho):
    # order: cone 1 is the one whose wall crossing (rho = max) is lower
    R = float(rho.max())
    if best["z1"] + best["t1"] * R > best["z2"] + best["t2"] * R:
        best["z1"], best["z2"] = best["z2"], best["z1"]
        best["t1"], best["t2"] = best["t2"], best["t1"]
        best["fraction_cone1"] = 1.0 - best["fraction_cone1"]
    for k in ("1", "2"):
        t = best["t" + k]
        best["inclination%s_deg" % k] = math.degrees(math.atan(abs(t)))
        best["apex%s" % k] = "down" if t > 0 else "up"   # apex on the axis below/above the wall line
    return best


def _line(x, y, w):
    """line y = a + b x by weighted least squares in y, |b| <= tan(MAX_CONE_DEG)"""
    if x.size < 2:
        return float(np.average(y, weights=w)) if x.size else 0.0, 0.0
    cx, cy = np.average(x, weights=w), np.average(y, weights=w)
    sxx = np.average((x - cx) ** 2, weights=w)
    b = np.average((x - cx) * (y - cy), weights=w) / sxx if sxx > 0 else 0.0
    bmax = math.tan(math.radians(MAX_CONE_DEG))
    b = max(-bmax, min(bmax, b))
    return float(cy - b * cx), float(b)


def axisymmetry_index(p, w=None):
    """1 - R^2 of z ~ x, y over the band grains (see module doc)"""
    w = np.ones(len(p)) if w is None else w
    A = np.column_stack([np.ones(len(p)), p[:, 0], p[:, 1]])
    sw = np.sqrt(w)
    sol, *_ = np.linalg.lstsq(A * sw[:, None], p[:, 2] * sw, rcond=None)
    res = p[:, 2] - A @ sol
    zc = np.average(p[:, 2], weights=w)
    sst = np.average((p[:, 2] - zc) ** 2, weights=w)
    if sst <= 0:
        return 1.0
    return float(np.average(res ** 2, weights=w) / sst)


def band_grains(x, y, z, erot, frac):
    e = np.asarray(erot)
    n = max(10, int(frac * e.size))
    sel = np.argsort(-e)[:n]
    return sel, np.column_stack([np.asarray(x)[sel], np.asarray(y)[sel], np.asarray(z)[sel]])


def _fit_both(p, w, H):
    pl = trimmed(lambda q, ww, prev: fit_plane(q, ww), plane_dist, p, w)
    # cones: the trimming from each of the best CONE_STARTS solutions of the grid
    cf = lambda q, ww, prev: fit_cones(q, ww, H, init=prev)  # noqa: E731
    cands = [trimmed(cf, cone_dist, p, w, c) for c in fit_cones(p, w, H, top=CONE_STARTS)]
    co = min(cands, key=lambda c: c["median_all"])
    return pl, co


def morphology(x, y, z, radius, erot, frac=0.15, H=None, seed=12345):
    """all morphology numbers of one configuration (dict, JSON-ready)"""
    x, y, z = np.asarray(x), np.asarray(y), np.asarray(z)
    sel, p = band_grains(x, y, z, erot, frac)
    w = np.ones(len(p))
    dmean = 2.0 * float(np.mean(radius))
    pl, co = _fit_both(p, w, H)
    dpl = np.abs(plane_dist(p, pl))
    keep = dpl <= np.quantile(dpl, KEEP)
    # the same fits to as many points spread uniformly over the sample
    # (cylinder of the grains' largest rho, their z range): the no-band baseline
    rng = np.random.default_rng(seed)
    n = len(p)
    rq = float(np.hypot(x, y).max()) * np.sqrt(rng.random(n))
    ph = 2 * math.pi * rng.random(n)
    q = np.column_stack([rq * np.cos(ph), rq * np.sin(ph), z.min() + (z.max() - z.min()) * rng.random(n)])
    npl, nco = _fit_both(q, w, H)
    phi = np.arctan2(p[:, 1], p[:, 0])
    ratio = pl["median_all"] / co["median_all"] if co["median_all"] > 0 else float("inf")
    cpl = pl["median_all"] / npl["median_all"]
    cco = co["median_all"] / nco["median_all"]
    return {"n_band": int(len(p)), "frac": frac, "mean_diameter": dmean,
            "plane": pl, "cones": co,
            "plane_thickness_d": 4.0 * pl["median_all"] / dmean,
            "cones_thickness_d": 4.0 * co["median_all"] / dmean,
            "plane_over_cones": ratio,
            "better": "cones" if cco < cpl else "plane",
            "contrast_plane": cpl, "contrast_cones": cco,
            "band_found": bool(min(cpl, cco) <= BAND_CONTRAST),
            "axisymmetry_index": axisymmetry_index(p[keep], w[keep]),
            "one_sidedness": float(abs(np.mean(np.exp(1j * phi))))}
