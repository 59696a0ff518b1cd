"""The membrane's cost (issue 4): bench/membrane/in.membrane_cost -var
variant A|A2|B on grains cut from the periodic packing, separate processes,
interleaved; A = grains + hard cylinder (fix wall/gran zcylinder) + two
platens, A2 = A with atom_style hybrid sphere bond, B = grains + membrane
+ platens.  With a prepared paper-scale sample (the full set): case
paper_relaxed, in.membrane_relaxed -var variant A|B from its prep.restart,
the issue's measure.  Writes results/membrane[_quick].json and .png."""
import os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import (BENCH, BUILD, RESULTS, ROOT, atoms, breakdown, carve, figure, fmt, hybrid,  # noqa: E402
                      lammps, membrane_data, parse_runs, repeat, save, shown, stacked, stats, write_json)

KEYS = ("Pair", "Bond", "Neigh", "Comm", "Modify", "Other", "Output")   # the plot's stacking order


def summarize(runs):
    """per variant (runs: variant -> the timed runs of its repetitions): loop
    time, neighbour rebuilds and LAMMPS's timing breakdown"""
    return {v: {"loop_s": stats([r["loop"] for r in rs]), "neigh_builds": [r.get("neigh_builds") for r in rs],
                "breakdown_s": breakdown(rs)} for v, rs in runs.items()}


def on_top_percent(runs, top, base):
    """100 (loop time of top / that of base - 1) per repetition"""
    return stats([100 * (t["loop"] / b["loop"] - 1) for t, b in zip(runs[top], runs[base])])


def synthetic(cfg):
    """the unrelaxed membrane around grains cut from the packing: A, A2, B"""
    data, ztop = carve(cfg["N"], cfg["R"], cfg["H"])
    ngr = atoms(data)
    hdata = hybrid(data)
    mem = membrane_data(cfg["R"] + 0.5e-3, ztop, ngr)

    def one(v, rep):
        log = os.path.join(BUILD, "log.membrane.%s.%s.%d" % (cfg["tag"], v, rep))
        cmd, _ = lammps(os.path.join(HERE, "in.membrane_cost"), log, variables={
            "variant": v, "grains": data, "hgrains": hdata, "mem": mem, "ztop": ztop,
            "R": cfg["R"], "nwarm": cfg["mem_warm"], "nsteps": cfg["mem_steps"]})
        return shown("bench/build", cmd), [r for r in parse_runs(log) if r["label"] == v][0]

    runs, cmds = repeat(["A", "A2", "B"], cfg["mem_reps"], one)
    res = {"grains": ngr, "membrane_nodes": atoms(mem), "membrane_data": os.path.basename(mem),
           "upper_platen_z": ztop, "steps_per_run": cfg["mem_steps"],
           "warmup_steps": cfg["mem_warm"], "repetitions": cfg["mem_reps"],
           "commands": cmds, "variants": {
               "A": "grains (atom_style sphere) + hard cylinder (fix wall/gran zcylinder, fazekas) + 2 platens",
               "A2": "as A with atom_style hybrid sphere bond",
               "B": "grains + membrane (bond membrane, fix membrane/pressure 500 Pa, nodes nve, grain-node contacts, node-node excluded) + 2 platens"}}
    res.update(summarize(runs))
    res["membrane_on_top_percent"] = on_top_percent(runs, "B", "A")
    res["membrane_on_top_of_A2_percent"] = on_top_percent(runs, "B", "A2")
    res["hybrid_style_percent"] = on_top_percent(runs, "A2", "A")
    return res


def paper_relaxed(cfg, prep):
    """the membrane at the paper's scale in its steady state: in.membrane_relaxed
    from a prepared paper-scale sample (PREP/prep.restart: 27,000 grains,
    14,904 nodes, the membrane relaxed by in.prepare), run (c)'s set-up, timed;
    A = the nodes deleted, the grains in fix platen's hard cylinder; B = the
    membrane as in.run has it.  Interleaved, the same steps; returns the
    results dict"""
    tri = os.path.join(ROOT, "examples", "triaxial")

    def one(v, rep):
        log = os.path.join(BUILD, "log.membrane_paper.%s.%d" % (v, rep))
        cmd, _ = lammps(os.path.join(BENCH, "membrane", "in.membrane_relaxed"), log, cwd=tri, variables={
            "variant": v, "prep": os.path.abspath(prep), "scale": "paper",
            "nwarm": cfg["memp_warm"], "nsteps": cfg["memp_steps"]})
        return shown("examples/triaxial", cmd, ROOT + "/"), parse_runs(log)[-1]

    runs, cmds = repeat(["A", "B"], cfg["mem_reps"], one)
    res = {"scene": "bench/membrane/in.membrane_relaxed from %s/prep.restart" % os.path.relpath(prep, ROOT),
           "atoms": {v: runs[v][0]["atoms"] for v in runs}, "steps_per_run": cfg["memp_steps"],
           "warmup_steps": cfg["memp_warm"], "repetitions": cfg["mem_reps"], "commands": cmds,
           "variants": {"A": "the membrane's nodes deleted, grains in fix platen/zcylinder Rc",
                        "B": "the membrane as in.run has it"}}
    res.update(summarize(runs))
    res["membrane_on_top_percent"] = on_top_percent(runs, "B", "A")
    res["B_minus_A_s"] = {k: res["B"]["breakdown_s"][k]["median"] - res["A"]["breakdown_s"][k]["median"]
                          for k in ("Pair", "Bond", "Neigh", "Modify")}
    return res


def plot(res, path):
    """stacked breakdown of each variant, the synthetic scene and (when
    measured) the paper's relaxed one"""
    panels = [("synthetic, unrelaxed: %d grains + %d nodes, %d steps" % (
        res["grains"], res["membrane_nodes"], res["steps_per_run"]), res, ["A", "A2", "B"])]
    if "paper_relaxed" in res:
        pr = res["paper_relaxed"]
        panels.append(("paper scale, relaxed (in.membrane_relaxed), %d steps" % pr["steps_per_run"], pr, ["A", "B"]))
    fig, axs = figure(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    for ax, (title, rr, vs) in zip(axs[0], panels):
        a = rr["A"]["loop_s"]["median"]
        top = stacked(ax, vs, {v: {k: rr[v]["breakdown_s"][k]["median"] / a for k in KEYS} for v in vs}, KEYS)
        ax.axhline(1.25, color="k", ls="--", lw=0.8)
        ax.text(len(vs) - 0.6, 1.27, "target A+25%", ha="right", fontsize=8)
        for i, v in enumerate(vs):
            nb = sorted(rr[v]["neigh_builds"])[res["repetitions"] // 2]
            ax.text(i, top[i] + 0.02, "%d rebuilds" % int(nb), ha="center", fontsize=8)
        ax.set_ylabel("time / loop time of A (median)")
        ax.set_title("%s\nB = A %+.0f%%" % (title, rr["membrane_on_top_percent"]["median"]), fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    save(fig, path)


def bench(cfg, meta):
    """the synthetic case and, with cfg["mem_paper_prep"] holding a prepared
    sample, paper_relaxed (which then decides target_met); writes the JSON and
    the plot, returns the summary rows"""
    res = synthetic(cfg)
    res["target_percent"] = 25
    res["target_met"] = res["membrane_on_top_percent"]["median"] <= 25
    pp = cfg.get("mem_paper_prep")
    if pp and all(os.path.isfile(os.path.join(pp, f)) for f in ("prep.restart", "prep.vars")):
        print("membrane benchmark: the paper's scale, relaxed, from %s ..." % pp, flush=True)
        res["paper_relaxed"] = paper_relaxed(cfg, pp)
        # the measure is at the paper's scale: the steady state decides
        res["target_met"] = res["paper_relaxed"]["membrane_on_top_percent"]["median"] <= 25
        res["target_from"] = "paper_relaxed (the synthetic scene above starts unrelaxed)"
    else:
        res["target_from"] = "the synthetic scene (no prepared paper-scale sample in %s)" % pp
    res.update(meta)
    write_json("membrane%s.json" % cfg["sfx"], res)
    plot(res, os.path.join(RESULTS, "membrane%s.png" % cfg["sfx"]))
    rows = [("membrane: B on top of A (%), synthetic, unrelaxed", fmt(res["membrane_on_top_percent"], "%.0f"),
             "" if "paper_relaxed" in res else "<= 25"),
            ("membrane: of which hybrid atom style A2/A (%)", fmt(res["hybrid_style_percent"], "%.0f"), ""),
            ("membrane: neighbour rebuilds A / A2 / B per %d steps" % res["steps_per_run"],
             " / ".join(str(sorted(res[v]["neigh_builds"])[len(res[v]["neigh_builds"]) // 2])
                        for v in ("A", "A2", "B")), "")]
    pr = res.get("paper_relaxed")
    if pr:
        rows += [("membrane, paper scale relaxed: B on top of A (%)", fmt(pr["membrane_on_top_percent"], "%.0f"), "<= 25"),
                 ("membrane, paper scale relaxed: B - A, s per %d steps" % pr["steps_per_run"],
                  ", ".join("%s %+.2f" % kv for kv in pr["B_minus_A_s"].items()), "")]
    return rows
