#!/usr/bin/python3
"""Random sequential placement of N grains (Gaussian diameters, mean 0.9 mm,
sd 0.025 mm, cut at +-4 sd) shrunk by a factor s0, in a periodic cube
(geom box, volume fraction 0.64 once grown back to full size) or in a
cylinder of radius R and height H (geom cyl).  Writes a LAMMPS data file
(atom_style sphere) that bench/packing/in.pack grows into a dense packing.
usage: seed_positions.py box|cyl N out [R H]"""
import sys
import numpy as np

geom, N, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rng = np.random.default_rng(4711)
dmean, dsd, rho = 0.9e-3, 0.025e-3, 7500.0
d = dmean + dsd * np.clip(rng.standard_normal(N), -4, 4)
s0 = 0.70
ds = s0 * d
if geom == "box":
    L = (N * np.pi / 6 * np.mean(d**3) / 0.64) ** (1 / 3)
    lo = np.array([0.0, 0.0, 0.0]); hi = np.array([L, L, L]); per = True
else:
    R, H = float(sys.argv[4]), float(sys.argv[5])
    lo = np.array([-R - 1e-3, -R - 1e-3, -1e-3]); hi = np.array([R + 1e-3, R + 1e-3, 1.3 * H])
    per = False
cell = ds.max()
ncell = np.maximum(((hi - lo) / cell).astype(int), 1)
csize = (hi - lo) / ncell
grid = {}
pos = np.zeros((N, 3))
placed = 0
for k in range(N):
    for tries in range(100000):
        if per:
            p = lo + rng.random(3) * (hi - lo)
        else:
            rad = 0.5 * ds[k]
            while True:
                xy = (rng.random(2) * 2 - 1) * (R - rad)
                if xy @ xy <= (R - rad) ** 2:
                    break
            p = np.array([xy[0], xy[1], rad + rng.random() * (H - 2 * rad)])
        c = ((p - lo) / csize).astype(int)
        ok = True
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    cc = c + (dx, dy, dz)
                    if per:
                        cc = cc % ncell
                    for j in grid.get(tuple(cc), ()):
                        dd = p - pos[j]
                        if per:
                            dd -= np.round(dd / (hi - lo)) * (hi - lo)
                        if dd @ dd < (0.5 * (ds[k] + ds[j])) ** 2:
                            ok = False
                            break
                    if not ok: break
                if not ok: break
            if not ok: break
        if ok:
            pos[k] = p
            grid.setdefault(tuple(c % ncell if per else c), []).append(k)
            break
    else:
        sys.exit("could not place grain %d" % k)
with open(out, "w") as f:
    f.write("MEMBRANE bench seed: %s N=%d s0=%g (bench/packing/seed_positions.py)\n\n" % (geom, N, s0))
    f.write("%d atoms\n1 atom types\n\n" % N)
    for a, b, n in zip(lo, hi, "xyz"):
        f.write("%.10g %.10g %slo %shi\n" % (a, b, n, n))
    f.write("\nAtoms # sphere\n\n")
    for k in range(N):
        f.write("%d 1 %.10g %.1f %.10g %.10g %.10g\n" % (k + 1, ds[k], rho, *pos[k]))
