#!/usr/bin/python3
"""Random sequential placement of N grains (Gaussian diameters, mean 0.9 mm,
sd 0.025 mm, cut at +-4 sd) shrunk by a factor s0, in a periodic cube
(volume fraction 0.64 once grown back to full size).  Writes a LAMMPS data
file (atom_style sphere) that bench/packing/in.pack grows into a dense packing.
usage: seed_positions.py box N out"""
import sys
import numpy as np

if len(sys.argv) != 4 or sys.argv[1] != "box":
    sys.exit(__doc__)
geom, N, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rng = np.random.default_rng(4711)
dmean, dsd, rho = 0.9e-3, 0.025e-3, 7500.0
d = dmean + dsd * np.clip(rng.standard_normal(N), -4, 4)
s0 = 0.70
ds = s0 * d
L = (N * np.pi / 6 * np.mean(d**3) / 0.64) ** (1 / 3)
lo = np.array([0.0, 0.0, 0.0]); hi = np.array([L, L, L])
cell = ds.max()
ncell = np.maximum(((hi - lo) / cell).astype(int), 1)
csize = (hi - lo) / ncell
grid = {}
pos = np.zeros((N, 3))


def free(k, p, c):
    """no placed grain overlaps grain k at p (cell c) in the 27 cells around it"""
    for dc in np.ndindex(3, 3, 3):
        for j in grid.get(tuple((c + np.array(dc) - 1) % ncell), ()):
            dd = p - pos[j]
            dd -= np.round(dd / (hi - lo)) * (hi - lo)
            if dd @ dd < (0.5 * (ds[k] + ds[j])) ** 2:
                return False
    return True


for k in range(N):
    for tries in range(100000):
        p = lo + rng.random(3) * (hi - lo)
        c = ((p - lo) / csize).astype(int)
        if free(k, p, c):
            pos[k] = p
            grid.setdefault(tuple(c % ncell), []).append(k)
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
