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
  analysis.json     numbers: f0, sigma0, peak ratio and its strain, values at
                    chosen strains, grains outside, band morphology
Band morphology (per dump at the chosen strain): the grains with the highest
rotational energy (top `--frac`, default 15 %) are fitted (i) by one plane
(total least squares: normal = smallest principal axis) and (ii) by a pair of
coaxial cones about the sample axis (z = z1 + t rho and z = z2 - t rho,
each grain assigned to the nearer cone, alternating fits).  Reported: the
plane's inclination from the horizontal, its rms distance (thickness =
2 x rms / mean diameter), the cones' half-opening angle, their rms and
thickness, the ratio rms_plane / rms_cones (>1: cones fit better), and the
axisymmetry index A = |sum_i w_i exp(i phi_i)| / sum_i w_i of the azimuths of
the band grains (0: axisymmetric, 1: all on one side).
"""
import argparse
import glob
import json
import math
import os
import re

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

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


def fit_plane(p, w):
    c = np.average(p, axis=0, weights=w)
    q = (p - c) * np.sqrt(w)[:, None]
    _, _, vt = np.linalg.svd(q, full_matrices=False)
    n = vt[2]
    if n[2] < 0:
        n = -n
    d = (p - c) @ n
    rms = math.sqrt(np.average(d ** 2, weights=w))
    incl = math.degrees(math.acos(min(1.0, abs(n[2]))))
    return {"normal": n.tolist(), "inclination_deg": incl, "rms": rms}


def fit_cones(p, w, H):
    rho = np.hypot(p[:, 0], p[:, 1])
    z = p[:, 2]
    best = None
    for t0 in np.tan(np.radians(np.arange(10, 81, 5))):
        # initial guess: upper cone opens downward from the top, lower upward
        z1, z2, t = 0.25 * H, 0.75 * H, t0
        for _ in range(30):
            d1 = (z - (z1 + t * rho)) / math.sqrt(1 + t * t)
            d2 = (z - (z2 - t * rho)) / math.sqrt(1 + t * t)
            m = np.abs(d1) <= np.abs(d2)
            # least squares in z1, z2, t: z = z1*m + z2*(1-m) + t*rho*(m - (1-m))
            A = np.column_stack([m, ~m, rho * np.where(m, 1.0, -1.0)]).astype(float)
            sw = np.sqrt(w)
            sol, *_ = np.linalg.lstsq(A * sw[:, None], z * sw, rcond=None)
            z1, z2, t = sol
        d = np.where(m, d1, d2)
        rms = math.sqrt(np.average(d ** 2, weights=w))
        if best is None or rms < best["rms"]:
            best = {"z1": z1, "z2": z2, "half_opening_deg": math.degrees(math.atan2(1.0, abs(t))),
                    "slope_deg": math.degrees(math.atan(abs(t))), "rms": rms,
                    "fraction_lower": float(np.mean(m))}
    return best


def morphology(dump, H, frac):
    e = dump["c_erot"]
    n = max(10, int(frac * e.size))
    sel = np.argsort(-e)[:n]
    p = np.column_stack([dump["x"][sel], dump["y"][sel], dump["z"][sel]])
    w = np.ones(n)
    dmean = 2 * np.mean(dump["radius"])
    pl = fit_plane(p, w)
    co = fit_cones(p, w, H)
    phi = np.arctan2(p[:, 1], p[:, 0])
    A = abs(np.sum(w * np.exp(1j * phi))) / np.sum(w)
    return {"n_band": int(n), "plane": pl, "cones": co,
            "plane_thickness_d": 2 * pl["rms"] / dmean,
            "cones_thickness_d": 2 * co["rms"] / dmean,
            "rms_plane_over_cones": pl["rms"] / co["rms"] if co["rms"] > 0 else None,
            "axisymmetry_index": float(A)}


def section(dump, path, title, slab):
    y = dump["y"]
    m = np.abs(y) < slab
    e = np.maximum(dump["c_erot"][m], 1e-30)
    fig, ax = plt.subplots(figsize=(4, 7))
    from matplotlib.collections import PatchCollection
    from matplotlib.patches import Circle
    r = np.sqrt(np.maximum(dump["radius"][m] ** 2 - y[m] ** 2, 0))
    pc = PatchCollection([Circle((x, z), rr) for x, z, rr in zip(dump["x"][m], dump["z"][m], r)],
                         cmap="inferno")
    le = np.log10(e)
    lo = np.percentile(np.log10(np.maximum(dump["c_erot"], 1e-30)), 5)
    pc.set_array(le)
    pc.set_clim(lo, le.max())
    ax.add_collection(pc)
    ax.set_xlim(dump["x"].min() - 1e-3, dump["x"].max() + 1e-3)
    ax.set_ylim(dump["z"].min() - 1e-3, dump["z"].max() + 1e-3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(title, fontsize=9)
    fig.colorbar(pc, ax=ax, label="log10 rotational energy (J)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--strain", type=float, default=0.10, help="strain of sections/morphology")
    ap.add_argument("--frac", type=float, default=0.15, help="fraction of band grains")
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
    ax.legend(fontsize=8, loc="lower right")
    if curves:
        ins = ax.inset_axes([0.12, 0.55, 0.38, 0.38])
        for run, c in curves.items():
            ins.plot(c["strain"], c["ratio"], lw=0.8)
        smax = max(c["strain"].max() for c in curves.values())
        ins.set_xlim(0, min(0.02, smax))
        ins.set_ylim(0, a.inset_max or 1.5 * max(1.0, min(
            np.interp(min(0.02, smax), c["strain"], c["ratio"]) for c in curves.values())))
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
        i = int(np.argmax(c["ratio"]))
        r = {"strain_reached": float(c["strain"].max()),
             "peak_ratio": float(c["ratio"][i]), "peak_strain": float(c["strain"][i]),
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
            r["morphology"] = morphology(d, H, a.frac)
            section(d, os.path.join(od, f"section_{run}.png"),
                    f"{LABEL.get(run, run)}, strain {a.strain:.2f}\nslab |y| < 0.5 d",
                    slab=0.5 * 2 * np.mean(d["radius"]))
        res["runs"][run] = r
    with open(os.path.join(od, "analysis.json"), "w") as f:
        json.dump(res, f, indent=1)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
