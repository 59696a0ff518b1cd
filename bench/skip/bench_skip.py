"""What the scene can skip (issue 6, part 3): the cost of each setting of
the triaxial compression (bench/accuracy/in.compress, run (c), prepared demo
sample, dt 1e-6, tdamp stable), as the CPU time of the timed loop relative
to the scene's own settings ("base": neigh_modify exclude type 2 2, fix nve
on the nodes (rotation frozen), no gravity, skin 0.2 mm, default bins,
neighbor bin, the curve averaged every step over 200 steps, thermo every
2000 steps, comm_modify cutoff 2 mm), one variant changed at a time;
variants and repetitions interleaved (A B C ... C B A ...), median [min, max]
of the per-repetition ratios.  Variants that change the physics (gravity,
rotating nodes) are marked: their cost is measured, they are not options.
The comm_modify cutoff only matters with more than one rank (one rank has
no ghosts with boundary f f f): it is measured on 2 ranks."""
import os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import triaxial_scene as ts  # noqa: E402
from benchlib import stats  # noqa: E402

VARIANTS = [
    ("base", {}, "the scene's settings", False),
    ("no exclusion", {"exclude": "no"}, "node-node pairs in the neighbour list (vanishing law): the cost of not excluding them", False),
    ("exclude molecule/intra", {"exclude": "mol"}, "the same pairs excluded by molecule instead of type", False),
    ("nodes nve/sphere", {"nodeint": "nve/sphere"}, "node rotation integrated (the paper freezes it: physics changes)", True),
    ("gravity on", {"gravity": 9.81}, "fix gravity on all (the paper has none: physics changes)", True),
    ("skin 0.1 mm", {"skin": 0.1e-3}, "neighbour skin", False),
    ("skin 0.4 mm", {"skin": 0.4e-3}, "neighbour skin", False),
    ("binsize 0.3 mm", {"binsize": 0.3e-3}, "neighbour bins (default: half the cutoff, 0.6 mm)", False),
    ("binsize 1.2 mm", {"binsize": 1.2e-3}, "neighbour bins", False),
    ("neighbor multi", {"neigh": "multi"}, "neighbor multi, collections grains / nodes", False),
    ("curve every 10 steps", {"cevery": 10}, "the curve sampled every 10 steps (in.run) instead of every step", False),
    ("no curve", {"curve": "no"}, "no curve file", False),
    ("thermo every 100", {"thermo": 100}, "thermo output every 100 steps", False),
    ("guard (every 100)", {"guard": "yes"}, "examples/triaxial/in.guard included", False),
]
COMM = [("comm cutoff 2 mm (2 ranks)", {"ccut": 2e-3}), ("comm cutoff default (2 ranks)", {"ccut": 0})]


def run(cfg, log=print):
    prep = ts.prepared(cfg.get("scale", "demo"), cfg.get("sample_seed", 20051), log=log)
    smax = cfg["skip_steps"] * 1e-6 * 2 * 1e-2 / float(open(os.path.join(prep, "prep.vars")).read().split("H0 equal")[1].split()[0])
    reps = cfg["skip_reps"]
    runs = {v[0]: [] for v in VARIANTS + COMM}
    cmds = {}
    order = VARIANTS
    for rep in range(reps):
        seq = order if rep % 2 == 0 else order[::-1]
        for name, v, _, _ in seq:
            r = ts.compress(prep, "skip.%d" % len(runs[name]), reuse=False, dt=1e-6, strain_max=smax, nprint=200, **v)
            if not r["ok"] or not r["run"]:
                raise RuntimeError("skip variant %s failed: %s" % (name, r["error"]))
            runs[name].append(r["run"])
            cmds[name] = "cd bench && " + r["command"].replace(ts.ROOT + "/bench/", "")
        for name, v in (COMM if rep % 2 == 0 else COMM[::-1]):
            r = ts.compress(prep, "skipc.%d" % len(runs[name]), reuse=False, np=2, dt=1e-6,
                            strain_max=smax * cfg["skip_comm_steps"] / cfg["skip_steps"], nprint=200, **v)
            if not r["ok"] or not r["run"]:
                raise RuntimeError("skip variant %s failed: %s" % (name, r["error"]))
            runs[name].append(r["run"])
            cmds[name] = "cd bench && " + r["command"].replace(ts.ROOT + "/bench/", "")
        log("  repetition %d of %d done" % (rep + 1, reps))
    base = runs["base"]
    res = {"steps": base[0]["steps"], "atoms": base[0]["atoms"], "repetitions": reps, "dt": 1e-6,
           "definitions": __doc__, "variants": {}}
    for name, v, what, phys in VARIANTS:
        rs = runs[name]
        e = {"vars": v, "what": what, "changes_physics": phys, "command": cmds[name],
             "cpu_s": stats([r["cpu_s"] for r in rs]), "wall_s": stats([r["loop"] for r in rs]),
             "ratio_to_base_cpu": stats([r["cpu_s"] / b["cpu_s"] for r, b in zip(rs, base)]),
             "ratio_to_base_wall": stats([r["loop"] / b["loop"] for r, b in zip(rs, base)]),
             "neigh_builds": [r.get("neigh_builds") for r in rs],
             "breakdown_s": {k: stats([r["sections"].get(k, 0.0) for r in rs])
                             for k in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")}}
        res["variants"][name] = e
    c2, c0 = runs[COMM[0][0]], runs[COMM[1][0]]
    for (name, v), rs in zip(COMM, (c2, c0)):
        res["variants"][name] = {"vars": v, "what": "ghost cutoff, 2 MPI ranks", "changes_physics": False,
                                 "command": cmds[name], "wall_s": stats([r["loop"] for r in rs]),
                                 "cpu_s": stats([r["cpu_s"] for r in rs]),
                                 "ratio_to_comm_2mm_wall": stats([r["loop"] / b["loop"] for r, b in zip(rs, c2)]),
                                 "breakdown_s": {k: stats([r["sections"].get(k, 0.0) for r in rs])
                                                 for k in ("Pair", "Bond", "Neigh", "Comm", "Modify")}}
    b = res["variants"]["base"]["breakdown_s"]
    tot = res["variants"]["base"]["wall_s"]["median"]
    res["base_breakdown_percent"] = {k: 100 * b[k]["median"] / tot for k in b}
    return res


def plot(res, path):
    from benchlib import plt
    p = plt()
    names = [n for n in res["variants"] if "ratio_to_base_cpu" in res["variants"][n] and n != "base"]
    fig, ax = p.subplots(figsize=(7, 4.5))
    y = range(len(names))
    med = [res["variants"][n]["ratio_to_base_cpu"]["median"] for n in names]
    lo = [m - res["variants"][n]["ratio_to_base_cpu"]["min"] for m, n in zip(med, names)]
    hi = [res["variants"][n]["ratio_to_base_cpu"]["max"] - m for m, n in zip(med, names)]
    cols = ["C3" if res["variants"][n]["changes_physics"] else "C0" for n in names]
    ax.barh(list(y), [m - 1 for m in med], left=1, xerr=[lo, hi], color=cols, capsize=2)
    ax.axvline(1, color="k", lw=0.8)
    ax.set_yticks(list(y)); ax.set_yticklabels(names, fontsize=8)
    ax.set_xlabel("CPU time / base (median [min,max]); red: changes the physics")
    ax.set_title("triaxial compression, demo sample, %d steps x %d reps" % (res["steps"], res["repetitions"]), fontsize=9)
    fig.tight_layout(); fig.savefig(path, dpi=110)
