#!/usr/bin/python3
"""MEMBRANE benchmarks: one command for issues 3 (contact law), 4 (membrane),
5 (platens + cylinder) and 6 (accuracy, stability, skip, scaling).  Usage
(from anywhere):

    /usr/bin/python3 bench/run_all.py [--quick] [--fresh] [--jobs N] [--tshare N]
        [--paper-prep DIR] [--only contact,membrane,platen,accuracy,stability,skip,scaling]

--quick: 1/8 of the grains (3,375; half the cylinder's radius and height,
a 72x54-node membrane) and fewer steps: a few minutes.  The full set uses
27,000 grains and the paper's 138x108-node membrane.
--jobs N: the accuracy part runs N of its compressions at a time (one core
each); every compression is stored in bench/build/ as it ends, so a run
that is stopped goes on where it was when started again.
Packings are made once with LAMMPS itself (bench/packing/) and kept in
bench/build/ (git-ignored); results go to bench/results/*.json and *.png.
Each part is the bench() of its module (bench/<part>/bench_<part>.py): it
runs, writes its JSON and PNG and returns its rows of the summary table."""
import importlib, os, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import BENCH, LMP, RESULTS, ROOT, arguments, stamp  # noqa: E402
import triaxial_scene as ts  # noqa: E402
for _d in ("contact", "membrane", "platen", "accuracy", "stability", "skip", "scaling"):
    sys.path.insert(0, os.path.join(BENCH, _d))

ALL = "contact,membrane,platen,accuracy,stability,skip,scaling"
# issue 6 parts (demo scale in --quick; the full set adds the small sample)
QUICK6 = dict(acc_strain=0.05, acc_dt_ref=0.25e-6, acc_ens_seeds=[1, 2, 3], acc_pert=1e-4, acc_pert_tight=1e-6,
              acc_dts=[0.5e-6, 1e-6, 1.5e-6, 2e-6, 2.5e-6, 3e-6, 4e-6, 5e-6, 6e-6, 8e-6],
              acc_skins=[0.1e-3, 0.4e-3], acc_skin_dt=2e-6)
QUICK6.update(stab_strain=0.02, stab_dts=[1e-6, 2e-6], stab_past_limit=[6e-6, 12e-6],
              skip_chunk=500, skip_rounds=8, prof_steps=6000, sc_warm=100, sc_steps=300, sc_reps=2, sc_dt=2e-6)
# the small sample's ensemble is the 1e-4 m/s one only: the runs with smaller
# perturbations (1e-6, 1e-9 m/s; what they show is in the quick set) would
# add six compressions at dt_ref, 2 h of CPU time
FULL6 = dict(QUICK6, scale="small", acc_strain=0.08, acc_ens_seeds=[1, 2, 3, 4, 5], acc_pert_tight=None,
             acc_tiny=False, stab_strain=0.05, skip_rounds=16, sc_steps=1000, sc_reps=3)


QUICK = dict(tag="quick", sfx="_quick", N=3375, R=5.25e-3, H=23e-3, c_steps=200, c_reps=3,
             pb_warm=300, pb_rounds=400, mem_warm=100, mem_steps=500, mem_reps=3, pl_steps=300, pl_reps=3)
FULL = dict(tag="full", sfx="", N=27000, R=10.5e-3, H=46e-3, c_steps=100, c_reps=3,
            pb_warm=300, pb_rounds=300, mem_warm=200, mem_steps=1000, mem_reps=3, pl_steps=300, pl_reps=4,
            memp_warm=100, memp_steps=1000)
ORDER = ("contact", "membrane", "accuracy", "stability", "skip", "scaling", "platen")   # the order they run in


def main():
    ap = arguments(__doc__)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default=ALL)
    ap.add_argument("--fresh", action="store_true", help="rerun the triaxial compressions stored in bench/build")
    ap.add_argument("--jobs", type=int, default=1,
                    help="accuracy: run this many compressions at a time (each on one core)")
    ap.add_argument("--tshare", type=lambda x: x if x == "body" else float(x), default=1,
                    help="accuracy, stability: the stable dashpot's runs with tshare N or body (pair_style "
                    "gran/fazekas/history; stability: the hard scenes only); results in *_tshare<N>.json")
    ap.add_argument("--mnode", type=float, default=1,
                    help="accuracy: the sweep's membrane nodes this many times heavier (in.compress -var "
                    "mnode_scale; the reference and ensemble keep the true mass); results in *_mnode<F>.json")
    ap.add_argument("--sweep-seeds", default=None,
                    help="accuracy: more realisations of each stable sweep run (comma list of seeds, perturbed as "
                    "the ensemble's members): the pass rate per dt in the JSON")
    ap.add_argument("--dts", default=None,
                    help="accuracy: only these time steps in the sweep (comma list); results in *_dts.json")
    ap.add_argument("--paper-prep", default=os.path.join(ROOT, "examples", "triaxial", "out-paper"),
                    help="scaling, membrane: a prepared paper-scale sample (prep.restart, prep.vars) for "
                    "the real scene (in.run) and the relaxed membrane; used when it is there")
    a = ap.parse_args()
    if a.fresh:
        os.environ["BENCH_FRESH"] = "1"
    cfg = dict(QUICK, **QUICK6) if a.quick else dict(FULL, **FULL6)
    cfg.update(jobs=a.jobs, acc_tshare=a.tshare, stab_tshare=a.tshare, paper_prep=a.paper_prep,
               mem_paper_prep=None if a.quick else a.paper_prep,   # the relaxed membrane: the full set only
               acc_mnode=a.mnode,
               tsfx=("_tshare%s" % ts.tshare_str(a.tshare) if a.tshare != 1 else "")    # of the accuracy and stability files
               + ("_mnode%g" % a.mnode if a.mnode != 1 else "") + ("_dts" if a.dts else ""))
    if a.dts:
        cfg["acc_dts"] = [float(x) for x in a.dts.split(",")]
    if a.sweep_seeds:
        cfg["acc_sweep_seeds"] = [int(x) for x in a.sweep_seeds.split(",")]
    lmp = os.path.realpath(LMP)
    meta = stamp(lammps="4Feb2025 (%s -> %s)" % (os.path.relpath(LMP, ROOT), lmp),
                 lammps_built=time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(lmp)))
                 if os.path.exists(LMP) else None,
                 run_all_command="/usr/bin/python3 bench/run_all.py" + (" --quick" if a.quick else "") +
                 ("" if a.only == ALL else " --only " + a.only) + (" --tshare %s" % ts.tshare_str(a.tshare) if a.tshare != 1 else "") +
                 (" --mnode %g" % a.mnode if a.mnode != 1 else "") + (" --dts " + a.dts if a.dts else "") +
                 (" --sweep-seeds " + a.sweep_seeds if a.sweep_seeds else ""),
                 date=time.strftime("%Y-%m-%d %H:%M:%S"),
                 note="machine shared with other jobs; ratios measured within one run (interleaved)")
    todo = a.only.split(",")
    summary = []
    t0 = time.time()
    for part in ORDER:
        if part in todo:
            print("%s benchmark ..." % part, flush=True)
            summary += importlib.import_module("bench_" + part).bench(cfg, meta)
    print("\n%-70s %-22s %s" % ("quantity (median [min, max])", "measured", "target"))
    for q, m, t in summary:
        print("%-70s %-22s %s" % (q, m, t))
    print("\n(%.0f s; results in %s)" % (time.time() - t0, RESULTS))


if __name__ == "__main__":
    main()
