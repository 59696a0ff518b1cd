"""What the scene can skip (issue 6, part 3): the cost of each setting of
the triaxial compression (run (c), prepared demo sample, dt 1e-6, stable
dashpot) in one LAMMPS process (bench/skip/in.skip): chunks of
skip_chunk steps, each with one setting changed against the scene's own
("base": neigh_modify exclude type 2 2, fix nve on the nodes (rotation
frozen), no gravity, skin 0.2 mm, default bins, neighbor bin, the curve
averaged every step over 200 steps, thermo every 2000 steps, comm_modify
cutoff 2 mm, no guard), the 14 variants in turn, skip_rounds rounds, the
order reversed every other round.  Ratio = loop time of the chunk / loop
time of the base chunk of the same round; median [min, max] over the
rounds.  Variants that change the physics (gravity, rotating nodes) are
marked: their cost is measured, they are not options.  comm_modify cutoff
does not enter on one rank (no ghosts with boundary f f f)."""
import os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import triaxial_scene as ts  # noqa: E402
from benchlib import (BENCH, RESULTS, breakdown, figure, labelled, lammps, lmp_command, lmp_env,  # noqa: E402
                      parse_runs, read_vars, save, shown, spread, stats, write_json)

VARIANTS = [
    ("base", "the scene's settings", False),
    ("no_exclusion", "node-node pairs in the neighbour list (vanishing law kn = kt = 1e-30): the cost of not excluding them", False),
    ("exclude_molecule", "the same pairs excluded by molecule/intra instead of type 2 2", False),
    ("nodes_nve_sphere", "node rotation integrated (the paper freezes it: physics changes)", True),
    ("gravity", "fix gravity 9.81 on all (the paper has none: physics changes)", True),
    ("skin_0.1mm", "neighbour skin 0.1 mm (base 0.2 mm)", False),
    ("skin_0.4mm", "neighbour skin 0.4 mm", False),
    ("binsize_0.3mm", "neighbour bins 0.3 mm (default: half the cutoff, 0.6 mm)", False),
    ("binsize_1.2mm", "neighbour bins 1.2 mm", False),
    ("neighbor_multi", "neighbor multi, collections grains / nodes", False),
    ("curve_every_10", "the curve sampled every 10 steps (as in.run) instead of every step", False),
    ("no_curve", "no curve (fix ave/time) at all", False),
    ("thermo_100", "thermo output every 100 steps (base 2000)", False),
    ("guard", "examples/triaxial/in.guard's checks on (every 100 steps, guard_dt every step)", False),
]


def run(cfg, log=print):
    """the settings in one process (in.skip) on the prepared sample; ratios to the base"""
    prep = ts.prepared(cfg.get("scale", "demo"), cfg.get("sample_seed", 20051), log=log)
    lg = os.path.join(prep, "log.skip")
    cmd, _ = lammps(os.path.join(HERE, "in.skip"), lg, cwd=prep, variables=dict(
        ts.scene_vars(prep), nchunk=cfg["skip_chunk"], nround=cfg["skip_rounds"]))
    runs = labelled(parse_runs(lg))
    ks = sorted(runs["base"])
    res = {"steps_per_chunk": cfg["skip_chunk"], "rounds": cfg["skip_rounds"], "dt": 1e-6,
           "atoms": runs["base"][ks[0]]["atoms"], "definitions": __doc__,
           "command": shown("bench", cmd, BENCH + "/"), "variants": {}}
    for name, what, phys in VARIANTS:
        rs = [runs[name][k] for k in ks]
        bs = [runs["base"][k] for k in ks]
        res["variants"][name] = {
            "what": what, "changes_physics": phys,
            "loop_s": stats([r["loop"] for r in rs]),
            "ratio_to_base_wall": stats([r["loop"] / b["loop"] for r, b in zip(rs, bs)]),
            "ratio_to_base_cpu": stats([r["cpu_s"] / b["cpu_s"] for r, b in zip(rs, bs)]),
            "ratio_of_sums_wall": sum(r["loop"] for r in rs) / sum(b["loop"] for b in bs),
            "neigh_builds": [r.get("neigh_builds") for r in rs],
            "pairs_in_list_mean": sum(r.get("neighbors", 0) for r in rs) / len(rs),
            "breakdown_s": breakdown(rs)}
    b = res["variants"]["base"]["breakdown_s"]
    tot = res["variants"]["base"]["loop_s"]["median"]
    res["base_breakdown_percent"] = {k: 100 * b[k]["median"] / tot for k in b}
    return res


def plot(res, path):
    """each variant's loop time / the base's, median [min, max]"""
    names = [n for n in res["variants"] if n != "base"]
    fig, ax = figure(figsize=(7, 4.5))
    y = range(len(names))
    med, err = spread([res["variants"][n]["ratio_to_base_wall"] for n in names])
    cols = ["C3" if res["variants"][n]["changes_physics"] else "C0" for n in names]
    ax.barh(list(y), [m - 1 for m in med], left=1, xerr=err, color=cols, capsize=2)
    ax.axvline(1, color="k", lw=0.8)
    ax.set_yticks(list(y)); ax.set_yticklabels(names, fontsize=8)
    ax.set_xlabel("loop time / base, same round (median [min,max]); red: changes the physics")
    ax.set_title("triaxial compression, demo sample, %d chunks of %d steps per variant, interleaved"
                 % (res["rounds"], res["steps_per_chunk"]), fontsize=9)
    save(fig, path)


GROUPS = [("pair gran/fazekas/history", ("PairGranFazekasHistory",)),
          ("bond membrane", ("BondMembrane",)),
          ("fix membrane/pressure", ("FixMembranePressure", "FixMembraneFacets")),
          ("fix platen (+ granular sub-models)", ("FixPlaten", "Granular_NS", "GranSubMod")),
          ("input variables and string parsing (in.seal, the curve)",
           ("Variable::", "strcmp", "re_compile", "strtod", "matchpattern", "matchone", "utils::", "str", "Tokenizer")),
          ("integrators (nve, nve/sphere, move)", ("FixNVE", "FixMove", "FixStoreState")),
          ("neighbour lists", ("Neighbor", "NPair", "NBin", "NStencil")),
          ("fix ave/time, computes", ("FixAveTime", "Compute"))]


def profile(cfg, log=print):
    """perf record (cpu-clock samples of the process: independent of the
    machine's load) of one base compression of the demo sample; shares of
    the samples grouped by component"""
    import shutil, subprocess
    if not shutil.which("perf"):
        return None
    prep = ts.prepared(cfg.get("scale", "demo"), cfg.get("sample_seed", 20051), log=log)
    data = os.path.join(prep, "perf.data")
    smax = cfg["prof_steps"] * 1e-6 * 2e-2 / float(read_vars(os.path.join(prep, "prep.vars"))["H0"])
    sv = dict(ts.scene_vars(prep), strain_max=repr(smax), cname="curve.perf", label="perf")
    cmd = ["perf", "record", "-F", "499", "-o", data] + lmp_command(
        os.path.join(BENCH, "accuracy", "in.compress"), os.path.join(prep, "log.perf"), sv)
    p = subprocess.run(cmd, cwd=prep, capture_output=True, text=True, env=lmp_env())
    if p.returncode != 0:
        return {"error": p.stderr[-500:]}
    rep = subprocess.run(["perf", "report", "-i", data, "--stdio", "--sort", "symbol"], capture_output=True, text=True).stdout
    syms = []
    for line in rep.splitlines():
        w = line.split()
        if len(w) >= 3 and w[0].endswith("%") and w[1] in ("[.]", "[k]"):
            syms.append((float(w[0][:-1]), " ".join(w[2:]).split("  ")[0]))
    groups = {g: 0.0 for g, _ in GROUPS}
    groups["kernel"] = groups["other"] = 0.0
    for pct, name in syms:
        for g, keys in GROUPS:
            if any(k in name for k in keys):
                groups[g] += pct
                break
        else:
            groups["kernel" if name.startswith("[k]") or "raw_spin" in name or "syscall" in name else "other"] += pct
    return {"command": " ".join(cmd[:5] + ["..."] + cmd[5:]), "steps": cfg["prof_steps"], "groups_percent": groups,
            "top_symbols_percent": syms[:25]}


def bench(cfg, meta):
    """run and profile, write the JSON and the plot; returns the summary rows"""
    r = run(cfg)
    r["profile"] = profile(cfg)
    r.update(meta)
    write_json("skip%s.json" % cfg["sfx"], r)
    plot(r, os.path.join(RESULTS, "skip%s.png" % cfg["sfx"]))
    rows = [("skip: perf profile of the base scene: %s (%%)" % g, "%.1f" % x, "")
            for g, x in ((r["profile"] or {}).get("groups_percent") or {}).items()]
    rows.append(("skip: base breakdown Pair/Bond/Neigh/Modify %",
                 "/".join("%.0f" % r["base_breakdown_percent"][k] for k in ("Pair", "Bond", "Neigh", "Modify")), ""))
    for n, v in r["variants"].items():
        x = v["ratio_to_base_wall"]
        rows.append(("skip: %s (loop time / base; pairs, rebuilds in %d x %d steps)" % (n, r["rounds"], r["steps_per_chunk"]),
                     "%.3f [%.3f, %.3f]; %.0f, %d" % (x["median"], x["min"], x["max"], v["pairs_in_list_mean"],
                                                     sum(v["neigh_builds"])),
                     "changes physics" if v["changes_physics"] else ""))
    return rows
