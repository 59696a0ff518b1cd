#!/usr/bin/python3
"""Unit test of tools/triaxial_ensemble.py on synthetic output folders.

Three seeds s1, s2, s3 with curve files of a known shape on the strains
(k + 0.5) 1e-4, k = 0 ... 2499 (0.00005 ... 0.24995: no point on a window
boundary, complete to 25 %):
    f(eps) = 1 + sin(pi/2 eps/0.04)            eps < 0.04 (peak 2 at 0.04)
           = 2 - 2.5 (eps - 0.04)              0.04 <= eps < 0.12
           = 1.8 + slope (eps - 0.12)          eps >= 0.12 (the re-rise)
    ratio_a = f + delta + noise,  ratio_b = ratio_a's f + delta + 0.05 [eps > 0.15] + noise'
    epsv_a = -0.1 eps,            epsv_b = epsv_a - 0.01 [eps > 0.15]
with slope = 0.5, 0.75, 1.0 (below the peak at 25 %) and delta = 0, 0.03, -0.02 per seed; s1 also has
c (= a's shape, its own noise) and d (= c + the same step).  The noise is
Gaussian, sigma = 0.02 per point, with its mean removed in every block of
100 points (the strain windows [j 0.01, (j + 1) 0.01)): windows made of
whole blocks ([0.14, 0.16], [0.24, 0.25]) carry no noise, so the re-rise is
analytic: slope (0.245 - 0.15) for a, that + 0.025 for b (half of [0.14,
0.16] lies above 0.15).  The window at 0.20 ([0.195, 0.205]) holds half of
two blocks: the noise of its mean has variance 2 (50 sigma^2 (1 - 50/100))
/ 100^2 = sigma^2/200, of b - a sigma^2/100 (sd 0.002 per seed, 0.00115 for
the mean of 3): the tilt effect there is checked to 0.01 per seed and to
0.005 for the mean (>= 4.3 sd).  The files hold the header twice more (a
redefinition at k = 300, a restart at k = 2000) and, before the restart,
the steps k = 2000 ... 2010 with ratio + 50, written again after it: only
the last line of a step may count (else the window at 0.20 is off by 5.5).
Old (13 columns) and new (14, with ratioF) layouts are both used.
"""
import contextlib
import io
import json
import math
import os
import sys
import tempfile
import unittest
import warnings

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import triaxial_ensemble as te  # noqa: E402

K = 2500
S = (np.arange(K) + 0.5) / 1e4
SIGMA = 0.02
SLOPES = (0.5, 0.75, 1.0)
DELTAS = (0.0, 0.03, -0.02)
HEADER = ("# Time-averaged data for fix curve\n"
          "# TimeStep v_strain v_sig v_ratio v_epsv v_tx v_ty f_top[10] c_nout[1] c_nout[2] "
          "c_erg c_fhi v_V v_ratioF\n")


def shape(s, slope):
    return np.where(s < 0.04, 1 + np.sin(0.5 * math.pi * s / 0.04),
                    np.where(s < 0.12, 2 - 2.5 * (s - 0.04), 1.8 + slope * (s - 0.12)))


def noise(rng, n=K):
    e = rng.normal(0.0, SIGMA, n).reshape(-1, 100)
    return (e - e.mean(axis=1, keepdims=True)).ravel()


def line(k, s, r, v, ncols):
    vals = [100 * (k + 1), s, 800.0 * r, r, v, 0.0, 0.0, 78, 0, 0.0085, 3e-8, -0.02, 2.5e-6, 1.1 * r]
    return " ".join(f"{x:.12g}" for x in vals[:ncols]) + "\n"


def write_curve(path, ratio, epsv, ncols=14, upto=K, tail=""):
    with open(path, "w") as f:
        f.write(HEADER)
        for k in range(min(upto, 2011)):
            if k == 300:
                f.write(HEADER)                  # redefinition: header again, no repeat
            bad = 50.0 if k >= 2000 else 0.0     # to be overwritten after the restart
            f.write(line(k, S[k], ratio[k] + bad, epsv[k], ncols))
        if upto > 2000:
            f.write(HEADER)                      # restart from k = 2000: steps written again
            for k in range(2000, upto):
                f.write(line(k, S[k], ratio[k], epsv[k], ncols))
        f.write(tail)


def make_seed(folder, i, runs="ab", b_upto=K, b_tail="", start_offset=0.0):
    """writes the seed's curves; returns {run: (ratio, epsv)} as generated"""
    os.makedirs(folder, exist_ok=True)
    rng = np.random.default_rng(1000 + i)
    f = shape(S, SLOPES[i]) + DELTAS[i]
    step = np.where(S > 0.15, 1.0, 0.0)
    ev = -0.1 * S
    out = {"a": (f + noise(rng), ev), "b": (f + 0.05 * step + noise(rng), ev - 0.01 * step)}
    out["c"] = (f + noise(rng) + start_offset * (S < 0.005), ev)
    out["d"] = (f + 0.05 * step + noise(rng), ev - 0.01 * step)
    ncols = 13 if i == 2 else 14
    for X in runs:
        upto, tail = (b_upto, b_tail) if X == "b" else (K, "")
        write_curve(os.path.join(folder, f"curve.run_{X}.dat"), *out[X], ncols=ncols, upto=upto,
                    tail=tail)
    return {X: out[X] for X in runs}


def window(r, lo, hi):
    m = (S >= lo) & (S <= hi)
    return float(r[m].mean())


class TestEnsemble(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        t = cls.tmp.name
        cls.dirs = [os.path.join(t, f"s{i + 1}") for i in range(3)]
        cls.data = [make_seed(d, i, runs="abcd" if i == 0 else "ab") for i, d in enumerate(cls.dirs)]
        cls.res, _, _ = te.analyse(cls.dirs)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def win(self, res, P, key, eps, kind="tilt_effect"):
        for w in res[kind][P][key]["windows"]:
            if abs(w["eps"] - eps) < 1e-9:
                return w
        self.fail(f"no window at {eps}")

    def test_tilt_effect(self):
        r = self.res
        self.assertEqual(r["runs_found"], {"a": ["s1", "s2", "s3"], "b": ["s1", "s2", "s3"],
                                           "c": ["s1"], "d": ["s1"]})
        for f in r["folders"]:
            self.assertTrue(all(f["complete"].values()))
        w = self.win(r, "ab", "ratio", 0.20)
        self.assertEqual(w["n"], 3)
        for v in w["per_seed"].values():
            self.assertAlmostEqual(v, 0.05, delta=0.01)
        self.assertAlmostEqual(w["mean"], 0.05, delta=0.005)
        self.assertTrue(w["significant"])
        # half the window above the step at 0.15; none of it at 0.05
        self.assertAlmostEqual(self.win(r, "ab", "ratio", 0.15)["mean"], 0.025, delta=0.005)
        w05 = self.win(r, "ab", "ratio", 0.05)
        self.assertAlmostEqual(w05["mean"], 0.0, delta=0.005)
        # epsv has no noise: exact
        self.assertAlmostEqual(self.win(r, "ab", "epsv", 0.20)["mean"], -0.01, places=9)
        self.assertAlmostEqual(self.win(r, "ab", "epsv", 0.05)["mean"], 0.0, places=9)
        # 0.25 is a window (the runs are complete), one-sided
        w25 = self.win(r, "ab", "ratio", 0.25)
        self.assertEqual(w25["n"], 3)
        self.assertFalse(any(w["largest_reached"] for w in r["tilt_effect"]["ab"]["ratio"]["windows"]))
        # the window mean against the generated data directly (the +50 lines of
        # the steps written twice must not count)
        for i, lab in enumerate(("s1", "s2", "s3")):
            a, b = self.data[i]["a"][0], self.data[i]["b"][0]
            self.assertAlmostEqual(w["per_seed"][lab], window(b, 0.195, 0.205) - window(a, 0.195, 0.205),
                                   places=9)
            self.assertAlmostEqual(w25["per_seed"][lab], window(b, 0.245, 0.25) - window(a, 0.245, 0.25),
                                   places=9)

    def test_rerise_analytic(self):
        for X, extra in (("a", 0.0), ("b", 0.025)):
            r = self.res["rerise"][X]
            exp = [s * (0.245 - 0.15) + extra for s in SLOPES]
            for lab, e in zip(("s1", "s2", "s3"), exp):
                d = r["per_seed_detail"][lab]
                self.assertAlmostEqual(d["rerise"], e, places=9)
                self.assertEqual(d["late_window"], [0.24, 0.25])
                self.assertTrue(d["late_complete"])
                self.assertEqual((d["n_early"], d["n_late"]), (200, 100))
            m = sum(exp) / 3
            sd = 0.25 * (0.245 - 0.15)      # sample sd of the slopes 0.5, 0.75, 1 is 0.25
            self.assertAlmostEqual(r["mean"], m, places=9)
            self.assertAlmostEqual(r["sd"], sd, places=9)
            self.assertAlmostEqual(r["se"], sd / math.sqrt(3), places=9)
            self.assertEqual(r["n"], 3)
            self.assertTrue(r["significant"])
            self.assertTrue(r["all_complete"])

    def test_ensemble_mean_sd_peak_noise(self):
        e = self.res["ensemble"]
        self.assertEqual(sorted(e), ["a", "b"])
        g = np.array(e["a"]["grid"])
        self.assertAlmostEqual(g[0], 0.005)
        self.assertAlmostEqual(g[-1], 0.25)
        self.assertTrue(np.allclose(np.diff(g), 0.0025))
        i = int(np.argmin(abs(g - 0.20)))
        vals = [window(self.data[k]["a"][0], 0.195, 0.205) for k in range(3)]
        self.assertAlmostEqual(e["a"]["ratio_mean"][i], np.mean(vals), places=9)
        self.assertAlmostEqual(e["a"]["ratio_sd"][i], np.std(vals, ddof=1), places=9)
        exact = [1.8 + s * 0.08 + d for s, d in zip(SLOPES, DELTAS)]
        self.assertAlmostEqual(e["a"]["ratio_mean"][i], np.mean(exact), delta=0.004)
        self.assertAlmostEqual(e["a"]["ratio_sd"][i], np.std(exact, ddof=1), delta=0.004)
        self.assertAlmostEqual(e["b"]["epsv_mean"][i], -0.1 * 0.20 - 0.01, places=9)
        self.assertAlmostEqual(e["b"]["epsv_sd"][i], 0.0, places=12)
        # the peak of the smoothed curve: at 0.04 (1.9957 noise-free; 1.9930 at
        # 0.0425, 1.9884 at 0.0375: the window noise, sd 0.0014, may move it a
        # grid step)
        p = self.res["peak"]["a"]
        v = [p["per_seed_detail"][lab]["value"] for lab in ("s1", "s2", "s3")]
        for lab, d in zip(("s1", "s2", "s3"), DELTAS):
            q = p["per_seed_detail"][lab]
            self.assertIn(round(q["strain"], 4), (0.0375, 0.04, 0.0425))
            self.assertAlmostEqual(q["value"], 2.0 + d, delta=0.01)
            self.assertFalse(q["at_end"])
        self.assertAlmostEqual(p["value"]["mean"], np.mean(v), places=12)
        self.assertAlmostEqual(p["value"]["sd"], np.std(v, ddof=1), places=12)
        # the noise figure: the injected sigma (the block means removed lie in
        # the span of the line fitted per window: ddof 2 gives sigma itself)
        nz = self.res["noise_overall"]
        self.assertAlmostEqual(nz["window_sd_detrended"], SIGMA, delta=0.002)
        self.assertGreaterEqual(nz["window_sd"], nz["window_sd_detrended"])
        self.assertEqual(self.res["noise"]["a"]["per_seed_detail"]["s1"]["windows"], 24)

    def test_missing_runs(self):
        t = self.tmp.name
        s4, s5 = os.path.join(t, "s4"), os.path.join(t, "s5")
        make_seed(s4, 1, runs="a")
        os.makedirs(s5, exist_ok=True)
        r, _, _ = te.analyse(self.dirs + [s4, s5])
        self.assertEqual(r["runs_found"]["a"], ["s1", "s2", "s3", "s4"])
        self.assertEqual(r["ensemble"]["a"]["n"], 4)
        self.assertEqual(r["ensemble"]["b"]["n"], 3)
        self.assertNotIn("c", r["ensemble"])        # c and d in one folder only
        self.assertEqual(self.win(r, "ab", "ratio", 0.20)["n"], 3)
        self.assertTrue(any("s5" in w for w in r["warnings"]))
        # the rate effect c - a: one seed, no spread, no flag
        w = self.win(r, "ca", "ratio", 0.20, kind="rate_effect")
        self.assertEqual((w["n"], w["sd"], w["se"], w["significant"]), (1, None, None, None))
        self.assertAlmostEqual(w["mean"], 0.0, delta=0.01)
        self.assertEqual(list(r["rate_effect"]["ca"]["start"]["per_seed"]), ["s1"])
        self.assertEqual(r["rerise"]["c"]["n"], 1)
        self.assertIsNone(r["rerise"]["c"]["sd"])

    def test_incomplete_run(self):
        t = self.tmp.name
        s6 = os.path.join(t, "s6")
        # b stopped at k = 1800 (strain 0.17995) with a half-written last line
        make_seed(s6, 0, runs="ab", b_upto=1800, b_tail="180200 0.18015 1440.2 1.8e")
        r, _, _ = te.analyse(self.dirs + [s6])
        f = [x for x in r["folders"] if x["label"] == "s6"][0]
        self.assertFalse(f["complete"]["b"])
        self.assertAlmostEqual(f["reached"]["b"], 0.17995, places=9)
        self.assertEqual(f["lines_dropped"].get("b"), 1)
        self.assertEqual(self.win(r, "ab", "ratio", 0.20)["n"], 3)     # s6 not there
        self.assertEqual(self.win(r, "ab", "ratio", 0.15)["n"], 4)
        last = r["tilt_effect"]["ab"]["ratio"]["windows"][-1]
        self.assertTrue(last["largest_reached"])
        self.assertAlmostEqual(last["eps"], 0.1725)                      # <= 0.17995 - 0.005
        self.assertEqual(last["n"], 4)
        self.assertAlmostEqual(last["mean"], 0.05, delta=0.005)
        d = r["rerise"]["b"]["per_seed_detail"]["s6"]
        self.assertFalse(d["late_complete"])
        self.assertAlmostEqual(d["late_window"][0], 0.16995, places=9)
        self.assertFalse(r["rerise"]["b"]["all_complete"])
        # linear there: the mean over the last 1 % (k = 1699 ... 1799) at its
        # mean strain 0.17495; the one point of block 16 carries noise (sd
        # 0.02/101 = 2e-4 in the mean): 0.001
        self.assertAlmostEqual(d["rerise"], SLOPES[0] * (0.17495 - 0.15) + 0.025, delta=0.001)
        self.assertTrue(r["peak"]["b"]["per_seed_detail"]["s6"]["strain"] <= 0.175)

    def test_degenerate_same_folder(self):
        with warnings.catch_warnings(), np.errstate(all="raise"):
            warnings.simplefilter("error")
            r, _, _ = te.analyse([self.dirs[0]] * 3)
        self.assertEqual(len([w for w in r["warnings"] if "same folder" in w]), 2)
        self.assertEqual(list(r["ensemble"]), ["a", "b", "c", "d"])
        for w in r["tilt_effect"]["ab"]["ratio"]["windows"]:
            self.assertEqual((w["n"], w["sd"], w["se"]), (3, 0.0, 0.0))
            self.assertTrue(w["degenerate"])
            self.assertIsNone(w["significant"])
            self.assertIsNone(w["significant_t95"])
        self.assertIsNone(r["rerise"]["a"]["significant"])
        self.assertLess(max(r["ensemble"]["a"]["ratio_sd"]), 1e-12)   # numpy: rounding only

    def test_start_rate(self):
        st = self.res["rate_effect"]["ca"]["start"]["per_seed"]["s1"]
        self.assertTrue(st["within_noise"])       # the same shape, own noise
        self.assertAlmostEqual(st["noise_a"], SIGMA, delta=0.004)
        self.assertEqual(st["pts_a"], 10.0)
        s7 = os.path.join(self.tmp.name, "s7")
        make_seed(s7, 0, runs="ac", start_offset=0.3)   # c 0.3 higher below 0.5 %
        r, _, _ = te.analyse([s7])
        st = r["rate_effect"]["ca"]["start"]["per_seed"]["s7"]
        self.assertFalse(st["within_noise"])
        self.assertAlmostEqual(st["max_abs_diff"], 0.3, delta=0.03)
        self.assertLess(st["at_strain"], 0.005)

    def test_main_writes(self):
        out = os.path.join(self.tmp.name, "out")
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf):
            te.main(self.dirs + ["-o", out, "--width", "0.01"])
        self.assertIn("tilt effect b - a", buf.getvalue())
        self.assertIn("re-rise a", buf.getvalue())

        def no_nan(x):
            raise ValueError(f"non-finite number {x} in ensemble.json")
        with open(os.path.join(out, "ensemble.json")) as f:
            d = json.load(f, parse_constant=no_nan)
        self.assertEqual([x["label"] for x in d["folders"]], ["s1", "s2", "s3"])
        self.assertGreater(os.path.getsize(os.path.join(out, "ensemble.png")), 10000)


if __name__ == "__main__":
    unittest.main(verbosity=1)
