"""Run time against error (issue 6, part 1): compression run (c) of the
triaxial scene from one prepared sample, swept over the time step, the
tangential dashpot (pair_style gran/fazekas/history tdamp stable|literal,
with the matching fazekas or fazekas/literal model of the platens) and the
neighbour skin.

The curve is sigma/sigma0(strain) as in.run writes it (averages over
windows of 200 us of simulated time), interpolated to a strain grid of
0.00025.  Reference: dt_ref, unperturbed.  Ensemble: the reference and
runs at dt_ref whose grain velocities got a uniform random perturbation of
at most pert_ens (1e-4 m/s per component: half the preparation's
relaxation tolerance v_tol = 2e-4 m/s, i.e. the same prepared state; the
grains move at up to 2e-2 m/s) with different seeds: the spread of chaotic
trajectories of one sample.  Smaller perturbations (1e-6, 1e-9 m/s) keep
the runs correlated longer than a change of dt does (their divergence
strains are in the JSON), so they understate the spread a dt change must
be compared with.
  * deterministic window [eps_lo, eps_det]: RMS of r/r_ref - 1 (1 % target);
  * divergence strain: the first strain where the curves, smoothed over
    0.2 % strain, differ from the reference's by more than 1 %;
  * pre-peak RMS of r/r_ref - 1 over [eps_lo, eps_peak] (the brief's 1 %
    measure; its floor is the ensemble members' own value);
  * ensemble test, before and after the peak: D = RMS of (r - m), m the
    ensemble mean; within the spread when D <= the largest leave-one-out
    D_k of the ensemble's members (the member against the mean of the
    others).
eps_peak = the strain of the maximum of the ensemble mean (smoothed over
5 windows).  Time = CPU seconds of the timed loop (LAMMPS's loop time x
%CPU: the machine is shared; wall seconds and steps are in the JSON too)."""
import os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import triaxial_scene as ts  # noqa: E402
from benchlib import BENCH, RESULTS, ROOT, figure, save, shown, write_json  # noqa: E402

WINDOW = 200e-6   # s of simulated time per curve point (in.run: 200 steps of 1e-6 s)


def nprint(dt):
    """the steps of one curve point (WINDOW of simulated time) at dt"""
    return max(1, int(round(WINDOW / dt)))


def ratio_on(grid, curve):
    """sigma/sigma0 of a curve on the strain grid (None: short, or not finite)"""
    c = np.array(curve)
    if c.ndim != 2 or len(c) < 3:
        return None
    s, r = c[:, 1], c[:, 3]
    if not np.all(np.isfinite(r)) or s[-1] < grid[-1]:
        return None
    return np.interp(grid, s, r)


def plan(cfg):
    """the compressions of the benchmark: (role, tag, -var options), every
    dt of the sweep in both modes (run() skips a mode's larger dt after its
    first failure)"""
    dref, seeds = cfg["acc_dt_ref"], cfg["acc_ens_seeds"]
    pert, ptight = cfg.get("acc_pert", 1e-6), cfg.get("acc_pert_tight")
    # acc_mnode F != 1: the sweep's membrane nodes F times heavier (in.compress
    # -var mnode_scale), the reference and the ensemble with their true mass
    mn = cfg.get("acc_mnode", 1)

    def heavier(role, tag, v):    # a sweep run (role, tag, options), its nodes mn times heavier
        return (role, tag, v) if mn == 1 else (role, "mnode%g.%s" % (mn, tag), dict(v, mnode_scale=mn))

    specs = [("ref", "ref.dt%g" % dref, dict(dt=dref))]
    for k, dt in enumerate(cfg["acc_dts"]):
        for m in (("stable", "literal") if k % 2 == 0 else ("literal", "stable")):
            specs.append(heavier("sweep", "%s.dt%g" % (m, dt), dict(dt=dt, tdamp=m)))
    specs += [("ens", "ens.p%g.seed%d" % (pert, s), dict(dt=dref, seed=s, pert=pert)) for s in seeds]
    # acc_sweep_seeds: more realisations of each stable sweep run, perturbed as
    # the ensemble's members (the criteria's pass rate per dt)
    for dt in cfg["acc_dts"]:
        for s in cfg.get("acc_sweep_seeds", []):
            specs.append(heavier("rep", "stable.dt%g.p%g.seed%d" % (dt, pert, s),
                                 dict(dt=dt, tdamp="stable", seed=s, pert=pert)))
    if cfg.get("acc_tiny", True):   # pert 1e-9 m/s
        specs.append(("tiny", "ens.seed1", dict(dt=dref, seed=1)))
    if ptight:
        specs += [("tight", "ens.p%g.seed%d" % (ptight, s), dict(dt=dref, seed=s, pert=ptight)) for s in seeds]
    specs += [("skin", "skin%g.dt%g" % (sk, cfg["acc_skin_dt"]), dict(dt=cfg["acc_skin_dt"], skin=sk))
              for sk in cfg["acc_skins"]]
    return specs


def run(cfg, log=print, jobs=1):
    """jobs > 1: the compressions run that many at a time first (each is
    stored in bench/build and taken from there by the pass that follows)"""
    prep = ts.prepared(cfg.get("scale", "demo"), cfg.get("sample_seed", 20051), log=log)
    smax = cfg["acc_strain"]

    # acc_tshare N != 1: every run with the stable dashpot (reference,
    # ensemble, sweep, skins) with the inertia shared by N contacts
    # (pair_style ... tshare N), stored under ts<N>.<tag>; the literal
    # dashpot's runs are the same for every N
    tshare = cfg.get("acc_tshare", 1)

    def one(tag, v):
        v = dict(v)
        v.setdefault("skin", 0.2e-3)
        v.setdefault("tdamp", "stable")
        v.setdefault("seed", 0)
        if v["tdamp"] == "stable":
            tag, v = ts.with_tshare(tag, v, tshare)
        v["nprint"] = nprint(v["dt"])
        r = ts.compress(prep, "acc." + tag, strain_max=smax, run=cfg.get("acc_run", "c"), **v)
        st = r["run"]
        log("  %-28s %s  cpu %6.1f s  wall %6.1f s%s" % (
            tag, "ok  " if r["ok"] else "FAIL", st["cpu_s"] if st else 0, st["loop"] if st else 0,
            "" if r["ok"] else "  (" + str(r["error"]) + ")"))
        r["tag"] = tag
        return r

    dref = cfg["acc_dt_ref"]
    ens_seeds = cfg["acc_ens_seeds"]
    pert = cfg.get("acc_pert", 1e-6)
    specs = plan(cfg)
    log("  reference dt = %g s, ensemble seeds %s, strain to %g, %d runs, %d at a time" % (
        dref, ens_seeds, smax, len(specs), jobs))
    if jobs > 1:
        from concurrent.futures import ThreadPoolExecutor
        with ThreadPoolExecutor(jobs) as ex:   # the smallest dt (longest) first
            list(ex.map(lambda sp: one(sp[1], sp[2]), sorted(specs, key=lambda sp: sp[2]["dt"])))
    ref = one(specs[0][1], specs[0][2])
    if not ref["ok"]:
        raise RuntimeError("the reference run failed: %s" % ref["error"])
    sweep = {m: [] for m in ("stable", "literal")}
    done = {"ens": [ref], "tiny": [], "tight": [], "skin": [], "rep": []}   # the runs of each role
    for role, tag, v in specs[1:]:
        if role == "sweep" and not any(not r["ok"] for r in sweep[v["tdamp"]]):   # up to the first failure
            r = one(tag, v)
            r["dt"], r["tdamp"] = v["dt"], v["tdamp"]
            sweep[v["tdamp"]].append(r)
        elif role != "sweep":
            done[role].append(dict(one(tag, v), **({"skin": v["skin"]} if role == "skin" else {})))
    ens, tight, skins = done["ens"], done["tight"], done["skin"]
    tiny = done["tiny"][0] if done["tiny"] else None
    ptight = cfg.get("acc_pert_tight")

    # ---- errors ----
    grid = np.arange(cfg.get("acc_eps_lo", 0.002), smax - 0.001 + 1e-12, 0.00025)
    E = np.array([ratio_on(grid, r["curve"]) for r in ens if r["ok"]])
    mean = E.mean(axis=0)
    k5 = np.ones(5) / 5
    smooth = np.convolve(mean, k5, mode="same")
    ip = int(np.argmax(smooth[2:-2])) + 2
    eps_peak = float(grid[ip])
    pre, post = grid <= eps_peak, grid > eps_peak
    rref = ratio_on(grid, ref["curve"])

    eps_det = cfg.get("acc_eps_det", 0.005)
    det = grid <= eps_det
    k8 = np.ones(8) / 8
    sref = np.convolve(rref, k8, mode="same")

    def pre_err(r):
        return (float(np.sqrt(np.mean((r[pre] / rref[pre] - 1) ** 2))),
                float(np.max(np.abs(r[pre] / rref[pre] - 1))))

    def det_err(r):
        return float(np.sqrt(np.mean((r[det] / rref[det] - 1) ** 2)))

    def divergence(r):
        d = np.abs(np.convolve(r, k8, mode="same") / sref - 1)[4:-4] > 0.01
        return float(grid[4:-4][np.argmax(d)]) if d.any() else None

    def dev(r, m, sel):
        return float(np.sqrt(np.mean((r[sel] - m[sel]) ** 2))) if sel.any() else 0.0

    def post_dev(r, m):
        return dev(r, m, post)

    n = len(E)
    loo_m = [(E.sum(axis=0) - E[k]) / (n - 1) for k in range(n)]
    loo = [post_dev(E[k], loo_m[k]) for k in range(n)]
    loo_pre = [dev(E[k], loo_m[k], pre) for k in range(n)]
    spread, spread_pre = max(loo), max(loo_pre)
    floor = [pre_err(E[k]) for k in range(1, n)]   # perturbed members vs the unperturbed reference
    res = {"prepared_sample": os.path.relpath(prep, ROOT), "strain_max": smax, "run": cfg.get("acc_run", "c"),
           "tshare_stable": tshare, "sweep_mnode_scale": cfg.get("acc_mnode", 1),
           "dt_ref": dref, "ensemble_seeds": ens_seeds, "perturbation_velocity_m_s": 1e-9,
           "window_s": WINDOW, "eps_peak": eps_peak, "ratio_peak_ensemble_mean": float(smooth[ip]),
           "strain_grid": [float(grid[0]), float(grid[-1]), 0.00025],
           "eps_det": eps_det, "perturbation_ensemble_m_s": pert,
           "ensemble_post_peak_spread_D": spread, "ensemble_member_D": loo,
           "ensemble_pre_peak_spread_D": spread_pre, "ensemble_member_D_pre": loo_pre,
           "ensemble_divergence_strain": [divergence(E[k]) for k in range(1, n)],
           "ensemble_pre_peak_floor_rms": [f[0] for f in floor],
           "ensemble_pre_peak_floor_max": [f[1] for f in floor],
           "ensemble_std_post_peak_mean": float(E[:, post].std(axis=0, ddof=1).mean()) if post.any() else 0.0,
           "definitions": __doc__}

    def entry(r):
        st = r["run"] or {}
        e = {"tag": r["tag"], "ok": r["ok"], "error": r["error"], "dt": r["vars"]["dt"],
             "tdamp": r["vars"]["tdamp"], "skin": r["vars"]["skin"], "seed": r["vars"]["seed"],
             "cpu_s": st.get("cpu_s"), "wall_s": st.get("loop"), "steps": st.get("steps"),
             "neigh_builds": st.get("neigh_builds"), "sections": st.get("sections"),
             "final": r["final"], "command": shown("bench", r["command"], BENCH + "/")}
        rr = ratio_on(grid, r["curve"]) if r["ok"] else None
        if rr is not None:
            e["pre_peak_rms"], e["pre_peak_max"] = pre_err(rr)
            e["det_rms"] = det_err(rr)
            e["divergence_strain"] = divergence(rr)
            e["post_peak_D"] = post_dev(rr, mean)
            e["pre_peak_D"] = dev(rr, mean, pre)
            e["within_1pct_pre"] = e["pre_peak_rms"] <= 0.01
            e["within_1pct_det"] = e["det_rms"] <= 0.01
            e["within_spread_pre"] = e["pre_peak_D"] <= spread_pre
            e["within_spread_post"] = e["post_peak_D"] <= spread
        return e

    res["reference"] = entry(ref)
    res["ensemble"] = [entry(r) for r in ens]
    res["sweep"] = {m: [entry(r) for r in sweep[m]] for m in sweep}
    res["skin"] = [entry(r) for r in skins]
    if done["rep"]:
        # every realisation of each stable dt (the sweep's and the repeats):
        # how many pass all three criteria
        res["sweep_repeats"] = [entry(r) for r in done["rep"]]
        rate = {}
        for e in res["sweep"]["stable"] + res["sweep_repeats"]:
            k = "%g" % e["dt"]
            n, p = rate.get(k, (0, 0))
            rate[k] = (n + 1, p + int(bool(e["ok"] and e.get("within_1pct_det") and e.get("within_spread_pre")
                                           and e.get("within_spread_post"))))
        res["pass_all_three_of_realisations_stable"] = {k: {"runs": n, "pass": p} for k, (n, p) in rate.items()}
        # the largest dt that passes in most of its realisations, as every smaller dt does
        best = None
        for k, (n, p) in sorted(rate.items(), key=lambda kv: float(kv[0])):
            if 2 * p <= n:
                break
            best = float(k)
        res["largest_dt_majority_pass_stable"] = best
    if tight:
        res["tight_ensemble"] = {"pert_m_s": ptight, "members": [entry(r) for r in tight]}
    if tiny is not None and tiny["ok"]:
        res["tiny_perturbation"] = entry(tiny)
        res["tiny_perturbation"]["pert_m_s"] = 1e-9
    tref = res["reference"]["cpu_s"] * dref   # cpu s x dt: the same for all dt if time ~ 1/dt

    def largest(good, *keys):    # the largest dt of good that passes all keys (None: none)
        return max([e["dt"] for e in good if all(e.get(k) for k in keys)] or [None], key=lambda x: x or 0)

    for m in sweep:
        good = [e for e in res["sweep"][m] if e["ok"]]
        fail = [e for e in res["sweep"][m] if not e["ok"]]
        res["largest_dt_1pct_pre_peak_" + m] = largest(good, "within_1pct_pre")
        res["largest_dt_within_spread_post_peak_" + m] = largest(good, "within_spread_post")
        res["largest_dt_1pct_deterministic_" + m] = largest(good, "within_1pct_det")
        res["largest_dt_within_spread_pre_peak_" + m] = largest(good, "within_spread_pre")
        # the answer: deterministic 1 % in the early window and within the ensemble spread before and after the peak,
        # for this dt and every smaller one of the sweep
        ok_all, best = True, None
        for e in sorted(res["sweep"][m], key=lambda e: e["dt"]):
            ok_all = ok_all and e["ok"] and bool(e.get("within_1pct_det") and e.get("within_spread_pre") and e.get("within_spread_post"))
            if ok_all:
                best = e["dt"]
        res["largest_dt_all_smaller_pass_" + m] = best
        res["largest_dt_both_" + m] = largest(good, "within_1pct_det", "within_spread_pre", "within_spread_post")
        res["largest_stable_dt_" + m] = largest(good)
        res["first_failed_dt_" + m] = fail[0]["dt"] if fail else None
        res["first_failure_" + m] = fail[0]["error"] if fail else None
    # speed-up at the chosen dt against the paper's 1e-6 (literal), measured cpu time
    base = [e for e in res["sweep"]["literal"] if e["dt"] == 1e-6 and e["ok"]]
    if base:
        res["speedup_vs_paper_literal_1e-6"] = {"%g" % e["dt"]: {"cpu": base[0]["cpu_s"] / e["cpu_s"], "steps": base[0]["steps"] / e["steps"]}
                                                for e in res["sweep"]["stable"] if e["ok"]}
    # Pareto front (time vs error) over every successful sweep point, both error measures
    pts = [e for m in sweep for e in res["sweep"][m] if e["ok"] and "pre_peak_rms" in e]
    for key in ("pre_peak_rms", "pre_peak_D", "post_peak_D"):
        front = []
        for e in sorted(pts, key=lambda e: e["cpu_s"]):
            if not front or e[key] < front[-1][key]:
                front.append(e)
        res["pareto_" + key] = [e["tag"] for e in front]
    res["cpu_s_x_dt_reference"] = tref
    return res


def plot(res, path):
    """CPU time against the ensemble distance before and after the peak, per
    dashpot mode, the skins, the Pareto front and the ensemble's spread"""
    fig, axs = figure(1, 2, figsize=(10, 4))
    for ax, key, lab, sp in ((axs[0], "pre_peak_D", "before the peak: RMS (r - ensemble mean)", res["ensemble_pre_peak_spread_D"]),
                             (axs[1], "post_peak_D", "after the peak: RMS (r - ensemble mean)", res["ensemble_post_peak_spread_D"])):
        for m, mk in (("stable", "o"), ("literal", "s")):
            pts = [e for e in res["sweep"][m] if e["ok"] and key in e]
            tsh = res.get("tshare_stable", 1)
            ax.plot([e["cpu_s"] for e in pts], [max(e[key], 1e-6) for e in pts], mk + "-",
                    label="tdamp " + m + (" tshare %s" % ts.tshare_str(tsh) if m == "stable" and tsh != 1 else ""))
            for e in pts:
                ax.annotate("%g" % (e["dt"] * 1e6), (e["cpu_s"], max(e[key], 1e-6)), fontsize=7,
                            xytext=(3, 3), textcoords="offset points")
        pts = [e for e in res["skin"] if e["ok"] and key in e]
        ax.plot([e["cpu_s"] for e in pts], [e[key] for e in pts], "^", label="skin %s mm (dt %g us)" % (
            ",".join("%g" % (e["skin"] * 1e3) for e in pts), pts[0]["dt"] * 1e6) if pts else "skin")
        front = [e for m in res["sweep"] for e in res["sweep"][m] if e["tag"] in res["pareto_" + key]]
        front.sort(key=lambda e: e["cpu_s"])
        ax.plot([e["cpu_s"] for e in front], [max(e[key], 1e-6) for e in front], "k--", lw=0.8, label="Pareto front")
        ax.axhline(sp, color="r", lw=0.8, ls=":")
        ax.text(ax.get_xlim()[1], sp * 1.03, "ensemble spread", color="r", ha="right", fontsize=8)
        ax.set_xscale("log"); ax.set_yscale("log")
        ax.set_xlabel("CPU time of the run (s), labels: dt in us"); ax.set_ylabel(lab)
        ax.legend(fontsize=7)
    fig.suptitle("run (c), %s to strain %g; peak at %.4f; reference dt %g s%s" % (
        res["prepared_sample"].split("/")[-1], res["strain_max"], res["eps_peak"], res["dt_ref"],
        ", the reference and ensemble with tshare %s" % ts.tshare_str(res["tshare_stable"]) if res.get("tshare_stable", 1) != 1 else ""),
        fontsize=9)
    save(fig, path)


def plot_curves(res, prep, path):
    """sigma/sigma0 of the reference ensemble and of the sweep at 1, 2, 4 us"""
    fig, ax = figure(figsize=(7, 4))
    for e in res["ensemble"]:
        c = np.loadtxt(os.path.join(prep, "curve." + "acc." + e["tag"]))
        ax.plot(c[:, 1], c[:, 3], color="grey", lw=0.7)
    tsh = " tshare %s" % ts.tshare_str(res["tshare_stable"]) if res.get("tshare_stable", 1) != 1 else ""
    for m, col in (("stable", "C0"), ("literal", "C1")):
        for e in res["sweep"][m]:
            if e["ok"] and e["dt"] in (1e-6, 2e-6, 4e-6):
                c = np.loadtxt(os.path.join(prep, "curve." + "acc." + e["tag"]))
                ax.plot(c[:, 1], c[:, 3], color=col, lw=0.8, ls={1e-6: "-", 2e-6: "--", 4e-6: ":"}[e["dt"]],
                        label="%s%s dt %g us" % (m, tsh if m == "stable" else "", e["dt"] * 1e6))
    ax.axvline(res["eps_peak"], color="k", lw=0.6, ls=":")
    ax.set_xlabel("axial strain"); ax.set_ylabel("sigma / sigma0")
    ax.set_title("grey: reference ensemble (dt %g s)" % res["dt_ref"], fontsize=9)
    ax.legend(fontsize=7)
    save(fig, path)


def summary(r):
    """the summary rows of run_all.py"""
    rows = []
    for m in ("stable", "literal"):
        v = {k[:-len(m) - 1]: x for k, x in r.items() if k.endswith("_" + m)}
        rows += [("accuracy %s: largest dt, 1 %% deterministic (strain <= %g)" % (m, r["eps_det"]),
                  str(v["largest_dt_1pct_deterministic"]), ""),
                 ("accuracy %s: largest dt within the ensemble spread before / after the peak" % m, "%s / %s" % (
                     v["largest_dt_within_spread_pre_peak"], v["largest_dt_within_spread_post_peak"]), ""),
                 ("accuracy %s: largest dt passing all three / with all smaller" % m, "%s / %s" % (
                     v["largest_dt_both"], v["largest_dt_all_smaller_pass"]), ">= 2e-6" if m == "stable" else "paper 1e-6"),
                 ("accuracy %s: largest dt that ran / first that failed" % m,
                  "%s / %s" % (v["largest_stable_dt"], v["first_failed_dt"]), "")]
    fl = r["ensemble_pre_peak_floor_rms"]
    rows += [("accuracy: pre-peak RMS r/r_ref-1 of the ensemble members (chaos floor)",
              "%.3g..%.3g" % (min(fl), max(fl)) if fl else "-", "1 % (brief)"),
             ("accuracy: peak strain / ensemble spread D before, after", "%.4f / %.3g, %.3g" % (
                 r["eps_peak"], r["ensemble_pre_peak_spread_D"], r["ensemble_post_peak_spread_D"]), "")]
    return rows + [("accuracy: stable dt %s vs literal 1e-6: CPU speed-up (steps)" % dt,
                    "%.2f (%.2f)" % (x["cpu"], x["steps"]), "")
                   for dt, x in r.get("speedup_vs_paper_literal_1e-6", {}).items() if dt in ("2e-06", "3e-06")]


def bench(cfg, meta):
    """run (cfg["jobs"] compressions at a time), write the JSON and the two
    plots (suffix cfg["sfx"] + cfg["tsfx"]); returns the summary rows"""
    sfx = cfg["sfx"] + cfg["tsfx"]
    r = run(cfg, jobs=cfg["jobs"])
    r.update(meta)
    write_json("accuracy%s.json" % sfx, r)
    plot(r, os.path.join(RESULTS, "accuracy%s.png" % sfx))
    plot_curves(r, os.path.join(ROOT, r["prepared_sample"]), os.path.join(RESULTS, "accuracy_curves%s.png" % sfx))
    return summary(r)
