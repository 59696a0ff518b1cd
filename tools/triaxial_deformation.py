#!/usr/bin/env python3
"""Shear-band detection from the local deformation tensor (triaxial runs).

    /usr/bin/python3 tools/triaxial_deformation.py DUMP0 DUMP1 [DUMP0 DUMP1 ...]
        [--frac 0.15] [--cutoff 1.5] [--min-neighbours 4] [--max-cond 100]
        [--H H] [--out JSON] [--png PNG] [--png-pair K] [--grains TXT]

The paper's second detector (Fazekas et al., the paragraph before
"SIMULATION RESULTS"): the shear intensity around every grain from the local
deformation tensor, the 3-d form of the 2-d method of Daudon et al. (1997),
beside the rotational detector of tools/triaxial_morphology.py.  Needs numpy
only (tools/triaxial_analysis.py, for read_dump and read_vars, and matplotlib
are imported only by the CLI and the plot), so the unit test
(unittest/triaxial/test_deformation.py) imports it directly.

Input: two grain dumps of the same grains at two strains (in.run's
`write_dump grains custom ... id type x y z radius c_erot omegax omegay
omegaz modify sort id`, dump.run_X.NNN); grains are matched by id (those in
both dumps).  Given several pairs, each is one increment.

Neighbours: the grains j whose centre lies within the cutoff (--cutoff, in
mean diameters d, default 1.5) of grain i's centre in the FIRST dump, found
with a cell list (cells of the cutoff's size, numpy only).  The radial
distribution function of the prepared packings has its first minimum at
1.3 - 1.4 d and is still low (g about 0.75) at 1.5 d, so the default takes the
first coordination shell (about 14 neighbours inside the sample, fewer at the
membrane and the platens) and the neighbour sets hardly change with the
cutoff; a larger one would smear the band (a few d thick) over more grains.

Local deformation (Falk & Langer 1998): with d0_ij, d1_ij the vectors from i
to its neighbours in the first and second dump, X = sum_j d0 d0^T and
Y = sum_j d1 d0^T, the best affine map is F = Y X^-1 (least squares of
sum_j |d1 - F d0|^2).  Grains with fewer than --min-neighbours (4: 12
equations for the 9 entries of F) neighbours, or with cond(X) =
lambda_max / lambda_min of the symmetric X above --max-cond (100: neighbours
nearly coplanar, F not determined across their plane), are flagged (valid
false) and left out of everything below.

Strain: Green-Lagrange E = (F^T F - I) / 2, which is exactly 0 for any rigid
rotation (the small-strain (F + F^T)/2 - I of a rotation by the angle a is
of order a^2/2, not 0, and the rotation of a band grain's neighbourhood over
a few percent of strain is not small).  Shear intensity: the von Mises
equivalent shear strain

    eta = sqrt(tr(dev(E)^2) / 2),  dev(E) = E - tr(E) I / 3,

i.e. sqrt(E_xy^2 + E_xz^2 + E_yz^2 + ((E_xx - E_yy)^2 + (E_yy - E_zz)^2 +
(E_xx - E_zz)^2) / 6) (Shimizu, Ogata & Li 2007; OVITO's atomic shear
strain); for a simple shear of amount gamma, eta = gamma/2 sqrt(1 + gamma^2/3).
Also given: the volumetric strain det F - 1, and the non-affine residual
D2min = sum_j |d1 - F d0|^2 / (n_i d^2), the mean squared non-affine
displacement per neighbour in squared mean diameters.

Band grains: the fraction `frac` of the valid grains with the highest shear
intensity, fitted by triaxial_morphology.morphology exactly as the
rotational detector: morphology() uses its per-grain score (erot) for the
ranking only (band_grains: argsort), so the shear intensity is passed in its
place; all positions are those of the SECOND dump (the rotational energy is
that of the second dump, so both sets are placed at the same configuration).
The rotational detector is run on the same valid grains (same N, same number
of band grains n = max(10, int(frac N))), so the two sets compare directly.

Agreement (per pair):
  overlap            |band_def & band_rot| / n; chance level n / N (= frac
                     up to rounding), with its hypergeometric sd and the
                     lift overlap / chance
  spearman           rank correlation (ties averaged) over the valid grains
                     of erot (second dump) and eta; also erot vs D2min, eta
                     vs D2min and erot of the FIRST dump vs eta
  inclinations       each detector's plane inclination, dip azimuth, better
                     model, cone inclinations; plane_incl_diff_deg (def minus
                     rot) and normal_angle_deg (the angle between the planes'
                     normals, 0 - 90 degrees, azimuth included)
  centre distance    cross_median_d: the median perpendicular distance of the
                     deformation set to the rotational plane (def_to_rot) and
                     of the rotational set to the deformation plane
                     (rot_to_def), in d; own_median_d: each set to its own
                     plane (median_all / d), the value the cross distance
                     takes when the two bands coincide
  eta_top_over_median mean eta of the deformation band grains / median eta of
                     all valid grains (another contrast: about 1.5 for a
                     uniform strain plus position noise)
Given several pairs, where pair k + 1 starts at the dump where pair k ends
(successive increments), "successive" holds each detector's agreement with
itself one step on, the scale for the agreement between the two: the overlap
of the deformation band sets of increments k and k + 1 (overlap_def) and of
the rotational band sets of their second dumps (overlap_rot), by grain id,
with the chance level n / N.

H (the sample height for the cone fit's starts): --H, else H0 (1 - NNN/1000)
from prep.vars beside the second dump, else the grains' z range.

Output: a few lines per pair on stdout; --out: JSON {method, pairs (the
numbers above, the two detectors' summaries and their full morphology dicts
as morphology_deformation / morphology_rotation), successive}; --png: plot()
of pair --png-pair; --grains: the per-grain table of that pair (id, position
in the second dump, radius, erot, shear, d2min, volumetric, n, valid,
band_def, band_rot).  Cost: the neighbour search and the fits of F take
about half a second for 30000 grains; the morphology fits (108 cone starts,
twice per detector) take the rest.
"""
import argparse
import itertools
import json
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import triaxial_morphology as tm  # noqa: E402

CUTOFF = 1.5          # neighbour cutoff, mean diameters
MIN_NEIGHBOURS = 4
MAX_COND = 100.0
FRAC = 0.15


def neighbour_pairs(p, rc):
    """all ordered pairs (i, j), i != j, with |p_j - p_i| < rc (cell list of
    cubic cells of side rc; occupied cells only, so outliers cost nothing);
    returns I, J sorted by I"""
    p = np.asarray(p, dtype=float)
    n = len(p)
    c = np.floor((p - p.min(0)) / rc).astype(np.int64)
    nc = c.max(0) + 3                      # +3: the offsets -1, +1 stay in range
    c += 1
    key = (c[:, 0] * nc[1] + c[:, 1]) * nc[2] + c[:, 2]
    order = np.argsort(key, kind="stable")
    cells, start, count = np.unique(key[order], return_index=True, return_counts=True)
    m = int(count.max())
    # table[k, s]: the s-th grain of occupied cell k, -1 past its count
    table = np.full((len(cells) + 1, m), -1, dtype=np.int64)   # last row: empty cell
    ck = np.repeat(np.arange(len(cells)), count)
    table[ck, np.arange(n) - start[ck]] = order
    I, J = [], []
    for off in itertools.product((-1, 0, 1), repeat=3):
        k2 = ((c[:, 0] + off[0]) * nc[1] + c[:, 1] + off[1]) * nc[2] + c[:, 2] + off[2]
        pos = np.searchsorted(cells, k2)
        pos[pos == len(cells)] = len(cells) - 1
        pos = np.where(cells[pos] == k2, pos, len(cells))
        jj = table[pos].ravel()
        ii = np.repeat(np.arange(n), m)
        ok = (jj >= 0) & (jj != ii)
        ii, jj = ii[ok], jj[ok]
        close = ((p[jj] - p[ii]) ** 2).sum(1) < rc * rc
        I.append(ii[close])
        J.append(jj[close])
    I, J = np.concatenate(I), np.concatenate(J)
    o = np.lexsort((J, I))
    return I[o], J[o]


def green_lagrange(F):
    """E = (F^T F - I) / 2 for an (N, 3, 3) stack"""
    return 0.5 * (np.einsum("nki,nkj->nij", F, F) - np.eye(3))


def shear_intensity(E):
    """von Mises equivalent shear strain sqrt(tr(dev(E)^2) / 2)"""
    dev = E - np.trace(E, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3.0
    return np.sqrt(0.5 * np.einsum("nij,nji->n", dev, dev))


def local_deformation(p0, p1, rc, dmean, min_neighbours=MIN_NEIGHBOURS, max_cond=MAX_COND):
    """per-grain best affine map of the neighbourhood (see module doc):
    dict of F, E (Green-Lagrange), shear (eta), volumetric (det F - 1),
    d2min (per neighbour, in dmean^2), n (neighbours), cond (of X), valid;
    the invalid grains have F = I and NaN strains"""
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    N = len(p0)
    I, J = neighbour_pairs(p0, rc)
    d0 = (p0[J] - p0[I]) / dmean           # in mean diameters: X of order n
    d1 = (p1[J] - p1[I]) / dmean
    nn = np.bincount(I, minlength=N)
    X = np.empty((N, 3, 3))
    Y = np.empty((N, 3, 3))
    for a in range(3):
        for b in range(3):
            X[:, a, b] = np.bincount(I, d0[:, a] * d0[:, b], minlength=N)
            Y[:, a, b] = np.bincount(I, d1[:, a] * d0[:, b], minlength=N)
    lam = np.linalg.eigvalsh(X)
    with np.errstate(divide="ignore", invalid="ignore"):
        cond = np.where(lam[:, 0] > 0, lam[:, 2] / lam[:, 0], np.inf)
    valid = (nn >= min_neighbours) & (cond <= max_cond)
    F = np.tile(np.eye(3), (N, 1, 1))
    # F = Y X^-1, i.e. F^T = X^-1 Y^T (X symmetric)
    F[valid] = np.transpose(np.linalg.solve(X[valid], np.transpose(Y[valid], (0, 2, 1))), (0, 2, 1))
    res = d1 - np.einsum("nij,nj->ni", F[I], d0)
    with np.errstate(divide="ignore", invalid="ignore"):
        d2min = np.bincount(I, (res ** 2).sum(1), minlength=N) / nn
    E = green_lagrange(F)
    eta = shear_intensity(E)
    vol = np.linalg.det(F) - 1.0
    for a in (E, eta, vol, d2min):
        a[~valid] = np.nan
    return {"F": F, "E": E, "shear": eta, "volumetric": vol, "d2min": d2min,
            "n": nn, "cond": cond, "valid": valid, "n_pairs": int(len(I))}


def ranks(a):
    """ranks 0 .. N-1, ties averaged"""
    a = np.asarray(a)
    r = np.empty(len(a))
    r[np.argsort(a, kind="mergesort")] = np.arange(len(a))
    _, inv, cnt = np.unique(a, return_inverse=True, return_counts=True)
    return (np.bincount(inv, r) / cnt)[inv]


def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ra -= ra.mean()
    rb -= rb.mean()
    den = math.sqrt(float((ra ** 2).sum() * (rb ** 2).sum()))
    return float((ra * rb).sum() / den) if den > 0 else 0.0


def _match(d0, d1):
    """indices into d0 and d1 of the ids in both"""
    _, i0, i1 = np.intersect1d(d0["id"].astype(np.int64), d1["id"].astype(np.int64),
                               assume_unique=True, return_indices=True)
    return i0, i1


def _xyz(d, i):
    return np.column_stack([d["x"][i], d["y"][i], d["z"][i]])


def _plane_summary(m):
    pl = m["plane"]
    out = {"plane_inclination_deg": pl["inclination_deg"], "plane_dip_azimuth_deg": pl["dip_azimuth_deg"],
           "better": m["better"], "band_found": m["band_found"],
           "contrast_plane": m["contrast_plane"], "contrast_cones": m["contrast_cones"],
           "plane_thickness_d": m["plane_thickness_d"],
           "cones_inclination_deg": [m["cones"]["inclination1_deg"], m["cones"]["inclination2_deg"]]}
    out["better_inclination_deg"] = (out["plane_inclination_deg"] if m["better"] == "plane"
                                     else out["cones_inclination_deg"])
    return out


def compare(d0, d1, frac=FRAC, cutoff=CUTOFF, H=None, seed=12345,
            min_neighbours=MIN_NEIGHBOURS, max_cond=MAX_COND):
    """both detectors on one increment d0 -> d1 (read_dump dicts); returns
    (summary dict, JSON-ready; per-grain dict of arrays over the matched grains)"""
    i0, i1 = _match(d0, d1)
    p0, p1 = _xyz(d0, i0), _xyz(d1, i1)
    rad = d1["radius"][i1]
    dmean = 2.0 * float(np.mean(rad))
    loc = local_deformation(p0, p1, cutoff * dmean, dmean, min_neighbours, max_cond)
    v = loc["valid"]
    x, y, z = p1[v, 0], p1[v, 1], p1[v, 2]
    eta, erot, d2 = loc["shear"][v], d1["c_erot"][i1][v], loc["d2min"][v]
    mdef = tm.morphology(x, y, z, rad[v], eta, frac, H, seed)
    mrot = tm.morphology(x, y, z, rad[v], erot, frac, H, seed)
    sdef, pdef = tm.band_grains(x, y, z, eta, frac)
    srot, prot = tm.band_grains(x, y, z, erot, frac)
    N, n = int(v.sum()), len(sdef)
    shared = len(np.intersect1d(sdef, srot))
    chance = n / N
    # hypergeometric sd of the shared count of two random n-sets out of N
    sd = math.sqrt(n * chance * (1 - chance) * (N - n) / (N - 1)) / n if N > 1 else 0.0
    na, nb = np.array(mdef["plane"]["normal"]), np.array(mrot["plane"]["normal"])
    sdf, srt = _plane_summary(mdef), _plane_summary(mrot)
    summary = {
        "n_grains": int(len(i0)), "n_valid": N, "n_flagged": int(len(i0) - N), "n_band": n,
        "frac": frac, "cutoff_d": cutoff, "mean_diameter": dmean,
        "neighbours_median": float(np.median(loc["n"])), "neighbour_pairs": loc["n_pairs"],
        "shear_median": float(np.median(eta)), "shear_p90": float(np.percentile(eta, 90)),
        "shear_max": float(eta.max()), "d2min_median": float(np.median(d2)),
        "volumetric_mean": float(np.mean(loc["volumetric"][v])),
        "eta_top_over_median": float(np.mean(eta[sdef]) / np.median(eta)) if np.median(eta) > 0 else None,
        "overlap": shared / n, "overlap_chance": chance, "overlap_chance_sd": sd,
        "overlap_lift": shared / n / chance,
        "spearman_erot_shear": spearman(erot, eta), "spearman_erot_d2min": spearman(erot, d2),
        "spearman_erot0_shear": spearman(d0["c_erot"][i0][v], eta),
        "spearman_shear_d2min": spearman(eta, d2),
        "deformation": sdf, "rotation": srt,
        "plane_incl_diff_deg": sdf["plane_inclination_deg"] - srt["plane_inclination_deg"],
        "normal_angle_deg": math.degrees(math.acos(min(1.0, abs(float(na @ nb))))),
        "cross_median_d": {"def_to_rot": float(np.median(np.abs(tm.plane_dist(pdef, mrot["plane"])))) / dmean,
                           "rot_to_def": float(np.median(np.abs(tm.plane_dist(prot, mdef["plane"])))) / dmean},
        "own_median_d": {"def": mdef["plane"]["median_all"] / dmean, "rot": mrot["plane"]["median_all"] / dmean},
        "morphology_deformation": mdef, "morphology_rotation": mrot,
    }
    band_def = np.zeros(len(i0), dtype=bool)
    band_rot = np.zeros(len(i0), dtype=bool)
    band_def[np.flatnonzero(v)[sdef]] = True
    band_rot[np.flatnonzero(v)[srot]] = True
    grains = {"id": d1["id"][i1], "x": p1[:, 0], "y": p1[:, 1], "z": p1[:, 2], "radius": rad,
              "erot": d1["c_erot"][i1], "shear": loc["shear"], "d2min": loc["d2min"],
              "volumetric": loc["volumetric"], "n": loc["n"], "valid": v,
              "band_def": band_def, "band_rot": band_rot}
    return summary, grains


def text_summary(s, label=""):
    d, r = s["deformation"], s["rotation"]
    return "\n".join([
        "%s: %d grains (%d flagged), %d band grains each (frac %.2f), neighbours median %.0f"
        % (label, s["n_grains"], s["n_flagged"], s["n_band"], s["frac"], s["neighbours_median"]),
        "  shear intensity median %.4f, p90 %.4f; top/median %.2f; D2min median %.2e d^2"
        % (s["shear_median"], s["shear_p90"], s["eta_top_over_median"] or float("nan"), s["d2min_median"]),
        "  overlap %.3f (chance %.3f +- %.3f, lift %.2f); Spearman erot-eta %.3f, erot-D2min %.3f,"
        " erot(first dump)-eta %.3f"
        % (s["overlap"], s["overlap_chance"], s["overlap_chance_sd"], s["overlap_lift"],
           s["spearman_erot_shear"], s["spearman_erot_d2min"], s["spearman_erot0_shear"]),
        "  plane deformation %.1f deg (az %.0f, contrast %.2f, %s, better %s) / rotation %.1f deg"
        " (az %.0f, contrast %.2f, %s, better %s); diff %.1f, normals %.1f deg"
        % (d["plane_inclination_deg"], d["plane_dip_azimuth_deg"], d["contrast_plane"],
           "band" if d["band_found"] else "no band", d["better"],
           r["plane_inclination_deg"], r["plane_dip_azimuth_deg"], r["contrast_plane"],
           "band" if r["band_found"] else "no band", r["better"],
           s["plane_incl_diff_deg"], s["normal_angle_deg"]),
        "  median distance to the other plane: def->rot %.2f d, rot->def %.2f d (own %.2f / %.2f d)"
        % (s["cross_median_d"]["def_to_rot"], s["cross_median_d"]["rot_to_def"],
           s["own_median_d"]["def"], s["own_median_d"]["rot"])])


def _strain_of(path):
    m = re.search(r"\.(\d{3})$", path)
    return int(m.group(1)) / 1000.0 if m else None


def height_of(path):
    """H0 (1 - NNN/1000) from prep.vars beside dump path, None without"""
    import triaxial_analysis as ta
    S = _strain_of(path)
    pv = ta.read_vars(os.path.join(os.path.dirname(os.path.abspath(path)), "prep.vars"))
    return pv["H0"] * (1.0 - S) if S is not None and "H0" in pv else None


def _trace(ax, pl, azim, u, **kw):
    """the plane's trace in the vertical plane of azimuth azim through the axis"""
    n, c = np.array(pl["normal"]), pl["centre"][2]
    a = math.radians(azim)
    k = -(n[0] * math.cos(a) + n[1] * math.sin(a)) / n[2]
    uu = np.array([u.min(), u.max()])
    ax.plot(uu, c + k * uu, **kw)


def plot(s, g, path, title):
    """three panels in the vertical plane through the axis along the
    deformation plane's dip: the section (grains within half a mean diameter
    of it, drawn as their cuts) coloured by shear intensity, the same by
    rotational energy (both linear, 0 to the section's 99th percentile), and
    all band grains projected on it (deformation only, rotation only, both),
    with both fitted planes' traces"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    md, mr = s["morphology_deformation"], s["morphology_rotation"]
    az = md["plane"]["dip_azimuth_deg"]
    a = math.radians(az)
    u = g["x"] * math.cos(a) + g["y"] * math.sin(a)
    w = -g["x"] * math.sin(a) + g["y"] * math.cos(a)
    sec = (np.abs(w) < 0.5 * s["mean_diameter"]) & g["valid"]
    W = u.max() - u.min()
    Hh = g["z"].max() - g["z"].min()
    fig, axs = plt.subplots(1, 3, figsize=(10.5, min(9.0, 1.4 + 2.5 * Hh / W)))
    for ax, key, cmap, lab in ((axs[0], "shear", "Blues", "shear intensity eta"),
                               (axs[1], "erot", "Reds", "rotational energy (J)")):
        r = np.sqrt(np.maximum(g["radius"][sec] ** 2 - w[sec] ** 2, 0))
        pc = PatchCollection([Circle((uu, zz), rr) for uu, zz, rr in zip(u[sec], g["z"][sec], r)],
                             cmap=cmap, edgecolor="0.55", linewidths=0.2)
        e = g[key][sec]
        hi = float(np.percentile(e, 99)) if e.size else 1.0
        pc.set_array(e)
        pc.set_clim(0.0, hi if hi > 0 else 1.0)
        ax.add_collection(pc)
        cb = fig.colorbar(pc, ax=ax, shrink=0.6, extend="max")
        cb.set_label(lab + ", linear,\n0 to the section's 99th percentile", fontsize=7)
    bd, br = g["band_def"], g["band_rot"]
    for m, col, lab in ((bd & ~br, "tab:blue", "deformation only"), (br & ~bd, "tab:red", "rotation only"),
                        (bd & br, "tab:purple", "both")):
        axs[2].scatter(u[m], g["z"][m], s=4, c=col, label="%s (%d)" % (lab, m.sum()))
    axs[2].legend(fontsize=7, loc="lower left", markerscale=2)
    for ax in axs:
        _trace(ax, md["plane"], az, u, color="tab:blue", lw=1.2, ls="-")
        _trace(ax, mr["plane"], az, u, color="tab:red", lw=1.2, ls="--")
        ax.set_xlim(u.min() - 1e-3, u.max() + 1e-3)
        ax.set_ylim(g["z"].min() - 1e-3, g["z"].max() + 1e-3)
        ax.set_aspect("equal")
        ax.set_xlabel("horizontal, azimuth %.0f deg (m)" % az, fontsize=8)
    axs[0].set_ylabel("z (m)")
    axs[0].set_title("section (1 d slab): shear intensity\nplane: deformation (solid)", fontsize=8)
    axs[1].set_title("section: rotational energy\nplane: rotation (dashed)", fontsize=8)
    axs[2].set_title("band grains (top %.0f %%), all, projected\noverlap %.2f (chance %.2f)"
                     % (100 * s["frac"], s["overlap"], s["overlap_chance"]), fontsize=8)
    fig.suptitle("%s\nplanes: deformation %.1f deg, rotation %.1f deg; Spearman(erot, eta) %.2f"
                 % (title, s["deformation"]["plane_inclination_deg"],
                    s["rotation"]["plane_inclination_deg"], s["spearman_erot_shear"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _json_ready(o):
    if isinstance(o, dict):
        return {k: _json_ready(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_json_ready(v) for v in o]
    if isinstance(o, (np.floating, np.integer, np.bool_)):
        return o.item()
    return o


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dumps", nargs="+", help="DUMP0 DUMP1 [DUMP0 DUMP1 ...]: increments")
    ap.add_argument("--frac", type=float, default=FRAC, help="band fraction (0.15)")
    ap.add_argument("--cutoff", type=float, default=CUTOFF, help="neighbour cutoff in mean diameters (1.5)")
    ap.add_argument("--min-neighbours", type=int, default=MIN_NEIGHBOURS)
    ap.add_argument("--max-cond", type=float, default=MAX_COND)
    ap.add_argument("--H", type=float, default=None, help="sample height (default: from prep.vars)")
    ap.add_argument("--out", help="JSON output")
    ap.add_argument("--png", help="plot of one pair (see --png-pair)")
    ap.add_argument("--png-pair", type=int, default=-1, help="index of the pair to plot (default the last)")
    ap.add_argument("--grains", help="per-grain table of the pair --png-pair")
    a = ap.parse_args(argv)
    if len(a.dumps) % 2:
        ap.error("the dumps come in pairs: DUMP0 DUMP1 [DUMP0 DUMP1 ...]")
    import time
    import triaxial_analysis as ta
    pairs = list(zip(a.dumps[0::2], a.dumps[1::2]))
    k_plot = a.png_pair % len(pairs)
    out = {"method": {"frac": a.frac, "cutoff_d": a.cutoff, "min_neighbours": a.min_neighbours,
                      "max_cond": a.max_cond, "strain": "Green-Lagrange (F^T F - I)/2",
                      "shear_intensity": "sqrt(tr(dev(E)^2)/2)",
                      "d2min": "sum_j |d1 - F d0|^2 / (n d^2)",
                      "positions": "second dump"},
           "pairs": [], "successive": []}
    bands = []
    for k, (f0, f1) in enumerate(pairs):
        t0 = time.time()
        d0, d1 = ta.read_dump(f0), ta.read_dump(f1)
        H = a.H if a.H is not None else height_of(f1)
        s, g = compare(d0, d1, a.frac, a.cutoff, H, min_neighbours=a.min_neighbours, max_cond=a.max_cond)
        s.update({"dump0": os.path.basename(f0), "dump1": os.path.basename(f1),
                  "strain0": _strain_of(f0), "strain1": _strain_of(f1), "H": H})
        label = "%s -> %s" % (os.path.basename(f0), os.path.basename(f1))
        print(text_summary(s, label) + "\n  (%.1f s)" % (time.time() - t0))
        out["pairs"].append(s)
        bands.append((f0, f1, set(g["id"][g["band_def"]].tolist()), set(g["id"][g["band_rot"]].tolist()),
                      s["n_band"] / s["n_valid"]))
        if k == k_plot and a.png:
            plot(s, g, a.png, label)
        if k == k_plot and a.grains:
            cols = ["id", "x", "y", "z", "radius", "erot", "shear", "d2min", "volumetric", "n",
                    "valid", "band_def", "band_rot"]
            np.savetxt(a.grains, np.column_stack([g[c].astype(float) for c in cols]),
                       header=" ".join(cols), fmt="%.8g")
    for k in range(len(bands) - 1):
        (_, e0, bd0, br0, c0), (s1, _, bd1, br1, c1) = bands[k], bands[k + 1]
        if os.path.abspath(e0) == os.path.abspath(s1):
            out["successive"].append({"pairs": [k, k + 1], "overlap_def": len(bd0 & bd1) / len(bd0),
                                      "overlap_rot": len(br0 & br1) / len(br0), "chance": 0.5 * (c0 + c1)})
            print("successive %d, %d: deformation sets overlap %.3f, rotational sets %.3f (chance %.3f)"
                  % (k, k + 1, out["successive"][-1]["overlap_def"], out["successive"][-1]["overlap_rot"],
                     out["successive"][-1]["chance"]))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(_json_ready(out), f, indent=1)
    return out


if __name__ == "__main__":
    main()
