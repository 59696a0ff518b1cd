#!/usr/bin/env python3
"""Ensemble statistics of the triaxial runs of several preparations (seeds).

    /usr/bin/python3 tools/triaxial_ensemble.py OUT1 OUT2 OUT3 ... [-o DIR]
        [--width 0.01] [--final 0.25]

Each OUTk is a triaxial output folder of examples/triaxial (one preparation,
i.e. one random seed) with curve files curve.run_X.dat, X = a (u0, tilt
free), b (u0, tilt frozen), c (2 u0, tilt free), d (2 u0, tilt frozen).  A
folder is called a "seed" below and named by its base name (#2, #3 appended
to repeated names).  Writes DIR/ensemble.json and DIR/ensemble.png (DIR: -o,
default the current directory) and prints a summary.

Reading.  tools/triaxial_analysis.py's read_curve (imported, not copied):
'#' lines (also headers repeated in the middle of a file by restarts and
redefinitions) are skipped and of the lines of one step the last is kept.
When read_curve fails on a line that does not parse (a run still writing its
last line), it is called again on a copy without the lines whose fields do
not all parse as numbers or whose number of fields differs from the most
common one (the number dropped is reported).  Rows whose strain, sigma/sigma0
("ratio") or volumetric strain ("epsv") is not finite are dropped; the rows
are ordered by strain.  Only strain, ratio and epsv are used.

Strain reached, complete runs, usable range.  reached = the largest strain of
the curve.  A run is "complete" when reached >= FINAL - END_TOL (FINAL =
--final = 0.25, END_TOL = 0.001: the last curve line lies a little below
the end strain).  A smoothed value at strain g (below) is "usable" for a run
when g <= limit, limit = max(FINAL, reached - w/2) for a complete run and
reached - w/2 otherwise: for a run still computing only full windows count;
at the end of a complete run the window is one-sided ([g - w/2, reached],
e.g. [0.245, 0.24997] at 0.25, centred near 0.2475).

Smoothing.  S_X(g) = the mean of the raw curve values (ratio or epsv) of the
points with strain in [g - w/2, g + w/2], w = --width (0.01); NaN for an
empty window (triaxial_analysis.smoothed gives 0 there and smooths only the
ratio, hence the own window_mean).  Grid: g = 0.005, 0.0075, ... (step
0.0025) up to the largest limit of all runs; each curve is NaN beyond its
own limit.

Statistics over seeds (the "stat" object): per_seed {seed: value}, n (seeds
with a value), mean, sd (sample standard deviation, ddof 1; null for n < 2),
se = sd / sqrt(n), significant = |mean| > 2 se (plain flag; null for n < 2
and for a degenerate sd <= 1e-12 max(1, |mean|), e.g. the same folder given
several times, flagged degenerate: true), significant_t95 = |mean| > t se
with t the two-sided 95 % Student quantile for n - 1 degrees of freedom
(null as above).  With n = 3 the plain 2 se flag is a two-sided level of
about 82 % only (t = 4.30 at 95 %).

ensemble[X]  (run letters present, with a usable grid point, in >= 2 seeds):
  seeds, grid (0.005 ... the smallest limit among them), ratio_mean,
  ratio_sd, epsv_mean, epsv_sd (mean and sample sd over the seeds of S_X at
  each grid point), n.

tilt_effect[P]  P = "ab" (b - a, rate u0) and "cd" (d - c, rate 2 u0), the
  frozen minus the free platen at equal rate, paired per seed (same
  preparation), for the seeds having both runs:
  ratio.windows, epsv.windows: a list of {eps, window [eps - w/2, eps + w/2],
  largest_reached, stat of S_Y(eps) - S_X(eps)} at eps = 0.05, 0.10, 0.15,
  0.20, 0.25 (each over the seeds where both runs are usable there), and,
  when some seed's pair does not reach 0.25, one more at the largest grid
  point usable for all its seeds that reach the grid at all (largest_reached:
  true);
  curve: grid, per_seed {seed: S_Y - S_X on the grid (null beyond)}, mean and
  n over the seeds present at each grid point.
rate_effect[P]  P = "ca" (c - a, tilt free) and "db" (d - b, tilt frozen),
  the same for the two rates; and start: the first 1 % of strain, per seed
  on the fine grid 0.0005, 0.0010, ... 0.0100 with window width 0.001 (both
  runs must reach 0.0105, else null): max_abs_diff = max |S_Y - S_X|,
  at_strain (its grid point), diff_at_max (S_Y - S_X there, signed);
  noise_X, noise_Y (keys with the run letters: noise_a, noise_c) = the
  sample sd of (raw ratio - its own window mean of width 0.001 centred at
  that point) over the raw points with strain <= 0.01; pts_X, pts_Y (pts_a,
  pts_c) = the median number of raw points per fine window;
  window_noise = sqrt(noise_X^2/pts_X + noise_Y^2/pts_Y) (the sd of the
  difference of two window means if the points were independent);
  max_over_noise = max_abs_diff / noise_X, max_over_window_noise =
  max_abs_diff / window_noise; within_noise = max_abs_diff <= 2 noise_X
  (the start is rate independent within the single-point noise); and stat
  objects over the seeds of max_abs_diff, noise_X and max_over_noise.
rerise[X]  per_seed_detail[seed]: early = the mean raw ratio of the points
  with strain in [0.14, 0.16]; late = the mean over [0.24, 0.25] if the run
  is complete, else over the largest window available, [reached - 0.01,
  reached] (late_complete: false; needs reached - 0.01 >= 0.16); rerise =
  late - early; the early window needs reached >= 0.16 - END_TOL; n_early,
  n_late points; the stat of rerise over seeds (per_seed, n, mean, ... in
  rerise[X] itself); all_complete (every late window was [0.24, 0.25]).
peak[X]  per_seed_detail[seed]: value, the largest S_X(g) of the ratio over
  the usable grid (from 0.005 on), and strain, its grid point; at_end: true
  when that is the last usable grid point (the curve still rises there, no
  interior peak); value and strain: stat objects of these over seeds.
noise[X]  per_seed_detail[seed]: the raw ratio points are cut into the
  windows [k w, (k + 1) w), k = 1, 2, ... (the start window [0, w) left
  out: it holds the rise from the preparation's load) up to (k + 1) w <=
  reached + END_TOL; window_sd = the mean over these windows of the sample
  sd of the points in each (windows of >= 3 points), the single-run noise
  figure, which includes the curve's own change across a window;
  window_sd_detrended = the same about a straight line fitted in each
  window (ddof 2, >= 4 points); windows (their number), points_per_window
  (mean); window_sd and window_sd_detrended: stat objects over seeds.
noise_overall: the mean of window_sd and of window_sd_detrended over all
  seeds and runs, curves (their number).
width, final; grid [0.005, its last point, 0.0025]; folders: label, path,
runs (found), reached, complete and lines_dropped per run; runs_found: run
letters and the seeds having each; warnings (folders missing or empty,
lines dropped, a folder given twice).
The figure: left, sigma/sigma0 vs strain, S_X of every seed (thin lines) and
for ensemble letters the mean +- sd band; right, the b - a difference
S_b - S_a per seed (thin) and its mean over seeds (thick; drawn only where
all the seeds that have a value somewhere have one), the report windows
dotted.
"""
import argparse
import glob
import json
import math
import os
import re
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import triaxial_analysis as ta  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402  (Agg: set by triaxial_analysis)

GRID_FROM = 0.005
GRID_STEP = 0.0025
WINDOWS = (0.05, 0.10, 0.15, 0.20, 0.25)
END_TOL = 0.001
RERISE_EARLY = (0.14, 0.16)
RERISE_LATE = (0.24, 0.25)
FINE_STEP, FINE_TO, FINE_WIDTH = 0.0005, 0.01, 0.001
TILT_PAIRS = (("ab", "a", "b"), ("cd", "c", "d"))
RATE_PAIRS = (("ca", "a", "c"), ("db", "b", "d"))
DEGENERATE = 1e-12
# two-sided 95 % Student t quantiles, 1 ... 30 degrees of freedom (then 1.96)
T95 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
       2.060, 2.056, 2.052, 2.048, 2.045, 2.042)
EPS = 1e-9


# ---------------------------------------------------------------- reading

def _clean_copy(path):
    """the lines of path without data lines that do not parse or whose field
    count differs from the most common one; returns (text, dropped)"""
    with open(path) as f:
        lines = f.read().splitlines(True)
    counts = {}
    parsed = []
    for line in lines:
        if line.startswith("#") or not line.strip():
            parsed.append(None)
            continue
        try:
            n = len([float(v) for v in line.split()])
        except ValueError:
            n = -1
        parsed.append(n)
        if n > 0:
            counts[n] = counts.get(n, 0) + 1
    common = max(counts, key=counts.get) if counts else None
    keep, dropped = [], 0
    for line, n in zip(lines, parsed):
        if n is None or n == common:
            keep.append(line if line.endswith("\n") else line + "\n")
        else:
            dropped += 1
    return "".join(keep), dropped


def load_curve(path):
    """(curve {strain, ratio, epsv}, lines dropped) or (None, dropped)"""
    dropped = 0
    try:
        c = ta.read_curve(path)
    except (ValueError, IndexError):
        text, dropped = _clean_copy(path)
        fd, tmp = tempfile.mkstemp(suffix=".dat")
        try:
            with os.fdopen(fd, "w") as f:
                f.write(text)
            c = ta.read_curve(tmp)
        finally:
            os.unlink(tmp)
    if c is None or any(k not in c for k in ("strain", "ratio", "epsv")):
        return None, dropped
    s, r, v = (np.asarray(c[k], float) for k in ("strain", "ratio", "epsv"))
    ok = np.isfinite(s) & np.isfinite(r) & np.isfinite(v)
    dropped += int((~ok).sum())
    s, r, v = s[ok], r[ok], v[ok]
    if s.size < 2:
        return None, dropped
    o = np.argsort(s, kind="stable")
    return {"strain": s[o], "ratio": r[o], "epsv": v[o]}, dropped


def prepare(c, width, final):
    s = c["strain"]
    c["reached"] = float(s.max())
    c["complete"] = bool(c["reached"] >= final - END_TOL)
    c["limit"] = max(final, c["reached"] - width / 2) if c["complete"] else c["reached"] - width / 2
    return c


def read_folders(paths, width, final, warnings):
    seeds = []      # [(label, path, {run: curve}, info)]
    used = {}
    real = {}
    for p in paths:
        base = os.path.basename(os.path.normpath(p)) or p
        k = used.get(base, 0) + 1
        used[base] = k
        label = base if k == 1 else f"{base}#{k}"
        rp = os.path.realpath(p)
        if rp in real:
            warnings.append(f"{label} is the same folder as {real[rp]}: the seeds are not independent")
        real.setdefault(rp, label)
        info = {"label": label, "path": p, "runs": [], "reached": {}, "complete": {},
                "lines_dropped": {}}
        runs = {}
        if not os.path.isdir(p):
            warnings.append(f"{p}: no such folder")
        for f in sorted(glob.glob(os.path.join(p, "curve.run_*.dat"))):
            m = re.search(r"curve\.run_(\w)\.dat$", f)
            if not m:
                continue
            run = m.group(1)
            c, dropped = load_curve(f)
            if dropped:
                info["lines_dropped"][run] = dropped
                warnings.append(f"{label} run {run}: {dropped} malformed or incomplete lines dropped")
            if c is None:
                warnings.append(f"{label} run {run}: no usable data")
                continue
            runs[run] = prepare(c, width, final)
            info["runs"].append(run)
            info["reached"][run] = runs[run]["reached"]
            info["complete"][run] = runs[run]["complete"]
        if not runs and os.path.isdir(p):
            warnings.append(f"{label}: no curve.run_X.dat with data")
        seeds.append((label, p, runs, info))
    return seeds


# ---------------------------------------------------------------- numbers

def window_mean(s, y, centres, width):
    """mean of y over s in [g - width/2, g + width/2] for every centre g (s
    sorted); NaN where empty; also the counts"""
    g = np.atleast_1d(np.asarray(centres, float))
    cs = np.concatenate([[0.0], np.cumsum(y)])
    lo = np.searchsorted(s, g - width / 2 - EPS * 1e-3, side="left")
    hi = np.searchsorted(s, g + width / 2 + EPS * 1e-3, side="right")
    n = hi - lo
    with np.errstate(invalid="ignore", divide="ignore"):
        m = np.where(n > 0, (cs[hi] - cs[lo]) / np.maximum(n, 1), np.nan)
    return m, n


def smooth(c, key, grid, width):
    m, _ = window_mean(c["strain"], c[key], grid, width)
    m = np.array(m, float)
    m[np.asarray(grid) > c["limit"] + EPS] = np.nan
    return m


def make_grid(upto, start=GRID_FROM, step=GRID_STEP):
    if upto < start - EPS:
        return np.zeros(0)
    n = int(math.floor((upto - start) / step + 1e-6)) + 1
    return np.round(start + step * np.arange(n), 8)


def fin(x):
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def stat(per_seed):
    vals = [float(v) for v in per_seed.values() if fin(v)]
    n = len(vals)
    out = {"per_seed": {k: (float(v) if fin(v) else None) for k, v in per_seed.items()},
           "n": n, "mean": None, "sd": None, "se": None, "significant": None,
           "significant_t95": None, "degenerate": False}
    if n == 0:
        return out
    mean = math.fsum(vals) / n
    out["mean"] = mean
    if n >= 2:
        sd = math.sqrt(math.fsum((v - mean) ** 2 for v in vals) / (n - 1))
        se = sd / math.sqrt(n)
        out["sd"], out["se"] = sd, se
        if sd <= DEGENERATE * max(1.0, abs(mean)):
            out["degenerate"] = True
        else:
            t = T95[n - 2] if n - 2 < len(T95) else 1.96
            out["significant"] = bool(abs(mean) > 2.0 * se)
            out["significant_t95"] = bool(abs(mean) > t * se)
    return out


def raw_mean(c, lo, hi):
    s = c["strain"]
    m = (s >= lo - EPS * 1e-3) & (s <= hi + EPS * 1e-3)
    return (float(c["ratio"][m].mean()) if m.any() else None), int(m.sum())


def ensemble(seeds, grid, width):
    out = {}
    letters = sorted({r for _, _, runs, _ in seeds for r in runs})
    for X in letters:
        have = [(lab, runs[X]) for lab, _, runs, _ in seeds
                if X in runs and runs[X]["limit"] >= GRID_FROM - EPS]
        if len(have) < 2:
            continue
        g = grid[grid <= min(c["limit"] for _, c in have) + EPS]
        e = {"seeds": [lab for lab, _ in have], "grid": g.tolist(), "n": len(have)}
        for key in ("ratio", "epsv"):
            M = np.array([smooth(c, key, g, width) for _, c in have])
            e[key + "_mean"] = M.mean(axis=0).tolist()
            e[key + "_sd"] = M.std(axis=0, ddof=1).tolist()
        out[X] = e
    return out


def pair_effect(seeds, X, Y, grid, width):
    """Y - X per seed at the report windows and on the grid"""
    pairs = [(lab, runs[X], runs[Y]) for lab, _, runs, _ in seeds if X in runs and Y in runs]
    if not pairs:
        return None
    res = {"seeds": [lab for lab, _, _ in pairs]}
    lim = {lab: min(cx["limit"], cy["limit"]) for lab, cx, cy in pairs}
    usable = [v for v in lim.values() if v >= GRID_FROM - EPS]
    ends = grid[grid <= min(usable) + EPS] if usable else grid[:0]
    eps_list = [(e, False) for e in WINDOWS]
    if any(lim[lab] < WINDOWS[-1] - EPS for lab in lim) and ends.size \
            and all(abs(ends[-1] - e) > EPS for e in WINDOWS):
        eps_list.append((float(ends[-1]), True))
    for key in ("ratio", "epsv"):
        wl = []
        for e, largest in eps_list:
            per = {}
            for lab, cx, cy in pairs:
                if e <= lim[lab] + EPS:
                    per[lab] = float(smooth(cy, key, [e], width)[0] - smooth(cx, key, [e], width)[0])
            d = {"eps": e, "window": [round(e - width / 2, 8), round(e + width / 2, 8)],
                 "largest_reached": largest}
            d.update(stat(per))
            wl.append(d)
        res[key] = {"windows": wl}
    D = {lab: smooth(cy, "ratio", grid, width) - smooth(cx, "ratio", grid, width)
         for lab, cx, cy in pairs}
    M = np.array(list(D.values()))
    n = np.isfinite(M).sum(axis=0)
    with np.errstate(invalid="ignore"):
        mean = np.where(n > 0, np.nansum(M, axis=0) / np.maximum(n, 1), np.nan)
    res["curve"] = {"grid": grid.tolist(), "per_seed": {k: v.tolist() for k, v in D.items()},
                    "mean": mean.tolist(), "n": n.tolist()}
    return res


def start_effect(seeds, X, Y):
    """the first 1 % of strain: Y - X on the fine grid, and the noise there"""
    fine = np.round(FINE_STEP * np.arange(1, int(round(FINE_TO / FINE_STEP)) + 1), 8)
    per = {}
    for lab, _, runs, _ in seeds:
        if X not in runs or Y not in runs:
            continue
        cx, cy = runs[X], runs[Y]
        if min(cx["reached"], cy["reached"]) < FINE_TO + FINE_WIDTH / 2 - EPS:
            per[lab] = None
            continue
        mx, nx = window_mean(cx["strain"], cx["ratio"], fine, FINE_WIDTH)
        my, ny = window_mean(cy["strain"], cy["ratio"], fine, FINE_WIDTH)
        d = my - mx
        if not np.any(np.isfinite(d)):
            per[lab] = None
            continue
        i = int(np.nanargmax(np.abs(d)))
        r = {"max_abs_diff": float(abs(d[i])), "at_strain": float(fine[i]),
             "diff_at_max": float(d[i])}
        for name, c, cnt in ((X, cx, nx), (Y, cy, ny)):
            s = c["strain"]
            m = s <= FINE_TO + EPS
            sm, _ = window_mean(s, c["ratio"], s[m], FINE_WIDTH)
            res = c["ratio"][m] - sm
            r["noise_" + name] = float(res.std(ddof=1)) if res.size >= 3 else None
            r["pts_" + name] = float(np.median(cnt))
        nX, nY, pX, pY = r["noise_" + X], r["noise_" + Y], r["pts_" + X], r["pts_" + Y]
        if fin(nX) and fin(nY) and pX > 0 and pY > 0:
            wn = math.sqrt(nX ** 2 / pX + nY ** 2 / pY)
            r["window_noise"] = wn
            r["max_over_window_noise"] = r["max_abs_diff"] / wn if wn > 0 else None
        else:
            r["window_noise"] = r["max_over_window_noise"] = None
        r["max_over_noise"] = r["max_abs_diff"] / nX if fin(nX) and nX > 0 else None
        r["within_noise"] = bool(r["max_abs_diff"] <= 2.0 * nX) if fin(nX) else None
        per[lab] = r
    if not per:
        return None
    out = {"fine_grid": [float(fine[0]), float(fine[-1]), FINE_STEP], "width": FINE_WIDTH,
           "per_seed": per}
    for k in ("max_abs_diff", "noise_" + X, "max_over_noise"):
        out[k] = stat({lab: (v[k] if v else None) for lab, v in per.items()})
    return out


def rerise(seeds):
    out = {}
    for X in sorted({r for _, _, runs, _ in seeds for r in runs}):
        per, vals = {}, {}
        for lab, _, runs, _ in seeds:
            if X not in runs:
                continue
            c = runs[X]
            r = {"early_window": list(RERISE_EARLY), "early": None, "late": None,
                 "late_window": None, "late_complete": None, "rerise": None}
            if c["reached"] >= RERISE_EARLY[1] - END_TOL:
                r["early"], r["n_early"] = raw_mean(c, *RERISE_EARLY)
                if c["complete"] and c["reached"] >= RERISE_LATE[1] - END_TOL:
                    lw, r["late_complete"] = list(RERISE_LATE), True
                elif c["reached"] - 0.01 >= RERISE_EARLY[1] - EPS:
                    lw, r["late_complete"] = [c["reached"] - 0.01, c["reached"]], False
                else:
                    lw = None
                if lw:
                    r["late_window"] = lw
                    r["late"], r["n_late"] = raw_mean(c, *lw)
                    if fin(r["early"]) and fin(r["late"]):
                        r["rerise"] = r["late"] - r["early"]
            per[lab] = r
            vals[lab] = r["rerise"]
        if per:
            o = {"per_seed_detail": per}
            o.update(stat(vals))
            o["all_complete"] = all(r["late_complete"] is True for r in per.values())
            out[X] = o
    return out


def peaks(seeds, grid, width):
    out = {}
    for X in sorted({r for _, _, runs, _ in seeds for r in runs}):
        per, val, at = {}, {}, {}
        for lab, _, runs, _ in seeds:
            if X not in runs:
                continue
            sm = smooth(runs[X], "ratio", grid, width)
            ok = np.flatnonzero(np.isfinite(sm))
            if not ok.size:
                per[lab] = None
                continue
            i = int(ok[np.argmax(sm[ok])])
            per[lab] = {"value": float(sm[i]), "strain": float(grid[i]), "at_end": bool(i == ok[-1])}
            val[lab], at[lab] = per[lab]["value"], per[lab]["strain"]
        if per:
            out[X] = {"per_seed_detail": per, "value": stat(val), "strain": stat(at)}
    return out


def noise(seeds, width):
    out = {}
    allsd, alldt = [], []
    for X in sorted({r for _, _, runs, _ in seeds for r in runs}):
        per, sd, dt = {}, {}, {}
        for lab, _, runs, _ in seeds:
            if X not in runs:
                continue
            c = runs[X]
            s, r = c["strain"], c["ratio"]
            sds, dts, npts = [], [], []
            k = 1
            while (k + 1) * width <= c["reached"] + END_TOL:
                m = (s >= k * width - EPS * 1e-3) & (s < (k + 1) * width - EPS * 1e-3)
                if m.sum() >= 3:
                    sds.append(float(r[m].std(ddof=1)))
                    npts.append(int(m.sum()))
                if m.sum() >= 4:
                    p = np.polyfit(s[m] - s[m].mean(), r[m], 1)
                    res = r[m] - np.polyval(p, s[m] - s[m].mean())
                    dts.append(float(math.sqrt(np.sum(res ** 2) / (m.sum() - 2))))
                k += 1
            d = {"windows": len(sds),
                 "window_sd": float(np.mean(sds)) if sds else None,
                 "window_sd_detrended": float(np.mean(dts)) if dts else None,
                 "points_per_window": float(np.mean(npts)) if npts else None}
            per[lab] = d
            sd[lab], dt[lab] = d["window_sd"], d["window_sd_detrended"]
            if sds:
                allsd.append(d["window_sd"])
            if dts:
                alldt.append(d["window_sd_detrended"])
        if per:
            out[X] = {"per_seed_detail": per, "window_sd": stat(sd), "window_sd_detrended": stat(dt)}
    overall = {"window_sd": float(np.mean(allsd)) if allsd else None,
               "window_sd_detrended": float(np.mean(alldt)) if alldt else None,
               "curves": len(allsd)}
    return out, overall


def analyse(paths, width=0.01, final=0.25):
    warnings = []
    seeds = read_folders(paths, width, final, warnings)
    limits = [c["limit"] for _, _, runs, _ in seeds for c in runs.values()]
    grid = make_grid(max(limits)) if limits else np.zeros(0)
    found = {}
    for lab, _, runs, _ in seeds:
        for r in runs:
            found.setdefault(r, []).append(lab)
    res = {"width": width, "final": final, "grid": [GRID_FROM, float(grid[-1]) if grid.size else None,
                                                    GRID_STEP],
           "folders": [info for _, _, _, info in seeds],
           "runs_found": {r: found[r] for r in sorted(found)},
           "warnings": warnings}
    res["ensemble"] = ensemble(seeds, grid, width)
    res["tilt_effect"] = {}
    for P, X, Y in TILT_PAIRS:
        e = pair_effect(seeds, X, Y, grid, width)
        if e:
            res["tilt_effect"][P] = e
    res["rate_effect"] = {}
    for P, X, Y in RATE_PAIRS:
        e = pair_effect(seeds, X, Y, grid, width)
        if e:
            e["start"] = start_effect(seeds, X, Y)
            res["rate_effect"][P] = e
    res["rerise"] = rerise(seeds)
    res["peak"] = peaks(seeds, grid, width)
    res["noise"], res["noise_overall"] = noise(seeds, width)
    return res, seeds, grid


# ---------------------------------------------------------------- output

def clean(o):
    """NaN and inf -> None, numpy scalars -> Python"""
    if isinstance(o, dict):
        return {str(k): clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [clean(v) for v in o]
    if isinstance(o, (np.floating, float)):
        return float(o) if math.isfinite(o) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, np.bool_):
        return bool(o)
    return o


def fmt(st, digits=4):
    if st is None or st.get("mean") is None:
        return "n/a"
    f = f"{{:+.{digits}f}}"
    t = f.format(st["mean"])
    if st["sd"] is None:
        return t + f"  (n={st['n']}, no sd)"
    flag = ("degenerate sd 0" if st["degenerate"]
            else "significant" if st["significant"] else "not significant")
    return t + f" sd {st['sd']:.{digits}f} se {st['se']:.{digits}f} n={st['n']}  {flag}"


def summary(res):
    L = []
    L.append(f"seeds: {', '.join(f['label'] for f in res['folders'])}")
    for f in res["folders"]:
        rs = ", ".join(f"{r} {f['reached'][r]:.4f}{'' if f['complete'][r] else ' (incomplete)'}"
                       for r in f["runs"])
        L.append(f"  {f['label']}: {rs or 'no runs'}")
    for w in res["warnings"]:
        L.append(f"warning: {w}")
    L.append(f"ensemble (>= 2 seeds): {', '.join(res['ensemble']) or 'none'}; "
             f"window width {res['width']}")
    def windows(e):
        for key in ("ratio", "epsv"):
            for w in e[key]["windows"]:
                tag = " (largest reached)" if w["largest_reached"] else ""
                L.append(f"  {key:5s} at {w['eps']:.4f}{tag}: {fmt(w)}")

    for P, e in res["tilt_effect"].items():
        L.append(f"tilt effect {P[1]} - {P[0]} (paired per seed):")
        windows(e)
    for P, e in res["rate_effect"].items():
        L.append(f"rate effect {P[0]} - {P[1]}:")
        windows(e)
        st = e.get("start")
        if st:
            for lab, v in st["per_seed"].items():
                if v is None:
                    L.append(f"  first 1 %, {lab}: not reached")
                    continue
                nz, wn = v["noise_" + P[1]], v["window_noise"]
                verdict = {True: "within", False: "beyond", None: "?"}[v["within_noise"]]
                L.append(f"  first 1 %, {lab}: max |{P[0]} - {P[1]}| {v['max_abs_diff']:.4f} at "
                         f"{v['at_strain']:.4f}; noise of {P[1]} "
                         f"{'n/a' if nz is None else f'{nz:.4f}'}, of a window difference "
                         f"{'n/a' if wn is None else f'{wn:.4f}'}: {verdict} 2 x noise")
    for X, r in res["rerise"].items():
        note = ("" if r["all_complete"]
                else "  (not all to 25 %: late window = last 1 % reached for some)")
        L.append(f"re-rise {X} (mean [0.24,0.25] - mean [0.14,0.16]): {fmt(r)}{note}")
    for X, p in res["peak"].items():
        ends = [lab for lab, v in p["per_seed_detail"].items() if v and v["at_end"]]
        note = f"  (at the end of the curve: {', '.join(ends)})" if ends else ""
        L.append(f"peak {X}: value {fmt(p['value'], 3)}; strain {fmt(p['strain'], 4)}{note}")
    no = res["noise_overall"]
    if no["window_sd"] is not None:
        L.append(f"single-run noise (sd of raw sigma/sigma0 in {res['width']} windows): "
                 f"{no['window_sd']:.4f}, detrended {no['window_sd_detrended']:.4f} "
                 f"({no['curves']} curves)")
    return "\n".join(L)


def plot(res, seeds, grid, width, path):
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 4.6))
    colors = {"a": "C0", "b": "C1", "c": "C2", "d": "C3"}
    letters = sorted({r for _, _, runs, _ in seeds for r in runs})
    for i, X in enumerate(letters):
        col = colors.get(X, f"C{4 + i}")
        for lab, _, runs, _ in seeds:
            if X in runs:
                a0.plot(grid, smooth(runs[X], "ratio", grid, width), color=col, lw=0.6, alpha=0.6)
        e = res["ensemble"].get(X)
        lbl = ta.LABEL.get(X, X)
        if e:
            g = np.array(e["grid"])
            m, s = np.array(e["ratio_mean"]), np.array(e["ratio_sd"])
            a0.fill_between(g, m - s, m + s, color=col, alpha=0.25, lw=0)
            a0.plot(g, m, color=col, lw=1.6, label=f"{lbl}: mean $\\pm$ sd, {e['n']} seeds")
        else:
            a0.plot([], [], color=col, lw=0.6, label=f"{lbl}: single seed")
    a0.set_xlabel("axial strain")
    a0.set_ylabel(r"$\sigma/\sigma_0$ (mean over %g strain)" % width)
    a0.set_xlim(0, None)
    if letters:
        a0.legend(fontsize=7)
    a0.set_title("sigma/sigma0: seeds (thin) and ensemble", fontsize=9)
    e = res["tilt_effect"].get("ab")
    if e:
        g = np.array(e["curve"]["grid"])
        for lab, v in e["curve"]["per_seed"].items():
            a1.plot(g, np.array(v, float), lw=0.7, alpha=0.7, label=lab)
        # the mean where every seed with a value anywhere has one (a constant set)
        n = np.array(e["curve"]["n"])
        m = np.array(e["curve"]["mean"], float)
        m[n < max(n.max() if n.size else 0, 1)] = np.nan
        a1.plot(g, m, color="k", lw=1.8, label=f"mean over seeds ({n.max() if n.size else 0})")
        for w in WINDOWS:
            a1.axvline(w, color="0.6", lw=0.5, ls=":")
        a1.axhline(0, color="k", lw=0.5)
        a1.legend(fontsize=7)
    else:
        a1.text(0.5, 0.5, "no seed with both runs a and b", ha="center", transform=a1.transAxes)
    a1.set_xlabel("axial strain")
    a1.set_ylabel(r"$d_{ab}$ = ratio$_b$ - ratio$_a$")
    a1.set_title("tilt effect at rate u0 (frozen - free), per seed", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", help="triaxial output folders, one per seed")
    ap.add_argument("-o", dest="outdir", default=".", help="output folder (default .)")
    ap.add_argument("--width", type=float, default=0.01, help="smoothing window (strain)")
    ap.add_argument("--final", type=float, default=0.25, help="end strain of a complete run")
    a = ap.parse_args(argv)
    res, seeds, grid = analyse(a.folders, a.width, a.final)
    os.makedirs(a.outdir, exist_ok=True)
    res = clean(res)
    with open(os.path.join(a.outdir, "ensemble.json"), "w") as f:
        json.dump(res, f, indent=1, allow_nan=False)
    plot(res, seeds, grid, a.width, os.path.join(a.outdir, "ensemble.png"))
    print(summary(res))
    print(f"wrote {os.path.join(a.outdir, 'ensemble.json')} and ensemble.png")
    return res


if __name__ == "__main__":
    main()
