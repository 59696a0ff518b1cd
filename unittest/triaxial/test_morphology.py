#!/usr/bin/python3
"""Unit test of tools/triaxial_morphology.py on synthetic grain sets.

Grains at random positions in the paper's cylinder (R = 10.5 mm, H = 46 mm,
diameters 0.9 mm); the rotational energy is high (log-normal, median 1e-9 J)
inside a known band and low (median 1e-13 J) elsewhere, with a few isolated
high-rotation grains outside it.  Bands: a plane (inclination 60 degrees,
dip azimuth 30 degrees, 6 d thick) and a pair of coaxial cones (dead-zone
cones on both platens: apex towards the sample centre, 55 degrees, 5 d
thick).  The fitter must recover the model, the inclination (2 degrees),
the thickness (15 %), the dip azimuth (5 degrees), the cones' heights (half
a diameter) and the axisymmetry index (< 0.2 for the plane, > 0.8 for the
cones); a band-less set (energy random) must not be reported as a band.
"""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import triaxial_morphology as tm  # noqa: E402

R, H, D, N = 10.5e-3, 46e-3, 0.9e-3, 27000


def grains(rng):
    r = R * np.sqrt(rng.random(N))
    ph = 2 * math.pi * rng.random(N)
    return r * np.cos(ph), r * np.sin(ph), H * rng.random(N), np.full(N, D / 2)


def energies(rng, inband, n_out=40):
    e = np.where(inband, 10 ** rng.normal(-9, 0.3, N), 10 ** rng.normal(-13, 0.5, N))
    out = np.flatnonzero(~inband)
    e[rng.choice(out, n_out, replace=False)] = 10 ** rng.normal(-9, 0.3, n_out)   # isolated outliers
    return e


class Morphology(unittest.TestCase):
    def test_plane(self):
        rng = np.random.default_rng(1)
        x, y, z, rad = grains(rng)
        th, al, T = math.radians(60), math.radians(30), 6 * D
        n = np.array([math.sin(th) * math.cos(al), math.sin(th) * math.sin(al), math.cos(th)])
        d = np.column_stack([x, y, z - H / 2]) @ n
        m = tm.morphology(x, y, z, rad, energies(rng, np.abs(d) < T / 2), frac=0.15, H=H)
        self.assertEqual(m["better"], "plane")
        self.assertLess(m["plane_over_cones"], 0.8)
        self.assertAlmostEqual(m["plane"]["inclination_deg"], 60, delta=2)
        self.assertAlmostEqual(m["plane"]["dip_azimuth_deg"], 30, delta=5)
        self.assertAlmostEqual(m["plane_thickness_d"], 6, delta=0.9)
        self.assertLess(m["axisymmetry_index"], 0.2)
        self.assertTrue(m["band_found"])
        self.assertLess(m["contrast_plane"], 0.3)

    def test_cones(self):
        rng = np.random.default_rng(2)
        x, y, z, rad = grains(rng)
        rho = np.hypot(x, y)
        t, T = math.tan(math.radians(55)), 5 * D
        # lower dead-zone cone: apex up at z = 0.25 H + t R... meets the wall at 0.05 H
        za, zb = 0.05 * H + t * R, 0.95 * H - t * R
        d1 = (z - (za - t * rho)) / math.sqrt(1 + t * t)
        d2 = (z - (zb + t * rho)) / math.sqrt(1 + t * t)
        inband = (np.abs(d1) < T / 2) | (np.abs(d2) < T / 2)
        m = tm.morphology(x, y, z, rad, energies(rng, inband), frac=0.12, H=H)
        self.assertEqual(m["better"], "cones")
        self.assertGreater(m["plane_over_cones"], 1.5)
        co = m["cones"]
        self.assertAlmostEqual(co["inclination1_deg"], 55, delta=2)
        self.assertAlmostEqual(co["inclination2_deg"], 55, delta=2)
        self.assertEqual((co["apex1"], co["apex2"]), ("up", "down"))
        for r in (R, R / 2):   # the cones' heights at the wall and at mid radius
            self.assertAlmostEqual(co["z1"] + co["t1"] * r, za - t * r, delta=0.5 * D)
            self.assertAlmostEqual(co["z2"] + co["t2"] * r, zb + t * r, delta=0.5 * D)
        self.assertTrue(m["band_found"])
        self.assertLess(m["contrast_cones"], 0.4)
        self.assertAlmostEqual(m["cones_thickness_d"], 5, delta=0.75)
        self.assertGreater(m["axisymmetry_index"], 0.8)

    def test_no_band(self):
        rng = np.random.default_rng(3)
        x, y, z, rad = grains(rng)
        m = tm.morphology(x, y, z, rad, rng.random(N), frac=0.15, H=H)
        # random grains: no model fits them better than points spread over
        # the sample, and the best plane is as thick as the sample
        self.assertFalse(m["band_found"])
        self.assertGreater(m["contrast_plane"], 0.8)
        self.assertGreater(m["plane_thickness_d"], 20)


if __name__ == "__main__":
    unittest.main(verbosity=2)
