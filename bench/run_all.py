#!/usr/bin/python3
"""MEMBRANE benchmarks: one command for issues 3 (contact law), 4 (membrane)
and 5 (platens + cylinder).  Usage (from anywhere):

    /usr/bin/python3 bench/run_all.py [--quick] [--fresh] [--jobs N]
        [--only contact,membrane,platen,accuracy,stability,skip,scaling]

--quick: 1/8 of the grains (3,375; half the cylinder's radius and height,
a 72x54-node membrane) and fewer steps: a few minutes.  The full set uses
27,000 grains and the paper's 138x108-node membrane.
--jobs N: the accuracy part runs N of its compressions at a time (one core
each); every compression is stored in bench/build/ as it ends, so a run
that is stopped goes on where it was when started again.
Packings are made once with LAMMPS itself (bench/packing/) and kept in
bench/build/ (git-ignored); results go to bench/results/*.json and *.png."""
import argparse, os, subprocess, sys, time
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import (BENCH, BUILD, LMP, RESULTS, ROOT, commit, interleaved, lammps, machine,
                      parse_runs, stats, write_json)
sys.path.insert(0, os.path.join(BENCH, "contact"))
import bench_contact
for _d in ("accuracy", "stability", "skip", "scaling"):
    sys.path.insert(0, os.path.join(BENCH, _d))

PY = "/usr/bin/python3"


def packing(geom, N, R=None, H=None):
    """dense packing data file (made once); returns (path, ztop)"""
    os.makedirs(BUILD, exist_ok=True)
    name = os.path.join(BUILD, "data.%s.%d" % (geom, N))
    if not os.path.exists(name):
        seed = os.path.join(BUILD, "seed.%s.%d" % (geom, N))
        if not os.path.exists(seed):
            args = [PY, os.path.join(BENCH, "packing", "seed_positions.py"), geom, str(N), seed]
            if geom == "cyl":
                args += [repr(R), repr(H)]
            subprocess.check_call(args)
        v = {"geom": geom, "seed": seed, "out": name}
        if geom == "cyl":
            v.update(R=R, H=H)
        print("  making packing %s (LAMMPS, 2 ranks) ..." % name, flush=True)
        lammps(os.path.join(BENCH, "packing", "in.pack"), name + ".log", np=2, variables=v)
    ztop = float(open(name + ".ztop").read().split()[0])
    return name, ztop


def carve(N, R, H):
    """grains in a cylinder of radius R (inner side of the membrane) and
    height H, cut from the dense periodic packing of N grains (data.box.N,
    tiled in z): every grain with its surface inside the cylinder.
    Returns (path, ztop = H)"""
    import numpy as np
    box, _ = packing("box", N)
    out = os.path.join(BUILD, "data.cylcut.%d.R%g.H%g" % (N, R, H))
    if not os.path.exists(out):
        txt = open(box).read()
        L = float([l for l in txt.splitlines() if l.endswith("xlo xhi")][0].split()[1])
        body = txt.split("Atoms # sphere")[1].split("Velocities")[0].strip().splitlines()
        a = np.array([[float(x) for x in l.split()[:7]] for l in body])
        d, x, y, z = a[:, 2], a[:, 4] - L / 2, a[:, 5] - L / 2, np.mod(a[:, 6], L)
        sel = []
        for k in range(int(np.ceil(H / L)) + 1):
            zk = z + k * L
            m = (np.hypot(x, y) + d / 2 <= R) & (zk - d / 2 >= 0) & (zk + d / 2 <= H)
            sel += [(dd, xx, yy, zz) for dd, xx, yy, zz in zip(d[m], x[m], y[m], zk[m])]
        with open(out, "w") as f:
            f.write("grains cut from %s: cylinder R=%g H=%g (bench/run_all.py)\n\n%d atoms\n1 atom types\n\n"
                    % (os.path.basename(box), R, H, len(sel)))
            f.write("%g %g xlo xhi\n%g %g ylo yhi\n%g %g zlo zhi\n\nAtoms # sphere\n\n"
                    % (-R - 1e-3, R + 1e-3, -R - 1e-3, R + 1e-3, -1e-3, H + 1e-3))
            for i, (dd, xx, yy, zz) in enumerate(sel):
                f.write("%d 1 %.10g 7500 %.10g %.10g %.10g\n" % (i + 1, dd, xx, yy, zz))
    return out, H


def hybrid(data):
    """the same grains as atom_style hybrid sphere bond (molecule 0)"""
    out = data + ".hybrid"
    if os.path.exists(out):
        return out
    sec, lines = None, []
    for line in open(data):
        s = line.strip()
        if s and s[0].isalpha() and not s[0].isdigit():
            sec = s.split()[0]
            if sec == "Atoms":
                line = "Atoms # hybrid\n"
            elif sec == "Pair":
                sec = "skip"; continue
        elif sec == "Atoms" and s:
            w = s.split()   # id type diameter density x y z [ix iy iz]
            line = " ".join([w[0], w[1], w[4], w[5], w[6], w[2], w[3], "0"] + w[7:]) + "\n"
        elif sec == "skip":
            continue
        lines.append(line)
    open(out, "w").writelines(lines)
    return out


def membrane_data(Rnode, ztop, offset):
    """membrane of the paper's spacing around the sample: the end rings' nodes
    (radius 0.5 mm) clear both platens (z = 0 and ztop), free ends"""
    import math
    h = 0.5e-3 * math.sqrt(3) / 2
    z0 = 0.55e-3
    rings = int(math.floor((ztop - 0.55e-3 - z0) / h)) + 1
    out = os.path.join(BUILD, "data.membrane.R%g.rings%d" % (Rnode, rings))
    if not os.path.exists(out):
        subprocess.check_call([PY, os.path.join(ROOT, "tools", "membrane_lattice.py"),
                               "--radius", repr(Rnode), "--rings", str(rings), "--z0", repr(z0),
                               "--height", repr((rings - 1) * h),
                               "--grains-types", "1", "--id-offset", str(offset),
                               "--molecule", "1", "-o", out])
    return out


def summarize_variants(runs):
    """per variant (runs: variant -> the timed runs of its repetitions): loop
    time, neighbour rebuilds and LAMMPS's timing breakdown"""
    return {v: {"loop_s": stats([r["loop"] for r in rs]),
                "neigh_builds": [r.get("neigh_builds") for r in rs],
                "breakdown_s": {k: stats([r["sections"].get(k, 0.0) for r in rs])
                                for k in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")}}
            for v, rs in runs.items()}


def on_top_percent(runs, top, base):
    """100 (loop time of top / that of base - 1) per repetition"""
    return stats([100 * (t["loop"] / b["loop"] - 1) for t, b in zip(runs[top], runs[base])])


def bench_membrane(cfg, meta, paper_prep=None):
    data, ztop = carve(cfg["N"], cfg["R"], cfg["H"])
    ngr = int(open(data).read().split(" atoms")[0].split()[-1])
    hdata = hybrid(data)
    mem = membrane_data(cfg["R"] + 0.5e-3, ztop, ngr)
    nodes = int([l for l in open(mem) if l.strip().endswith("atoms")][0].split()[0])
    variants = ["A", "A2", "B"]
    runs = {v: [] for v in variants}
    cmds = {}
    for rep, v in interleaved(variants, cfg["mem_reps"]):
        log = os.path.join(BUILD, "log.membrane.%s.%s.%d" % (cfg["tag"], v, rep))
        cmd, _ = lammps(os.path.join(BENCH, "membrane", "in.membrane_cost"), log, variables={
            "variant": v, "grains": data, "hgrains": hdata, "mem": mem, "ztop": ztop,
            "R": cfg["R"], "nwarm": cfg["mem_warm"], "nsteps": cfg["mem_steps"]})
        cmds[v] = "cd bench/build && " + cmd
        runs[v].append([r for r in parse_runs(log) if r["label"] == v][0])
    res = {"grains": ngr, "membrane_nodes": nodes, "membrane_data": os.path.basename(mem),
           "upper_platen_z": ztop, "steps_per_run": cfg["mem_steps"],
           "warmup_steps": cfg["mem_warm"], "repetitions": cfg["mem_reps"],
           "commands": cmds, "variants": {
               "A": "grains (atom_style sphere) + hard cylinder (fix wall/gran zcylinder, fazekas) + 2 platens",
               "A2": "as A with atom_style hybrid sphere bond",
               "B": "grains + membrane (bond membrane, fix membrane/pressure 500 Pa, nodes nve, grain-node contacts, node-node excluded) + 2 platens"}}
    res.update(summarize_variants(runs))
    n = cfg["mem_reps"]
    res["membrane_on_top_percent"] = on_top_percent(runs, "B", "A")
    res["membrane_on_top_of_A2_percent"] = on_top_percent(runs, "B", "A2")
    res["hybrid_style_percent"] = on_top_percent(runs, "A2", "A")
    res["target_percent"] = 25
    res["target_met"] = res["membrane_on_top_percent"]["median"] <= 25
    if paper_prep and all(os.path.isfile(os.path.join(paper_prep, f)) for f in ("prep.restart", "prep.vars")):
        print("membrane benchmark: the paper's scale, relaxed, from %s ..." % paper_prep, flush=True)
        res["paper_relaxed"] = bench_membrane_paper(cfg, paper_prep)
        # the measure is at the paper's scale: the steady state decides
        res["target_met"] = res["paper_relaxed"]["membrane_on_top_percent"]["median"] <= 25
        res["target_from"] = "paper_relaxed (the synthetic scene above starts unrelaxed)"
    else:
        res["target_from"] = "the synthetic scene (no prepared paper-scale sample in %s)" % paper_prep
    res.update(meta)
    write_json("membrane%s.json" % cfg["sfx"], res)
    # plot: stacked breakdown, the synthetic scene and (when measured) the paper's relaxed one
    from benchlib import plt
    p = plt()
    panels = [("synthetic, unrelaxed: %d grains + %d nodes, %d steps" % (ngr, nodes, cfg["mem_steps"]), res, variants)]
    if "paper_relaxed" in res:
        pr = res["paper_relaxed"]
        panels.append(("paper scale, relaxed (in.membrane_relaxed), %d steps" % pr["steps_per_run"], pr, ["A", "B"]))
    fig, axs = p.subplots(1, len(panels), figsize=(6 * len(panels), 4), squeeze=False)
    for ax, (title, rr, vs) in zip(axs[0], panels):
        bottom = [0.0] * len(vs)
        for k in ("Pair", "Bond", "Neigh", "Comm", "Modify", "Other", "Output"):
            vals = [rr[v]["breakdown_s"][k]["median"] / rr["A"]["loop_s"]["median"] for v in vs]
            ax.bar(vs, vals, bottom=bottom, label=k)
            bottom = [b + x for b, x in zip(bottom, vals)]
        ax.axhline(1.25, color="k", ls="--", lw=0.8)
        ax.text(len(vs) - 0.6, 1.27, "target A+25%", ha="right", fontsize=8)
        for i, v in enumerate(vs):
            ax.text(i, bottom[i] + 0.02, "%d rebuilds" % int(sorted(rr[v]["neigh_builds"])[n // 2]), ha="center", fontsize=8)
        ax.set_ylabel("time / loop time of A (median)")
        ax.set_title("%s\nB = A %+.0f%%" % (title, rr["membrane_on_top_percent"]["median"]), fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, "membrane%s.png" % cfg["sfx"]), dpi=110)
    return res


def bench_membrane_paper(cfg, prep):
    """the membrane at the paper's scale in its steady state: in.membrane_relaxed
    from a prepared paper-scale sample (PREP/prep.restart: 27,000 grains,
    14,904 nodes, the membrane relaxed by in.prepare), run (c)'s set-up, timed;
    A = the nodes deleted, the grains in fix platen's hard cylinder; B = the
    membrane as in.run has it.  Interleaved, the same steps; returns the
    results dict"""
    tri = os.path.join(ROOT, "examples", "triaxial")
    variants = ["A", "B"]
    runs = {v: [] for v in variants}
    cmds = {}
    for rep, v in interleaved(variants, cfg["mem_reps"]):
        log = os.path.join(BUILD, "log.membrane_paper.%s.%d" % (v, rep))
        cmd, _ = lammps(os.path.join(BENCH, "membrane", "in.membrane_relaxed"), log, cwd=tri, variables={
            "variant": v, "prep": os.path.abspath(prep), "scale": "paper",
            "nwarm": cfg["memp_warm"], "nsteps": cfg["memp_steps"]})
        cmds[v] = "cd examples/triaxial && " + cmd.replace(ROOT + "/", "")
        runs[v].append(parse_runs(log)[-1])
    res = {"scene": "bench/membrane/in.membrane_relaxed from %s/prep.restart" % os.path.relpath(prep, ROOT),
           "atoms": {v: runs[v][0]["atoms"] for v in variants}, "steps_per_run": cfg["memp_steps"],
           "warmup_steps": cfg["memp_warm"], "repetitions": cfg["mem_reps"], "commands": cmds,
           "variants": {"A": "the membrane's nodes deleted, grains in fix platen zcylinder Rc",
                        "B": "the membrane as in.run has it"}}
    res.update(summarize_variants(runs))
    res["membrane_on_top_percent"] = on_top_percent(runs, "B", "A")
    res["B_minus_A_s"] = {k: res["B"]["breakdown_s"][k]["median"] - res["A"]["breakdown_s"][k]["median"]
                          for k in ("Pair", "Bond", "Neigh", "Modify")}
    return res


def bench_platen(cfg, meta):
    data, ztop = carve(cfg["N"], cfg["R"], cfg["H"])
    ngr = int(open(data).read().split(" atoms")[0].split()[-1])
    log = os.path.join(BUILD, "log.platen.%s" % cfg["tag"])
    cmd, _ = lammps(os.path.join(BENCH, "platen", "in.platen_cost"), log, variables={
        "grains": data, "ztop": ztop, "R": cfg["R"], "nsteps": cfg["pl_steps"], "nrep": cfg["pl_reps"]})
    runs = {}
    for r in parse_runs(log):
        if r["label"]:
            v, k = r["label"].split()
            runs.setdefault(v, {})[int(k)] = r
    ks = sorted(runs["W0"])
    frac = [100 * (1 - runs["W0"][k]["loop"] / runs["W2"][k]["loop"]) for k in ks]
    frac1 = [100 * (1 - runs["W0"][k]["loop"] / runs["W1"][k]["loop"]) for k in ks]
    cyl = [100 * (runs["W2"][k]["loop"] - runs["W1"][k]["loop"]) / runs["W2"][k]["loop"] for k in ks]
    modfrac = [100 * runs["W2"][k]["sections"]["Modify"] / runs["W2"][k]["loop"] for k in ks]
    mod0 = [100 * runs["W0"][k]["sections"]["Modify"] / runs["W0"][k]["loop"] for k in ks]
    walls_mod = [100 * (runs["W2"][k]["sections"]["Modify"] - runs["W0"][k]["sections"]["Modify"]) / runs["W2"][k]["loop"] for k in ks]
    res = {"grains": ngr, "steps_per_run": cfg["pl_steps"], "repetitions": cfg["pl_reps"],
           "command": "cd bench/build && " + cmd,
           "variants": {"W2": "pair + nve/sphere + 2 platens + cylinder", "W1": "pair + nve/sphere + 2 platens",
                        "W0": "pair + nve/sphere"},
           "walls_percent_of_step": stats(frac), "platens_percent_of_step": stats(frac1),
           "cylinder_percent_of_step": stats(cyl),
           "walls_modify_percent_of_step": stats(walls_mod),
           "modify_percent_of_step_with_walls": stats(modfrac),
           "modify_percent_of_step_without_walls": stats(mod0),
           "loop_s": {v: stats([runs[v][k]["loop"] for k in ks]) for v in ("W0", "W1", "W2")},
           "breakdown_s": {v: {s: stats([runs[v][k]["sections"].get(s, 0) for k in ks])
                               for s in ("Pair", "Neigh", "Comm", "Modify", "Other")} for v in ("W0", "W1", "W2")},
           "target_percent": 5}
    res["target_met"] = res["walls_modify_percent_of_step"]["median"] <= 5  # the loop-time difference is biased: without walls the released packing loosens and Pair gets cheaper
    res.update(meta)
    write_json("platen%s.json" % cfg["sfx"], res)
    from benchlib import plt
    p = plt()
    fig, ax = p.subplots(figsize=(5.5, 3.8))
    xs = ["platens", "cylinder", "both\n(loop-time diff.)", "both\n(Modify diff.)"]
    ys = [res["platens_percent_of_step"], res["cylinder_percent_of_step"], res["walls_percent_of_step"],
          res["walls_modify_percent_of_step"]]
    ax.bar(xs, [y["median"] for y in ys], yerr=[[y["median"] - y["min"] for y in ys], [y["max"] - y["median"] for y in ys]], capsize=3)
    ax.axhline(5, color="k", ls="--", lw=0.8); ax.text(3.4, 5.2, "target 5%", ha="right", fontsize=8)
    ax.set_ylabel("% of a grain step")
    ax.set_title("platens + cylinder, %d grains, median [min,max] of %d" % (ngr, cfg["pl_reps"]), fontsize=9)
    fig.tight_layout(); fig.savefig(os.path.join(RESULTS, "platen%s.png" % cfg["sfx"]), dpi=110)
    return res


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


def summary_accuracy(r, summary):
    for m in ("stable", "literal"):
        tgt = ">= 2e-6" if m == "stable" else "paper 1e-6"
        summary.append(("accuracy %s: largest dt, 1 %% deterministic (strain <= %g)" % (m, r["eps_det"]),
                        str(r["largest_dt_1pct_deterministic_" + m]), ""))
        summary.append(("accuracy %s: largest dt within the ensemble spread before / after the peak" % m,
                        "%s / %s" % (r["largest_dt_within_spread_pre_peak_" + m], r["largest_dt_within_spread_post_peak_" + m]), ""))
        summary.append(("accuracy %s: largest dt passing all three / with all smaller" % m,
                        "%s / %s" % (r["largest_dt_both_" + m], r["largest_dt_all_smaller_pass_" + m]), tgt))
        summary.append(("accuracy %s: largest dt that ran / first that failed" % m,
                        "%s / %s" % (r["largest_stable_dt_" + m], r["first_failed_dt_" + m]), ""))
    fl = r["ensemble_pre_peak_floor_rms"]
    summary.append(("accuracy: pre-peak RMS r/r_ref-1 of the ensemble members (chaos floor)",
                    "%.3g..%.3g" % (min(fl), max(fl)) if fl else "-", "1 % (brief)"))
    summary.append(("accuracy: peak strain / ensemble spread D before, after", "%.4f / %.3g, %.3g" % (
        r["eps_peak"], r["ensemble_pre_peak_spread_D"], r["ensemble_post_peak_spread_D"]), ""))
    for dt, x in r.get("speedup_vs_paper_literal_1e-6", {}).items():
        if dt in ("2e-06", "3e-06"):
            summary.append(("accuracy: stable dt %s vs literal 1e-6: CPU speed-up (steps)" % dt,
                            "%.2f (%.2f)" % (x["cpu"], x["steps"]), ""))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", default=ALL)
    ap.add_argument("--fresh", action="store_true", help="rerun the triaxial compressions stored in bench/build")
    ap.add_argument("--jobs", type=int, default=1,
                    help="accuracy: run this many compressions at a time (each on one core)")
    ap.add_argument("--tshare", type=float, default=1,
                    help="accuracy, stability: the stable dashpot's runs with tshare N (pair_style "
                    "gran/fazekas/history; stability: the hard scenes only); results in *_tshare<N>.json")
    ap.add_argument("--paper-prep", default=os.path.join(ROOT, "examples", "triaxial", "out-paper"),
                    help="scaling, membrane: a prepared paper-scale sample (prep.restart, prep.vars) for "
                    "the real scene (in.run) and the relaxed membrane; used when it is there")
    a = ap.parse_args()
    if a.fresh:
        os.environ["BENCH_FRESH"] = "1"
    if a.quick:
        cfg = dict(tag="quick", sfx="_quick", N=3375, R=5.25e-3, H=23e-3, c_steps=200, c_reps=3,
                   pb_warm=300, pb_rounds=400, mem_warm=100, mem_steps=500, mem_reps=3, pl_steps=300, pl_reps=3)
    else:
        cfg = dict(tag="full", sfx="", N=27000, R=10.5e-3, H=46e-3, c_steps=100, c_reps=3,
                   pb_warm=300, pb_rounds=300, mem_warm=200, mem_steps=1000, mem_reps=3, pl_steps=300, pl_reps=4,
                   memp_warm=100, memp_steps=1000)
    meta = {"commit": commit(), "machine": machine(), "lammps": "4Feb2025 (%s -> %s)" % (os.path.relpath(LMP, ROOT), os.path.realpath(LMP)),
            "lammps_built": time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(os.path.getmtime(os.path.realpath(LMP)))) if os.path.exists(LMP) else None,
            "run_all_command": "/usr/bin/python3 bench/run_all.py" + (" --quick" if a.quick else "") +
            ("" if a.only == ALL else " --only " + a.only) + (" --tshare %g" % a.tshare if a.tshare != 1 else ""),
            "date": time.strftime("%Y-%m-%d %H:%M:%S"),
            "note": "machine shared with other jobs; ratios measured within one run (interleaved)"}
    todo = a.only.split(",")
    summary = []
    t0 = time.time()
    if "contact" in todo:
        print("contact benchmark ...", flush=True)
        data, _ = packing("box", cfg["N"])
        out = bench_contact.run(data, cfg["tag"], cfg["c_steps"], cfg["c_reps"])
        out["pair_compute_1rank"] = bench_contact.pair_compute(data, cfg["tag"], cfg["pb_warm"], cfg["pb_rounds"])
        out["targets"] = bench_contact.targets(out)
        out.update(meta)
        out["ratio_vs_gran_hertz_history"] = out["configs"]["1rank"]["ratio_vs_gran_hertz_history"]["median"]
        write_json("contact%s.json" % cfg["sfx"], out)
        bench_contact.plot(out, os.path.join(RESULTS, "contact%s.png" % cfg["sfx"]))
        for c, r in out["configs"].items():
            fz = r["pair_style_used"]
            s = r["styles"]
            summary.append(("contact %s: %s us/atom-step (x procs)" % (c, fz),
                            "%.3f" % s[fz]["us_per_atom_step_x_procs"]["median"], ""))
            for key, tgt in (("ratio_vs_gran_hertz_history", "<= 0.8"),
                             ("ratio_vs_gran_hertz_history_omp", "<= 1.0"),
                             ("speedup_vs_granular_fazekas", ">= 1.4"),
                             ("speedup_vs_granular_hertz_linear_history", "")):
                x = r[key]
                summary.append(("contact %s: %s" % (c, key), "%.2f [%.2f, %.2f]" % (x["median"], x["min"], x["max"]), tgt))
        pc = out["pair_compute_1rank"]["styles"]
        for st, tgt in (("fazekas", "<= 0.8"), ("fazekas_literal", ""), ("granular_fazekas", "")):
            x = pc[st]["ratio_vs_hertz_history"]
            summary.append(("contact pair compute alone, 1 rank: %s / hertz_history" % st,
                            "%.3f [%.3f, %.3f]" % (x["median"], x["p10"], x["p90"]), tgt))
    if "membrane" in todo:
        print("membrane benchmark ...", flush=True)
        r = bench_membrane(cfg, meta, None if a.quick else a.paper_prep)
        x = r["membrane_on_top_percent"]
        summary.append(("membrane: B on top of A (%), synthetic, unrelaxed", "%.0f [%.0f, %.0f]" % (x["median"], x["min"], x["max"]),
                        "" if "paper_relaxed" in r else "<= 25"))
        x = r["hybrid_style_percent"]
        summary.append(("membrane: of which hybrid atom style A2/A (%)", "%.0f [%.0f, %.0f]" % (x["median"], x["min"], x["max"]), ""))
        summary.append(("membrane: neighbour rebuilds A / A2 / B per %d steps" % r["steps_per_run"],
                        " / ".join(str(sorted(r[v]["neigh_builds"])[len(r[v]["neigh_builds"]) // 2]) for v in ("A", "A2", "B")), ""))
        pr = r.get("paper_relaxed")
        if pr:
            x = pr["membrane_on_top_percent"]
            summary.append(("membrane, paper scale relaxed: B on top of A (%)",
                            "%.0f [%.0f, %.0f]" % (x["median"], x["min"], x["max"]), "<= 25"))
            summary.append(("membrane, paper scale relaxed: B - A, s per %d steps" % pr["steps_per_run"],
                            ", ".join("%s %+.2f" % kv for kv in pr["B_minus_A_s"].items()), ""))
    c6 = dict(QUICK6 if a.quick else FULL6)
    tsfx = "_tshare%g" % a.tshare if a.tshare != 1 else ""   # accuracy and stability result files
    if "accuracy" in todo:
        import bench_accuracy
        print("accuracy benchmark (run time against error) ...", flush=True)
        c6["acc_tshare"] = a.tshare
        asfx = cfg["sfx"] + tsfx
        r = bench_accuracy.run(c6, jobs=a.jobs)
        r.update(meta)
        write_json("accuracy%s.json" % asfx, r)
        bench_accuracy.plot(r, os.path.join(RESULTS, "accuracy%s.png" % asfx))
        bench_accuracy.plot_curves(r, os.path.join(ROOT, r["prepared_sample"]),
                                   os.path.join(RESULTS, "accuracy_curves%s.png" % asfx))
        summary_accuracy(r, summary)
    if "stability" in todo:
        import bench_stability
        print("stability benchmark ...", flush=True)
        c6["stab_tshare"] = a.tshare
        ssfx = cfg["sfx"] + tsfx
        r = bench_stability.run(c6)
        r.update(meta)
        write_json("stability%s.json" % ssfx, r)
        if r["contacts"]:
            bench_stability.plot(r, os.path.join(RESULTS, "stability%s.png" % ssfx))
        for k, v in r["contacts"].items():
            est = r["estimates"][k.split("_")[0]]
            summary.append(("stability: %s largest stable dt / first unstable (s)" % k,
                            "%s / %s" % (v["largest_stable_dt"] and "%.3g" % v["largest_stable_dt"],
                                         v["first_unstable_dt"] and "%.3g" % v["first_unstable_dt"]),
                            "est. %.3g%s" % (est["estimate_dt"], ", sheet %.3g" % est["sheet_dt"] if "sheet_dt" in est else "")))
        for e in r["hard_scenes"]:
            summary.append(("stability: %s, dt %g" % (e["scene"], e["dt"]),
                            "ok" if e["ok"] else "ERROR", (e["error"] or "")[:60]))
        summary.append(("stability: NaN in any output", str(r["nan_anywhere"]), "False"))
    if "skip" in todo:
        import bench_skip
        print("skip benchmark (what the scene can skip) ...", flush=True)
        r = bench_skip.run(c6)
        r["profile"] = bench_skip.profile(c6)
        r.update(meta)
        write_json("skip%s.json" % cfg["sfx"], r)
        bench_skip.plot(r, os.path.join(RESULTS, "skip%s.png" % cfg["sfx"]))
        if r["profile"] and "groups_percent" in r["profile"]:
            for g, x in r["profile"]["groups_percent"].items():
                summary.append(("skip: perf profile of the base scene: %s (%%)" % g, "%.1f" % x, ""))
        summary.append(("skip: base breakdown Pair/Bond/Neigh/Modify %",
                        "/".join("%.0f" % r["base_breakdown_percent"][k] for k in ("Pair", "Bond", "Neigh", "Modify")), ""))
        for n, v in r["variants"].items():
            x = v["ratio_to_base_wall"]
            summary.append(("skip: %s (loop time / base; pairs, rebuilds in %d x %d steps)" % (n, r["rounds"], r["steps_per_chunk"]),
                            "%.3f [%.3f, %.3f]; %.0f, %d" % (x["median"], x["min"], x["max"], v["pairs_in_list_mean"],
                                                            sum(v["neigh_builds"])),
                            "changes physics" if v["changes_physics"] else ""))
    if "scaling" in todo:
        import bench_scaling
        print("scaling benchmark (paper-size membrane scene) ...", flush=True)
        N, R, H = 27000, 10.5e-3, 46e-3
        data, ztop = carve(N, R, H)
        ngr = int(open(data).read().split(" atoms")[0].split()[-1])
        mem = membrane_data(R + 0.5e-3, ztop, ngr)
        r = bench_scaling.run(c6, data, hybrid(data), mem, ztop, R)
        prep_steps = 4 * 98000
        r["projection"] = bench_scaling.project(r, 1.0, prep_steps)
        pp = a.paper_prep
        if all(os.path.isfile(os.path.join(pp, f)) for f in ("prep.restart", "prep.vars")):
            print("scaling benchmark: the real scene, in.run from %s ..." % pp, flush=True)
            sc = bench_scaling.run_scene(c6, pp)
            sc["projection"] = bench_scaling.project(sc, 1.0, sc["prep_steps_at_1e-6"] or prep_steps, H0=sc["H0_m"])
            r["scene"] = sc
            r["projection_synthetic"] = r["projection"]
            r["projection"] = sc["projection"]
            r["projection_from"] = "scene: " + sc["scene"]
        else:
            r["projection_from"] = "the synthetic scene (no prepared paper-scale sample in %s)" % pp
        r.update(meta)
        write_json("scaling%s.json" % cfg["sfx"], r)
        bench_scaling.plot(r, os.path.join(RESULTS, "scaling%s.png" % cfg["sfx"]))
        for lab, rr in (("synthetic", r), ("in.run", r.get("scene"))):
            if not rr:
                continue
            for n, v in rr["configs"].items():
                x = v["speedup_vs_1rank"]
                summary.append(("scaling (%s): %s speed-up vs 1 rank (%d atoms)" % (lab, n, rr["atoms"]),
                                "%.2f [%.2f, %.2f]" % (x["median"], x["min"], x["max"]), ""))
                summary.append(("scaling (%s): %s ms/step, Pair/Bond/Neigh/Comm/Modify %%" % (lab, n),
                                "%.1f; " % v["ms_per_step"]["median"] +
                                "/".join("%.0f" % v["breakdown_percent"][k] for k in ("Pair", "Bond", "Neigh", "Comm", "Modify")), ""))
        summary.append(("scaling: projection from", r["projection_from"], ""))
        for dt, t in r["projection"]["totals_h"].items():
            summary.append(("scaling: projected a-d + preparation, dt %s (h): here 2 cores / cluster %d ranks"
                            % (dt, r["projection"]["cluster_ranks"]),
                            "%.1f / %.1f" % (t["here_2cores_h"], t["cluster_h"]), "<= 3 h here"))
    if "platen" in todo:
        print("platen benchmark ...", flush=True)
        r = bench_platen(cfg, meta)
        for key, tgt in (("walls_modify_percent_of_step", "<= 5"), ("walls_percent_of_step", "(biased)"), ("platens_percent_of_step", ""),
                         ("cylinder_percent_of_step", "")):
            x = r[key]
            summary.append(("platen: %s" % key, "%.1f [%.1f, %.1f]" % (x["median"], x["min"], x["max"]), tgt))
    print("\n%-70s %-22s %s" % ("quantity (median [min, max])", "measured", "target"))
    for q, m, t in summary:
        print("%-70s %-22s %s" % (q, m, t))
    print("\n(%.0f s; results in %s)" % (time.time() - t0, RESULTS))


if __name__ == "__main__":
    main()
