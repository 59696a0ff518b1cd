"""Scaling and cost breakdown at the paper's scale (issue 6, part 4).

Scene: bench/membrane/in.membrane_cost variant B, the paper-size membrane
scene of the benchmarks (grains cut from the 27,000-grain periodic packing
into R = 10.5 mm, H = 46 mm: ~24,000 grains; 138 x 104 membrane nodes,
bond_style membrane, fix membrane/pressure 500 Pa, two fix platen, the
paper's law, dt 1e-6), a warm-up and then the timed steps, in three
configurations, interleaved: 1 MPI rank; 2 MPI ranks; 1 rank x 2 OpenMP
threads (-sf omp: pair gran/fazekas/history/omp, nve/sphere/omp).
Reported: loop wall time, speed-up against 1 rank, LAMMPS's timing
breakdown (Pair, Bond, Neigh, Comm, Modify, Other) and a projection of the
four paper-scale runs (a-d to 25 % strain) and the preparation.

Projection model (written down, not fitted beyond what is stated):
  time = steps x t_step(P)
  steps of a run = 0.25 H0 / (u dt), H0 = 46 mm, u = u0 (a, b) or 2 u0 (c, d)
  t_step(1) = the measured 1-rank step time of this scene (the triaxial
     compression has the same bodies; its fixes cost more: the measured
     demo-scale Modify share is applied as a factor, see 'modify_factor')
  here:      t_step(2) measured (2 ranks, or 1 x 2 threads, the faster)
  cluster:   Amdahl with the serial fraction s from the measured 2-rank
     speed-up S2 (s = 2/S2 - 1, clipped to [0.02, 1]): t(P) = t(1) (s + (1-s)/P),
     P up to N_atoms/2000 (LAMMPS's granular styles keep ~80 % parallel
     efficiency down to a few thousand atoms per rank; below that
     communication dominates); the 2-rank number on this shared 2-core
     machine is dominated by contention, so the cluster column is an
     upper bound of the run time only as good as that s.
  preparation: prep_steps (the demo's preparation steps x the height ratio
     4: the contraction and relaxations scale with the column's height)."""
import os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import BUILD, lammps, parse_runs, stats  # noqa: E402

CONFIGS = [("1 rank", dict(np=1, nthreads=1, extra=None)),
           ("2 ranks", dict(np=2, nthreads=1, extra=None)),
           ("1 rank x 2 threads", dict(np=1, nthreads=2, extra=["-sf", "omp", "-pk", "omp", "2"]))]
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


def run(cfg, data, hdata, mem, ztop, R, log=print):
    runs = {c: [] for c, _ in CONFIGS}
    cmds = {}
    for rep in range(cfg["sc_reps"]):
        for name, kw in (CONFIGS if rep % 2 == 0 else CONFIGS[::-1]):
            lg = os.path.join(BUILD, "log.scaling.%s.%d" % (name.replace(" ", "_"), rep))
            cmd, _ = lammps(os.path.join(os.path.dirname(HERE), "membrane", "in.membrane_cost"), lg, variables={
                "variant": "B", "grains": data, "hgrains": hdata, "mem": mem, "ztop": ztop, "R": R,
                "nwarm": cfg["sc_warm"], "nsteps": cfg["sc_steps"]}, **kw)
            cmds[name] = "cd bench/build && " + ("OMP_NUM_THREADS=2 " if kw["nthreads"] > 1 else "") + cmd
            r = [x for x in parse_runs(lg) if x["label"] == "B"][0]
            runs[name].append(r)
            log("  %-20s rep %d: loop %.2f s for %d steps (%.0f%% CPU)" % (name, rep, r["loop"], r["steps"], r.get("cpu_percent", 0)))
    one = runs["1 rank"]
    res = {"atoms": one[0]["atoms"], "steps": one[0]["steps"], "warmup": cfg["sc_warm"], "repetitions": cfg["sc_reps"],
           "definitions": __doc__, "commands": cmds, "configs": {}}
    for name, _ in CONFIGS:
        rs = runs[name]
        res["configs"][name] = {
            "loop_s": stats([r["loop"] for r in rs]),
            "ms_per_step": stats([1e3 * r["loop"] / r["steps"] for r in rs]),
            "speedup_vs_1rank": stats([o["loop"] / r["loop"] for o, r in zip(one, rs)]),
            "cpu_percent": [r.get("cpu_percent") for r in rs],
            "breakdown_s": {k: stats([r["sections"].get(k, 0.0) for r in rs]) for k in SECTIONS},
            "breakdown_percent": {k: 100 * stats([r["sections"].get(k, 0.0) for r in rs])["median"] /
                                  stats([r["loop"] for r in rs])["median"] for k in SECTIONS}}
    return res


def project(res, modify_factor, prep_steps, dts=(1e-6, 2e-6)):
    H0, u0 = 46e-3, 1e-2
    t1 = res["configs"]["1 rank"]["ms_per_step"]["median"] * 1e-3 * modify_factor
    best2 = min(res["configs"]["2 ranks"]["ms_per_step"]["median"], res["configs"]["1 rank x 2 threads"]["ms_per_step"]["median"]) * 1e-3 * modify_factor
    S2 = t1 / best2
    s = min(1.0, max(0.02, 2.0 / S2 - 1.0)) if S2 > 0 else 1.0
    N = res["atoms"]
    Pmax = max(2, int(N / 2000))
    rows = []
    for dt in dts:
        for run, u in (("a", u0), ("b", u0), ("c", 2 * u0), ("d", 2 * u0), ("prep", None)):
            steps = prep_steps * (1e-6 / dt) if run == "prep" else 0.25 * H0 / (u * dt)
            rows.append({"dt": dt, "run": run, "steps": steps,
                         "here_1rank_h": steps * t1 / 3600, "here_2cores_h": steps * best2 / 3600,
                         "cluster_P": Pmax, "cluster_h": steps * t1 * (s + (1 - s) / Pmax) / 3600,
                         "cluster_16_h": steps * t1 * (s + (1 - s) / 16) / 3600})
    tot = {}
    for dt in dts:
        sel = [r for r in rows if r["dt"] == dt]
        tot[str(dt)] = {k: sum(r[k] for r in sel) for k in ("here_1rank_h", "here_2cores_h", "cluster_h", "cluster_16_h")}
    return {"t_step_1rank_s": t1, "t_step_2cores_s": best2, "speedup_2cores": S2, "serial_fraction": s,
            "modify_factor": modify_factor, "prep_steps_at_1e-6": prep_steps, "cluster_ranks": Pmax,
            "rows": rows, "totals_h": tot}


def plot(res, path):
    from benchlib import plt
    p = plt()
    fig, axs = p.subplots(1, 2, figsize=(10, 4))
    names = list(res["configs"])
    bottom = [0.0] * len(names)
    ref = res["configs"]["1 rank"]["loop_s"]["median"]
    for k in SECTIONS:
        vals = [res["configs"][n]["breakdown_s"][k]["median"] / ref for n in names]
        axs[0].bar(names, vals, bottom=bottom, label=k)
        bottom = [b + v for b, v in zip(bottom, vals)]
    axs[0].set_ylabel("time / 1-rank loop time (median)")
    axs[0].set_title("%d atoms, %d steps: breakdown" % (res["atoms"], res["steps"]), fontsize=9)
    axs[0].legend(fontsize=7)
    pr = res.get("projection")
    if pr:
        for j, (dt, mk) in enumerate(((1e-6, "o"), (2e-6, "s"))):
            rows = [r for r in pr["rows"] if r["dt"] == dt]
            x = range(len(rows))
            axs[1].plot(x, [r["here_2cores_h"] for r in rows], mk + "-", label="here, 2 cores, dt %g" % dt)
            axs[1].plot(x, [r["cluster_h"] for r in rows], mk + "--", label="cluster %d ranks, dt %g" % (pr["cluster_ranks"], dt))
        axs[1].set_xticks(range(5)); axs[1].set_xticklabels(["a", "b", "c", "d", "prep"])
        axs[1].axhline(1, color="grey", lw=0.6, ls=":")
        axs[1].set_yscale("log"); axs[1].set_ylabel("projected hours")
        axs[1].set_title("projection (model in the JSON)", fontsize=9)
        axs[1].legend(fontsize=7)
    fig.tight_layout(); fig.savefig(path, dpi=110)
