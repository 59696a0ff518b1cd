#!/usr/bin/python3
"""The triaxial scene's cost against its grains alone (issue 20), at the
paper's scale from the committed prepared sample:

    /usr/bin/python3 bench/scene/bench_scene.py [--np 2] [--reps 3] [--run a]
        [--dt 3e-6] [--tshare 3] [--segments 2] [--perf] [--pair] [--lmp LMP]

S = examples/triaxial/in.run itself (run a: the platen at u0 s with free
tilt; its curve, path file, guard, membrane, seals, fix balance), one
segment of 0.1 % of strain as warm-up and --segments more timed (in.run
-var dstrain 0.001); S_noguard = the same with -var guard no; S_omp = S on
one rank with --np OpenMP threads (-sf omp: the pair style's /omp variant
and LAMMPS's nve/sphere/omp, nve/omp; the rest serial); G =
bench/scene/in.scene_grains, the same grains, law, time step, skin and
balance with the membrane's nodes deleted and a hard cylinder instead, the
same number of warm-up and timed steps.  Separate processes, interleaved,
--reps repetitions.  Reported per variant: the loop time per step (median
[min, max]), LAMMPS's breakdown; scene_vs_grains_cylinder = S / G per step,
node_vs_grain_cost = ((S - G) / nodes) / (G / grains), both per repetition
(S and G of the same round), the guard's share (S - S_noguard) / S and
threads_vs_ranks = S_omp / S per step (> 1: the ranks are faster);
S_nve = S with -var nodeint nve (LAMMPS's fix nve for the nodes and rings),
membrane_nve_vs_fix_nve = S / S_nve per step (and of the Modify section);
largest_dt_passing is taken from the accuracy benchmark's files.
--perf: one more S run on 1 rank under `perf record` (when perf is there),
its symbols' shares of the samples ("where a node's time goes").
--full --new VARS (instead of all that; [--strain-max 0.25]): run (a) to
25 % with today's settings (tshare 3, dt 3e-6) and with VARS, one after the
other: bench/results/scene_run_a.json; the wall-time ratios of it and of the
earlier pairs kept as scene_run_a_<commit>.json (the previous pair is moved
there when a new one starts) (median, range) are
run_a_speedup_vs_tshare3_dt3e-6 in scene.json.
--pair (instead of all that; with --dt 1e-6 --np 1 for issue 20's measure):
G's grains with the pair style's default, with tshare 3, with tdamp body
and with LAMMPS's gran/hertz/history, interleaved: bench/results/scene_pair.json.  Writes
bench/results/scene.json (commit, CPU model, commands)."""
import gzip, json, os, re, shutil, subprocess, sys, time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import (BUILD, RESULTS, ROOT, arguments, fmt, lmp_command, lmp_env, parse_runs, read_vars,  # noqa: E402
                      repeat, shown, stamp, stats, write_json, figure, save, stacked)

TRI = os.path.join(ROOT, "examples", "triaxial")
PREP = os.path.join(TRI, "reference-paper")
GRAINS = os.path.join(ROOT, "bench", "scene", "in.scene_grains")
BASE = os.path.join(BUILD, "scene")
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Modify", "Other")


def prepared(folder):
    """a scratch folder with the paper-scale prep.restart (unzipped from
    examples/triaxial/reference-paper/state) and prep.vars"""
    os.makedirs(folder, exist_ok=True)
    restart = os.path.join(folder, "prep.restart")
    if not os.path.exists(restart):
        with gzip.open(os.path.join(PREP, "state", "prep.restart.gz")) as src, open(restart + ".tmp", "wb") as dst:
            shutil.copyfileobj(src, dst)
        os.replace(restart + ".tmp", restart)
    shutil.copy(os.path.join(PREP, "prep.vars"), folder)
    return folder


def steps_per_segment(h0, dt, run):
    """in.run's steps per 0.001 of strain of a sample of height h0: 0.001 H0 /
    (u dt), u = u0 s (a, b) or 2 u0 s (c, d), u0 = 1e-2 m/s, s = 1 at the
    paper's scale"""
    u = 1e-2 * (2 if run in "cd" else 1)
    return int(round(0.001 * h0 / (u * dt)))


def timed(runs):
    """the loop time, steps and breakdown summed over the runs after the
    first (the warm-up); None without a run after it"""
    rs = runs[1:]
    if not rs:
        return None
    return {"loop": sum(r["loop"] for r in rs), "steps": sum(r["steps"] for r in rs),
            "atoms": rs[-1]["atoms"], "sections": {k: sum(r["sections"].get(k, 0.0) for r in rs) for k in SECTIONS}}


def perf_profile(a, prep, lmp, nseg):
    """shares of the perf samples per symbol of one S run on 1 rank"""
    if not shutil.which("perf"):
        return {"skipped": "perf not found"}
    data = os.path.join(BASE, "perf.data")
    cmd, _ = launch("perf", "in.run", run_vars(a, os.path.join(BASE, "perf"), nseg), 1, lmp,
                    links=[os.path.join(prep, f) for f in ("prep.restart", "prep.vars")],
                    prefix=["perf", "record", "-F", "499", "-o", data])
    rep = subprocess.run(["perf", "report", "-i", data, "--no-children", "--sort", "symbol", "--stdio"],
                         capture_output=True, text=True).stdout
    shares = {}
    for line in rep.splitlines():
        w = line.split()
        if len(w) >= 3 and w[0].endswith("%") and w[1].startswith("["):
            pct = float(w[0][:-1])
            if pct >= 0.2:
                name = " ".join(x for x in w[2:] if x != "-")
                shares[name] = pct
    return {"command": cmd, "percent_of_samples": shares}


def accuracy_dt_files():
    """(tag, file name) of every accuracy_tshare{3,body}[_mnode<F>]_dts.json in
    RESULTS, tshare 3 first, then by node mass (true mass first): tags
    tshare3, tshare3_mnode1.5, ..., body, body_mnode2, ..."""
    found = []
    for name in os.listdir(RESULTS) if os.path.isdir(RESULTS) else ():
        m = re.fullmatch(r"accuracy_tshare(3|body)(?:_mnode([0-9.]+))?_dts\.json", name)
        if m:
            tag = ("tshare3" if m.group(1) == "3" else "body") + ("_mnode" + m.group(2) if m.group(2) else "")
            found.append(((m.group(1) != "3", float(m.group(2) or 1)), tag, name))
    return [(tag, name) for _, tag, name in sorted(found)]


def largest_dt_passing():
    """the accuracy benchmark's largest dt that passes its three criteria with
    every smaller dt of its sweep (dt_all_three: at that dt, whatever the
    smaller ones did; dt_majority_of_realisations: in most realisations of
    it and of every smaller dt, with --sweep-seeds) (bench/results/accuracy_tshare{3,body}*_dts.json,
    run_all.py --only accuracy --tshare 3|body --dts ... [--mnode F]), per setting;
    None where those files are not there"""
    out = {}
    for tag, name in accuracy_dt_files():
        with open(os.path.join(RESULTS, name)) as f:
            r = json.load(f)
        out[tag] = {"dt": r.get("largest_dt_all_smaller_pass_stable"),
                    "dt_all_three": r.get("largest_dt_both_stable"),
                    "dt_majority_of_realisations": r.get("largest_dt_majority_pass_stable"),
                    "source": "bench/results/" + name,
                    "sweep": [e["dt"] for e in r["sweep"]["stable"]]}
    return out or None


def launch(name, infile, var, np, lmp, omp=None, links=(), prefix=()):
    """one LAMMPS run of infile from examples/triaxial in a fresh folder
    BASE/name (in.run's -var out; with links to the files links): np ranks
    or, with omp, one rank with omp threads of -sf omp; its command after
    prefix (e.g. perf record).  Returns the command as the results record it
    and timed() of its log (exits when LAMMPS fails)"""
    out = os.path.join(BASE, name)
    shutil.rmtree(out, ignore_errors=True)    # in.run would continue from a restart left there
    os.makedirs(out)
    for f in links:
        os.symlink(f, os.path.join(out, os.path.basename(f)))
    log = os.path.join(out, "log")
    cmd = list(prefix) + lmp_command(infile, log, var, np=1 if omp else np, lmp=lmp,
                                     extra=["-sf", "omp", "-pk", "omp", str(omp)] if omp else None)
    r = subprocess.run(cmd, cwd=TRI, env=lmp_env(omp or 1), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit("bench_scene: %s failed (%d), see %s" % (name, r.returncode, log))
    return shown("examples/triaxial", " ".join(cmd), ROOT + "/", omp=omp), timed(parse_runs(log))


def run_vars(a, out, nseg, guard="yes"):
    """in.run's variables of variant S"""
    return {"scale": "paper", "out": out, "run": a.run, "dt": a.dt, "tshare": a.tshare,
            "strain_max": "%.3f" % (0.001 * (1 + a.segments)), "dstrain": 0.001, "guard": guard}


def pair_vs_hertz(a, prep, head):
    """--pair: the grains of in.scene_grains at --dt with the pair style's
    default (no keywords), with tshare 3 and with LAMMPS's gran/hertz/history,
    interleaved; the ratios of the Pair section and of the loop per step to
    gran/hertz/history's, per repetition (results/scene_pair.json)"""
    variants = {"default": {"tshare": 1}, "tshare3": {"tshare": 3}, "body": {"tshare": "body"},
                "hertz": {"tshare": 1, "hertz": "yes"}}
    nwarm, nsteps = 1000, 3000

    def one(v, rep):
        var = dict({"prep": prep, "scale": "paper", "run": a.run, "dt": a.dt, "nwarm": nwarm, "nsteps": nsteps},
                   **variants[v])
        return launch("pair.%s.%d" % (v, rep), GRAINS, var, a.np, a.lmp)

    runs, cmds = repeat(list(variants), a.reps, one)
    res = dict(head, settings={"dt": a.dt, "ranks": a.np, "run": a.run, "warmup_steps": nwarm, "steps_timed": nsteps,
                               "repetitions": a.reps, "grains": runs["hertz"][0]["atoms"],
                               "sample": "examples/triaxial/reference-paper/state/prep.restart.gz"},
               commands=cmds, variants={"default": "pair_style gran/fazekas/history tdamp stable, tshare 1 "
                                        "(the sample's; the default until 2026-12-25)",
                                        "tshare3": "pair_style gran/fazekas/history tshare 3",
                                        "body": "pair_style gran/fazekas/history tdamp body (the default since)",
                                        "hertz": "pair_style gran/hertz/history 6.67e7 NULL 4.7e7 NULL 0.5 1"})
    rivals = [v for v in variants if v != "hertz"]
    for v in rivals:
        res["%s_vs_hertz_pair" % v] = stats([r["sections"]["Pair"] / h["sections"]["Pair"]
                                             for r, h in zip(runs[v], runs["hertz"])])
        res["%s_vs_hertz_loop" % v] = stats([r["loop"] / h["loop"] for r, h in zip(runs[v], runs["hertz"])])
    res["pair_per_step_s"] = {v: stats([r["sections"]["Pair"] / r["steps"] for r in runs[v]]) for v in variants}
    path = write_json("scene_pair.json", res)
    for v in rivals:
        print("%-8s / gran/hertz/history: Pair %s, loop %s" % (
            v, fmt(res["%s_vs_hertz_pair" % v], "%.3f"), fmt(res["%s_vs_hertz_loop" % v], "%.3f")))
    print("wrote", path)


def new_vars(spec):
    """--new's in.run variables, "name=value,name=value" as a dict ({} for None)"""
    return dict(kv.split("=", 1) for kv in spec.split(",")) if spec else {}


def full_run_a(a, prep, head):
    """--full: in.run's run (a) at the paper's scale from the prepared sample
    to --strain-max with everything it writes (curve, path, dumps, restarts,
    guard), once with today's settings (tshare 3, dt 3e-6) and once with
    --new, one after the other on --np ranks; the wall time of each process
    and LAMMPS's loop time summed over its runs; run_a_speedup = today's wall
    time / the new one's (results/scene_run_a.json); each run's curve summarised
    (curve_summary) and kept (results/scene_run_a/, gzipped)"""
    keep_previous_pair()
    new = new_vars(a.new)
    settings = {"today": {"tshare": 3, "dt": 3e-6}, "new": new}
    res = dict(head, settings={"scale": "paper", "run": "a", "ranks": a.np, "strain_max": a.strain_max,
                               "sample": "examples/triaxial/reference-paper/state/prep.restart.gz",
                               "variants": settings}, commands={}, runs={})
    for v in ("today", "new"):
        var = {"scale": "paper", "out": os.path.join(BASE, "full_" + v), "run": "a", "strain_max": a.strain_max}
        var.update(settings[v])
        t0 = time.time()
        cmd, _ = launch("full_" + v, "in.run", var, a.np, a.lmp,
                        links=[os.path.join(prep, f) for f in ("prep.restart", "prep.vars")])
        wall = time.time() - t0
        runs = parse_runs(os.path.join(BASE, "full_" + v, "log"))
        res["commands"][v] = cmd
        res["runs"][v] = {"wall_s": wall, "loop_s": sum(r["loop"] for r in runs),
                          "steps": sum(r["steps"] for r in runs),
                          "sections_s": {k: sum(r["sections"].get(k, 0.0) for r in runs) for k in SECTIONS},
                          "curve": curve_summary(os.path.join(BASE, "full_" + v, "curve.run_a.dat"))}
        save_curve(v)
        print("%-6s %s: %.0f s wall, %d steps" % (v, settings[v], wall, res["runs"][v]["steps"]), flush=True)
    t, n = res["runs"]["today"], res["runs"]["new"]
    res["run_a_speedup_vs_tshare3_dt3e6"] = t["wall_s"] / n["wall_s"]
    res["run_a_loop_speedup"] = t["loop_s"] / n["loop_s"]
    res["per_step_ratio_new_vs_today"] = (n["loop_s"] / n["steps"]) / (t["loop_s"] / t["steps"])
    path = write_json("scene_run_a.json", res)
    print("run (a) to %s: today / new wall time %.3f (loop %.3f); wrote %s" % (
        a.strain_max, res["run_a_speedup_vs_tshare3_dt3e6"], res["run_a_loop_speedup"], path))
    # scene.json's key over every pair, this one included
    scene = os.path.join(RESULTS, "scene.json")
    if os.path.exists(scene):
        with open(scene) as f:
            sj = json.load(f)
        sj["run_a_speedup_vs_tshare3_dt3e6"] = run_a_speedup()
        write_json("scene.json", sj)


def keep_previous_pair():
    """the pair already in results/scene_run_a.json renamed to
    scene_run_a_<its commit, 7 digits>.json before a new pair is run (kept for
    run_a_speedup(); a pair of the same commit is replaced)"""
    path = os.path.join(RESULTS, "scene_run_a.json")
    if os.path.exists(path):
        with open(path) as f:
            commit = json.load(f).get("commit") or "unknown"
        os.replace(path, os.path.join(RESULTS, "scene_run_a_%s.json" % commit[:7]))


def curve_summary(path):
    """in.run's curve file: the peak of sigma/sigma0 and its strain, the mean
    of sigma/sigma0 past 10 % of strain, the last line's strain, ratio and
    volumetric strain"""
    rows = [[float(x) for x in line.split()] for line in open(path) if line.strip() and not line.startswith("#")]
    rows = [r for r in rows if len(r) == 18]
    peak = max(rows, key=lambda r: r[3])
    late = [r[3] for r in rows if r[1] > 0.1]
    return {"peak_ratio": peak[3], "peak_strain": peak[1], "mean_ratio_past_0.1": sum(late) / len(late) if late else None,
            "last_strain": rows[-1][1], "last_ratio": rows[-1][3], "last_eps_v": rows[-1][4], "lines": len(rows)}


def save_curve(v):
    """--full's curve file of variant v, gzipped under results/scene_run_a/"""
    folder = os.path.join(RESULTS, "scene_run_a")
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(BASE, "full_" + v, "curve.run_a.dat"), "rb") as src, \
            gzip.open(os.path.join(folder, "curve.run_a.%s.dat.gz" % v), "wb") as dst:
        shutil.copyfileobj(src, dst)


def run_a_speedup():
    """the wall-time ratios of --full's run (a) pairs (results/scene_run_a.json,
    the latest, and earlier pairs kept as results/scene_run_a_<commit>.json):
    their median and range, and each pair with its settings, commit and
    source; None where none was run"""
    names = sorted(n for n in os.listdir(RESULTS) if n.startswith("scene_run_a") and n.endswith(".json"))
    pairs = []
    for name in names:
        with open(os.path.join(RESULTS, name)) as f:
            r = json.load(f)
        pairs.append({"ratio": r["run_a_speedup_vs_tshare3_dt3e6"],
                      "wall_s": {v: r["runs"][v]["wall_s"] for v in r["runs"]},
                      "new": r["settings"]["variants"]["new"], "commit": r["commit"],
                      "source": "bench/results/" + name})
    if not pairs:
        return None
    return dict(stats([p["ratio"] for p in pairs]), pairs=pairs)


def plot(res, path):
    """per step of each variant: the sections stacked (medians), and the
    median with its range over the repetitions on top"""
    names = list(res["per_step_s"])
    parts = {v: {k: 1e3 * res["breakdown_per_step_s"][v][k]["median"] for k in SECTIONS} for v in names}
    fig, ax = figure(figsize=(7, 4))
    stacked(ax, names, parts, SECTIONS)
    med = [1e3 * res["per_step_s"][v]["median"] for v in names]
    lo = [m - 1e3 * res["per_step_s"][v]["min"] for v, m in zip(names, med)]
    hi = [1e3 * res["per_step_s"][v]["max"] - m for v, m in zip(names, med)]
    ax.errorbar(names, med, yerr=[lo, hi], fmt="k_", capsize=3, label="loop: median, range")
    ax.set_ylabel("ms per step (sections: medians)")
    st = res["settings"]
    ax.set_title("paper scale, run %s, %d ranks; S/G %.3f, node/grain %.3f%s" % (
        st["run"], st["ranks"], res["scene_vs_grains_cylinder"]["median"], res["node_vs_grain_cost"]["median"],
        ", S/S_new same strain %.3f" % res["new_vs_S_same_strain_speedup"]["median"]
        if "new_vs_S_same_strain_speedup" in res else ""), fontsize=9)
    ax.legend(fontsize=8)
    save(fig, path)


def main():
    ap = arguments(__doc__, lmp=True)
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--run", default="a", choices=["a", "c"])
    ap.add_argument("--dt", type=float, default=3e-6)
    ap.add_argument("--tshare", type=lambda x: x if x == "body" else int(x), default=3)
    ap.add_argument("--segments", type=int, default=2)
    ap.add_argument("--perf", action="store_true")
    ap.add_argument("--new", default=None,
                    help="one more in.run variant S_new with these variables instead (e.g. "
                    "tshare=body,dt=5e-6,mnode_scale=2): its time for the same strain window against S's")
    ap.add_argument("--full", action="store_true",
                    help="instead: run (a) to --strain-max with today's settings and with --new (full_run_a)")
    ap.add_argument("--strain-max", default="0.25")
    ap.add_argument("--pair", action="store_true",
                    help="instead: the pair style's cost against gran/hertz/history on the grains (pair_vs_hertz)")
    a = ap.parse_args()
    head = stamp()    # the machine's load before the runs
    prep = prepared(os.path.join(BASE, "prep"))
    if a.pair:
        return pair_vs_hertz(a, prep, head)
    if a.full:
        if not a.new:
            sys.exit("bench_scene: --full needs --new (the new settings)")
        return full_run_a(a, prep, head)
    pv = read_vars(os.path.join(prep, "prep.vars"))
    nseg = steps_per_segment(float(pv["H0"]), a.dt, a.run)

    def one(v, rep):
        name = "%s.%d" % (v, rep)
        if v == "G":
            return launch(name, GRAINS, {"prep": prep, "scale": "paper", "run": a.run, "dt": a.dt, "tshare": a.tshare,
                                         "nwarm": nseg, "nsteps": nseg * a.segments}, a.np, a.lmp)
        var = run_vars(a, os.path.join(BASE, name), nseg, "no" if v == "S_noguard" else "yes")
        if v == "S_new":
            var.update(new)
        if v == "S_nve":
            var["nodeint"] = "nve"
        return launch(name, "in.run", var,
                      a.np, a.lmp, omp=a.np if v == "S_omp" else None,
                      links=[os.path.join(prep, f) for f in ("prep.restart", "prep.vars")])

    new = new_vars(a.new)
    variants = ["S", "G", "S_noguard", "S_omp", "S_nve"] + (["S_new"] if new else [])
    runs, cmds = repeat(variants, a.reps, one)
    per_step = {v: [r["loop"] / r["steps"] for r in runs[v]] for v in variants}
    grains = runs["G"][0]["atoms"]
    nodes = runs["S"][0]["atoms"] - grains
    ratio = [s / g for s, g in zip(per_step["S"], per_step["G"])]
    node = [((s - g) / nodes) / (g / grains) for s, g in zip(per_step["S"], per_step["G"])]
    guard = [1 - n / s for s, n in zip(per_step["S"], per_step["S_noguard"])]
    threads = [t / s for s, t in zip(per_step["S"], per_step["S_omp"])]
    nodeint = [s / n for s, n in zip(per_step["S"], per_step["S_nve"])]
    nodeint_modify = [s["sections"]["Modify"] / n["sections"]["Modify"] for s, n in zip(runs["S"], runs["S_nve"])]
    res = dict(
        head, settings={"scale": "paper", "run": a.run, "dt": a.dt, "tshare": a.tshare, "ranks": a.np,
                  "threads_per_rank": 1, "steps_timed": runs["S"][0]["steps"], "warmup_steps": nseg,
                  "repetitions": a.reps, "sample": "examples/triaxial/reference-paper/state/prep.restart.gz",
                  "grains": grains, "nodes": nodes, "H0": pv.get("H0")},
        commands=cmds,
        variants={"S": "examples/triaxial/in.run (run %s), everything it does" % a.run,
                  "S_noguard": "in.run -var guard no",
                  "S_omp": "in.run on 1 rank x %d OpenMP threads (-sf omp)" % a.np,
                  "S_nve": "in.run -var nodeint nve: the nodes and rings integrated by LAMMPS's fix nve "
                           "instead of fix membrane/nve",
                  "G": "bench/scene/in.scene_grains: the grains alone in a hard cylinder, same law, dt, skin, balance"},
        per_step_s={v: stats(per_step[v]) for v in variants},
        breakdown_per_step_s={v: {k: stats([r["sections"][k] / r["steps"] for r in runs[v]]) for k in SECTIONS}
                              for v in variants},
        scene_vs_grains_cylinder=stats(ratio), node_vs_grain_cost=stats(node), guard_share_of_scene=stats(guard),
        threads_vs_ranks=stats(threads),
        membrane_nve_vs_fix_nve=stats(nodeint), membrane_nve_vs_fix_nve_modify=stats(nodeint_modify),
        largest_dt_passing=largest_dt_passing(),
        run_a_speedup_vs_tshare3_dt3e6=run_a_speedup(),
        targets={"scene_vs_grains_cylinder": "<= 1.3", "node_vs_grain_cost": "<= 0.5"})
    if new:
        # the same strain window (in.run's segments) with fewer, larger steps
        res["variants"]["S_new"] = "in.run with " + " ".join("-var %s %s" % kv for kv in new.items())
        res["settings"]["new"] = new
        res["new_vs_S_same_strain_speedup"] = stats([s["loop"] / n["loop"] for s, n in zip(runs["S"], runs["S_new"])])
        res["new_steps_timed"] = runs["S_new"][0]["steps"]
    if a.perf:
        res["perf_1rank_S"] = perf_profile(a, prep, a.lmp, nseg)
    path = write_json("scene.json", res)
    plot(res, os.path.join(RESULTS, "scene.png"))
    for v in variants:
        print("%-10s %s ms per step" % (v, fmt({k: 1e3 * x for k, x in res["per_step_s"][v].items()
                                                   if k in ("median", "min", "max")}, "%.3f")))
    print("scene / grains in a cylinder: %s; a node / a grain: %s; guard %.1f %%" % (
        fmt(res["scene_vs_grains_cylinder"], "%.3f"), fmt(res["node_vs_grain_cost"], "%.3f"),
        100 * res["guard_share_of_scene"]["median"]))
    print("1 rank x %d threads / %d ranks: %s" % (a.np, a.np, fmt(res["threads_vs_ranks"], "%.3f")))
    print("fix membrane/nve / fix nve for the nodes: loop %s, Modify %s" % (
        fmt(res["membrane_nve_vs_fix_nve"], "%.3f"), fmt(res["membrane_nve_vs_fix_nve_modify"], "%.3f")))
    if new:
        print("S / S_new for the same strain (%d against %d steps): %s" % (
            runs["S"][0]["steps"], res["new_steps_timed"], fmt(res["new_vs_S_same_strain_speedup"], "%.3f")))
    print("wrote", path)


if __name__ == "__main__":
    main()
