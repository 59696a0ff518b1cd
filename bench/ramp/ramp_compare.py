#!/usr/bin/env python3
"""Compares the starts of runs (a) and (c) for each ramp length of
bench/ramp/ramp_sweep.sh:

    /usr/bin/python3 bench/ramp/ramp_compare.py OUTDIR

For each OUTDIR/ramp<R>/ and OUTDIR/affine/ (in.run's default start, the
velocity field of a uniform compression, listed as ramp "affine") with
curve.run_a.dat and curve.run_c.dat: the first
point's sigma/sigma0, the largest sigma/sigma0 below 0.1 % strain (the
impact stress of a sudden start shows there), and on a grid of 0.05 %
strain from 0.05 % to the strain reached (curves smoothed over 0.05 %) the
largest and the rms |c - a|, against the noise of one curve (rms of a
minus its 0.2 % running mean, from 0.4 % strain on, where the mean rise is
slow).  Writes OUTDIR/ramp.json and ramp.png."""
import glob
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.dirname(HERE), os.path.join(HERE, "..", "..", "tools")]
import triaxial_analysis as ta  # noqa: E402
from benchlib import arguments, figure, save, write_json  # noqa: E402


def main():
    ap = arguments(__doc__)
    ap.add_argument("outdir")
    a = ap.parse_args()
    res = {}
    fig, ax = figure(figsize=(6.5, 4.5))
    dirs = sorted((d for d in glob.glob(os.path.join(a.outdir, "ramp*"))
                   if os.path.isdir(d) and re.fullmatch(r"ramp[0-9.e-]+", os.path.basename(d))),
                  key=lambda d: float(re.sub("^ramp", "", os.path.basename(d))))
    if os.path.isdir(os.path.join(a.outdir, "affine")):
        dirs.insert(0, os.path.join(a.outdir, "affine"))
    for d in dirs:
        name = os.path.basename(d)
        ramp = "affine" if name == "affine" else float(re.sub("^ramp", "", name))
        ca = ta.read_curve(os.path.join(d, "curve.run_a.dat"))
        cc = ta.read_curve(os.path.join(d, "curve.run_c.dat"))
        if ca is None or cc is None:
            continue
        smax = min(ca["strain"].max(), cc["strain"].max())
        grid = np.arange(0.0005, smax - 0.00025, 0.0005)
        sa, sc = ta.smoothed(ca, grid, 0.0005), ta.smoothed(cc, grid, 0.0005)
        diff = sc - sa
        # noise of one curve where it is smooth on average (0.4 % to the end)
        late = ca["strain"] >= 0.004
        noise = float(np.sqrt(np.mean((ca["ratio"][late] -
                                       ta.smoothed(ca, ca["strain"][late], 0.002)) ** 2)))
        r = {"ramp": ramp, "first_a": float(ca["ratio"][0]), "first_c": float(cc["ratio"][0]),
             "max_below_0.001_a": float(ca["ratio"][ca["strain"] < 0.001].max()),
             "max_below_0.001_c": float(cc["ratio"][cc["strain"] < 0.001].max()),
             "max_abs_c_minus_a": float(np.abs(diff).max()),
             "at_strain": float(grid[np.argmax(np.abs(diff))]),
             "rms_c_minus_a": float(np.sqrt(np.mean(diff ** 2))),
             "noise_rms_a": noise, "strain_reached": float(smax)}
        res[str(ramp)] = r
        l, = ax.plot(ca["strain"], ca["ratio"], lw=0.8, label="ramp %s: (a)" % ramp)
        ax.plot(cc["strain"], cc["ratio"], lw=0.8, ls="--", color=l.get_color(), label="(c)")
        print("ramp %-7s first a/c %.3f/%.3f  max<0.1%% a/c %.3f/%.3f  |c-a| max %.4f at %.4f,"
              " rms %.4f; noise of (a) %.4f" % (str(ramp), r["first_a"], r["first_c"],
                                                r["max_below_0.001_a"], r["max_below_0.001_c"],
                                                r["max_abs_c_minus_a"], r["at_strain"],
                                                r["rms_c_minus_a"], noise))
    ax.set_xlabel("axial strain")
    ax.set_ylabel(r"$\sigma/\sigma_0$")
    ax.legend(fontsize=6, ncol=2)
    save(fig, os.path.join(a.outdir, "ramp.png"), dpi=120)
    write_json("ramp.json", res, a.outdir)


if __name__ == "__main__":
    main()
