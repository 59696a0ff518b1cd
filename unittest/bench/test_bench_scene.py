#!/usr/bin/python3
"""Unit test of the benchmarks' scene helpers (bench/triaxial_scene.py,
bench/accuracy/bench_accuracy.py), without LAMMPS (lammps() is replaced by a
recorder):
  * a compression of a prepared sample runs with that sample's scale: a
    small-scale sample must get -var scale small (the inputs' default is
    demo; without it the sample ran with scale.demo's platens), a demo
    sample no scale option (its stored runs keep their cache key);
  * the accuracy benchmark's plan lists every dt of the sweep in both
    dashpot modes, the ensemble, the reference and the skins, each once.
"""
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH = os.path.join(HERE, "..", "..", "bench")
sys.path.insert(0, BENCH)
sys.path.insert(0, os.path.join(BENCH, "accuracy"))
import triaxial_scene as ts  # noqa: E402
import bench_accuracy  # noqa: E402


def fake_prep(root, scale):
    d = os.path.join(root, "tri-%s" % scale)
    os.makedirs(d)
    with open(os.path.join(d, "prep.vars"), "w") as f:
        f.write("# written by in.prepare (scale %s)\nvariable H0 equal 0.024\n" % scale)
    return d


class SceneVars(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.calls = []
        self.real = ts.lammps

        def record(inp, log, variables=None, **kw):
            self.calls.append(dict(variables))
            return "lmp", 1.0

        ts.lammps = record

    def tearDown(self):
        ts.lammps = self.real
        self.tmp.cleanup()

    def test_small_sample_gets_its_scale(self):
        prep = fake_prep(self.tmp.name, "small")
        r = ts.compress(prep, "t", dt=2e-6, strain_max=0.01)
        self.assertEqual(len(self.calls), 1)
        self.assertEqual(self.calls[0].get("scale"), "small")
        self.assertEqual(self.calls[0]["out"], os.path.abspath(prep))
        self.assertEqual(self.calls[0]["dt"], 2e-6)
        self.assertTrue(r["ok"])

    def test_demo_sample_keeps_the_default(self):
        prep = fake_prep(self.tmp.name, "demo")
        ts.compress(prep, "t", dt=1e-6)
        self.assertNotIn("scale", self.calls[0])
        self.assertEqual(ts.scene_vars(prep), dict(tri=ts.TRI, out=os.path.abspath(prep)))

    def test_stored_run_is_not_repeated(self):
        prep = fake_prep(self.tmp.name, "paper")
        ts.compress(prep, "t", dt=1e-6)
        ts.compress(prep, "t", dt=1e-6)
        ts.compress(prep, "t", dt=2e-6)
        self.assertEqual([c["dt"] for c in self.calls], [1e-6, 2e-6])
        self.assertEqual(self.calls[0]["scale"], "paper")


class Plan(unittest.TestCase):
    def test_every_run_once(self):
        cfg = dict(acc_dt_ref=0.25e-6, acc_ens_seeds=[1, 2, 3], acc_pert=1e-4, acc_pert_tight=1e-6,
                   acc_dts=[0.5e-6, 1e-6, 2e-6], acc_skins=[0.1e-3, 0.4e-3], acc_skin_dt=2e-6)
        specs = bench_accuracy.plan(cfg)
        tags = [t for _, t, _ in specs]
        self.assertEqual(len(tags), len(set(tags)))
        self.assertEqual(specs[0][0], "ref")
        sweep = sorted((v["tdamp"], v["dt"]) for r, _, v in specs if r == "sweep")
        self.assertEqual(sweep, sorted((m, dt) for m in ("stable", "literal") for dt in cfg["acc_dts"]))
        roles = [r for r, _, _ in specs]
        self.assertEqual(roles.count("ens"), 3)
        self.assertEqual(roles.count("tight"), 3)
        self.assertEqual(roles.count("tiny"), 1)
        self.assertEqual([v["skin"] for r, _, v in specs if r == "skin"], cfg["acc_skins"])
        self.assertTrue(all(v["dt"] == 0.25e-6 for r, _, v in specs if r in ("ref", "ens", "tight", "tiny")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
