"""The confinement paths (examples/paths, examples/triaxial/in.path) at the
demo scale, run by the CTest test triaxial_paths into FOLDER (argument 1):
the undrained test keeps the sample's volume (inside the membrane's inner
side) within 0.1 % of its prepared value, the
constant-mean-stress path keeps p within 1 % of p0 (means over 0.5 % of
strain, and the median), both reach their strain
with sigma_3 >= 0, and their first percent of strain (short of the chaotic
horizon) follows the committed demo references within 0.02 in q/p; the
stress-controlled platen holds sigma_1 within 1 % of its ramp and runs away
within 5 % of the strain-controlled peak; the strain-controlled cycles reach
their turning points, each loop dissipates, and bad cycle bounds are an
ERROR."""
import os, sys, unittest
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PATHS = os.path.join(HERE, "..", "..", "examples", "paths")
sys.path.insert(0, PATHS)
from plot_paths import angles, cycles, read_path, summary  # noqa: E402
from envelope import fit  # noqa: E402
from compare import compare  # noqa: E402

FOLDER = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(PATHS)
STRAIN = 0.02


def both(name):
    """this run's path and the committed reference's, cut to the first 1 %"""
    run = read_path(os.path.join(FOLDER, "out-%s-demo" % name))
    ref = read_path(os.path.join(PATHS, "reference-%s-demo" % name))
    return run, ref


class Angles(unittest.TestCase):
    def test_synthetic(self):
        # sigma_1 = 3 sigma_3: sin(phi) = 1/2; eps_v = -eps_1/2: sin(psi) = 0.5/2.5
        e = np.linspace(0.0, 0.1, 501)
        d = {"strain": e, "s1": np.full_like(e, 1500.0), "s3": np.full_like(e, 500.0),
             "epsv": -0.5 * e}
        a = angles(d)
        self.assertAlmostEqual(a["phi_peak_deg"], 30.0, places=9)
        self.assertAlmostEqual(a["phi_last2pc_deg"], 30.0, places=9)
        self.assertAlmostEqual(a["psi_max_deg"], np.degrees(np.arcsin(0.2)), places=9)


class Envelope(unittest.TestCase):
    def test_circles_on_a_line(self):
        # circles tangent to t = s sin(30 deg) + c cos(30 deg), c = 100 Pa
        phi, c = np.radians(30.0), 100.0
        peaks = []
        for s3 in (250.0, 500.0, 1000.0):
            # s1 from t = s sin(phi) + c cos(phi): (s1 - s3)/2 = (s1 + s3)/2 sin(phi) + c cos(phi)
            s1 = (s3 * (1 + np.sin(phi)) + 2 * c * np.cos(phi)) / (1 - np.sin(phi))
            peaks.append((s1, s3))
        f = fit(peaks)
        self.assertAlmostEqual(f["phi_deg"], 30.0, places=9)
        self.assertAlmostEqual(f["c_Pa"], 100.0, places=6)
        self.assertLess(f["phi_err_deg"], 1e-6)


class Compare(unittest.TestCase):
    def test_noise_and_limits(self):
        # sd 0.05 between seeds: two realisations differ with sd 0.05 sqrt(2);
        # 3 of those (0.2121) pass, more fails; the servo's error by its limit
        ens = {"paths": {"undrained": {"qp_peak": {"n": 3, "mean": 1.3, "sd": 0.05},
                                       "max_abs_vin_rel": {"n": 3, "mean": 5e-4, "sd": 1e-4},
                                       "du_last": {"n": 1, "mean": -1e4, "sd": None}}}}
        ref = {"qp_peak": 1.30, "max_abs_vin_rel": 4e-4, "du_last": -1e4}
        rows, ok = compare("undrained", {"qp_peak": 1.51, "max_abs_vin_rel": 9e-4, "du_last": 0.0}, ref,
                           ens, k=3.0)
        self.assertTrue(ok)
        self.assertEqual(sorted(r[0] for r in rows), ["max_abs_vin_rel", "qp_peak"])
        z = [r[4] for r in rows if r[0] == "qp_peak"][0]
        self.assertAlmostEqual(z, 0.21 / (0.05 * np.sqrt(2)), places=12)
        self.assertFalse(compare("undrained", {"qp_peak": 1.52, "max_abs_vin_rel": 9e-4}, ref, ens)[1])
        self.assertFalse(compare("undrained", {"qp_peak": 1.30, "max_abs_vin_rel": 1.1e-3}, ref, ens)[1])
        self.assertFalse(compare("undrained", ref, ref, {"paths": {}})[1])    # nothing to compare
        # meanp: p within 1 % in its median and in every 0.5 % window
        ens = {"paths": {"meanp": {"qp_peak": {"n": 3, "mean": 1.57, "sd": 0.006}}}}
        ref = {"qp_peak": 1.57, "median_abs_p_rel": 0.004, "max_abs_p_rel_window": 0.008}
        self.assertTrue(compare("meanp", ref, ref, ens)[1])
        self.assertFalse(compare("meanp", {**ref, "max_abs_p_rel_window": 0.012}, ref, ens)[1])
        self.assertFalse(compare("meanp", {**ref, "median_abs_p_rel": 0.011}, ref, ens)[1])


class Paths(unittest.TestCase):
    def test_undrained_volume(self):
        d = read_path(os.path.join(FOLDER, "out-undrained-demo"))
        s = summary(d)
        self.assertGreaterEqual(s["strain_last"], STRAIN - 5e-4)
        # the volume inside the membrane's inner side within 0.1 % of its
        # prepared value (the void ratio's; the node surface's V moves more)
        self.assertLess(s["max_abs_vin_rel"], 1e-3)
        self.assertTrue(np.all(d["s3"] >= 0.0))
        # the dense sample dilates: the servo raises sigma_3 (du < 0)
        self.assertLess(s["du_last"], 0.0)

    def test_meanp_constant(self):
        d = read_path(os.path.join(FOLDER, "out-meanp-demo"))
        s = summary(d)
        self.assertGreaterEqual(s["strain_last"], STRAIN - 5e-4)
        # p within 1 % of p0: the means over 0.5 % of strain and the median
        # (single 200-step averages follow sigma_1's stick-slip, up to 5 %)
        self.assertLess(s["max_abs_p_rel_window"], 0.01)
        self.assertLess(s["median_abs_p_rel"], 0.01)
        self.assertTrue(np.all(d["s3"] >= 0.0))

    def test_stress_controlled(self):
        d = read_path(os.path.join(FOLDER, "out-stress-demo"))
        r = d["s1"] / d["s1t"] - 1.0
        self.assertGreater(len(r), 20)
        self.assertLess(np.max(np.abs(r[2:])), 0.01)     # after the first 2 points
        log = open(os.path.join(FOLDER, "out-stress-demo", "log.run_c")).read()
        self.assertIn("the platen ran away", log)
        # it runs away where the strain-controlled test peaks
        peak = np.max(read_path(os.path.join(PATHS, "reference-strain-demo"))["s1"])
        self.assertLess(abs(d["s1"][-1] / peak - 1.0), 0.05)

    def test_cyclic(self):
        d = read_path(os.path.join(FOLDER, "out-cyclic-demo"))
        c = cycles(d)
        self.assertEqual(len(c), 6)     # the first loading and ncyc = 5 cycles
        top = c[0]["top_s1"]
        for k in c:
            self.assertLess(abs(k["top_s1"] / top - 1.0), 0.01)
        for k in c[1:]:
            self.assertGreater(k["accumulated_strain"], 0.0)
            self.assertGreater(k["hysteresis_Pa"], 0.0)
        # the ratchet slows: the last cycle accumulates less than the first
        self.assertLess(c[-1]["accumulated_strain"], c[1]["accumulated_strain"])
        # an amplitude the sample cannot take: a clear ERROR, exit 1 (run.sh)
        log = open(os.path.join(FOLDER, "big", "out-cyclic-demo", "log.run_c")).read()
        self.assertRegex(log, r"ERROR: in.run: load cyclic: the platen ran away at step \d+, "
                              r"strain [0-9.]+, cycle 0 \(0: the first loading\): the amplitude "
                              r"chi 3.0 sigma0 is larger than the sample can take")

    def test_cyclic_strain(self):
        d = read_path(os.path.join(FOLDER, "out-cyclic-strain-demo"))
        self.assertGreaterEqual(d["strain"][-1], STRAIN - 5e-4)    # then on to STRAIN
        c = cycles(d)
        self.assertEqual(len(c), 6)     # the first loading and ncyc = 5 cycles
        for k in c:     # the tops at ehi = 1 %, less at most one 40-step average
            self.assertLess(abs(k["top_strain"] - 0.01), 1e-4)
        for k in c[1:]:
            self.assertLess(abs(k["bottom_strain"] - 0.005), 1e-4)    # elo
            self.assertGreater(k["work_Pa"], 0.0)    # a loop that dissipates
            self.assertGreater(k["secant_modulus_Pa"], 0.0)
            self.assertGreater(k["bottom_s1"], 0.0)
        # the loops after the first shake down to one size: the work of each
        # within 25 % of their median (a turning point resolved late, or a
        # loop closed in a later one, breaks this)
        w = [k["work_Pa"] for k in c[2:]]
        for x in w:
            self.assertLess(abs(x / np.median(w) - 1), 0.25, w)
        log = open(os.path.join(FOLDER, "bad", "out-cyclic-strain-demo", "log.run_c")).read()
        self.assertIn("ERROR: in.run: load cyclic with cycle strain needs strain_max >= ehi > elo "
                      "and ncyc >= 1 (ehi 0.01, elo 0.02, ncyc 5, strain_max 0.02)", log)

    def test_custom(self):
        # sigma_3 = 500 (1 + 0.2 sin(2 pi t / 0.5 s)); each line averages the
        # steps N-190, ..., N (every 10th): its centre is N - 95
        d = read_path(os.path.join(FOLDER, "out-custom-demo"))
        self.assertGreaterEqual(d["strain"][-1], STRAIN - 5e-4)
        t = (d["step"] - 95) * 3e-6
        f = 500 * (1 + 0.2 * np.sin(2 * np.pi * t / 0.5))
        self.assertLess(np.max(np.abs(d["s3"] - f)), 1e-3)
        self.assertGreater(np.max(d["s3"]) - np.min(d["s3"]), 40.0)    # it moved
        log = open(os.path.join(FOLDER, "neg", "out-custom-demo", "log.run_c")).read()
        self.assertRegex(log, r"ERROR: Fix halt condition for fix-id s3_below_zero met on step 1667 ")
        log = open(os.path.join(FOLDER, "sigc", "out-strain-demo", "log.run_c")).read()
        self.assertIn("ERROR: in.run: the confining pressure sigma_c must be > 0, not -5", log)

    def test_strain_cycles_synthetic(self):
        # a parallelogram loop: sigma_1 = 1e3 + 2e5 eps +- h (+h loading, -h
        # unloading) between 0.5 % and 1 %: the work per cycle is 2 h 0.005
        h, up = 10.0, lambda a, b: np.linspace(a, b, 201)[1:]
        e = np.concatenate([up(0.0, 0.01)] + [np.concatenate([up(0.01, 0.005), up(0.005, 0.01)])] * 3
                           + [up(0.01, 0.02)])
        sign = np.concatenate([np.ones(200)] + [np.concatenate([-np.ones(200), np.ones(200)])] * 3
                              + [np.ones(200)])
        c = cycles({"strain": e, "s1": 1e3 + 2e5 * e + h * sign})
        self.assertEqual(len(c), 4)
        for k in c[1:]:
            # less the two trapezoids across the jumps of 2 h at the turns
            self.assertAlmostEqual(k["work_Pa"], 2 * h * 0.005 - 2 * h * 0.005 / 200, delta=1e-12)
            # from the bottom (unloading, -h) to the top's strain (loading, +h)
            self.assertAlmostEqual(k["secant_modulus_Pa"], 2e5 + 2 * h / 0.005, delta=1e-6 * 2e5)
            self.assertAlmostEqual(k["bottom_strain"], 0.005, places=12)
        # the second top a rounding (1e-9) short of the first: its cycle
        # closes there, not in a later loop
        e2 = e.copy()
        e2[599] -= 1e-9
        c2 = cycles({"strain": e2, "s1": 1e3 + 2e5 * e2 + h * sign})
        self.assertEqual(len(c2), 4)
        self.assertAlmostEqual(c2[1]["work_Pa"], c[1]["work_Pa"], delta=1e-6)

    def test_first_percent_as_reference(self):
        for name in ("undrained", "meanp"):
            run, ref = both(name)
            for d in (run, ref):
                self.assertGreater(np.sum(d["strain"] < 0.01), 10, name)
            x = ref["strain"][ref["strain"] < 0.01]
            qr = np.interp(x, run["strain"], run["q"] / run["p"])
            self.assertLess(np.max(np.abs(qr - (ref["q"] / ref["p"])[: len(x)])), 0.02, name)


if __name__ == "__main__":
    unittest.main()
