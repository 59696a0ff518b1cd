"""Scaling and cost breakdown at the paper's scale (issue 6, part 4).

Scenes: (1) when a prepared paper-scale sample is there (run_all.py
--paper-prep, default examples/triaxial/out-paper: prep.restart and
prep.vars from `run.sh paper` or `background.sh paper`), the real one:
examples/triaxial/in.run, run (a), from that sample, at dt sc_dt, one
segment of sc_steps steps of warm-up and one timed; the projection is made
from it.  (2) Always: bench/membrane/in.membrane_cost variant B, the paper-size membrane
scene of the benchmarks (grains cut from the 27,000-grain periodic packing
into R = 10.5 mm, H = 46 mm: ~24,000 grains; 138 x 104 membrane nodes,
bond_style membrane, fix membrane/pressure 500 Pa, two fix platen, the
paper's law, dt 1e-6), a warm-up and then the timed steps, in three
configurations, interleaved: 1 MPI rank; 2 MPI ranks; 1 rank x 2 OpenMP
threads (-sf omp: pair gran/fazekas/history/omp, nve/sphere/omp).
Reported: loop wall time, speed-up against 1 rank, LAMMPS's timing
breakdown (Pair, Bond, Neigh, Comm, Modify, Other) and a projection of the
four paper-scale runs (a-d to 25 % strain) and the preparation.

Projection model (written down; the efficiencies are assumptions):
  time = steps x t_step
  steps of a run = 0.25 H0 / (u dt), H0 = the prepared sample's (in.run
     scene) or 46 mm, u = u0 (a, b) or 2 u0 (c, d);
     preparation: the prepared sample's recorded steps (prep.vars
     prepsteps) or the demo's 98,000 steps x 4 (the height ratio:
     contraction and relaxations scale with the column's height), x 1e-6/dt
  t_step = one core's time per step of the scene at 1 rank: the smallest
     loop time x %CPU / steps of the repetitions (the CPU time the run got
     on the shared machine), x modify_factor (1.0)
  here, 2 cores: the measured median 2-rank loop time / steps; the model
     t_step / (2 e2), e2 = the measured 2-rank speed-up / 2, is kept as
     here_2cores_model_h (e2 = 0.9 assumed and used when the measured
     speed-up is below 1, i.e. the machine was busy)
  cluster: t_step / (P ecl), P = atoms / 2000 ranks, ecl = 0.8 assumed
  The measured 2-rank and 1 x 2-thread speed-ups are reported.  Open MPI
  binds each mpirun's ranks to cores 0 (and 1); benchlib turns that off
  (jobs started side by side shared core 0)."""
import os, shutil, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import (BENCH, BUILD, RESULTS, ROOT, SECTIONS, atoms, breakdown, carve, figure, fmt,  # noqa: E402
                      hybrid, lammps, membrane_data, parse_runs, read_vars, repeat, save, shown, stacked,
                      stats, write_json)

CONFIGS = {"1 rank": dict(np=1, nthreads=1, extra=None),
           "2 ranks": dict(np=2, nthreads=1, extra=None),
           "1 rank x 2 threads": dict(np=1, nthreads=2, extra=["-sf", "omp", "-pk", "omp", "2"])}
SYNTHETIC = (27000, 10.5e-3, 46e-3)    # the synthetic scene's packing, R, H: the paper's size


def run(cfg, data, hdata, mem, ztop, R, log=print):
    """the synthetic scene (in.membrane_cost variant B) in every configuration"""
    def one(name, kw, rep):
        lg = os.path.join(BUILD, "log.scaling.%s.%d" % (name.replace(" ", "_"), rep))
        cmd, _ = lammps(os.path.join(BENCH, "membrane", "in.membrane_cost"), lg, variables={
            "variant": "B", "grains": data, "hgrains": hdata, "mem": mem, "ztop": ztop, "R": R,
            "nwarm": cfg["sc_warm"], "nsteps": cfg["sc_steps"]}, **kw)
        return (shown("bench/build", cmd, omp=2 if kw["nthreads"] > 1 else None),
                [x for x in parse_runs(lg) if x["label"] == "B"][0])

    runs, cmds = interleave(cfg, one, log)
    res = summarize(runs, cfg)
    res.update({"warmup": cfg["sc_warm"], "commands": cmds})
    return res


def interleave(cfg, one, log):
    """sc_reps interleaved repetitions of every configuration; one(name, kw,
    rep) -> (command, parsed run), each logged"""
    def logged(name, rep):
        cmd, r = one(name, CONFIGS[name], rep)
        log("  %-20s rep %d: loop %.2f s for %d steps (%.0f%% CPU)" % (name, rep, r["loop"], r["steps"],
                                                                         r.get("cpu_percent", 0)))
        return cmd, r
    return repeat(list(CONFIGS), cfg["sc_reps"], logged)


def summarize(runs, cfg):
    """per configuration: loop time, ms per step, speed-up against 1 rank
    (repetition by repetition), %CPU, LAMMPS's breakdown"""
    one = runs["1 rank"]
    res = {"atoms": one[0]["atoms"], "steps": one[0]["steps"], "repetitions": cfg["sc_reps"],
           "definitions": __doc__, "configs": {}}
    for name in CONFIGS:
        rs = runs[name]
        loop, bd = stats([r["loop"] for r in rs]), breakdown(rs)
        res["configs"][name] = {
            "loop_s": loop,
            "ms_per_step": stats([1e3 * r["loop"] / r["steps"] for r in rs]),
            "speedup_vs_1rank": stats([o["loop"] / r["loop"] for o, r in zip(one, rs)]),
            "cpu_percent": [r.get("cpu_percent") for r in rs],
            "breakdown_s": bd,
            "breakdown_percent": {k: 100 * bd[k]["median"] / loop["median"] for k in SECTIONS}}
    return res


def run_scene(cfg, prepared, log=print):
    """the real scene: examples/triaxial/in.run (run a, guard, seal, curve,
    fix balance) from a prepared paper-scale sample (PREPARED/prep.restart,
    PREPARED/prep.vars), at dt sc_dt, in segments of sc_steps steps: one
    segment of warm-up, one timed; the same configurations, interleaved"""
    tri = os.path.join(ROOT, "examples", "triaxial")
    pv = {k: float(v) for k, v in read_vars(os.path.join(prepared, "prep.vars")).items()}
    dt, u0 = cfg["sc_dt"], 1e-2
    dstrain = cfg["sc_steps"] * u0 * dt / pv["H0"]
    def one(name, kw, rep):
        out = os.path.join(BUILD, "scaling-scene.%s.%d" % (name.replace(" ", "_"), rep))
        if os.path.isdir(out):
            shutil.rmtree(out)
        os.makedirs(out)
        shutil.copy(os.path.join(prepared, "prep.vars"), out)
        os.symlink(os.path.abspath(os.path.join(prepared, "prep.restart")), os.path.join(out, "prep.restart"))
        lg = os.path.join(out, "log.run_a")
        cmd, _ = lammps(os.path.join(tri, "in.run"), lg, cwd=tri, variables={
            "scale": "paper", "run": "a", "out": out, "dt": dt, "dstrain": "%.10g" % dstrain,
            "strain_max": "%.10g" % (2 * dstrain), "dump_every": 1000}, **kw)
        r = parse_runs(lg)[-1]
        shutil.rmtree(out)
        return shown("examples/triaxial", cmd, ROOT + "/", omp=2 if kw["nthreads"] > 1 else None), r

    runs, cmds = interleave(cfg, one, log)
    res = summarize(runs, cfg)
    res.update({"scene": "examples/triaxial/in.run, run a, from %s/prep.restart" % os.path.relpath(prepared, ROOT),
                "dt": dt, "commands": cmds, "prep_steps_at_1e-6": pv.get("prepsteps"), "H0_m": pv["H0"]})
    return res


def project(res, modify_factor, prep_steps, dts=(1e-6, 2e-6, 3e-6), e2=0.9, ecl=0.8, atoms_per_rank=2000,
            H0=46e-3):
    """projection of the four paper-scale runs and the preparation (model in
    the module's docstring); returns the table.  The 2-core efficiency is the
    measured 2-rank speed-up / 2 when that is above 1 (a machine that let the
    runs have both cores), else the assumed e2.  here_2cores_h: the measured
    2-rank time per step (median) when it was measured, else the model
    (here_2cores_model_h = 1-core time / (2 e2))."""
    u0 = 1e-2
    one = res["configs"]["1 rank"]
    cpu = [l * c / 100.0 for l, c in zip(one["loop_s"]["values"], one["cpu_percent"])]
    t1 = min(cpu) / res["steps"] * modify_factor          # s of one core per step
    N = res["atoms"]
    P = max(2, int(N / atoms_per_rank))
    S2 = {n: res["configs"][n]["speedup_vs_1rank"]["median"] for n in ("2 ranks", "1 rank x 2 threads")}
    measured = S2["2 ranks"] > 1.0
    if measured:
        e2 = S2["2 ranks"] / 2
    t2 = res["configs"]["2 ranks"]["ms_per_step"]["median"] * 1e-3 if measured else t1 / (2 * e2)
    rows = []
    for dt in dts:
        for run, u in (("a", u0), ("b", u0), ("c", 2 * u0), ("d", 2 * u0), ("prep", None)):
            steps = prep_steps * (1e-6 / dt) if run == "prep" else 0.25 * H0 / (u * dt)
            rows.append({"dt": dt, "run": run, "steps": steps,
                         "here_1core_h": steps * t1 / 3600, "here_2cores_h": steps * t2 / 3600,
                         "here_2cores_model_h": steps * t1 / (2 * e2) / 3600,
                         "cluster_P": P, "cluster_h": steps * t1 / (P * ecl) / 3600})
    tot = {}
    for dt in dts:
        sel = [r for r in rows if r["dt"] == dt]
        tot[str(dt)] = {k: sum(r[k] for r in sel) for k in ("here_1core_h", "here_2cores_h", "here_2cores_model_h",
                                                              "cluster_h")}
    return {"t_step_1core_s": t1, "t_step_1core_from": "min over repetitions of loop time x %CPU / steps (1 rank)",
            "t_step_2cores_s": t2, "t_step_2cores_from": "median 2-rank loop time / steps (measured)" if measured
            else "model: t_step_1core / (2 x efficiency)", "H0_m": H0,
            "measured_speedup_2cores": S2,
            "efficiency_2cores": e2, "efficiency_2cores_from": "measured (2-rank speed-up / 2)" if measured
            else "assumed (the measured 2-rank speed-up was below 1: the machine was busy)",
            "efficiency_cluster_assumed": ecl, "cluster_ranks": P,
            "atoms_per_rank": atoms_per_rank, "modify_factor": modify_factor,
            "prep_steps_at_1e-6": prep_steps, "rows": rows, "totals_h": tot}


def plot(res, path):
    """the breakdown of each configuration (the real scene's when measured) and the projection"""
    fig, axs = figure(1, 2, figsize=(10, 4))
    src = res.get("scene") or res    # the real scene's breakdown when it was measured
    names = list(src["configs"])
    ref = src["configs"]["1 rank"]["loop_s"]["median"]
    stacked(axs[0], names, {n: {k: src["configs"][n]["breakdown_s"][k]["median"] / ref for k in SECTIONS}
                            for n in names}, SECTIONS)
    axs[0].set_ylabel("time / 1-rank loop time (median)")
    axs[0].set_title("%s, %d atoms, %d steps: breakdown" % ("in.run" if src is not res else "synthetic scene",
                                                              src["atoms"], src["steps"]), fontsize=9)
    axs[0].legend(fontsize=7)
    pr = res.get("projection")
    if pr:
        for j, (dt, mk) in enumerate(((1e-6, "o"), (2e-6, "s"), (3e-6, "^"))):
            rows = [r for r in pr["rows"] if r["dt"] == dt]
            x = range(len(rows))
            axs[1].plot(x, [r["here_1core_h"] for r in rows], mk + ":", label="here, 1 core, dt %g" % dt)
            axs[1].plot(x, [r["here_2cores_h"] for r in rows], mk + "-", label="here, 2 cores (e=%.2f), dt %g" % (pr["efficiency_2cores"], dt))
            axs[1].plot(x, [r["cluster_h"] for r in rows], mk + "--", label="cluster %d ranks (e=%.1f), dt %g" % (pr["cluster_ranks"], pr["efficiency_cluster_assumed"], dt))
        axs[1].set_xticks(range(5)); axs[1].set_xticklabels(["a", "b", "c", "d", "prep"])
        axs[1].axhline(1, color="grey", lw=0.6, ls=":")
        axs[1].set_yscale("log"); axs[1].set_ylabel("projected hours")
        axs[1].set_title("projection (model in the JSON)", fontsize=9)
        axs[1].legend(fontsize=7)
    save(fig, path)


def bench(cfg, meta):
    """the synthetic scene, the real one when cfg["paper_prep"] holds a prepared
    sample (the projection then comes from it); writes the JSON and the plot,
    returns the summary rows"""
    N, R, H = SYNTHETIC
    data, ztop = carve(N, R, H)
    mem = membrane_data(R + 0.5e-3, ztop, atoms(data))
    r = run(cfg, data, hybrid(data), mem, ztop, R)
    prep_steps = 4 * 98000
    r["projection"] = project(r, 1.0, prep_steps)
    pp = cfg["paper_prep"]
    if all(os.path.isfile(os.path.join(pp, f)) for f in ("prep.restart", "prep.vars")):
        print("scaling benchmark: the real scene, in.run from %s ..." % pp, flush=True)
        sc = run_scene(cfg, pp)
        sc["projection"] = project(sc, 1.0, sc["prep_steps_at_1e-6"] or prep_steps, H0=sc["H0_m"])
        r["scene"] = sc
        r["projection_synthetic"] = r["projection"]
        r["projection"] = sc["projection"]
        r["projection_from"] = "scene: " + sc["scene"]
    else:
        r["projection_from"] = "the synthetic scene (no prepared paper-scale sample in %s)" % pp
    r.update(meta)
    write_json("scaling%s.json" % cfg["sfx"], r)
    plot(r, os.path.join(RESULTS, "scaling%s.png" % cfg["sfx"]))
    rows = []
    for lab, rr in (("synthetic", r), ("in.run", r.get("scene"))):
        for n, v in (rr or {}).get("configs", {}).items():
            rows += [("scaling (%s): %s speed-up vs 1 rank (%d atoms)" % (lab, n, rr["atoms"]),
                      fmt(v["speedup_vs_1rank"]), ""),
                     ("scaling (%s): %s ms/step, Pair/Bond/Neigh/Comm/Modify %%" % (lab, n),
                      "%.1f; " % v["ms_per_step"]["median"] +
                      "/".join("%.0f" % v["breakdown_percent"][k] for k in ("Pair", "Bond", "Neigh", "Comm", "Modify")), "")]
    rows.append(("scaling: projection from", r["projection_from"], ""))
    for dt, t in r["projection"]["totals_h"].items():
        rows.append(("scaling: projected a-d + preparation, dt %s (h): here 2 cores / cluster %d ranks"
                     % (dt, r["projection"]["cluster_ranks"]),
                     "%.1f / %.1f" % (t["here_2cores_h"], t["cluster_h"]), "<= 3 h here"))
    return rows
