"""The platens' and the hard cylinder's cost (issue 5): bench/platen/in.platen_cost
on grains cut from the periodic packing, one process, interleaved: W2 =
pair + nve/sphere + fix platen lo + hi + fix wall/gran zcylinder, W1 =
without the cylinder, W0 = no walls.  The headline is the Modify-section
difference (W2 - W0) / W2 loop time: without walls the pre-stressed packing
loosens and the pair gets cheaper, so the loop-time difference is biased
high.  Writes results/platen[_quick].json and .png."""
import os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import (BUILD, RESULTS, atoms, breakdown, carve, figure, fmt, labelled, lammps,  # noqa: E402
                      parse_runs, save, shown, spread, stats, write_json)

VARIANTS = {"W2": "pair + nve/sphere + 2 platens + cylinder", "W1": "pair + nve/sphere + 2 platens",
            "W0": "pair + nve/sphere"}


def run(cfg):
    """the three variants, cfg["pl_reps"] interleaved repetitions; the results dict"""
    data, ztop = carve(cfg["N"], cfg["R"], cfg["H"])
    log = os.path.join(BUILD, "log.platen.%s" % cfg["tag"])
    cmd, _ = lammps(os.path.join(HERE, "in.platen_cost"), log, variables={
        "grains": data, "ztop": ztop, "R": cfg["R"], "nsteps": cfg["pl_steps"], "nrep": cfg["pl_reps"]})
    runs = labelled(parse_runs(log))
    ks = sorted(runs["W0"])

    def pct(f):    # stats of f(W0, W1, W2) (percent) over the repetitions
        return stats([f(*(runs[v][k] for v in ("W0", "W1", "W2"))) for k in ks])

    def mod(r):
        return r["sections"]["Modify"]

    res = {"grains": atoms(data), "steps_per_run": cfg["pl_steps"], "repetitions": cfg["pl_reps"],
           "command": shown("bench/build", cmd), "variants": VARIANTS,
           "walls_percent_of_step": pct(lambda w0, w1, w2: 100 * (1 - w0["loop"] / w2["loop"])),
           "platens_percent_of_step": pct(lambda w0, w1, w2: 100 * (1 - w0["loop"] / w1["loop"])),
           "cylinder_percent_of_step": pct(lambda w0, w1, w2: 100 * (w2["loop"] - w1["loop"]) / w2["loop"]),
           "walls_modify_percent_of_step": pct(lambda w0, w1, w2: 100 * (mod(w2) - mod(w0)) / w2["loop"]),
           "modify_percent_of_step_with_walls": pct(lambda w0, w1, w2: 100 * mod(w2) / w2["loop"]),
           "modify_percent_of_step_without_walls": pct(lambda w0, w1, w2: 100 * mod(w0) / w0["loop"]),
           "loop_s": {v: stats([runs[v][k]["loop"] for k in ks]) for v in ("W0", "W1", "W2")},
           "breakdown_s": {v: breakdown([runs[v][k] for k in ks], ("Pair", "Neigh", "Comm", "Modify", "Other"))
                           for v in ("W0", "W1", "W2")},
           "target_percent": 5}
    # the loop-time difference is biased: without walls the released packing loosens and Pair gets cheaper
    res["target_met"] = res["walls_modify_percent_of_step"]["median"] <= 5
    return res


def plot(res, path):
    """the four shares, median [min, max], against the 5 % target"""
    fig, ax = figure(figsize=(5.5, 3.8))
    xs = ["platens", "cylinder", "both\n(loop-time diff.)", "both\n(Modify diff.)"]
    med, err = spread([res[k] for k in ("platens_percent_of_step", "cylinder_percent_of_step",
                                        "walls_percent_of_step", "walls_modify_percent_of_step")])
    ax.bar(xs, med, yerr=err, capsize=3)
    ax.axhline(5, color="k", ls="--", lw=0.8); ax.text(3.4, 5.2, "target 5%", ha="right", fontsize=8)
    ax.set_ylabel("% of a grain step")
    ax.set_title("platens + cylinder, %d grains, median [min,max] of %d" % (res["grains"], res["repetitions"]),
                 fontsize=9)
    save(fig, path)


def bench(cfg, meta):
    """run, write the JSON and the plot; returns the summary rows"""
    res = run(cfg)
    res.update(meta)
    write_json("platen%s.json" % cfg["sfx"], res)
    plot(res, os.path.join(RESULTS, "platen%s.png" % cfg["sfx"]))
    return [("platen: %s" % key, fmt(res[key], "%.1f"), tgt) for key, tgt in (
        ("walls_modify_percent_of_step", "<= 5"), ("walls_percent_of_step", "(biased)"),
        ("platens_percent_of_step", ""), ("cylinder_percent_of_step", ""))]
