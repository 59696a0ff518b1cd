#!/usr/bin/env python3
"""Analysis of the triaxial runs of examples/triaxial (Fazekas et al.).

    /usr/bin/python3 tools/triaxial_analysis.py OUTDIR [--strain 0.10,0.25]
        [--strain S ...] [--log] [--frac 0.15] [--azimuth DEG]
        [--inset-max R] [--sigma-c PA] [--ks N_PER_M] [--rm M]

Reads from OUTDIR: curve.run_X.dat (X = a, b, c, d; fix ave/time of in.run,
columns as in in.curve: step, strain, sigma (Pa), sigma/sigma0, volumetric
strain, tilt x, tilt y, platen contacts, grains outside, largest node axis
distance, rotational energy, force on the upper ring, enclosed volume V,
sigma/(F0/A); '#' lines, also repeated headers in the middle, are skipped;
of the lines of one step, written again after a restart, the last is kept;
older files without the last column work, ratioF is then absent), the
per-grain dumps dump.run_X.NNN (strain NNN/1000; id type x y z radius c_erot
omegax omegay omegaz) and prep.vars ("variable NAME equal VALUE": H0, V0,
sigma0, f0, f0mem, F0, ...).  Writes into OUTDIR:

  stress.png        sigma/sigma0 vs axial strain, all runs; inset: the first
                    1 % of strain (y range from the data there, dotted line
                    at sigma/sigma0 = 1)
  stress_F0.png     the same curves as sigma/(F0/A) (F0 the preparation's
                    axial load, A = pi Rm^2), same inset (no line); only when
                    some curve has the ratioF column
  volumetric.png    volumetric strain (> 0: compaction) vs axial strain
  tilt.png          tilt angles of the upper platen about x and y (degrees)
  section_X_SSS.png for every strain S of --strain (SSS = 1000 S, 3 digits,
                    e.g. section_c_100.png) and every run with
                    dump.run_X.SSS: the grains within half a mean diameter of
                    the vertical plane through the axis along the fitted
                    band plane's dip (or --azimuth degrees), drawn as their
                    cuts, coloured by rotational energy: linear by default,
                    from 0 to the 99th percentile of the grains in the
                    section, clipped above; --log: log10 of it, from the 5th
                    percentile of all grains to the section's largest value
  band_X_SSS.png    the band grains (top --frac by rotational energy) with the
                    fitted plane (section along its dip) and cones (rho-z)
  analysis.json     (also printed to stdout):
    prep            prep.vars
    runs[X]         strain_reached; peak_ratio, peak_strain (the largest
                    sigma/sigma0 from PEAK_FROM = 0.5 % strain on);
                    peak_ratioF (the largest sigma/(F0/A) from 0.5 % on;
                    null without that column); tilt_max_deg, tilt_final_deg
                    [about x, about y], grains_outside_max; ratio_at_S,
                    epsv_at_S (interpolated, S = 0.01 0.02 0.05 0.10 0.15
                    0.20 0.25, where the curve reaches S - 0.001);
                    epsv_inner_at_S (the same of the volume inside the
                    membrane's inner side, epsv_inner(); with prep.vars);
                    start_ratio (sigma/sigma0 of the curve's first point,
                    the average over the first nfine steps of the run,
                    strain about 0); points_below_0.005
                    (number of curve points with strain < 0.005);
                    last1pct_ratio, last1pct_ratio_sd (mean and standard
                    deviation (ddof 0) of sigma/sigma0 over the points with
                    strain >= strain_reached - 0.01); windows, windows_sd,
                    windows_n ({"0.01": ..., ...}: mean, standard deviation
                    (ddof 0, a noise estimate) and number of the points with
                    strain in [s - 0.005, s + 0.005], s = 0.01 ... 0.25 step
                    0.01, for every s the curve reaches to within 0.001;
                    the last window may thus be one-sided);
                    mohr_coulomb (below);
                    at["S"] per section strain S ("0.10", two decimals, three
                    where needed) with a dump: morphology (the dict of
                    tools/triaxial_morphology.py), band_inclination_deg (the
                    fitted plane's angle from the horizontal), band_minus_mc_deg
                    and band_minus_mc_eff_deg (that minus the Mohr-Coulomb
                    inclinations below), tilt_azimuth_deg and tilt_vs_band_deg
                    (below), section {file, scale, clim [lo, hi], azimuth_deg,
                    n_grains}, band_plot; and, for compatibility, morphology,
                    tilt_azimuth_deg, tilt_vs_band_deg of the FIRST --strain
                    given directly in runs[X] (when its dump exists)
    pairs[XY]       for each pair of runs the largest and mean relative
                    difference of sigma/sigma0 (smoothed over 0.5 %) from
                    0.5 % up to 15 % strain (or the strain both reached)

Mohr-Coulomb (runs[X]["mohr_coulomb"]): sigma1 = the axial stress sigma
(Pa) at the peak of sigma/sigma0, sigma3 = sigma_c (--sigma-c, default the
sigma_c of potentials/fazekas2005.params, else 500 Pa); phi_peak_deg =
asin((sigma1 - sigma3)/(sigma1 + sigma3)), inclination_mc_deg = 45 + phi/2,
the angle between the Mohr-Coulomb failure plane and the horizontal (sigma1
is vertical); the same with sigma3_eff = sigma_c + sqrt(3) ks / Rm, the
membrane's hoop term (ks: --ks, default the params file's ks, else 0.5 N/m;
Rm: --rm, default 10.5e-3 s + 0.5e-3 m, the membrane node radius, with the
scale s = H0/0.046 rounded to the nearest of 0.25, 0.5, 1; null without H0):
phi_peak_eff_deg, inclination_mc_eff_deg.  Also stored: sigma1, ks, Rm,
scale, band_inclination_deg {"S": ...}.  The band's measured inclination
(morphology "plane" -> "inclination_deg") is acos|n_z| of the fitted plane's
unit normal, i.e. already the angle between the band plane and the
horizontal (0: horizontal band), the same convention as 45 + phi/2; it is
used unconverted.

Band morphology (per dump): tools/triaxial_morphology.py (one plane vs a
pair of coaxial cones fitted to the top `--frac` (15 %) of the grains by
rotational energy; inclination, thickness in mean diameters, band contrast
against uniformly spread points, axisymmetry index; its docstring defines
every number), with H = H0 (1 - S).  For a platen tilted by more than 0.5
degrees at S: tilt_azimuth_deg, the azimuth of its normal (u_x ~ tan(ty),
u_y ~ -tan(tx)), and tilt_vs_band_deg, its angle to the band plane's dip
azimuth as axes (0-90 degrees).
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import triaxial_morphology as tm  # noqa: E402

PEAK_FROM = 0.005   # strain from which the peak ratio is searched
WINDOW = 0.005      # half width of the window means
COLS = ["step", "strain", "sigma", "ratio", "epsv", "tx", "ty", "ncont", "nout", "rmaxn",
        "erot", "fring", "V", "ratioF", "tqx", "tqy", "rtqx", "rtqy"]
LABEL = {"a": "(a) $u_0$, tilt free", "b": "(b) $u_0$, tilt frozen",
         "c": "(c) $2u_0$, tilt free", "d": "(d) $2u_0$, tilt frozen"}
PARAMS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "potentials",
                      "fazekas2005.params")
SCALES = (0.25, 0.5, 1.0)
H_PAPER = 0.046


def read_variables(path, style):
    """the numeric 'variable NAME <style> VALUE' lines of a LAMMPS input"""
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        lines = f.readlines()
    for line in lines:
        m = re.match(r"\s*variable\s+(\S+)\s+" + style + r"\s+(\S+)", line)
        if m:
            try:
                out[m.group(1)] = float(m.group(2))
            except ValueError:
                pass
    return out


def read_vars(path):
    """prep.vars: the 'variable NAME equal VALUE' lines in.prepare writes"""
    return read_variables(path, "equal")


def read_params(path=PARAMS):
    """the numeric 'variable NAME index VALUE' lines of the parameter file"""
    return read_variables(path, "index")


def read_curve(path):
    rows = []
    with open(path) as f:
        lines = f.readlines()
    for line in lines:
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(v) for v in line.split()])
    if not rows:
        return None
    a = np.array(rows)
    # restarts append: keep the last line of every step
    _, idx = np.unique(a[:, 0][::-1], return_index=True)
    a = a[::-1][idx]
    return {k: a[:, i] for i, k in enumerate(COLS[: a.shape[1]])}


def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    names = lines[i].split()[2:]
    data = np.array([[float(v) for v in l.split()] for l in lines[i + 1:] if l.strip()])
    return {n: data[:, j] for j, n in enumerate(names)}


def morphology(dump, H, frac):
    return tm.morphology(dump["x"], dump["y"], dump["z"], dump["radius"], dump["c_erot"], frac, H)


def rotate(dump, azim_deg):
    """coordinates in the vertical plane of azimuth azim (u) and across it (v)"""
    a = math.radians(azim_deg)
    u = dump["x"] * math.cos(a) + dump["y"] * math.sin(a)
    v = -dump["x"] * math.sin(a) + dump["y"] * math.cos(a)
    return u, v


def section(dump, path, title, slab, azim=0.0, log=False):
    """vertical section through the axis at azimuth azim: the grains within
    slab of the plane, drawn as their cuts and coloured by rotational energy,
    linear from 0 to the 99th percentile of these grains (clipped above) or,
    with log, log10 from the 5th percentile of all grains to the section's
    largest value; returns the colour scale"""
    xs, y = rotate(dump, azim)
    m = np.abs(y) < slab
    w = xs.max() - xs.min() + 2e-3
    h = dump["z"].max() - dump["z"].min() + 2e-3
    fig, ax = plt.subplots(figsize=(4.2, min(9.0, 1.6 + 3.0 * h / w)))
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    r = np.sqrt(np.maximum(dump["radius"][m] ** 2 - y[m] ** 2, 0))
    pc = PatchCollection([Circle((x, z), rr) for x, z, rr in zip(xs[m], dump["z"][m], r)],
                         cmap="Reds", edgecolor="0.55", linewidths=0.2)
    if log:
        e = np.log10(np.maximum(dump["c_erot"][m], 1e-30))
        lo = float(np.percentile(np.log10(np.maximum(dump["c_erot"], 1e-30)), 5))
        hi = float(e.max()) if e.size else lo + 1.0
        label, extend = "log10 rotational energy (J)", "min"
    else:
        e = dump["c_erot"][m]
        lo = 0.0
        hi = float(np.percentile(e, 99)) if e.size else 0.0
        label, extend = "rotational energy (J), linear\n0 to the section's 99th percentile", "max"
    if not hi > lo:
        hi = lo + (abs(lo) if lo else 1e-30)
    pc.set_array(e)
    pc.set_clim(lo, hi)
    ax.add_collection(pc)
    ax.set_xlim(xs.min() - 1e-3, xs.max() + 1e-3)
    ax.set_ylim(dump["z"].min() - 1e-3, dump["z"].max() + 1e-3)
    ax.set_aspect("equal")
    ax.set_xlabel("horizontal, azimuth %.0f deg (m)" % azim)
    ax.set_ylabel("z (m)")
    ax.set_title(title, fontsize=9)
    cb = fig.colorbar(pc, ax=ax, shrink=0.7, extend=extend)
    cb.set_label(label, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return {"file": os.path.basename(path), "scale": "log10" if log else "linear",
            "clim": [lo, hi], "azimuth_deg": float(azim), "n_grains": int(m.sum())}


def smoothed(c, grid, width=0.005):
    """sigma/sigma0 averaged over a strain window of `width` around each grid point"""
    s, r = c["strain"], c["ratio"]
    cs = np.concatenate([[0.0], np.cumsum(r)])
    lo = np.searchsorted(s, grid - width / 2)
    hi = np.searchsorted(s, grid + width / 2)
    return (cs[hi] - cs[lo]) / np.maximum(hi - lo, 1)


def compare_runs(curves, upto=0.15):
    """for each pair of runs: the largest and the mean relative difference of
    their sigma/sigma0 curves, smoothed over 0.5 % strain, from 0.5 % to
    min(upto, the strain both reached)"""
    out = {}
    keys = sorted(curves)
    for i, p in enumerate(keys):
        for q in keys[i + 1:]:
            smax = min(upto, curves[p]["strain"].max(), curves[q]["strain"].max()) - 0.0025
            if smax <= PEAK_FROM:
                continue
            g = np.linspace(PEAK_FROM, smax, 200)
            a, b = smoothed(curves[p], g), smoothed(curves[q], g)
            rel = np.abs(a - b) / (0.5 * (a + b))
            out[p + q] = {"upto": float(smax + 0.0025), "max_rel_diff": float(rel.max()),
                          "mean_rel_diff": float(rel.mean()), "at_max": float(g[np.argmax(rel)])}
    return out


def band_plot(dump, m, path, title):
    sel, p = tm.band_grains(dump["x"], dump["y"], dump["z"], dump["c_erot"], m["frac"])
    pl, co = m["plane"], m["cones"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(7, 5.5))
    u, v = rotate({"x": p[:, 0], "y": p[:, 1]}, pl["dip_azimuth_deg"])
    a1.scatter(u, p[:, 2], s=2, c="tab:red")
    n = np.array(pl["normal"])
    nh = math.hypot(n[0], n[1])
    uu = np.linspace(u.min(), u.max(), 2)
    if nh > 1e-12:   # z = c - (nh/nz) u along the dip direction
        a1.plot(uu, pl["centre"][2] - nh / n[2] * uu, "k-", lw=1)
    a1.set_aspect("equal")
    a1.set_xlabel("along the dip (m)")
    a1.set_ylabel("z (m)")
    a1.set_title("plane: %.1f deg, %.1f d thick\ncontrast %.2f" % (
        pl["inclination_deg"], m["plane_thickness_d"], m["contrast_plane"]), fontsize=8)
    rho = np.hypot(p[:, 0], p[:, 1])
    a2.scatter(rho, p[:, 2], s=2, c="tab:red")
    rr = np.linspace(0, rho.max(), 2)
    for k in ("1", "2"):
        a2.plot(rr, co["z" + k] + co["t" + k] * rr, "k-", lw=1)
    a2.set_ylim(a1.get_ylim())
    a2.set_xlabel("rho (m)")
    a2.set_title("cones: %.1f / %.1f deg, %.1f d thick\ncontrast %.2f" % (
        co["inclination1_deg"], co["inclination2_deg"], m["cones_thickness_d"],
        m["contrast_cones"]), fontsize=8)
    fig.suptitle("%s\nbetter: %s (plane/cones %.2f), axisymmetry %.2f" % (
        title, m["better"], m["plane_over_cones"], m["axisymmetry_index"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def stress_plot(curves, key, ylab, path, line1=True, inset_max=None):
    """key vs strain for the curves that have it; inset: the first 1 % of
    strain, y from the data there (dotted line at 1 with line1)"""
    cv = {run: c for run, c in curves.items() if key in c}
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for run, c in cv.items():
        ax.plot(c["strain"], c[key], label=LABEL.get(run, run), lw=1)
    ax.set_xlabel("axial strain")
    ax.set_ylabel(ylab)
    ax.legend(fontsize=8, loc="upper right")
    if cv:
        # main axes from 0 (the curves lie in the upper half, the inset and
        # the legend below them)
        top = max(float(np.nanmax(c[key][c["strain"] >= PEAK_FROM])) if np.any(c["strain"] >= PEAK_FROM)
                  else float(np.nanmax(c[key])) for c in cv.values())
        ax.set_ylim(0, 1.25 * top)
        ax.set_xlim(0, None)
        ins = ax.inset_axes([0.45, 0.1, 0.5, 0.33])
        lo, hi = [], []
        for run, c in cv.items():
            ins.plot(c["strain"], c[key], lw=0.8)
            v = c[key][c["strain"] <= 0.01]
            v = v[np.isfinite(v)]
            if v.size:
                lo.append(v.min())
                hi.append(v.max())
        ins.set_xlim(0, 0.01)
        if lo:
            y0, y1 = min(lo), max(hi)
            pad = 0.05 * (y1 - y0) if y1 > y0 else 0.05 * max(abs(y1), 1e-12)
            ins.set_ylim(y0 - pad, inset_max or (y1 + pad))
        if line1:
            ins.axhline(1.0, color="k", lw=0.6, ls=":")
        ins.tick_params(labelsize=6)
        ins.set_title("first 1 % of strain", fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def strain_key(s):
    """'0.10' (two decimals, three where needed)"""
    return f"{s:.2f}" if abs(100 * s - round(100 * s)) < 1e-9 else f"{s:.3f}"


def parse_strains(values):
    out = []
    for v in values or ["0.10,0.25"]:
        for t in str(v).split(","):
            if t.strip():
                s = float(t)
                if all(abs(s - o) > 1e-12 for o in out):
                    out.append(s)
    return out


def curve_numbers(c):
    """start_ratio, points_below_0.005, last 1 %, window means (module doc)"""
    s, r = c["strain"], c["ratio"]
    smax = float(s.max())
    out = {"start_ratio": float(r[0]),
           "points_below_0.005": int(np.sum(s < 0.005))}
    last = s >= smax - 0.01
    out["last1pct_ratio"] = float(r[last].mean())
    out["last1pct_ratio_sd"] = float(r[last].std())
    win, wsd, wn = {}, {}, {}
    for k in range(1, 26):
        w = k / 100.0
        if smax < w - 1e-3:
            break
        m = (s >= w - WINDOW - 1e-12) & (s <= w + WINDOW + 1e-12)
        if m.any():
            key = f"{w:.2f}"
            win[key] = float(r[m].mean())
            wsd[key] = float(r[m].std())
            wn[key] = int(m.sum())
    out["windows"], out["windows_sd"], out["windows_n"] = win, wsd, wn
    return out


def inner_volume(V, H, d_node):
    """the volume inside the membrane's inner side, pi H (R_eq - d_node/2)^2
    with R_eq = sqrt(V/(pi H)), V the node surface's volume and H the
    sample's height (in.path's Vin; exact for a cylinder of any radius)"""
    return np.pi * H * (np.sqrt(V / (np.pi * H)) - 0.5 * d_node) ** 2


def epsv_inner(c, H0, V0, d_node):
    """the volumetric strain of inner_volume(), H = H0 (1 - strain): the
    grains' and pores' volume (the curve's epsv is the node surface's, which
    includes a shell of the nodes' radius that shrinks with the membrane's
    area as the sample shortens)"""
    return 1.0 - inner_volume(c["V"], H0 * (1.0 - c["strain"]), d_node) / inner_volume(V0, H0, d_node)


def scale_of(H0):
    """the scale s: H0/0.046 rounded to the nearest of SCALES"""
    if not H0:
        return None
    return min(SCALES, key=lambda v: abs(H0 / H_PAPER - v))


def mohr_coulomb(sigma1, sigma3, ks, Rm):
    """peak friction angle and band inclination from the horizontal (module doc)"""
    def phi(s3):
        if not s1 + s3 > 0:
            return None
        return math.degrees(math.asin(max(-1.0, min(1.0, (s1 - s3) / (s1 + s3)))))
    s1 = float(sigma1)
    p = phi(sigma3)
    out = {"sigma1": s1, "sigma3": float(sigma3), "phi_peak_deg": p,
           "inclination_mc_deg": None if p is None else 45.0 + 0.5 * p,
           "ks": ks, "Rm": Rm, "sigma3_eff": None, "phi_peak_eff_deg": None,
           "inclination_mc_eff_deg": None}
    if ks is not None and Rm:
        s3e = float(sigma3) + math.sqrt(3.0) * ks / Rm
        pe = phi(s3e)
        out.update({"sigma3_eff": s3e, "phi_peak_eff_deg": pe,
                    "inclination_mc_eff_deg": None if pe is None else 45.0 + 0.5 * pe})
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--strain", action="append", default=None,
                    help="strain(s) of sections/morphology: repeat or comma list (default 0.10,0.25)")
    ap.add_argument("--log", action="store_true",
                    help="log10 colour scale of the sections (default: linear)")
    ap.add_argument("--frac", type=float, default=0.15, help="fraction of band grains")
    ap.add_argument("--azimuth", type=float, default=None,
                    help="azimuth of the section plane (default: the band plane's dip)")
    ap.add_argument("--inset-max", type=float, default=None,
                    help="upper ratio of the inset (default: from the data)")
    ap.add_argument("--sigma-c", type=float, default=None,
                    help="confining pressure sigma3 (Pa; default: potentials/fazekas2005.params, else 500)")
    ap.add_argument("--ks", type=float, default=None,
                    help="membrane spring constant (N/m; default: the params file, else 0.5)")
    ap.add_argument("--rm", type=float, default=None,
                    help="membrane radius (m; default 10.5e-3 s + 0.5e-3, s from H0)")
    a = ap.parse_args(argv)
    strains = parse_strains(a.strain)
    od = a.outdir
    pv = read_vars(os.path.join(od, "prep.vars"))
    par = read_params()
    sigma_c = a.sigma_c if a.sigma_c is not None else par.get("sigma_c", 500.0)
    ks = a.ks if a.ks is not None else par.get("ks", 0.5)
    H0 = pv.get("H0", None)
    scale = scale_of(H0)
    Rm = a.rm if a.rm is not None else (10.5e-3 * scale + 0.5e-3 if scale else None)
    res = {"prep": pv, "runs": {}}
    curves = {}
    for f in sorted(glob.glob(os.path.join(od, "curve.run_*.dat"))):
        run = re.search(r"curve\.run_(\w)\.dat", f).group(1)
        c = read_curve(f)
        if c is not None:
            curves[run] = c

    stress_plot(curves, "ratio", r"$\sigma/\sigma_0$", os.path.join(od, "stress.png"),
                inset_max=a.inset_max)
    if any("ratioF" in c for c in curves.values()):
        stress_plot(curves, "ratioF", r"$\sigma/(F_0/A)$", os.path.join(od, "stress_F0.png"),
                    line1=False)

    for key, fname, ylab, scl in (("epsv", "volumetric.png", "volumetric strain (>0: compaction)", 1.0),):
        fig, ax = plt.subplots(figsize=(6, 4))
        for run, c in curves.items():
            ax.plot(c["strain"], c[key] * scl, label=LABEL.get(run, run), lw=1)
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel("axial strain")
        ax.set_ylabel(ylab)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(od, fname), dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 4))
    for run, c in curves.items():
        l, = ax.plot(c["strain"], np.degrees(c["tx"]), lw=1, label=LABEL.get(run, run) + " about x")
        ax.plot(c["strain"], np.degrees(c["ty"]), lw=1, ls="--", color=l.get_color(),
                label=LABEL.get(run, run) + " about y")
    ax.set_xlabel("axial strain")
    ax.set_ylabel("platen tilt (deg)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(od, "tilt.png"), dpi=120)
    plt.close(fig)

    for run, c in curves.items():
        late = np.flatnonzero(c["strain"] >= PEAK_FROM)
        i = int(late[np.argmax(c["ratio"][late])]) if late.size else int(np.argmax(c["ratio"]))
        tilt = np.degrees(np.hypot(c["tx"], c["ty"]))
        r = {"strain_reached": float(c["strain"].max()),
             "peak_ratio": float(c["ratio"][i]), "peak_strain": float(c["strain"][i]),
             "peak_ratioF": None,
             "tilt_max_deg": float(tilt.max()),
             "grains_outside_max": float(c["nout"].max()),
             "tilt_final_deg": [float(np.degrees(c["tx"][-1])), float(np.degrees(c["ty"][-1]))]}
        if "ratioF" in c:
            rf = c["ratioF"][late] if late.size else c["ratioF"]
            if np.any(np.isfinite(rf)):
                r["peak_ratioF"] = float(np.nanmax(rf))
        for s in (0.01, 0.02, 0.05, 0.10, 0.15, 0.20, 0.25):
            if c["strain"].max() >= s - 1e-3:
                r[f"ratio_at_{s:.2f}"] = float(np.interp(s, c["strain"], c["ratio"]))
                r[f"epsv_at_{s:.2f}"] = float(np.interp(s, c["strain"], c["epsv"]))
                if "V" in c and all(k in pv for k in ("H0", "V0")):
                    ein = epsv_inner(c, pv["H0"], pv["V0"], par.get("d_node", 1e-3))
                    r[f"epsv_inner_at_{s:.2f}"] = float(np.interp(s, c["strain"], ein))
        r.update(curve_numbers(c))
        mc = mohr_coulomb(c["sigma"][i], sigma_c, ks, Rm)
        mc["scale"] = scale
        mc["band_inclination_deg"] = {}
        r["mohr_coulomb"] = mc
        r["at"] = {}
        for k, S in enumerate(strains):
            pm = int(round(1000 * S))
            dp = os.path.join(od, f"dump.run_{run}.{pm:03d}")
            if not os.path.exists(dp):
                continue
            d = read_dump(dp)
            H = H0 * (1 - S) if H0 else d["z"].max()
            m = morphology(d, H, a.frac)
            at = {"morphology": m}
            # the plane's inclination is acos|n_z|: from the horizontal, as 45 + phi/2
            bi = float(m["plane"]["inclination_deg"])
            at["band_inclination_deg"] = bi
            for k1, k2 in (("band_minus_mc_deg", "inclination_mc_deg"),
                           ("band_minus_mc_eff_deg", "inclination_mc_eff_deg")):
                at[k1] = None if mc[k2] is None else bi - mc[k2]
            mc["band_inclination_deg"][strain_key(S)] = bi
            # platen normal at that strain: u_x ~ tan(ty), u_y ~ -tan(tx) (fix platen)
            tx = float(np.interp(S, c["strain"], c["tx"]))
            ty = float(np.interp(S, c["strain"], c["ty"]))
            if math.hypot(tx, ty) > math.radians(0.5):
                taz = math.degrees(math.atan2(-math.tan(tx), math.tan(ty)))
                at["tilt_azimuth_deg"] = taz
                # angle between the platen normal's and the band normal's
                # horizontal directions, as axes (0: the same vertical plane)
                dd = abs((taz - m["plane"]["dip_azimuth_deg"]) % 180.0)
                at["tilt_vs_band_deg"] = min(dd, 180.0 - dd)
            az = a.azimuth if a.azimuth is not None else m["plane"]["dip_azimuth_deg"]
            at["section"] = section(
                d, os.path.join(od, f"section_{run}_{pm:03d}.png"),
                f"{LABEL.get(run, run)}, strain {S:.2f}\n"
                f"section through the axis, slab 1 d", slab=0.5 * 2 * np.mean(d["radius"]),
                azim=az, log=a.log)
            at["band_plot"] = f"band_{run}_{pm:03d}.png"
            band_plot(d, m, os.path.join(od, at["band_plot"]),
                      f"{LABEL.get(run, run)}, strain {S:.2f}, top {100 * a.frac:.0f} % rotation")
            r["at"][strain_key(S)] = at
            if k == 0:   # the first strain given, under the old keys
                for key in ("morphology", "tilt_azimuth_deg", "tilt_vs_band_deg"):
                    if key in at:
                        r[key] = at[key]
        res["runs"][run] = r
    res["pairs"] = compare_runs(curves)
    with open(os.path.join(od, "analysis.json"), "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))
    return res


if __name__ == "__main__":
    main()
