"""The Mohr-Coulomb envelope of a family of triaxial tests at several
confining pressures (examples/paths/run.sh with SIGMA_C):
    /usr/bin/python3 examples/paths/envelope.py FOLDER FOLDER FOLDER ...
Each folder holds a path.run_c.dat.  The peak of each test is the window of
0.5 % of axial strain with the largest mean of sin(phi) = (s1 - s3)/(s1 +
s3); its mean s1 and s3 give the Mohr circle, centre s = (s1 + s3)/2, radius
t = (s1 - s3)/2.  The envelope t = s sin(phi) + c cos(phi) is fitted by least
squares (slope and intercept with their standard errors), and through the
origin (c = 0).  Writes envelope.json and envelope.png beside the first
folder and prints the JSON."""
import json, os, sys
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_paths import read_path, windows  # noqa: E402


def peak(d, width=0.005):
    """mean s1, s3 over the window of the largest mean sin(phi)"""
    e = d["strain"]
    a, sphi = windows(e, (d["s1"] - d["s3"]) / (d["s1"] + d["s3"]), width, starts=True)
    k = int(np.argmax(sphi))
    return (float(windows(e, d["s1"], width)[k]), float(windows(e, d["s3"], width)[k]),
            float(a[k] + width / 2))


def fit(peaks):
    """the envelope of the circles of peaks [(s1, s3), ...]: phi and c with
    their standard errors (None with fewer than 3 circles), and phi through
    the origin"""
    s = np.array([(a + b) / 2 for a, b in peaks])
    t = np.array([(a - b) / 2 for a, b in peaks])
    A = np.vstack([s, np.ones_like(s)]).T
    (slope, icpt), res, _, _ = np.linalg.lstsq(A, t, rcond=None)
    phi = np.degrees(np.arcsin(slope))
    out = {"phi_deg": float(phi), "c_Pa": float(icpt / np.cos(np.radians(phi))),
           "phi_origin_deg": float(np.degrees(np.arcsin(np.dot(s, t) / np.dot(s, s))))}
    n = len(s)
    if n >= 3:
        sigma2 = float(np.sum((t - A @ np.array([slope, icpt])) ** 2)) / (n - 2)
        cov = sigma2 * np.linalg.inv(A.T @ A)
        out["phi_err_deg"] = float(np.degrees(np.sqrt(cov[0, 0]) / np.cos(np.radians(phi))))
        out["c_err_Pa"] = float(np.sqrt(cov[1, 1]) / np.cos(np.radians(phi)))
    return out


def main(folders):
    pk = []
    for f in folders:
        s1, s3, e = peak(read_path(f))
        pk.append({"folder": os.path.basename(os.path.normpath(f)), "s1": s1, "s3": s3,
                   "strain_at_peak": e,
                   "phi_deg": float(np.degrees(np.arcsin((s1 - s3) / (s1 + s3))))})
    res = {"peaks": pk, "envelope": fit([(p["s1"], p["s3"]) for p in pk])}
    base = os.path.dirname(os.path.abspath(folders[0]))
    json.dump(res, open(os.path.join(base, "envelope.json"), "w"), indent=1)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    th = np.linspace(0, np.pi, 200)
    for p in pk:
        c, r = (p["s1"] + p["s3"]) / 2, (p["s1"] - p["s3"]) / 2
        ax.plot(c + r * np.cos(th), r * np.sin(th), label="%s (%.1f°)" % (p["folder"], p["phi_deg"]))
    env = res["envelope"]
    smax = max(p["s1"] for p in pk)
    x = np.linspace(0, smax, 10)
    tphi = np.tan(np.radians(env["phi_deg"]))
    ax.plot(x, env["c_Pa"] + x * tphi, "k--", label="phi %.1f°, c %.0f Pa" % (env["phi_deg"], env["c_Pa"]))
    ax.set_xlabel("normal stress (Pa)")
    ax.set_ylabel("shear stress (Pa)")
    ax.set_aspect("equal")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(base, "envelope.png"), dpi=90)
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1:])
