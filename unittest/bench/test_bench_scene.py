#!/usr/bin/python3
"""Unit test of the benchmarks' scene helpers (bench/triaxial_scene.py,
bench/accuracy/bench_accuracy.py, bench/scaling/bench_scaling.py,
bench/membrane/bench_membrane.py), without LAMMPS (lammps() is replaced by a
recorder):
  * a compression of a prepared sample runs with that sample's scale: a
    small-scale sample must get -var scale small (the inputs' default is
    demo; without it the sample ran with scale.demo's platens), a demo
    sample no scale option (its stored runs keep their cache key);
  * a run with tshare N != 1 is stored under its own tag with -var tshare
    N; N = 1 leaves tag and options (and so the stored run) as they are;
  * the accuracy benchmark's plan lists every dt of the sweep in both
    dashpot modes, the ensemble, the reference and the skins, each once;
    the full set's plan has no 1e-6 / 1e-9 m/s runs;
  * the scaling benchmark's real scene runs in.run from the prepared sample
    in two segments of sc_steps steps (one timed), in each configuration;
    its projection takes the 2-core time per step as measured, and the
    prepared sample's height and preparation steps;
  * the membrane's paper-scale case runs in.membrane_relaxed's A and B
    interleaved from the prepared sample and reports B on top of A;
  * bench/scene: in.run's steps per 0.1 % of strain (run a and c) from the
    sample's H0, the timed part of a run without its warm-up segment, and
    the largest passing dt read from the accuracy benchmark's files, and
    the pair style against gran/hertz/history per repetition (--pair), and
    run (a) to 25 % with today's and the new settings (--full): the wall-time
    ratio and each run's curve summarised and kept.
"""
import json
import os
import sys
import tempfile
import unittest
from unittest import mock

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH = os.path.join(HERE, "..", "..", "bench")
sys.path.insert(0, BENCH)
sys.path.insert(0, os.path.join(BENCH, "accuracy"))
sys.path.insert(0, os.path.join(BENCH, "scaling"))
sys.path.insert(0, os.path.join(BENCH, "membrane"))
sys.path.insert(0, os.path.join(BENCH, "scene"))
import triaxial_scene as ts  # noqa: E402
import bench_accuracy  # noqa: E402
import bench_membrane  # noqa: E402
import bench_scaling  # noqa: E402
import bench_scene  # noqa: E402
import run_all  # noqa: E402


def fake_prep(root, scale):
    d = os.path.join(root, "tri-%s" % scale)
    os.makedirs(d)
    with open(os.path.join(d, "prep.vars"), "w") as f:
        f.write("# written by in.prepare (scale %s)\nvariable H0 equal 0.024\n" % scale)
    return d


class Recorded(unittest.TestCase):
    """a temporary folder with an empty prepared sample in it (out-paper) and
    the calls of a recorder that replace() puts in place of LAMMPS; both are
    undone after each test"""
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.prep = os.path.join(self.tmp.name, "out-paper")
        os.makedirs(self.prep)
        self.calls = []

    def replace(self, module, record, build=True):
        """module.lammps becomes record (and module.BUILD the folder) for this test"""
        self.enterContext(mock.patch.object(module, "lammps", record))
        if build:
            self.enterContext(mock.patch.object(module, "BUILD", self.tmp.name))


class SceneVars(Recorded):
    def setUp(self):
        super().setUp()

        def record(inp, log, variables=None, **kw):
            self.calls.append(dict(variables))
            return "lmp", 1.0

        self.replace(ts, record, build=False)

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

    def test_tshare_runs_apart_and_one_as_before(self):
        prep = fake_prep(self.tmp.name, "paper")
        v = {"dt": 2e-6}
        self.assertEqual(ts.with_tshare("t", v, 1), ("t", {"dt": 2e-6}))
        tag, v3 = ts.with_tshare("t", v, 3)
        self.assertEqual((tag, v3), ("ts3.t", {"dt": 2e-6, "tshare": 3}))
        self.assertEqual(v, {"dt": 2e-6})
        ts.compress(prep, "t", **v)
        ts.compress(prep, tag, **v3)
        tag1, v1 = ts.with_tshare("t", v, 1)
        ts.compress(prep, tag1, **v1)   # N = 1: the run stored first
        self.assertEqual(len(self.calls), 2)
        self.assertNotIn("tshare", self.calls[0])
        self.assertEqual(self.calls[1]["tshare"], 3)
        self.assertEqual(self.calls[1]["label"], "ts3.t")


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

    def test_sweep_repeats_are_perturbed_stable_runs(self):
        cfg = dict(acc_dt_ref=0.25e-6, acc_ens_seeds=[1], acc_pert=1e-4, acc_dts=[2e-6, 5e-6], acc_skins=[],
                   acc_skin_dt=2e-6, acc_tiny=False, acc_sweep_seeds=[1, 2], acc_mnode=1.5)
        specs = bench_accuracy.plan(cfg)
        reps = [(t, v) for r, t, v in specs if r == "rep"]
        self.assertEqual(len(reps), 4)
        self.assertEqual(len({t for _, t, _ in specs}), len(specs))
        self.assertEqual(sorted((v["dt"], v["seed"]) for _, v in reps), [(2e-6, 1), (2e-6, 2), (5e-6, 1), (5e-6, 2)])
        self.assertTrue(all(v["tdamp"] == "stable" and v["pert"] == 1e-4 and v["mnode_scale"] == 1.5
                            for _, v in reps))

    def test_full_set_without_the_small_perturbations(self):
        roles = [r for r, _, _ in bench_accuracy.plan(run_all.FULL6)]
        self.assertNotIn("tight", roles)
        self.assertNotIn("tiny", roles)
        self.assertEqual(roles.count("ens"), 5)


LOG = """Loop time of {loop} on {np} procs for {steps} steps with 41904 atoms

{cpu}% CPU use with {np} MPI tasks x 1 OpenMP threads

Section |  min time  |  avg time  |  max time  |%varavg| %total
---------------------------------------------------------------
Pair    | 1.0        | 1.0        | 1.0        |   0.0 | 70.00
Modify  | 0.5        | 0.5        | 0.5        |   0.0 | 20.00
"""


class Scaling(Recorded):
    def setUp(self):
        super().setUp()
        with open(os.path.join(self.prep, "prep.vars"), "w") as f:
            f.write("variable H0 equal 0.0475\nvariable prepsteps equal 388000\n")
        open(os.path.join(self.prep, "prep.restart"), "w").close()

        def record(inp, log, variables=None, cwd=None, np=1, nthreads=1, extra=None):
            out = variables["out"]
            self.calls.append(dict(variables=dict(variables), inp=inp, cwd=cwd, np=np, extra=extra,
                                   files=sorted(os.listdir(out))))
            H0, dt, u = 0.0475, variables["dt"], 1e-2
            nseg = round(float(variables["dstrain"]) * H0 / u / dt)
            # 1 rank: 20 s, then 28 s (a noisy machine): the projection's
            # one core is the fastest, its 2 cores the measured 2-rank time,
            # not the model 1-core time / median speed-up (20 / 2.18 = 9.2 ms)
            n1 = sum(1 for c in self.calls if c["np"] == 1 and not c["extra"])
            loop = ([20.0, 28.0][(n1 - 1) % 2] if np == 1 else 11.0) if nthreads == 1 else 15.0
            with open(log, "w") as f:    # warm-up segment, then the timed one
                f.write(LOG.format(loop=99.0, np=np, steps=nseg, cpu=100.0))
                f.write(LOG.format(loop=loop, np=np, steps=nseg, cpu=100.0))
            return "lmp", 1.0

        self.replace(bench_scaling, record)

    def test_scene_segments_and_projection(self):
        cfg = dict(sc_dt=2e-6, sc_steps=1000, sc_reps=2)
        r = bench_scaling.run_scene(cfg, self.prep, log=lambda *a: None)
        self.assertEqual(len(self.calls), 6)    # 3 configurations x 2 repetitions
        for c in self.calls:
            v = c["variables"]
            self.assertTrue(c["inp"].endswith(os.path.join("examples", "triaxial", "in.run")))
            self.assertEqual(os.path.dirname(c["inp"]), c["cwd"])
            self.assertEqual((v["run"], v["scale"], v["dt"]), ("a", "paper", 2e-6))
            self.assertEqual(round(float(v["dstrain"]) * 0.0475 / 1e-2 / 2e-6), 1000)
            self.assertAlmostEqual(float(v["strain_max"]), 2 * float(v["dstrain"]))
            self.assertEqual(c["files"], ["prep.restart", "prep.vars"])
        self.assertEqual(sum(1 for c in self.calls if c["extra"] and "omp" in c["extra"]), 2)
        self.assertEqual(r["steps"], 1000)    # the timed segment, not the warm-up
        self.assertAlmostEqual(r["configs"]["2 ranks"]["speedup_vs_1rank"]["median"], (20.0 + 28.0) / 2 / 11.0)
        self.assertEqual((r["H0_m"], r["prep_steps_at_1e-6"]), (0.0475, 388000))
        pr = bench_scaling.project(r, 1.0, r["prep_steps_at_1e-6"], H0=r["H0_m"])
        self.assertAlmostEqual(pr["t_step_1core_s"], 0.020)
        self.assertAlmostEqual(pr["t_step_2cores_s"], 0.011)
        row = [x for x in pr["rows"] if x["run"] == "a" and x["dt"] == 2e-6][0]
        self.assertAlmostEqual(row["steps"], 0.25 * 0.0475 / (1e-2 * 2e-6))
        self.assertAlmostEqual(row["here_2cores_h"], row["steps"] * 0.011 / 3600)
        self.assertAlmostEqual(row["here_2cores_model_h"], row["steps"] * 0.020 / (24.0 / 11.0) / 3600)
        prep = [x for x in pr["rows"] if x["run"] == "prep" and x["dt"] == 2e-6][0]
        self.assertAlmostEqual(prep["steps"], 194000)

    def test_busy_machine_falls_back_to_the_model(self):
        r = bench_scaling.run_scene(dict(sc_dt=2e-6, sc_steps=500, sc_reps=1), self.prep, log=lambda *a: None)
        r["configs"]["2 ranks"]["speedup_vs_1rank"]["median"] = 0.7    # slower on 2: a busy machine
        pr = bench_scaling.project(r, 1.0, 388000, H0=0.0475)
        self.assertAlmostEqual(pr["t_step_2cores_s"], 20.0 / 500 / (2 * 0.9))


class MembranePaper(Recorded):
    """the membrane's paper-scale case: in.membrane_relaxed from the prepared
    sample in examples/triaxial, variants A and B interleaved, the last run
    of each log timed, B on top of A per repetition"""
    def setUp(self):
        super().setUp()
        loops = {"A": [10.0, 12.0, 11.0], "B": [15.0, 15.0, 16.5]}

        def record(inp, log, variables=None, cwd=None, **kw):
            v = variables["variant"]
            self.calls.append(dict(variables=dict(variables), inp=inp, cwd=cwd))
            k = sum(1 for c in self.calls if c["variables"]["variant"] == v) - 1
            with open(log, "w") as f:    # the warm-up run, then the timed one
                f.write(LOG.format(loop=99.0, np=1, steps=100, cpu=100.0))
                f.write(LOG.format(loop=loops[v][k], np=1, steps=1000, cpu=100.0))
                if v == "B":
                    f.write("Bond    | 0.25       | 0.25       | 0.25       |   0.0 |  2.00\n")
            return "lmp", 1.0

        self.replace(bench_membrane, record)

    def test_interleaved_and_on_top(self):
        r = bench_membrane.paper_relaxed(dict(mem_reps=3, memp_warm=100, memp_steps=1000), self.prep)
        order = [c["variables"]["variant"] for c in self.calls]
        self.assertEqual(order, ["A", "B", "B", "A", "A", "B"])
        for c in self.calls:
            v = c["variables"]
            self.assertTrue(c["inp"].endswith(os.path.join("bench", "membrane", "in.membrane_relaxed")))
            self.assertTrue(c["cwd"].endswith(os.path.join("examples", "triaxial")))
            self.assertEqual((v["prep"], v["scale"], v["nwarm"], v["nsteps"]),
                             (os.path.abspath(self.prep), "paper", 100, 1000))
        # per repetition: 15/10, 15/12, 16.5/11 - 1
        self.assertEqual(r["membrane_on_top_percent"]["values"], [50.0, 25.0, 50.0])
        self.assertEqual(r["A"]["loop_s"]["values"], [10.0, 12.0, 11.0])
        self.assertAlmostEqual(r["B_minus_A_s"]["Bond"], 0.25)
        self.assertAlmostEqual(r["B_minus_A_s"]["Pair"], 0.0)



class Scene(unittest.TestCase):
    def test_segments_and_timed_part(self):
        # in.run prints 15952 steps per 0.01 of strain for run a at 3 us
        self.assertEqual(bench_scene.steps_per_segment(0.0478560932596714, 3e-6, "a"), 1595)
        self.assertEqual(bench_scene.steps_per_segment(0.0478560932596714, 3e-6, "c"), 798)
        runs = [{"loop": 9.0, "steps": 100, "atoms": 5, "sections": {"Pair": 8.0}},
                {"loop": 2.0, "steps": 200, "atoms": 7, "sections": {"Pair": 1.5, "Bond": 0.25}},
                {"loop": 3.0, "steps": 300, "atoms": 7, "sections": {"Pair": 2.5}}]
        t = bench_scene.timed(runs)
        self.assertEqual((t["loop"], t["steps"], t["atoms"]), (5.0, 500, 7))
        self.assertEqual((t["sections"]["Pair"], t["sections"]["Bond"], t["sections"]["Modify"]), (4.0, 0.25, 0.0))

    def test_largest_dt_from_the_accuracy_files(self):
        with tempfile.TemporaryDirectory() as d:
            with mock.patch.object(bench_scene, "RESULTS", d):
                self.assertIsNone(bench_scene.largest_dt_passing())
                with open(os.path.join(d, "accuracy_tshare3_mnode2_dts.json"), "w") as f:
                    json.dump({"largest_dt_all_smaller_pass_stable": 4e-6,
                               "sweep": {"stable": [{"dt": 2e-6}, {"dt": 4e-6}]}}, f)
                r = bench_scene.largest_dt_passing()
                # every sweep there, tshare 3 first, then by node mass; other files ignored
                for name in ("accuracy_tsharebody_mnode2.5_dts.json", "accuracy_tsharebody_dts.json",
                             "accuracy_tshare3_dts.json", "accuracy_tsharebody_mnode10_dts.json"):
                    with open(os.path.join(d, name), "w") as f:
                        json.dump({"sweep": {"stable": []}}, f)
                for name in ("accuracy_tshare3.json", "accuracy_tsharebody_mnode2_dts.png"):
                    open(os.path.join(d, name), "w").close()
                self.assertEqual(list(bench_scene.largest_dt_passing()),
                                 ["tshare3", "tshare3_mnode2", "body", "body_mnode2.5", "body_mnode10"])
        self.assertEqual(list(r), ["tshare3_mnode2"])
        self.assertEqual((r["tshare3_mnode2"]["dt"], r["tshare3_mnode2"]["sweep"]), (4e-6, [2e-6, 4e-6]))

    def test_pair_against_hertz_per_repetition(self):
        # Pair 1.2 s per run of hertz, default 1.5 / 1.2 / 1.8 against 1.2 / 1.0 / 1.5
        pair = {("hertz", 0): 1.2, ("hertz", 1): 1.0, ("hertz", 2): 1.5, ("default", 0): 1.5,
                ("default", 1): 1.2, ("default", 2): 1.8, ("tshare3", 0): 1.2, ("tshare3", 1): 0.9,
                ("tshare3", 2): 1.5, ("body", 0): 1.1, ("body", 1): 0.9, ("body", 2): 1.2}
        seen = []

        def fake_run(cmd, **kw):
            seen.append(cmd)
            return mock.Mock(returncode=0)

        def fake_parse(log):
            v, rep = os.path.basename(os.path.dirname(log)).split(".")[1:]
            p = pair[(v, int(rep))]
            return [{"loop": 9.0, "steps": 10, "atoms": 5, "sections": {}},
                    {"loop": 2 * p, "steps": 3000, "atoms": 27000, "sections": {"Pair": p}}]

        written = {}
        with tempfile.TemporaryDirectory() as d:
            a = mock.Mock(run="a", dt=1e-6, np=1, reps=3, lmp="lmp")
            with mock.patch.object(bench_scene.subprocess, "run", fake_run), \
                    mock.patch.object(bench_scene, "BASE", d), \
                    mock.patch.object(bench_scene, "parse_runs", fake_parse), \
                    mock.patch.object(bench_scene, "write_json", lambda name, res: written.update({name: res})), \
                    mock.patch("builtins.print"):
                bench_scene.pair_vs_hertz(a, d, {})
        # 4 variants x 3 repetitions, interleaved; hertz runs with -var hertz yes only
        self.assertEqual(len(seen), 12)
        self.assertEqual(sum("tshare body" in " ".join(c) for c in seen), 3)
        self.assertEqual(sum("hertz" in c for c in seen), 3)
        r = written["scene_pair.json"]
        self.assertEqual([round(x, 5) for x in r["default_vs_hertz_pair"]["values"]], [1.25, 1.2, 1.2])
        self.assertAlmostEqual(r["tshare3_vs_hertz_pair"]["median"], 1.0)
        self.assertEqual([round(x, 5) for x in r["body_vs_hertz_pair"]["values"]], [round(1.1 / 1.2, 5), 0.9, 0.8])
        self.assertAlmostEqual(r["default_vs_hertz_loop"]["median"], 1.2)   # loop = 2 Pair here
        self.assertEqual(r["settings"]["steps_timed"], 3000)

    def test_full_run_a_ratio_and_curves(self):
        # today 1200 s wall / 1190 s loop over 2 runs, new 700 / 690; their
        # curves: sigma/sigma0 peaks 2.4 at 2 % (today) and 2.3 at 3 % (new)
        seen, written = [], {}
        curves = {"today": [(0.0, 1.0, -0.0), (0.02, 2.4, -0.01), (0.15, 2.0, -0.04), (0.25, 2.1, -0.05)],
                  "new": [(0.0, 1.0, -0.0), (0.03, 2.3, -0.01), (0.2, 2.2, -0.04), (0.25, 2.0, -0.06)]}
        wall = {"today": 1200.0, "new": 700.0}
        clock = [0.0]    # the time: each run takes its wall time

        def fake_run(cmd, **kw):
            seen.append(cmd)
            v = "today" if "tshare 3" in " ".join(cmd) else "new"
            folder = os.path.dirname(cmd[cmd.index("-log") + 1])
            with open(os.path.join(folder, "curve.run_a.dat"), "w") as f:
                f.write("# Time-averaged data for fix curve\n# TimeStep v_strain ...\n")
                for e, r, ev in curves[v]:
                    f.write(" ".join(str(x) for x in [100, e, 1.0, r, ev] + [0.0] * 13) + "\n")
            clock[0] += wall[v]
            return mock.Mock(returncode=0)

        def fake_parse(log):
            v = os.path.basename(os.path.dirname(log)).split("_")[1]
            loop = wall[v] - 10.0
            return [{"loop": loop / 2, "steps": 100, "atoms": 5, "sections": {"Pair": 1.0}},
                    {"loop": loop / 2, "steps": 100, "atoms": 5, "sections": {"Pair": 2.0}}]

        with tempfile.TemporaryDirectory() as d:
            # the pair of an earlier run is kept under its commit
            with open(os.path.join(d, "scene_run_a.json"), "w") as f:
                json.dump({"commit": "0123456789abcdef", "run_a_speedup_vs_tshare3_dt3e6": 1.5,
                           "runs": {"today": {"wall_s": 1500.0}, "new": {"wall_s": 1000.0}},
                           "settings": {"variants": {"new": {"dt": "5e-6"}}}}, f)
            with open(os.path.join(d, "scene.json"), "w") as f:
                json.dump({"commit": "x", "scene_vs_grains_cylinder": 1.4}, f)
            a = mock.Mock(np=2, lmp="lmp", strain_max="0.25", new="tshare=body,dt=5e-6,mnode_scale=2")
            with mock.patch.object(bench_scene.subprocess, "run", fake_run), \
                    mock.patch.object(bench_scene, "BASE", d), \
                    mock.patch.object(bench_scene, "RESULTS", d), \
                    mock.patch.object(bench_scene, "parse_runs", fake_parse), \
                    mock.patch.object(bench_scene.time, "time", lambda: clock[0]), \
                    mock.patch.object(bench_scene, "write_json", lambda name, res: written.update({name: res})), \
                    mock.patch("builtins.print"):
                bench_scene.full_run_a(a, d, {})
                kept = sorted(os.listdir(os.path.join(d, "scene_run_a")))
                with open(os.path.join(d, "scene_run_a_0123456.json")) as f:
                    self.assertEqual(json.load(f)["run_a_speedup_vs_tshare3_dt3e6"], 1.5)
                self.assertFalse(os.path.exists(os.path.join(d, "scene_run_a.json")))    # written by the mock
        self.assertEqual(len(seen), 2)
        self.assertIn("-var tshare 3 -var dt 3e-06", " ".join(seen[0]))
        self.assertIn("-var tshare body -var dt 5e-6 -var mnode_scale 2", " ".join(seen[1]))
        self.assertTrue(all("-var strain_max 0.25" in " ".join(c) for c in seen))
        r = written["scene_run_a.json"]
        self.assertAlmostEqual(r["run_a_speedup_vs_tshare3_dt3e6"], 1200.0 / 700.0)
        self.assertAlmostEqual(r["run_a_loop_speedup"], 1190.0 / 690.0)
        self.assertEqual(r["runs"]["today"]["sections_s"]["Pair"], 3.0)
        c = r["runs"]["today"]["curve"]
        self.assertEqual((c["peak_ratio"], c["peak_strain"], c["last_eps_v"], c["lines"]), (2.4, 0.02, -0.05, 4))
        self.assertAlmostEqual(c["mean_ratio_past_0.1"], 2.05)
        self.assertEqual((r["runs"]["new"]["curve"]["peak_strain"], r["runs"]["new"]["curve"]["last_ratio"]), (0.03, 2.0))
        self.assertEqual(kept, ["curve.run_a.new.dat.gz", "curve.run_a.today.dat.gz"])
        # scene.json gets the key of the pairs on disk (here the kept one: the new pair went to the mock)
        sj = written["scene.json"]
        self.assertEqual(sj["scene_vs_grains_cylinder"], 1.4)
        self.assertEqual(sj["run_a_speedup_vs_tshare3_dt3e6"]["values"], [1.5])
        # scene.json's key: every pair kept, their median
        with tempfile.TemporaryDirectory() as d:
            with mock.patch.object(bench_scene, "RESULTS", d):
                self.assertIsNone(bench_scene.run_a_speedup())
                for name, wt, wn in (("scene_run_a.json", 1200.0, 700.0), ("scene_run_a_abc.json", 1300.0, 700.0)):
                    with open(os.path.join(d, name), "w") as f:
                        json.dump(dict(r, commit="abc", run_a_speedup_vs_tshare3_dt3e6=wt / wn), f)
                s = bench_scene.run_a_speedup()
        self.assertEqual(len(s["pairs"]), 2)
        self.assertAlmostEqual(s["median"], (1200.0 / 700.0 + 1300.0 / 700.0) / 2)
        self.assertEqual(s["pairs"][1]["source"], "bench/results/scene_run_a_abc.json")


if __name__ == "__main__":
    unittest.main(verbosity=2)
