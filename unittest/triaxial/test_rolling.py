"""Rolling resistance in the triaxial scene (examples/triaxial/in.pair,
-var rolling sds), run by the CTest test triaxial_rolling into FOLDER
(argument 1): a demo sample prepared and compressed to 1 % with rolling sds
(pair_style granular with the fazekas sub-models), and the same sample run
with rolling none, which must stop with a clear ERROR.  The prepared sample
records its rolling, the test's law carries the rolling sub-model, and the
void ratio of the first line is the preparation's (1/f0mem - 1)."""
import os, re, sys, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "examples", "paths"))
from plot_paths import read_path  # noqa: E402

FOLDER = sys.argv.pop(1) if len(sys.argv) > 1 else "."


def read(*p):
    return open(os.path.join(FOLDER, *p)).read()


class Rolling(unittest.TestCase):
    def test_prepared_and_run_with_rolling(self):
        self.assertIn("variable rolling_prep string sds", read("out-prep-demo", "prep.vars"))
        log = read("out-strain-demo", "log.run_c")
        self.assertRegex(log, r"\npair_style +granular\n")
        self.assertRegex(log, r"\npair_coeff +\* \* fazekas .* rolling sds 1e4 0.04 0.1\n")
        self.assertRegex(log, r"fix +top grains platen .* rolling sds 1e4 0.04 0.1\n")
        d = read_path(os.path.join(FOLDER, "out-strain-demo"))
        self.assertGreaterEqual(d["strain"][-1], 0.0095)
        self.assertTrue((d["s1"] > d["s3"]).all())

    def test_void_ratio_starts_at_the_preparations(self):
        f0mem = float(re.search(r"variable f0mem equal (\S+)",
                                read("out-prep-demo", "prep.vars")).group(1))
        d = read_path(os.path.join(FOLDER, "out-strain-demo"))
        # the first line averages the first 200 steps (strain 1e-4)
        self.assertLess(abs(d["e"][0] - (1.0 / f0mem - 1.0)), 2e-3)

    def test_other_rolling_than_the_preparations_is_an_error(self):
        self.assertIn("ERROR: in.run: rolling none, but the sample was prepared with rolling sds",
                      read("none", "out-strain-demo", "log.run_c"))


if __name__ == "__main__":
    unittest.main()
