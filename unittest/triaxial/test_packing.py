#!/usr/bin/env python3
"""tools/triaxial_packing.py on a synthetic sample: grains on a simple cubic
lattice (spacing a, diameter a: volume fraction pi/6 in any region much
larger than a) inside a ring of membrane nodes; f_core and the radial
profile must give pi/6 within the sampling error, f_sample the grain
volume over pi Rc^2 H0 exactly."""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "triaxial_packing.py")


def write_sample(d, a=1e-3, R=12e-3, H=20e-3, dnode=1e-3):
    atoms = []
    n = int(R / a) + 1
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            for k in range(int(H / a)):
                x, y, z = i * a, j * a, (k + 0.5) * a
                if math.hypot(x, y) + 0.5 * a <= R - 0.5 * dnode:
                    atoms.append((1, x, y, z, a))
    Rm = R
    for k in range(200):
        t = 2 * math.pi * k / 200
        atoms.append((2, Rm * math.cos(t), Rm * math.sin(t), 0.0, dnode))
    with open(os.path.join(d, "prep.data"), "w") as f:
        f.write("synthetic\n\n%d atoms\n2 atom types\n\nAtoms # hybrid\n\n" % len(atoms))
        for m, (t, x, y, z, dd) in enumerate(atoms):
            f.write("%d %d %.10g %.10g %.10g %g 7500 0 0 0 0\n" % (m + 1, t, x, y, z, dd))
        f.write("\nVelocities\n\n")
    with open(os.path.join(d, "prep.vars"), "w") as f:
        f.write("variable H0 equal %.10g\nvariable f0 equal 0.5\n" % H)
    ng = sum(1 for t in atoms if t[0] == 1)
    return ng * math.pi / 6 * a ** 3 / (math.pi * (R - 0.5 * dnode) ** 2 * H)


class Packing(unittest.TestCase):
    def test_simple_cubic(self):
        with tempfile.TemporaryDirectory() as d:
            fs = write_sample(d)
            out = os.path.join(d, "p.json")
            subprocess.check_call([sys.executable, TOOL, d, "--json", out], stdout=subprocess.DEVNULL)
            r = json.load(open(out))
            self.assertAlmostEqual(r["f_sample"], fs, delta=1e-9)
            # the core (r < Rc - 2 d, 2 d < z < H - 2 d) cuts lattice spheres:
            # sampled with 4000 points each, and the region is 9 x 16 spacings,
            # so its fraction differs from pi/6 by boundary effects < 2 %
            self.assertAlmostEqual(r["f_core"], math.pi / 6, delta=0.02 * math.pi / 6)
            inner = r["profile"]["f"][2:8]
            self.assertAlmostEqual(sum(inner) / len(inner), math.pi / 6, delta=0.03)


if __name__ == "__main__":
    unittest.main()
