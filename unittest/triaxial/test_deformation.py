#!/usr/bin/python3
"""Unit test of tools/triaxial_deformation.py on synthetic grain sets.

Grains at random positions in the paper's cylinder (R = 10.5 mm, H = 46 mm,
diameters d = 0.9 mm, 27000 grains: about 17 neighbours within the default
cutoff of 1.5 d), moved to a second configuration by a known map:

  neighbours  the cell list against all pairs by brute force (2000 grains)
  affine      a uniform affine map x -> F x + c: every valid grain's
              Green-Lagrange E equals (F^T F - I)/2 to 1e-10, the shear
              intensity the von Mises value of it, D2min 0; the flagged
              grains are exactly those with < 4 neighbours or cond(X) > 100
  rotation    a rigid rotation by 40 degrees about an oblique axis plus a
              translation: E = 0, shear intensity 0, det F - 1 = 0 to 1e-10
              (while the small-strain (F + F^T)/2 - I of it is not small)
  slab        a simple-shear band (mid-plane through the sample centre,
              inclination 60 degrees, dip azimuth 30 degrees, T = 6 d thick,
              shear gamma = 0.2 along the dip, rigid blocks on either side),
              s the distance from the mid-plane: where |s| < T/2 - cutoff
              (the core) the shear intensity is the imposed one (1e-10),
              where |s| > T/2 + cutoff it is 0, so all the top 15 % lie
              within T/2 + cutoff of the mid-plane and, the core (about
              2 (T - 2 cutoff) / H = 12 % of the sample) being smaller than
              the top 15 %, every core grain is among them (both exact, from
              the geometry); the fitted plane within 1 degree of 60 degrees
              and its dip azimuth within 2 degrees (the top grains are a slab
              symmetric about the mid-plane, about 4000 grains with an rms
              height residual of about 2.5 d over a dip extent of +-R: the
              slope's standard error is about 0.1 degrees, the platens' clipping
              of the band a little more); the morphology
              of a monotone transform of the score equals that of the score
              (morphology uses it for the ranking only); the agreement with
              a rotational energy high in the core (overlap at least the
              core's share of the band set, about 0.78, minus 0.02; planes
              within 2 degrees; band-centre distances as the own ones;
              Spearman > 0.2) and with a random one (overlap within 4 sd of
              chance, |Spearman| < 0.05, no rotational band)
  no band     the uniform map plus noise (0.02 d on every position): the
              morphology's contrast says no band (plane > 0.7; a band: <= 0.6)
  spearman    ranks with ties against a hand computation
  cli         the command line on three dumps written as in.run writes them
              (3000 grains, the small scale's cylinder): two successive
              increments of a band with a smooth profile (displacement
              0.1 T/2 tanh(2 s / T) along the dip each, so that the shear
              intensity peaks at the mid-plane without ties), JSON and PNG
              written,
              the grains matched by id although the second and third dumps
              list them in another order and lack one grain, H from
              prep.vars, the successive self-agreement of the two increments
              (same band: the deformation sets overlap > 0.9)
"""
import contextlib
import io
import json
import math
import os
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import triaxial_deformation as td  # noqa: E402
import triaxial_morphology as tm  # noqa: E402

R, H, D, N = 10.5e-3, 46e-3, 0.9e-3, 27000
RC = td.CUTOFF * D


def grains(rng, n=N):
    r = R * np.sqrt(rng.random(n))
    ph = 2 * math.pi * rng.random(n)
    return np.column_stack([r * np.cos(ph), r * np.sin(ph), H * rng.random(n)])


def dump(p, erot):
    n = len(p)
    return {"id": np.arange(1, n + 1, dtype=float), "x": p[:, 0], "y": p[:, 1], "z": p[:, 2],
            "radius": np.full(n, D / 2), "c_erot": erot}


F_AFF = np.array([[1.02, 0.03, -0.01], [0.00, 0.99, 0.04], [0.02, -0.03, 0.96]])


class Deformation(unittest.TestCase):
    def test_neighbours(self):
        p = grains(np.random.default_rng(5), 2000)
        I, J = td.neighbour_pairs(p, RC)
        dd = ((p[:, None, :] - p[None, :, :]) ** 2).sum(-1)
        bi, bj = np.nonzero((dd < RC * RC) & ~np.eye(len(p), dtype=bool))
        self.assertEqual(sorted(zip(I.tolist(), J.tolist())), sorted(zip(bi.tolist(), bj.tolist())))

    def test_affine(self):
        rng = np.random.default_rng(1)
        p0 = grains(rng)
        p1 = p0 @ F_AFF.T + np.array([1e-3, -2e-3, 0.5e-3])
        loc = td.local_deformation(p0, p1, RC, D)
        v = loc["valid"]
        self.assertGreater(v.mean(), 0.995)
        np.testing.assert_array_equal(~v, (loc["n"] < td.MIN_NEIGHBOURS) | (loc["cond"] > td.MAX_COND))
        E0 = 0.5 * (F_AFF.T @ F_AFF - np.eye(3))
        self.assertLess(np.abs(loc["E"][v] - E0).max(), 1e-10)
        self.assertLess(np.abs(loc["F"][v] - F_AFF).max(), 1e-10)
        dev = E0 - np.trace(E0) / 3 * np.eye(3)
        eta0 = math.sqrt(E0[0, 1] ** 2 + E0[0, 2] ** 2 + E0[1, 2] ** 2 + (
            (E0[0, 0] - E0[1, 1]) ** 2 + (E0[1, 1] - E0[2, 2]) ** 2 + (E0[0, 0] - E0[2, 2]) ** 2) / 6)
        self.assertAlmostEqual(eta0, math.sqrt(0.5 * np.sum(dev * dev)), delta=1e-15)
        self.assertLess(np.abs(loc["shear"][v] - eta0).max(), 1e-10)
        self.assertLess(np.abs(loc["volumetric"][v] - (np.linalg.det(F_AFF) - 1)).max(), 1e-10)
        self.assertLess(loc["d2min"][v].max(), 1e-20)
        self.assertTrue(np.all(np.isnan(loc["shear"][~v])))

    def test_rotation(self):
        rng = np.random.default_rng(2)
        p0 = grains(rng)
        k = np.array([1.0, 2.0, 3.0]) / math.sqrt(14.0)
        K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        a = math.radians(40)
        Q = np.eye(3) + math.sin(a) * K + (1 - math.cos(a)) * K @ K
        p1 = p0 @ Q.T + np.array([3e-3, 1e-3, -2e-3])
        loc = td.local_deformation(p0, p1, RC, D)
        v = loc["valid"]
        self.assertLess(np.abs(loc["E"][v]).max(), 1e-10)
        self.assertLess(loc["shear"][v].max(), 1e-10)
        self.assertLess(np.abs(loc["volumetric"][v]).max(), 1e-10)
        self.assertLess(loc["d2min"][v].max(), 1e-20)
        small = 0.5 * (loc["F"][v] + np.transpose(loc["F"][v], (0, 2, 1))) - np.eye(3)
        self.assertGreater(np.abs(small).max(), 0.1)   # why not the small-strain tensor

    def test_slab(self):
        rng = np.random.default_rng(3)
        p0 = grains(rng)
        th, al, T, g = math.radians(60), math.radians(30), 6 * D, 0.2
        n = np.array([math.sin(th) * math.cos(al), math.sin(th) * math.sin(al), math.cos(th)])
        t = np.array([math.cos(th) * math.cos(al), math.cos(th) * math.sin(al), -math.sin(th)])
        s0 = (p0 - np.array([0, 0, H / 2])) @ n
        p1 = p0 + g * np.clip(s0, -T / 2, T / 2)[:, None] * t
        Fs = np.eye(3) + g * np.outer(t, n)
        eta_s = td.shear_intensity(td.green_lagrange(Fs[None]))[0]
        self.assertAlmostEqual(eta_s, g / 2 * math.sqrt(1 + g * g / 3), delta=1e-12)
        loc = td.local_deformation(p0, p1, RC, D)
        v = loc["valid"]
        core = v & (np.abs(s0) < T / 2 - RC)
        outer = v & (np.abs(s0) > T / 2 + RC)
        self.assertLess(np.abs(loc["shear"][core] - eta_s).max(), 1e-10)
        self.assertLess(loc["shear"][outer].max(), 1e-10)
        self.assertLess(core.sum(), 0.15 * v.sum())   # the core is within the top 15 %
        # the detector on the second configuration, as the CLI runs it
        erot = np.where(np.abs(s0) < T / 2 - RC, 10 ** rng.normal(-9, 0.3, N), 10 ** rng.normal(-13, 0.5, N))
        s, gr = td.compare(dump(p0, erot), dump(p1, erot), frac=0.15, H=H)
        band = gr["band_def"]
        self.assertEqual(band.sum(), s["n_band"])
        self.assertEqual(s["n_band"], int(0.15 * s["n_valid"]))
        self.assertLess(np.abs(s0[band]).max(), T / 2 + RC)
        self.assertTrue(np.all(band[core]))
        md = s["morphology_deformation"]
        self.assertEqual(md["better"], "plane")
        self.assertTrue(md["band_found"])
        self.assertLess(md["contrast_plane"], 0.3)
        self.assertAlmostEqual(md["plane"]["inclination_deg"], 60, delta=1)
        self.assertAlmostEqual(md["plane"]["dip_azimuth_deg"], 30, delta=2)
        # morphology() ranks the score only: a monotone transform changes nothing
        x, y, z = gr["x"][gr["valid"]], gr["y"][gr["valid"]], gr["z"][gr["valid"]]
        sc = gr["shear"][gr["valid"]]
        m2 = tm.morphology(x, y, z, np.full(len(x), D / 2), np.exp(40 * sc) - 7, 0.15, H)
        # (the same grains; their order among equal scores, and so the sums'
        # rounding, may differ)
        for key in ("plane", "cones"):
            for k, val in md[key].items():
                if isinstance(val, str):
                    self.assertEqual(m2[key][k], val)
                else:
                    np.testing.assert_allclose(m2[key][k], val, rtol=1e-9, atol=1e-12)
        self.assertEqual(m2["better"], md["better"])
        # agreement with a rotational energy high in the band
        # both sets hold the whole core, the rest of the rotational set is random
        self.assertGreater(s["overlap"], core.sum() / s["n_band"] - 0.02)
        self.assertAlmostEqual(s["overlap_chance"], s["n_band"] / s["n_valid"], delta=1e-12)
        self.assertLess(abs(s["plane_incl_diff_deg"]), 2)
        self.assertLess(s["normal_angle_deg"], 2)
        self.assertGreater(s["spearman_erot_shear"], 0.2)   # random: about 0 (below)
        for k in ("def_to_rot", "rot_to_def"):
            self.assertLess(s["cross_median_d"][k], 1.2 * max(s["own_median_d"].values()))
        # ... and with a random one: chance
        s, _ = td.compare(dump(p0, erot), dump(p1, rng.random(N)), frac=0.15, H=H)
        self.assertLess(abs(s["overlap"] - s["overlap_chance"]), 4 * s["overlap_chance_sd"])
        self.assertLess(abs(s["spearman_erot_shear"]), 0.05)
        self.assertFalse(s["rotation"]["band_found"])

    def test_no_band(self):
        rng = np.random.default_rng(4)
        p0 = grains(rng)
        p1 = p0 @ F_AFF.T + 0.02 * D * rng.normal(size=p0.shape)
        s, _ = td.compare(dump(p0, rng.random(N)), dump(p1, rng.random(N)), frac=0.15, H=H)
        self.assertFalse(s["deformation"]["band_found"])
        self.assertGreater(s["deformation"]["contrast_plane"], 0.7)
        self.assertGreater(s["morphology_deformation"]["plane_thickness_d"], 20)

    def test_spearman(self):
        a = np.array([1.0, 2.0, 2.0, 3.0, 5.0])
        b = np.array([1.0, 3.0, 2.0, 4.0, 4.0])
        ra, rb = np.array([0, 1.5, 1.5, 3, 4]), np.array([0, 2, 1, 3.5, 3.5])
        np.testing.assert_allclose(td.ranks(a), ra)
        np.testing.assert_allclose(td.ranks(b), rb)
        self.assertAlmostEqual(td.spearman(a, b), np.corrcoef(ra, rb)[0, 1], delta=1e-12)
        x = np.random.default_rng(6).normal(size=200)
        self.assertAlmostEqual(td.spearman(x, x ** 3), 1.0, delta=1e-12)
        self.assertAlmostEqual(td.spearman(x, -x), -1.0, delta=1e-12)

    def test_cli(self):
        rng = np.random.default_rng(7)
        n, Rs, Hs = 3000, 5.6e-3, 23e-3
        r = Rs * np.sqrt(rng.random(n))
        ph = 2 * math.pi * rng.random(n)
        p = np.column_stack([r * np.cos(ph), r * np.sin(ph), Hs * rng.random(n)])
        th, T = math.radians(55), 5 * D
        nn = np.array([math.sin(th), 0.0, math.cos(th)])
        t = np.array([math.cos(th), 0.0, -math.sin(th)])
        s0 = (p - np.array([0, 0, Hs / 2])) @ nn
        with tempfile.TemporaryDirectory() as tmp:
            with open(os.path.join(tmp, "prep.vars"), "w") as f:
                f.write("variable H0 equal %.10g\n" % (Hs / 0.98))
            names = []
            for k in range(3):
                q = p + 0.1 * k * T / 2 * np.tanh(2 * s0 / T)[:, None] * t
                e = 10 ** rng.normal(-12, 0.5, n)
                order = np.arange(n) if k == 0 else rng.permutation(np.arange(1, n))
                names.append(os.path.join(tmp, "dump.run_c.%03d" % (10 * k)))
                with open(names[-1], "w") as f:
                    f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\n" % (k, len(order)))
                    f.write("ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n-1 1\n")
                    f.write("ITEM: ATOMS id type x y z radius c_erot omegax omegay omegaz\n")
                    for i in order:
                        f.write("%d 1 %.9g %.9g %.9g %.9g %.6g 0 0 0\n" % (i + 1, *q[i], D / 2, e[i]))
            js, png = os.path.join(tmp, "d.json"), os.path.join(tmp, "d.png")
            with contextlib.redirect_stdout(io.StringIO()) as out:
                td.main([names[0], names[1], names[1], names[2], "--out", js, "--png", png])
            self.assertIn("successive 0, 1", out.getvalue())
            self.assertTrue(os.path.getsize(png) > 0)
            with open(js) as f:
                res = json.load(f)
        self.assertEqual(len(res["pairs"]), 2)
        self.assertEqual([q["n_grains"] for q in res["pairs"]], [n - 1, n - 1])
        self.assertAlmostEqual(res["pairs"][0]["H"], Hs / 0.98 * 0.99, delta=1e-9)
        for q in res["pairs"]:
            self.assertAlmostEqual(q["deformation"]["plane_inclination_deg"], 55, delta=2)
        self.assertEqual(res["successive"][0]["pairs"], [0, 1])
        self.assertGreater(res["successive"][0]["overlap_def"], 0.9)


if __name__ == "__main__":
    unittest.main(verbosity=2)
