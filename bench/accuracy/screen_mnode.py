#!/usr/bin/python3
"""Screening of a heavier membrane (issue 20): the error of sigma/sigma0 in
the accuracy benchmark's deterministic window (eps <= 0.5 %, RMS against
the reference at 0.25 us with the nodes' true mass), not its ensemble
criteria, for in.compress -var mnode_scale F (the nodes F times heavier)
over dt, the stable dashpot with tshare N:

    /usr/bin/python3 bench/accuracy/screen_mnode.py [--scale small] [--tshare 3]
        [--scales 1,4] [--dts 3e-6,4e-6,5e-6,6e-6] [--strain 0.006]

Run (c) of the sample prepared by bench/triaxial_scene.py (seed 20051),
each run stored in bench/build like the benchmark's own.  Writes
bench/results/accuracy_mnode_screen.json."""
import os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)
import triaxial_scene as ts  # noqa: E402
from benchlib import arguments, stamp, write_json  # noqa: E402
from bench_accuracy import nprint, ratio_on  # noqa: E402

DREF = 0.25e-6


def main():
    ap = arguments(__doc__)
    ap.add_argument("--scale", default="small")
    ap.add_argument("--tshare", type=int, default=3)
    ap.add_argument("--scales", default="1,4")
    ap.add_argument("--dts", default="3e-6,4e-6,5e-6,6e-6")
    ap.add_argument("--strain", type=float, default=0.006)
    a = ap.parse_args()
    head = stamp()
    prep = ts.prepared(a.scale, 20051)
    grid = np.arange(0.002, 0.005 + 1e-12, 0.00025)

    def one(dt, f):
        tag, v = ts.with_tshare("mnode%g.dt%g" % (f, dt), dict(dt=dt, skin=0.2e-3, tdamp="stable", seed=0,
                                                                 mnode_scale=f, nprint=nprint(dt)), a.tshare)
        r = ts.compress(prep, "scr." + tag, strain_max=a.strain, run="c", **v)
        print("  %-24s %s cpu %.1f s" % (tag, "ok" if r["ok"] else "FAIL " + str(r["error"]),
                                         r["run"]["cpu_s"] if r["run"] else 0), flush=True)
        return r

    ref = one(DREF, 1)
    rref = ratio_on(grid, ref["curve"])
    rows = []
    for f in [float(x) for x in a.scales.split(",")]:
        for dt in [float(x) for x in a.dts.split(",")]:
            r = one(dt, f)
            c = ratio_on(grid, r["curve"]) if r["ok"] else None
            rms = float(np.sqrt(np.mean((c / rref - 1) ** 2))) if c is not None else None
            rows.append({"mnode_scale": f, "dt": dt, "ok": r["ok"], "error": r["error"], "det_rms": rms,
                         "cpu_s": r["run"]["cpu_s"] if r["run"] else None, "command": r["command"]})
            print("mnode_scale %g dt %g: deterministic-window RMS %s" % (
                f, dt, "%.2f %%" % (100 * rms) if rms is not None else "-"), flush=True)
    res = dict(head, scale=a.scale, run="c", tshare=a.tshare, dt_ref=DREF, strain_max=a.strain,
               window="sigma/sigma0 on eps 0.002-0.005 (step 0.00025), RMS of ratio/reference - 1",
               reference_command=ref["command"], rows=rows,
               note="deterministic window only: the ensemble criteria before and after the peak "
                    "(bench/accuracy) are not evaluated here")
    print("wrote", write_json("accuracy_mnode_screen.json", res))


if __name__ == "__main__":
    main()
