"""tools/triaxial_sample.py, your own grains: the diameters of a uniform
distribution and of a grain-size distribution file (by number and by mass,
as a sieve curve) follow their cumulative distribution within the
Kolmogorov-Smirnov bound of the sample size; the paper's default is
unchanged; a file that is missing or malformed is a clear ERROR."""
import os, subprocess, sys, tempfile, types, unittest
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, "..", "..", "tools")
sys.path.insert(0, TOOLS)
import triaxial_sample as ts  # noqa: E402
import triaxial_fabric as tf  # noqa: E402

N = 20000
KS = 1.63 / np.sqrt(N)    # the 99 % Kolmogorov-Smirnov bound


def args(**kw):
    a = dict(grains=N, mean=0.9e-3, sd=0.025e-3, cut=4.0, distribution="gauss", dmin=0.0,
             dmax=0.0, psd=None, psd_basis="mass")
    a.update(kw)
    return types.SimpleNamespace(**a)


def ks(sample, cdf):
    """the largest distance of the sample's CDF from cdf"""
    x = np.sort(sample)
    n = x.size
    F = cdf(x)
    return max(np.max(np.arange(1, n + 1) / n - F), np.max(F - np.arange(n) / n))


class Sample(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        # a sieve curve: 0 % below 0.6 mm, 30 % passing 0.8 mm, 100 % at 1.2 mm
        self.psd = os.path.join(self.dir, "psd.txt")
        with open(self.psd, "w") as f:
            f.write("# d (m) fraction passing\n0.6e-3 0.0\n0.8e-3 0.3\n1.2e-3 1.0\n")
        self.x, self.F = np.array([0.6e-3, 0.8e-3, 1.2e-3]), np.array([0.0, 0.3, 1.0])

    def test_uniform(self):
        d = ts.diameters(np.random.default_rng(1), args(distribution="uniform", dmin=0.8e-3,
                                                        dmax=1.0e-3))
        self.assertTrue(np.all((d >= 0.8e-3) & (d <= 1.0e-3)))
        self.assertLess(ks(d, lambda x: (x - 0.8e-3) / 0.2e-3), KS)

    def test_psd_number(self):
        d = ts.diameters(np.random.default_rng(2), args(distribution="psd", psd=self.psd,
                                                        psd_basis="number"))
        self.assertLess(ks(d, lambda x: np.interp(x, self.x, self.F)), KS)

    def test_psd_mass(self):
        # the mass-weighted CDF of the grains is the sieve curve
        d = np.sort(ts.diameters(np.random.default_rng(3), args(distribution="psd", psd=self.psd)))
        m = np.cumsum(d ** 3) / np.sum(d ** 3)
        dev = np.max(np.abs(m - np.interp(d, self.x, self.F)))
        # mass weighting makes the bound looser than for numbers; a number
        # sample read as mass is off by more than 0.1 here
        self.assertLess(dev, 3 * KS)
        dn = np.sort(ts.diameters(np.random.default_rng(3), args(distribution="psd", psd=self.psd,
                                                                 psd_basis="number")))
        mn = np.cumsum(dn ** 3) / np.sum(dn ** 3)
        self.assertGreater(np.max(np.abs(mn - np.interp(dn, self.x, self.F))), 0.05)

    def test_default_unchanged(self):
        d = ts.diameters(np.random.default_rng(20051), args(grains=5))
        self.assertTrue(np.array_equal(d, ts.truncated_normal(np.random.default_rng(20051), 5,
                                                              0.9e-3, 0.025e-3, 4.0)))

    def test_bad_files(self):
        bad = os.path.join(self.dir, "bad.txt")
        with open(bad, "w") as f:
            f.write("0.6e-3 0.0\n0.5e-3 1.0\n")
        for path, msg in ((os.path.join(self.dir, "none.txt"), "cannot read the grain-size"),
                          (bad, "diameters must be > 0 and rising")):
            r = subprocess.run([sys.executable, os.path.join(TOOLS, "triaxial_sample.py"),
                                "--grains", "10", "--radius", "3e-3", "--height", "0.03",
                                "--distribution", "psd", "--psd", path, "-o",
                                os.path.join(self.dir, "out.data")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("triaxial_sample.py: ERROR:", r.stderr)
            self.assertIn(msg, r.stderr)


class Fabric(unittest.TestCase):
    def test_known_anisotropy(self):
        # normals of density (1 + a (3 cos^2 - 1)/2)/(4 pi), by rejection;
        # the estimate's sd for n normals is about 7.5 * 0.3 / sqrt(n)
        rng = np.random.default_rng(7)
        for a in (0.0, 0.4, -0.3):
            v = rng.normal(size=(400000, 3))
            v /= np.linalg.norm(v, axis=1)[:, None]
            w = 1 + a * (3 * v[:, 2] ** 2 - 1) / 2
            keep = rng.random(len(v)) * (1 + abs(a)) < w
            n = v[keep]
            phi, est = tf.fabric(n * rng.uniform(0.5, 2.0, size=(len(n), 1)))    # any length
            self.assertAlmostEqual(np.trace(phi), 1.0, places=12)
            self.assertLess(abs(est - a), 4 * 7.5 * 0.3 / np.sqrt(len(n)), a)


if __name__ == "__main__":
    unittest.main()
