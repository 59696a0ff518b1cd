"""The noise between seeds of the paths and of the Mohr-Coulomb envelope:
    /usr/bin/python3 examples/paths/ensemble.py OUT.json SEED_BASE SEED_BASE ...
Each SEED_BASE is a BASE of examples/paths/run.sh for one seed (SEED=...),
with any of out-PATH-small/ (PATH strain, undrained, meanp, stress, cyclic,
cyclic-strain, custom) and
out-strain-small-s250/, out-strain-small-s1000/ (SIGMA_C 250 and 1000; the
500 Pa member is out-strain-small/).  A committed reference folder
(reference-PATH-small, -s250, -s1000) is taken where the out- folder is
missing, so examples/paths itself is the seed 20051.  Writes OUT.json: per
path the numbers of plot_paths.summary() for each seed with their mean and
sample sd over the seeds; for the envelope each seed's peaks and fit
(envelope.fit) and the mean and sd of the peak angles and of phi and c."""
import json, os, sys
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from envelope import fit, peak  # noqa: E402
from plot_paths import read_path, summary  # noqa: E402

PATHS = ("strain", "undrained", "meanp", "stress", "cyclic", "cyclic-strain", "custom")
KEYS = ("qp_peak", "strain_at_qp_peak", "phi_peak_deg", "phi_last2pc_deg", "psi_max_deg",
        "max_abs_epsv", "median_abs_p_rel", "max_abs_p_rel_window", "du_last", "p_last",
        "qp_last", "e_last", "max_abs_vin_rel", "strain_last", "cyc_acc_first", "cyc_acc_last",
        "cyc_hyst_last_Pa", "cyc_work_mean_Pa", "cyc_secant_mean_Pa", "cyc_top_s1_last")


def folder(base, name):
    """out-NAME or, failing it, reference-NAME in base (None if neither)"""
    for pre in ("out-", "reference-"):
        f = os.path.join(base, pre + name)
        if os.path.isfile(os.path.join(f, "path.run_c.dat")):
            return f
    return None


def stats(values):
    """mean and sample sd (None for fewer than 2 values) of the non-None values"""
    v = np.array([x for x in values if x is not None], dtype=float)
    return {"n": int(len(v)), "mean": float(v.mean()) if len(v) else None,
            "sd": float(v.std(ddof=1)) if len(v) > 1 else None}


def main(out, bases):
    res = {"seeds": [os.path.normpath(b) for b in bases], "paths": {}, "envelope": {}}
    for p in PATHS:
        per = {}
        for b in bases:
            f = folder(b, p + "-small")
            if f:
                s = summary(read_path(f))
                per[os.path.normpath(b)] = {"folder": f, **{k: s.get(k) for k in KEYS}}
        res["paths"][p] = {"seeds": per,
                           **{k: stats([v[k] for v in per.values()]) for k in KEYS}}
    fams = {}
    for b in bases:
        fs = [folder(b, "strain-small-s250"), folder(b, "strain-small"),
              folder(b, "strain-small-s1000")]
        if None in fs:
            continue
        pk = []
        for f in fs:
            s1, s3, e = peak(read_path(f))
            pk.append({"folder": f, "s1": s1, "s3": s3, "strain_at_peak": e,
                       "phi_deg": float(np.degrees(np.arcsin((s1 - s3) / (s1 + s3))))})
        fams[os.path.normpath(b)] = {"peaks": pk, "fit": fit([(q["s1"], q["s3"]) for q in pk])}
    env = {"seeds": fams}
    if fams:
        for k, sc in enumerate((250, 500, 1000)):
            env["phi_peak_deg_%d" % sc] = stats([f["peaks"][k]["phi_deg"] for f in fams.values()])
        for k in ("phi_deg", "c_Pa", "phi_origin_deg"):
            env[k] = stats([f["fit"][k] for f in fams.values()])
        # all the seeds' circles in one fit
        env["pooled"] = fit([(q["s1"], q["s3"]) for f in fams.values() for q in f["peaks"]])
    res["envelope"] = env
    json.dump(res, open(out, "w"), indent=1)
    print(json.dumps({p: {k: res["paths"][p][k] for k in KEYS} for p in PATHS}, indent=1))
    print(json.dumps({k: v for k, v in env.items() if k != "seeds"}, indent=1))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
