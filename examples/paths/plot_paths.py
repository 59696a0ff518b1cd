"""Plots and numbers of the confinement paths (examples/paths/run.sh):
    /usr/bin/python3 examples/paths/plot_paths.py OUT_OR_REFERENCE_DIR ...
Each argument is a folder with path.run_c.dat (in.run -var path ...), named
out-PATH-SCALE/ or reference-PATH-SCALE/.  Writes paths.png (q against p, q/p
and the excess pore pressure against the axial strain, the volumetric
strain) into the first folder's parent and prints a JSON summary per path:
the largest |eps_v| (undrained: the servo's volume error); |p/p0 - 1| (meanp;
p0 the mean stress at the start): largest and median of the file's values
(200-step averages) and largest mean over windows of 0.5 % of axial strain;
the peak and final q/p; the peak and late friction angles and the largest
dilatancy angle (angles()).
    /usr/bin/python3 examples/paths/plot_paths.py --cycles PNG FOLDER ...
plots sigma_1 against the axial strain of each folder (the cyclic paths)."""
import json, os, sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from triaxial_analysis import inner_volume  # noqa: E402

COLS = ["step", "strain", "s1", "s3", "p", "q", "du", "epsv", "V", "p0"]


def read_path(folder):
    """the columns of folder/path.run_c.dat as a dict of arrays"""
    rows = [line.split() for line in open(os.path.join(folder, "path.run_c.dat"))
            if line.strip() and not line.startswith("#")]
    # a run continued by a later in.run may have written more columns
    n = min(len(r) for r in rows)
    d = np.array([[float(v) for v in r[:n]] for r in rows])
    out = {c: d[:, k] for k, c in enumerate(COLS)}
    # the target of sigma_1 (load stress), the void ratio and the grains'
    # stress on the lower platen, in files that have them
    for k, c in enumerate(["s1t", "e", "s1b"]):
        if n > len(COLS) + k:
            out[c] = d[:, len(COLS) + k]
    p = prep_numbers(folder)
    if "e" not in out and p is not None:
        out["e"] = void_ratio(p, out)
    # the relative change of the volume inside the membrane's inner side,
    # (1 + e)/(1 + e0) - 1 with e0 = 1/f0mem - 1 the prepared one (what the
    # undrained servo holds; epsv is the node surface's)
    if "e" in out and p is not None:
        out["vin_rel"] = (1.0 + out["e"]) * p["f0mem"] - 1.0
    return out


def prep_numbers(folder):
    """H0, V0, f0mem and d_node of the run in folder: from its prep.vars and
    the parameter file, or from the LAMMPS log (logs/log.run_c[.gz] or
    log.run_c), which echoes both; None where not found"""
    import gzip, re
    texts = []
    for f in ("prep.vars", "log.run_c", os.path.join("logs", "log.run_c"),
              os.path.join("logs", "log.run_c.gz")):
        q = os.path.join(folder, f)
        if os.path.isfile(q):
            texts.append((gzip.open(q, "rt") if q.endswith(".gz") else open(q)).read())
    texts.append(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                   "potentials", "fazekas2005.params")).read())
    out = {}
    for k in ("H0", "V0", "f0mem", "d_node"):
        for t in texts:
            m = re.search(r"^variable\s+%s\s+(?:equal|index)\s+(\S+)" % k, t, re.M)
            if m:
                out[k] = float(m.group(1))
                break
    return out if len(out) == 4 else None


def void_ratio(p, d):
    """the void ratio of in.run's path file (its 12th column) for a file
    written without it, from the preparation's numbers p (prep_numbers()):
    e = inner_volume(V, H) / V_s - 1, H = H0 (1 - strain), V_s = f0mem
    inner_volume(V0, H0) (in.prepare's f0mem)"""
    vs = p["f0mem"] * inner_volume(p["V0"], p["H0"], p["d_node"])
    return inner_volume(d["V"], p["H0"] * (1.0 - d["strain"]), p["d_node"]) / vs - 1.0


def windows(e, y, width, starts=False):
    """means of y over consecutive windows [a, a + width) of e (starts: also
    the windows' a)"""
    a = np.array([a for a in np.arange(0.0, e[-1], width) if np.any((e >= a) & (e < a + width))])
    m = np.array([y[(e >= b) & (e < b + width)].mean() for b in a])
    return (a, m) if starts else m


def angles(d):
    """friction and dilatancy angles (degrees) of triaxial compression:
    sin(phi) = (s1 - s3)/(s1 + s3), its largest 0.5 %-window mean (peak) and
    its mean over the last 2 % of strain; sin(psi) = -r/(2 - r) with r =
    d(eps_v)/d(eps_1) (eps_v > 0 in compression), r fitted over windows of 1 %,
    the largest psi"""
    e = d["strain"]
    sphi = (d["s1"] - d["s3"]) / (d["s1"] + d["s3"])
    peak = np.max(windows(e, sphi, 0.005))
    last = sphi[e >= e[-1] - 0.02].mean()
    psi = []
    for a in np.arange(0.0, e[-1] - 0.005, 0.01):
        m = (e >= a) & (e < a + 0.01)
        if np.sum(m) >= 3:
            r = np.polyfit(e[m], d["epsv"][m], 1)[0]
            psi.append(np.degrees(np.arcsin(-r / (2.0 - r))))
    deg = lambda x: float(np.degrees(np.arcsin(x)))
    return {"phi_peak_deg": deg(peak), "phi_last2pc_deg": deg(last),
            "psi_max_deg": float(max(psi)) if psi else None}


def work(e, s1, a, b):
    """the integral of sigma_1 d(eps_1) from point a to point b (trapezoids)"""
    return float(np.sum(0.5 * (s1[a:b] + s1[a + 1:b + 1]) * np.diff(e[a:b + 1])))


def cycles(d):
    """the cycles of load cyclic, split at the maxima of the target s1t (the
    tops of the load): per cycle the axial strain and sigma_1 at its top, the
    strain accumulated since the last top, the work of sigma_1 per volume
    over the cycle (the integral of sigma_1 d(eps_1) from top to top, Pa) and
    its hysteresis part (that work less the mean sigma_1 times the
    accumulated strain).  Strain-controlled cycles (cycle strain: no target
    of sigma_1, s1t 0 or absent): strain_cycles()"""
    if "s1t" not in d or not np.any(d["s1t"]):
        return strain_cycles(d)
    t, e, s1 = d["s1t"], d["strain"], d["s1"]
    tops = [i for i in range(1, len(t) - 1) if t[i] >= t[i - 1] and t[i] > t[i + 1]]
    out = []
    for k, i in enumerate(tops):
        c = {"top_strain": float(e[i]), "top_s1": float(s1[i])}
        if k:
            j = tops[k - 1]
            w = work(e, s1, j, i)
            c["accumulated_strain"] = float(e[i] - e[j])
            c["work_Pa"] = w
            c["hysteresis_Pa"] = w - float(np.mean(s1[j:i + 1])) * c["accumulated_strain"]
        out.append(c)
    return out


def strain_cycles(d):
    """the cycles of load cyclic with cycle strain (in.run): the first loading
    to its top (the first maximum of the axial strain), then each cycle from a
    top down to the next minimum (the bottom) and up again until the strain
    is back at the top's: sigma_1 at the top (the largest of the three
    200-step averages about it) and at the bottom, the secant
    modulus of the reloading (sigma_1 at the top's strain on the way back up
    less sigma_1 at the bottom, over their strain difference, Pa), and the
    work of sigma_1 per volume around the closed strain loop, the integral of
    sigma_1 d(eps_1) (Pa: the energy dissipated per cycle and volume).
    sigma_1 is the mean of the upper and the lower platen's (s1b, in files
    that have it): their difference is the force that accelerates the
    sample, large at the turning points, and the mean is free of it to first
    order"""
    e = d["strain"]
    s1 = 0.5 * (d["s1"] + d["s1b"]) if "s1b" in d else d["s1"]
    tops = [i for i in range(1, len(e) - 1) if e[i] >= e[i - 1] and e[i] > e[i + 1]]
    # sigma_1 at a top: the largest of the three averages about it (the one
    # at the turn also averages the first steps of the unloading)
    top = lambda i: float(np.max(s1[i - 1:i + 2]))
    out = [{"top_strain": float(e[tops[0]]), "top_s1": top(tops[0])}] if tops else []
    for k, i in enumerate(tops):
        nxt = tops[k + 1] if k + 1 < len(tops) else len(e)
        b = i + int(np.argmin(e[i:nxt]))
        # the reloading back to the top's strain, at the latest at the next
        # top (which may lie a rounding short of this one's strain)
        up = np.nonzero(e[b:min(nxt, len(e) - 1) + 1] >= e[i])[0]
        if b == i or (not len(up) and nxt == len(e)):
            break    # the last unloading did not close
        if len(up):
            j = b + int(up[0])
            # sigma_1 at the top's strain on the way up (between j - 1 and j)
            s1j = float(np.interp(e[i], e[j - 1:j + 1], s1[j - 1:j + 1]))
        else:
            j = nxt
            s1j = float(s1[j])
        w = work(e, s1, i, j)
        w -= (e[j] - e[i]) * 0.5 * (s1j + s1[j])    # back to exactly the top's strain
        out.append({"top_strain": float(e[i]), "top_s1": top(i),
                    "bottom_strain": float(e[b]), "bottom_s1": float(s1[b]),
                    "reload_s1": s1j,
                    "secant_modulus_Pa": (s1j - float(s1[b])) / (float(e[i]) - float(e[b])),
                    "work_Pa": w})
    return out


def cycle_numbers(d):
    """the cycles' numbers of summary(): for load cyclic the strain accumulated
    in the first and the last cycle and the last one's hysteresis; for cycle
    strain the mean work and reloading modulus of the cycles and sigma_1 at
    the last top (none for a path without cycles)"""
    c = cycles(d)[1:]
    if not c:
        return {}
    if "hysteresis_Pa" in c[0]:
        return {"cyc_acc_first": c[0]["accumulated_strain"],
                "cyc_acc_last": c[-1]["accumulated_strain"],
                "cyc_hyst_last_Pa": c[-1]["hysteresis_Pa"]}
    return {"cyc_work_mean_Pa": float(np.mean([k["work_Pa"] for k in c])),
            "cyc_secant_mean_Pa": float(np.mean([k["secant_modulus_Pa"] for k in c])),
            "cyc_top_s1_last": c[-1]["top_s1"]}


def summary(d):
    """the numbers the tests and the doc page quote"""
    qp = d["q"] / d["p"]
    k = int(np.argmax(qp))
    rel = d["p"] / d["p0"] - 1.0
    # means of p over windows of 0.5 % of axial strain
    win = windows(d["strain"], rel, 0.005)
    return {"points": len(d["strain"]), "strain_last": float(d["strain"][-1]),
            "max_abs_epsv": float(np.max(np.abs(d["epsv"]))),
            "max_abs_p_rel": float(np.max(np.abs(rel))),
            "median_abs_p_rel": float(np.median(np.abs(rel))),
            "max_abs_p_rel_window": float(np.max(np.abs(win))),
            "qp_peak": float(qp[k]), "strain_at_qp_peak": float(d["strain"][k]),
            "qp_last": float(qp[-1]), "du_last": float(d["du"][-1]),
            "s3_last": float(d["s3"][-1]), "p_last": float(d["p"][-1]), **angles(d),
            **({"e_first": float(d["e"][0]), "e_last": float(d["e"][-1])} if "e" in d else {}),
            **({"max_abs_vin_rel": float(np.max(np.abs(d["vin_rel"])))} if "vin_rel" in d else {}),
            **cycle_numbers(d)}


def main(folders):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(10, 8))
    out = {}
    for f in folders:
        name = os.path.basename(os.path.normpath(f)).replace("reference-", "").replace("out-", "")
        d = read_path(f)
        out[name] = summary(d)
        ax[0, 0].plot(d["p"], d["q"], label=name)
        ax[0, 1].plot(100 * d["strain"], d["q"] / d["p"], label=name)
        ax[1, 0].plot(100 * d["strain"], d["du"], label=name)
        ax[1, 1].plot(100 * d["strain"], 100 * d["epsv"], label=name)
    for a, (x, y) in zip(ax.flat, [("p (Pa)", "q (Pa)"), ("axial strain (%)", "q/p"),
                                   ("axial strain (%)", "du = sigma_c - sigma_3 (Pa)"),
                                   ("axial strain (%)", "volumetric strain (%)")]):
        a.set_xlabel(x)
        a.set_ylabel(y)
        a.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(os.path.dirname(os.path.abspath(folders[0])), "paths.png")
    fig.savefig(png, dpi=90)
    print(json.dumps(out, indent=1))
    print("wrote", png)


def plot_cycles(folders, png):
    """sigma_1 against the axial strain of cyclic paths (--cycles PNG)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(folders), figsize=(5 * len(folders), 4), squeeze=False)
    for a, f in zip(ax[0], folders):
        d = read_path(f)
        if "s1b" in d:
            a.plot(100 * d["strain"], d["s1"], lw=0.5, color="0.7", label="upper platen")
            a.plot(100 * d["strain"], 0.5 * (d["s1"] + d["s1b"]), lw=0.8,
                   label="mean of both platens")
            a.legend(fontsize=8)
        else:
            a.plot(100 * d["strain"], d["s1"], lw=0.8)
        a.set_title(os.path.basename(os.path.normpath(f)), fontsize=9)
        a.set_xlabel("axial strain (%)")
        a.set_ylabel("sigma_1 (Pa)")
    fig.tight_layout()
    fig.savefig(png, dpi=90)
    print("wrote", png)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if sys.argv[1] == "--cycles":
        plot_cycles(sys.argv[3:], sys.argv[2])
    else:
        main(sys.argv[1:])
