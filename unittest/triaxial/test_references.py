#!/usr/bin/python3
"""The committed reference outputs of examples/triaxial meet what
doc/triaxial.rst claims of them (issue 19):

  * every curve (reference-*/curve.run_X.dat, the ensemble's seeds too)
    starts at sigma/sigma0 = 1.00 +- 0.02 and has at least 20 points below
    0.5 % strain;
  * the paper-scale runs a, b, c, d reach 25 % strain (to within one curve
    line) and the small-scale energy run too;
  * no LAMMPS log of the reference chains (logs/*.gz) has "Unused restart
    file" (a restart whose contact history was not read back), a lost atom
    or a capped preparation stage ("did not end by its criteria").
"""

import glob
import gzip
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import triaxial_analysis as ta  # noqa: E402

TRI = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                    "examples", "triaxial"))


def curve(path):
    """(strain, sigma/sigma0) of a curve file, through the analysis's reader
    (the last line of each step kept)"""
    c = ta.read_curve(path)
    return list(zip(c["strain"], c["ratio"]))


class References(unittest.TestCase):
    def curves(self):
        files = sorted(glob.glob(os.path.join(TRI, "reference-*", "curve.run_?.dat")) +
                       glob.glob(os.path.join(TRI, "reference-*", "*", "curve.run_?.dat")))
        self.assertGreaterEqual(len(files), 14, "the committed curves are there")
        return files

    def test_start_and_first_points(self):
        for f in self.curves():
            c = curve(f)
            name = os.path.relpath(f, TRI)
            with self.subTest(curve=name):
                self.assertAlmostEqual(c[0][1], 1.0, delta=0.02, msg="%s starts at %g" %
                                       (name, c[0][1]))
                n = sum(1 for s, _ in c if s < 0.005)
                self.assertGreaterEqual(n, 20, "%s: %d points below 0.5 %%" % (name, n))

    def test_runs_reach_25_percent(self):
        files = [os.path.join(TRI, "reference-paper", "curve.run_%s.dat" % r) for r in "abcd"]
        files.append(os.path.join(TRI, "reference-small-energy", "curve.run_c.dat"))
        for f in files:
            c = curve(f)
            step = c[-1][0] - c[-2][0]
            with self.subTest(curve=os.path.relpath(f, TRI)):
                self.assertGreaterEqual(c[-1][0], 0.25 - 1.5 * step)

    def test_logs_clean(self):
        logs = sorted(glob.glob(os.path.join(TRI, "reference-*", "logs", "*.gz")) +
                      glob.glob(os.path.join(TRI, "reference-*", "*", "logs", "*.gz")))
        self.assertGreaterEqual(len(logs), 6, "the committed logs are there")
        for f in logs:
            with gzip.open(f, "rt", errors="replace") as g:
                text = g.read()
            with self.subTest(log=os.path.relpath(f, TRI)):
                self.assertNotIn("Unused restart file", text)
                self.assertNotIn("Lost atoms", text)
                self.assertNotIn("did not end by its criteria", text.replace(
                    "print 'ERROR: in.prepare: relaxation ${rstage} did not end by its criteria", ""))


if __name__ == "__main__":
    unittest.main(verbosity=2)
