#!/usr/bin/python3
"""Unit test of tools/triaxial_analysis.py on a synthetic output folder.

The folder (a temporary directory) holds prep.vars (H0 = 0.023 m: scale
0.5, sigma0 = 1000 Pa), curve.run_c.dat and dump.run_c.050.  The curve has
a point every 1e-4 of strain at (k + 1/2) 1e-4 up to 0.15, sigma/sigma0 =
1 + 10 strain up to 0.05 and 1.5 beyond, sigma = sigma0 ratio, ratioF = 2
ratio; repeated headers of both styles (the old 13-column one and the new
one) in the middle, and ten lines written twice (a restart: the first copy
with a wrong ratio, the second, which counts, right).  The dump: grains at
random in the small scale's cylinder with a plane band (60 degrees from the
horizontal, the Mohr-Coulomb inclination of the peak, 4 d thick) of high
rotational energy, as in test_morphology.py.  Checked: start_ratio,
points_below_0.005, the window means and standard deviations against their
analytic values, the last 1 %, the peaks, the Mohr-Coulomb angles (sigma1 =
1500 Pa, sigma3 = 500 Pa: phi = 30 degrees) with and without the membrane
term and with --rm/--ks, the linear and log sections and their colour
scales, the per-strain keys and the old ones, and an old-format curve (no
ratioF column).
"""
import contextlib
import io
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import triaxial_analysis as ta  # noqa: E402

H0, SIGMA0, D, R, NG = 0.023, 1000.0, 0.9e-3, 10.5e-3 * 0.5, 3000
NPTS, DS = 1500, 1e-4
NEW_HEADER = ("# Time-averaged data for fix curve\n# TimeStep v_strain v_sig v_ratio v_epsv v_tx v_ty "
              "f_top[10] c_nout[1] c_nout[2] c_erg c_fhi v_V v_ratioF\n")
OLD_HEADER = ("# Time-averaged data for fix curve\n# TimeStep v_strain v_sig v_ratio v_epsv v_tx v_ty "
              "f_top[10] c_nout c_rmaxn c_erg c_fhi v_V\n")


def ratio_of(e):
    return np.where(e <= 0.05, 1.0 + 10.0 * e, 1.5)


def curve_line(k, new=True, ratio=None):
    e = (k + 0.5) * DS
    r = float(ratio_of(e)) if ratio is None else ratio
    v = [10 * (k + 1), e, SIGMA0 * r, r, -0.1 * e, 0.0, 0.0, 20, 0, 0.0058, 1e-9, -0.03, 2.4e-6]
    if new:
        v.append(2.0 * r)
    return " ".join(repr(float(x)) if i else str(x) for i, x in enumerate(v)) + "\n"


def write_curve(path, new=True):
    with open(path, "w") as f:
        f.write(NEW_HEADER if new else OLD_HEADER)
        for k in range(700):
            f.write(curve_line(k, new, ratio=99.0 if k >= 690 else None))
        # a restart from k = 690 (its lines win) and a redefinition of the fix
        f.write(OLD_HEADER)
        f.write(NEW_HEADER)
        for k in range(690, NPTS):
            f.write(curve_line(k, new))


def write_dump(path, seed=1):
    rng = np.random.default_rng(seed)
    H = H0 * 0.95
    r = R * np.sqrt(rng.random(NG))
    ph = 2 * math.pi * rng.random(NG)
    x, y, z = r * np.cos(ph), r * np.sin(ph), H * rng.random(NG)
    th, al = math.radians(60), math.radians(30)
    n = np.array([math.sin(th) * math.cos(al), math.sin(th) * math.sin(al), math.cos(th)])
    inband = np.abs(np.column_stack([x, y, z - H / 2]) @ n) < 2 * D
    e = np.where(inband, 10 ** rng.normal(-9, 0.3, NG), 10 ** rng.normal(-13, 0.5, NG))
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n45190\nITEM: NUMBER OF ATOMS\n%d\n" % NG)
        f.write("ITEM: BOX BOUNDS ff ff ff\n-6e-3 6e-3\n-6e-3 6e-3\n-1e-3 3e-2\n")
        f.write("ITEM: ATOMS id type x y z radius c_erot omegax omegay omegaz\n")
        for i in range(NG):
            f.write("%d 1 %.8g %.8g %.8g %.8g %.6g 0 0 0\n" % (i + 1, x[i], y[i], z[i], D / 2, e[i]))


def write_folder(d, new=True, dump=True):
    os.makedirs(d)
    with open(os.path.join(d, "prep.vars"), "w") as f:
        f.write("# written by in.prepare (scale small)\n")
        for k, v in (("H0", H0), ("V0", 2.4e-6), ("sigma0", SIGMA0), ("f0", 0.6), ("F0", 0.05)):
            f.write("variable %s equal %r\n" % (k, v))
    write_curve(os.path.join(d, "curve.run_c.dat"), new)
    if dump:
        write_dump(os.path.join(d, "dump.run_c.050"))


def analyse(d, *opts):
    with contextlib.redirect_stdout(io.StringIO()):
        ta.main([d] + list(opts))
    with open(os.path.join(d, "analysis.json")) as f:
        return json.load(f)


def is_png(path):
    with open(path, "rb") as f:
        return os.path.getsize(path) > 1000 and f.read(8) == b"\x89PNG\r\n\x1a\n"


def section_grains(d, azim):
    """c_erot of the grains in the section slab (half a mean diameter)"""
    dump = ta.read_dump(os.path.join(d, "dump.run_c.050"))
    u, v = ta.rotate(dump, azim)
    return dump["c_erot"][np.abs(v) < np.mean(dump["radius"])], dump["c_erot"]


class Analysis(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="test_analysis_")
        cls.lin = os.path.join(cls.tmp, "linear")
        cls.log = os.path.join(cls.tmp, "log")
        cls.old = os.path.join(cls.tmp, "old")
        write_folder(cls.lin)
        write_folder(cls.log)
        write_folder(cls.old, new=False, dump=False)
        cls.rlin = analyse(cls.lin, "--strain", "0.05", "--strain", "0.10",
                           "--sigma-c", "500", "--ks", "0.5")
        cls.rlog = analyse(cls.log, "--strain", "0.05,0.10", "--log", "--ks", "1.0", "--rm", "0.01")
        cls.rold = analyse(cls.old)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_curve_numbers(self):
        r = self.rlin["runs"]["c"]
        # the first point, at strain 0.5e-4
        self.assertAlmostEqual(r["start_ratio"], 1.0005, delta=1e-12)
        self.assertEqual(r["points_below_0.005"], 50)
        self.assertAlmostEqual(r["strain_reached"], (NPTS - 0.5) * DS, delta=1e-12)
        # the restart's second copy counts (the first has ratio 99)
        self.assertAlmostEqual(r["peak_ratio"], 1.5, delta=1e-12)
        self.assertAlmostEqual(r["peak_strain"], 0.05005, delta=1e-12)
        self.assertAlmostEqual(r["peak_ratioF"], 3.0, delta=1e-12)
        self.assertAlmostEqual(r["last1pct_ratio"], 1.5, delta=1e-12)
        self.assertLess(r["last1pct_ratio_sd"], 1e-9)
        w, sd, n = r["windows"], r["windows_sd"], r["windows_n"]
        self.assertEqual(sorted(w), ["%.2f" % (k / 100) for k in range(1, 16)])
        # uniform points 1e-4 apart, 100 per window: sd of 10 strain
        sd_lin = 10 * DS * math.sqrt((100 ** 2 - 1) / 12.0)
        for k in range(1, 5):
            s = "%.2f" % (k / 100)
            self.assertAlmostEqual(w[s], 1 + 10 * k / 100, delta=1e-9)
            self.assertAlmostEqual(sd[s], sd_lin, delta=1e-9)
            self.assertEqual(n[s], 100)
        # half rising (mean strain 0.0475), half at 1.5
        self.assertAlmostEqual(w["0.05"], 0.5 * (1 + 10 * 0.0475) + 0.5 * 1.5, delta=1e-9)
        for k in range(6, 16):
            s = "%.2f" % (k / 100)
            self.assertAlmostEqual(w[s], 1.5, delta=1e-12)
            self.assertLess(sd[s], 1e-9)
        self.assertEqual(n["0.15"], 50)   # one-sided: the curve ends at 0.15
        for p in ("stress.png", "stress_F0.png", "volumetric.png", "tilt.png"):
            self.assertTrue(is_png(os.path.join(self.lin, p)), p)

    def test_mohr_coulomb(self):
        mc = self.rlin["runs"]["c"]["mohr_coulomb"]
        s1, s3 = 1500.0, 500.0
        self.assertAlmostEqual(mc["sigma1"], s1, delta=1e-9)
        self.assertEqual(mc["sigma3"], s3)
        phi = math.degrees(math.asin((s1 - s3) / (s1 + s3)))
        self.assertAlmostEqual(phi, 30.0, delta=1e-9)
        self.assertAlmostEqual(mc["phi_peak_deg"], phi, delta=1e-9)
        self.assertAlmostEqual(mc["inclination_mc_deg"], 45 + phi / 2, delta=1e-9)
        self.assertEqual(mc["scale"], 0.5)
        s3e = s3 + math.sqrt(3) * 0.5 / (10.5e-3 * 0.5 + 0.5e-3)
        self.assertAlmostEqual(mc["sigma3_eff"], s3e, delta=1e-9)
        pe = math.degrees(math.asin((s1 - s3e) / (s1 + s3e)))
        self.assertAlmostEqual(mc["phi_peak_eff_deg"], pe, delta=1e-9)
        self.assertAlmostEqual(mc["inclination_mc_eff_deg"], 45 + pe / 2, delta=1e-9)
        # --ks 1.0 --rm 0.01
        mo = self.rlog["runs"]["c"]["mohr_coulomb"]
        s3o = s3 + math.sqrt(3) * 1.0 / 0.01
        self.assertAlmostEqual(mo["sigma3_eff"], s3o, delta=1e-9)
        self.assertAlmostEqual(mo["phi_peak_eff_deg"],
                               math.degrees(math.asin((s1 - s3o) / (s1 + s3o))), delta=1e-9)
        # the band (60 degrees from the horizontal) against 45 + phi/2 = 60
        at = self.rlin["runs"]["c"]["at"]["0.05"]
        self.assertAlmostEqual(at["band_inclination_deg"], 60, delta=3)
        self.assertAlmostEqual(at["band_minus_mc_deg"], 0, delta=3)
        self.assertAlmostEqual(mc["band_inclination_deg"]["0.05"], at["band_inclination_deg"])
        self.assertAlmostEqual(at["band_minus_mc_eff_deg"],
                               at["band_inclination_deg"] - mc["inclination_mc_eff_deg"], delta=1e-9)

    def test_linear_section(self):
        r = self.rlin["runs"]["c"]
        self.assertEqual(sorted(r["at"]), ["0.05"])   # no dump at 0.10
        self.assertTrue(is_png(os.path.join(self.lin, "section_c_050.png")))
        self.assertTrue(is_png(os.path.join(self.lin, "band_c_050.png")))
        self.assertFalse(os.path.exists(os.path.join(self.lin, "section_c_100.png")))
        sec = r["at"]["0.05"]["section"]
        self.assertEqual(sec["scale"], "linear")
        self.assertEqual(sec["file"], "section_c_050.png")
        e, _ = section_grains(self.lin, sec["azimuth_deg"])
        self.assertEqual(sec["n_grains"], e.size)
        self.assertEqual(sec["clim"][0], 0.0)
        self.assertAlmostEqual(sec["clim"][1], float(np.percentile(e, 99)), delta=1e-20)
        # the old keys: the first strain given
        self.assertEqual(r["morphology"], r["at"]["0.05"]["morphology"])
        self.assertEqual(r["morphology"]["plane"]["dip_azimuth_deg"], sec["azimuth_deg"])

    def test_log_section(self):
        r = self.rlog["runs"]["c"]
        self.assertTrue(is_png(os.path.join(self.log, "section_c_050.png")))
        sec = r["at"]["0.05"]["section"]
        self.assertEqual(sec["scale"], "log10")
        e, ea = section_grains(self.log, sec["azimuth_deg"])
        self.assertAlmostEqual(sec["clim"][0], float(np.percentile(np.log10(ea), 5)), delta=1e-9)
        self.assertAlmostEqual(sec["clim"][1], float(np.log10(e.max())), delta=1e-9)

    def test_old_format(self):
        r = self.rold["runs"]["c"]
        self.assertIsNone(r["peak_ratioF"])
        self.assertFalse(os.path.exists(os.path.join(self.old, "stress_F0.png")))
        self.assertTrue(is_png(os.path.join(self.old, "stress.png")))
        self.assertAlmostEqual(r["peak_ratio"], 1.5, delta=1e-12)
        self.assertEqual(r["points_below_0.005"], 50)
        self.assertEqual(r["windows"], self.rlin["runs"]["c"]["windows"])
        self.assertEqual(r["at"], {})
        self.assertNotIn("morphology", r)
        # sigma_c of potentials/fazekas2005.params (500 Pa)
        self.assertEqual(r["mohr_coulomb"]["sigma3"], 500.0)

    def test_strain_options(self):
        self.assertEqual(ta.parse_strains(None), [0.10, 0.25])
        self.assertEqual(ta.parse_strains(["0.05,0.10", "0.25", "0.10"]), [0.05, 0.10, 0.25])
        self.assertEqual([ta.strain_key(s) for s in (0.1, 0.05, 0.125)], ["0.10", "0.05", "0.125"])


if __name__ == "__main__":
    unittest.main(verbosity=2)
