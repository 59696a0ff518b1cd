#!/usr/bin/env python3
"""Writes data.membrane-granular: 32 spheres of the reference scene (type 1
grains d=0.9 mm rho=7500, type 2 membrane-like nodes d=1 mm rho=100) on a
jittered lattice with overlaps of up to ~2 % of d, random velocities and
spins, for the force-style regression tests of granular styles."""
import random

random.seed(20250204)
lines = []
n = 0
a = 0.00089  # lattice spacing < diameter -> overlapping neighbours
atoms, vels = [], []
for ix in range(4):
    for iy in range(4):
        for iz in range(2):
            n += 1
            t = 2 if iz == 1 and ix % 2 == 0 else 1
            d, rho = (1.0e-3, 100.0) if t == 2 else (0.9e-3, 7500.0)
            x = ix * a + random.uniform(-2e-5, 2e-5)
            y = iy * a + random.uniform(-2e-5, 2e-5)
            z = iz * a + random.uniform(-2e-5, 2e-5)
            atoms.append(f"{n} {t} {d:.6g} {rho:.6g} {x:.9e} {y:.9e} {z:.9e}")
            v = [random.uniform(-0.05, 0.05) for _ in range(3)]
            w = [random.uniform(-50.0, 50.0) for _ in range(3)]
            vels.append(f"{n} " + " ".join(f"{c:.9e}" for c in v + w))
with open("data.membrane-granular", "w") as f:
    f.write("LAMMPS data file: granular test configuration (make_granular_data.py)\n\n")
    f.write(f"{n} atoms\n2 atom types\n\n")
    f.write(f"-0.002 0.005 xlo xhi\n-0.002 0.005 ylo yhi\n-0.002 0.003 zlo zhi\n\n")
    f.write("Atoms # sphere\n\n" + "\n".join(atoms) + "\n\nVelocities\n\n" + "\n".join(vels) + "\n")
