#!/usr/bin/env python3
"""Analysis of the triaxial runs of examples/triaxial (Fazekas et al.).

    /usr/bin/python3 tools/triaxial_analysis.py examples/triaxial/out-demo [--strain 0.10]

Reads curve.run_X.dat (fix ave/time of in.run), dump.run_X.NNN (per-grain
dumps with rotational energy) and prep.vars from the output folder and writes
there:
  stress.png        sigma/sigma0 vs axial strain, all runs (inset: low ratios)
  volumetric.png    volumetric strain vs axial strain
  tilt.png          tilt angles of the upper platen (degrees)
  section_X.png     vertical cross section through the axis at the chosen
                    strain, grains coloured by rotational energy (log scale)
  analysis.json     numbers: f0, sigma0, peak ratio and its strain (searched
                    from 0.5 % strain on, after the start transient), largest
                    tilt, values at chosen strains, grains outside, band
                    morphology; for a tilted platen the azimuth of its
                    normal and its angle to the band plane's normal (as
                    axes, 0-90 degrees) at the section strain; for each
                    pair of runs the largest and mean relative difference of
                    sigma/sigma0 (smoothed over 0.5 %) up to 15 % strain
  band_X.png        the band grains (highest rotational energy) with the
                    fitted plane (section along its dip) and cones (rho-z)
Band morphology (per dump at the chosen strain): tools/triaxial_morphology.py
(one plane vs a pair of coaxial cones fitted to the top `--frac` (15 %) of
the grains by rotational energy; inclination, thickness in mean diameters,
band contrast against uniformly spread points, axisymmetry index; its
docstring defines every number).  The section is the vertical plane through
the axis that contains the fitted plane's dip direction (the inclined band
shows its true dip there), or `--azimuth` degrees.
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
COLS = ["step", "strain", "sigma", "ratio", "epsv", "tx", "ty", "ncont", "nout", "rmaxn",
        "erot", "fring", "V"]
LABEL = {"a": "(a) $u_0$, tilt free", "b": "(b) $u_0$, tilt frozen",
         "c": "(c) $2u_0$, tilt free", "d": "(d) $2u_0$, tilt frozen"}


def read_vars(path):
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        m = re.match(r"\s*variable\s+(\S+)\s+equal\s+(\S+)", line)
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


def read_curve(path):
    rows = []
    for line in open(path):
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


def section(dump, path, title, slab, azim=0.0):
    xs, y = rotate(dump, azim)
    m = np.abs(y) < slab
    e = np.maximum(dump["c_erot"][m], 1e-30)
    w = xs.max() - xs.min() + 2e-3
    h = dump["z"].max() - dump["z"].min() + 2e-3
    fig, ax = plt.subplots(figsize=(4.2, min(9.0, 1.6 + 3.0 * h / w)))
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    r = np.sqrt(np.maximum(dump["radius"][m] ** 2 - y[m] ** 2, 0))
    pc = PatchCollection([Circle((x, z), rr) for x, z, rr in zip(xs[m], dump["z"][m], r)],
                         cmap="Reds")
    le = np.log10(e)
    lo = np.percentile(np.log10(np.maximum(dump["c_erot"], 1e-30)), 5)
    pc.set_array(le)
    pc.set_clim(lo, le.max())
    ax.add_collection(pc)
    ax.set_xlim(xs.min() - 1e-3, xs.max() + 1e-3)
    ax.set_ylim(dump["z"].min() - 1e-3, dump["z"].max() + 1e-3)
    ax.set_aspect("equal")
    ax.set_xlabel("horizontal, azimuth %.0f deg (m)" % azim)
    ax.set_ylabel("z (m)")
    ax.set_title(title, fontsize=9)
    fig.colorbar(pc, ax=ax, label="log10 rotational energy (J)", shrink=0.7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--strain", type=float, default=0.10, help="strain of sections/morphology")
    ap.add_argument("--frac", type=float, default=0.15, help="fraction of band grains")
    ap.add_argument("--azimuth", type=float, default=None,
                    help="azimuth of the section plane (default: the band plane's dip)")
    ap.add_argument("--inset-max", type=float, default=None,
                    help="upper ratio of the inset (default: 1.5)")
    a = ap.parse_args()
    od = a.outdir
    pv = read_vars(os.path.join(od, "prep.vars"))
    res = {"prep": pv, "runs": {}}
    curves = {}
    for f in sorted(glob.glob(os.path.join(od, "curve.run_*.dat"))):
        run = re.search(r"curve\.run_(\w)\.dat", f).group(1)
        c = read_curve(f)
        if c is not None:
            curves[run] = c

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for run, c in curves.items():
        ax.plot(c["strain"], c["ratio"], label=LABEL.get(run, run), lw=1)
    ax.set_xlabel("axial strain")
    ax.set_ylabel(r"$\sigma/\sigma_0$")
    ax.legend(fontsize=8, loc="upper right")
    if curves:
        # main axes from 0 (the curves lie in the upper half, the inset and
        # the legend below them); the start transient is allowed to leave it
        top = max(float(np.max(c["ratio"][c["strain"] >= PEAK_FROM])) if np.any(c["strain"] >= PEAK_FROM)
                  else float(np.max(c["ratio"])) for c in curves.values())
        ax.set_ylim(0, 1.25 * top)
        ax.set_xlim(0, None)
        ins = ax.inset_axes([0.45, 0.1, 0.5, 0.33])
        for run, c in curves.items():
            ins.plot(c["strain"], c["ratio"], lw=0.8)
        smax = max(c["strain"].max() for c in curves.values())
        ins.set_xlim(0, min(0.02, smax))
        ins.set_ylim(0, a.inset_max or 1.1 * top)
        ins.axhline(1.0, color="k", lw=0.4, ls=":")
        ins.tick_params(labelsize=6)
        ins.set_title("low strain", fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(od, "stress.png"), dpi=120)
    plt.close(fig)

    for key, fname, ylab, scale in (("epsv", "volumetric.png", "volumetric strain (>0: compaction)", 1.0),):
        fig, ax = plt.subplots(figsize=(6, 4))
        for run, c in curves.items():
            ax.plot(c["strain"], c[key] * scale, label=LABEL.get(run, run), lw=1)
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

    H0 = pv.get("H0", None)
    for run, c in curves.items():
        # the peak after the start transient (the platen goes from rest to
        # its velocity in one step: a spike within the first 0.2 %)
        late = np.flatnonzero(c["strain"] >= PEAK_FROM)
        i = int(late[np.argmax(c["ratio"][late])]) if late.size else int(np.argmax(c["ratio"]))
        tilt = np.degrees(np.hypot(c["tx"], c["ty"]))
        r = {"strain_reached": float(c["strain"].max()),
             "peak_ratio": float(c["ratio"][i]), "peak_strain": float(c["strain"][i]),
             "tilt_max_deg": float(tilt.max()),
             "grains_outside_max": float(c["nout"].max()),
             "tilt_final_deg": [float(np.degrees(c["tx"][-1])), float(np.degrees(c["ty"][-1]))]}
        for s in (0.01, 0.02, 0.05, 0.10, 0.15, 0.20, 0.25):
            if c["strain"].max() >= s - 1e-3:
                r[f"ratio_at_{s:.2f}"] = float(np.interp(s, c["strain"], c["ratio"]))
                r[f"epsv_at_{s:.2f}"] = float(np.interp(s, c["strain"], c["epsv"]))
        pm = int(round(1000 * a.strain))
        dp = os.path.join(od, f"dump.run_{run}.{pm:03d}")
        if os.path.exists(dp):
            d = read_dump(dp)
            H = H0 * (1 - a.strain) if H0 else d["z"].max()
            m = morphology(d, H, a.frac)
            r["morphology"] = m
            # platen normal at that strain: u_x ~ tan(ty), u_y ~ -tan(tx) (fix platen)
            tx = float(np.interp(a.strain, c["strain"], c["tx"]))
            ty = float(np.interp(a.strain, c["strain"], c["ty"]))
            if math.hypot(tx, ty) > math.radians(0.5):
                taz = math.degrees(math.atan2(-math.tan(tx), math.tan(ty)))
                r["tilt_azimuth_deg"] = taz
                # angle between the platen normal's and the band normal's
                # horizontal directions, as axes (0: the same vertical plane)
                dd = abs((taz - m["plane"]["dip_azimuth_deg"]) % 180.0)
                r["tilt_vs_band_deg"] = min(dd, 180.0 - dd)
            az = a.azimuth if a.azimuth is not None else m["plane"]["dip_azimuth_deg"]
            section(d, os.path.join(od, f"section_{run}.png"),
                    f"{LABEL.get(run, run)}, strain {a.strain:.2f}\n"
                    f"section through the axis, slab 1 d", slab=0.5 * 2 * np.mean(d["radius"]),
                    azim=az)
            band_plot(d, m, os.path.join(od, f"band_{run}.png"),
                      f"{LABEL.get(run, run)}, strain {a.strain:.2f}, top {100 * a.frac:.0f} % rotation")
        res["runs"][run] = r
    res["pairs"] = compare_runs(curves)
    with open(os.path.join(od, "analysis.json"), "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
