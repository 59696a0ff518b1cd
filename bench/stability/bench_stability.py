"""Stability stress tests (issue 6, part 2).

1. Per contact kind (in.contact_dt: gg grain-grain, gm grain-membrane node,
   gp grain-platen, mm the membrane springs), a persistent contact under
   the static load F, perturbed, run for T = 4 ms (at least 400 steps) at
   dt = 1e-6 * 2^(k/4).  Verdict from the perturbation's amplitude
   A = max(|v_n|/v_n0, |v_t|/v_t0) (mm: the excess energy E - E_eq over
   its initial value) in the last 10 % of the run: "decays" (A < 0.5),
   "bounded" (0.5 <= A <= 2), "grows" (A > 2), "runaway" (overlap outside
   (0, 3) x the static one, LAMMPS error or non-finite output).  The
   limit is the first dt that grows or runs away.  Estimates next to it:
   the model sheet's 1/omega (explicit Verlet limit 2/omega) and our own
   (tangential effective mass with rotation, 1/m_t = sum 1/m + R^2/I;
   explicit dashpot limit 2 m/g).
2. Hard scenes on the prepared demo sample (bench/accuracy/in.compress,
   run (c), guard on): the reference settings, 10 x sigma_c, 10 x u0,
   a 10 x softer membrane (ks/10), an almost frictionless sample
   (mu = 0.01), each at dt = 1e-6 and at the candidate dt; and the scene
   past its dt limit, where the guard must stop it with an ERROR naming
   the cause.  Verdict: "ok" (run to the end, nothing lost, no grain
   outside, no NaN) or the ERROR line."""
import math, os, re, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import triaxial_scene as ts  # noqa: E402
from benchlib import (BENCH, LMP, RESULTS, ROOT, figure, first_error, floats, lmp_env, read_vars,  # noqa: E402
                      save, shown, write_json)

P = {k: float(v) for k, v in read_vars(os.path.join(ROOT, "potentials", "fazekas2005.params")).items()}


def estimates(F=4e-4):
    """explicit stability limits (s) of each kind: model sheet and re-derived"""
    mg = P["rho_g"] * math.pi / 6 * P["d_mean"] ** 3
    mn = P["rho_node"] * math.pi / 6 * P["d_node"] ** 3
    d0 = (F / P["kn"]) ** (2.0 / 3.0)
    kn_eff = 1.5 * P["kn"] * math.sqrt(d0)
    gn_eff = P["gn"] * math.sqrt(d0)
    out = {}
    for kind, mi, mj, rot_j in (("gg", mg, mg, True), ("gm", mg, mn, False), ("gp", mg, math.inf, False)):
        meff = 1.0 / (1.0 / mi + (0 if mj == math.inf else 1.0 / mj))
        inv_mt = 3.5 / mi + (0 if mj == math.inf else (3.5 / mj if rot_j else 1.0 / mj))
        mt = 1.0 / inv_mt
        wn, wt = math.sqrt(kn_eff / meff), math.sqrt(P["kt"] / mt)
        out[kind] = {"meff": meff, "m_t": mt,
                     "normal_spring_dt": 2 / wn, "normal_dashpot_dt": 2 * meff / gn_eff,
                     "tangential_spring_dt": 2 / wt, "tangential_dashpot_literal_dt": 2 * mt / P["gt"],
                     "estimate_dt": min(2 / wn, 2 / wt, 2 * meff / gn_eff)}
    lam = 9.0   # largest eigenvalue of the triangular lattice's Laplacian
    out["mm"] = {"spring_dt": 2 / math.sqrt(lam * P["ks"] / mn), "dashpot_dt": 2 * mn / (lam * P["gs"])}
    out["mm"]["estimate_dt"] = min(out["mm"]["spring_dt"], out["mm"]["dashpot_dt"])
    # the model sheet's numbers: 1/omega in steps of 1e-6 s -> Verlet limit 2/omega
    sheet = {"gg": (36, 12), "gm": (7, 2.3)}
    for k, (n, t) in sheet.items():
        out[k]["sheet_inv_omega_steps"] = {"normal": n, "tangential": t}
        out[k]["sheet_dt"] = 2e-6 * min(n, t)
    return out


def contact_run(kind, dt, tdamp, T=4e-3, F=4e-4):
    """one persistent contact of kind at dt (in.contact_dt) and its verdict"""
    T = max(T, 400 * dt)
    cmd = [LMP, "-in", os.path.join(HERE, "in.contact_dt"), "-log", "none", "-echo", "none",
           "-var", "kind", kind, "-var", "dt", repr(dt), "-var", "tdamp", tdamp, "-var", "T", repr(T),
           "-var", "F", repr(F), "-var", "pdir", os.path.join(ROOT, "potentials")]
    p = subprocess.run(cmd, capture_output=True, text=True, cwd=HERE, env=lmp_env())
    out = p.stdout + p.stderr
    err = first_error(out)
    rows, hdr = [], None    # the thermo table (screen output)
    for l in out.splitlines():
        w = l.split()
        if w and w[0] == "Step":
            hdr = w; continue
        if hdr and w and re.match(r"^-?\d", w[0]) and len(w) == len(hdr):
            rows.append(floats(w))
        elif hdr and l.startswith("Loop time"):
            hdr = None
    res = {"dt": dt, "steps": int(round(T / dt)), "error": err}
    if err and not rows:
        raise RuntimeError("in.contact_dt failed before its run: %s (%s)" % (err, " ".join(cmd)))
    if err or not rows or any(x != x or abs(x) == math.inf for r in rows for x in r):
        res["verdict"] = "runaway"
        res["why"] = err or "non-finite output"
        return res
    n = len(rows)
    late = rows[int(0.9 * n):] or rows[-1:]
    if kind == "mm":
        e0 = rows[0][2]                       # the initial kinetic energy = E - E_eq at t = 0
        eq = rows[0][3]                       # bond energy at t = 0 is E_eq (the flat lattice)
        A = max(r[4] - eq for r in late) / e0
    else:
        A = max(max(abs(r[2]) / 1e-3, abs(r[3]) / 1e-4) for r in late)
        ov = [r[4] for r in rows]
        if min(ov) <= 0 or max(ov) > 3:
            res.update(verdict="runaway", why="overlap %.3g..%.3g x static" % (min(ov), max(ov)), A=A)
            return res
    res["A"] = A
    res["verdict"] = "decays" if A < 0.5 else ("bounded" if A <= 2 else "grows")
    return res


def contact_sweep(log=print, kmax=32):
    """each kind and dashpot mode over dt = 1e-6 2^(k/4) up to its limit"""
    res = {}
    for kind in ("gg", "gm", "gp", "mm"):
        for tdamp in (("stable", "literal") if kind != "mm" else ("stable",)):
            pts, limit = [], None
            for k in range(-4, kmax + 1):
                dt = 1e-6 * 2 ** (k / 4.0)
                r = contact_run(kind, dt, tdamp)
                pts.append(r)
                if r["verdict"] in ("grows", "runaway"):
                    if limit is None:
                        limit = dt
                    if dt > 2.5e-6 and len([p for p in pts if p["verdict"] in ("grows", "runaway")]) >= 2:
                        break
            last_ok = max([p["dt"] for p in pts if p["verdict"] in ("decays", "bounded") and (limit is None or p["dt"] < limit)] or [None],
                          key=lambda x: x or 0)
            key = kind if kind == "mm" else kind + "_" + tdamp
            res[key] = {"first_unstable_dt": limit, "largest_stable_dt": last_ok, "points": pts,
                        "verdict_at_1e-6": ([p["verdict"] for p in pts if abs(p["dt"] - 1e-6) < 1e-12] + ["-"])[0],
                        "verdict_at_2e-6": ([p["verdict"] for p in pts if abs(p["dt"] - 2e-6) < 1e-12] + ["-"])[0]}
            log("  %-12s stable up to %-10s first unstable %-10s (at 1e-6: %s, 2e-6: %s)" % (
                key, "%.3g" % last_ok if last_ok else "-", "%.3g" % limit if limit else "-",
                res[key]["verdict_at_1e-6"], res[key]["verdict_at_2e-6"]))
    return res


def hard_scenes(cfg, dts, log=print):
    """stab_tshare N != 1: every run with tshare N (tags ts<N>.*)"""
    prep = ts.prepared(cfg.get("scale", "demo"), cfg.get("sample_seed", 20051), log=log)
    tshare = cfg.get("stab_tshare", 1)
    scenes = [("reference", {}), ("10x sigma_c", {"sigma_c": 10 * P["sigma_c"]}),
              ("10x u0", {"u0": 10 * P["u0"]}), ("membrane 10x softer", {"ks": P["ks"] / 10}),
              ("almost frictionless (mu 0.01)", {"mu": 0.01})]
    out = []

    def one(scene, tag, v, dt, extra):
        tag, vv = ts.with_tshare(tag, v, tshare)
        r = ts.compress(prep, tag, dt=dt, strain_max=cfg["stab_strain"], nprint=max(1, int(round(200e-6 / dt))),
                        guard="yes", **vv)
        e = {"scene": scene, "dt": dt, "vars": v, "ok": r["ok"], "error": r["error"], "nan": r["nan"],
             "final": r["final"]}
        e.update(extra(r))
        e["command"] = shown("bench", r["command"], BENCH + "/")
        e["verdict"] = "ok" if r["ok"] else (r["error"] or "failed")
        out.append(e)
        return e

    for name, v in scenes:
        for dt in dts:
            e = one(name, "hard.%s.dt%g" % (re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_"), dt), v, dt,
                    lambda r: {"cpu_s": (r["run"] or {}).get("cpu_s")})
            log("  %-32s dt %-8g %s" % (name, dt, e["verdict"] if e["ok"] else "STOP: " + str(e["verdict"])))
    # past the limit: the guard must stop the run with an ERROR naming the cause
    for dt in cfg["stab_past_limit"]:
        e = one("reference past its limit (guard every 10 steps)", "past.dt%g" % dt, {"guard_every": 10}, dt,
                lambda r: {"guard_fired": bool(r["error"] and "guard_" in r["error"])})
        log("  %-32s dt %-8g %s" % ("past the limit", dt, e["verdict"]))
    return out


def run(cfg, log=print):
    """the estimates, the contact sweep (tshare 1 only) and the hard scenes"""
    res = {"definitions": __doc__, "estimates": estimates(), "tshare": cfg.get("stab_tshare", 1)}
    if res["tshare"] == 1:
        log("  contact kinds (in.contact_dt) ...")
        res["contacts"] = contact_sweep(log)
    else:   # the two-body contact sweep does not depend on a packing's N
        log("  tshare %s: hard scenes only" % ts.tshare_str(res["tshare"]))
        res["contacts"] = {}
    log("  hard scenes (in.compress, guard on, to strain %g) ..." % cfg["stab_strain"])
    res["hard_scenes"] = hard_scenes(cfg, cfg["stab_dts"], log)
    res["nan_anywhere"] = any(e["nan"] for e in res["hard_scenes"])
    return res


def plot(res, path):
    """each contact kind's verdicts against dt, with the estimates"""
    fig, ax = figure(figsize=(7, 4))
    keys = list(res["contacts"])
    for i, k in enumerate(keys):
        for pt in res["contacts"][k]["points"]:
            col = {"decays": "C2", "bounded": "C1", "grows": "C3", "runaway": "k"}[pt["verdict"]]
            ax.plot(pt["dt"], i, "o", color=col, ms=5)
        kind = k.split("_")[0]
        est = res["estimates"][kind]
        ax.plot(est["estimate_dt"], i, "|", color="b", ms=16, mew=2)
        if "sheet_dt" in est:
            ax.plot(est["sheet_dt"], i, "|", color="m", ms=16, mew=2)
    ax.set_yticks(range(len(keys))); ax.set_yticklabels(keys)
    ax.set_xscale("log"); ax.set_xlabel("dt (s)")
    for lab, col in (("decays", "C2"), ("bounded", "C1"), ("grows", "C3"), ("runaway", "k")):
        ax.plot([], [], "o", color=col, label=lab)
    ax.plot([], [], "|", color="b", ms=10, mew=2, label="estimate (re-derived)")
    ax.plot([], [], "|", color="m", ms=10, mew=2, label="model sheet 2/omega")
    ax.axvline(1e-6, color="grey", lw=0.6, ls=":")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("stability of each contact kind against dt (paper's parameters)", fontsize=9)
    save(fig, path)


def bench(cfg, meta):
    """run, write the JSON and (with the contact sweep) the plot, suffix
    cfg["sfx"] + cfg["tsfx"]; returns the summary rows"""
    sfx = cfg["sfx"] + cfg["tsfx"]
    r = run(cfg)
    r.update(meta)
    write_json("stability%s.json" % sfx, r)
    if r["contacts"]:
        plot(r, os.path.join(RESULTS, "stability%s.png" % sfx))
    rows = []
    for k, v in r["contacts"].items():
        est = r["estimates"][k.split("_")[0]]
        rows.append(("stability: %s largest stable dt / first unstable (s)" % k,
                     "%s / %s" % (v["largest_stable_dt"] and "%.3g" % v["largest_stable_dt"],
                                  v["first_unstable_dt"] and "%.3g" % v["first_unstable_dt"]),
                     "est. %.3g%s" % (est["estimate_dt"], ", sheet %.3g" % est["sheet_dt"] if "sheet_dt" in est else "")))
    rows += [("stability: %s, dt %g" % (e["scene"], e["dt"]), "ok" if e["ok"] else "ERROR", (e["error"] or "")[:60])
             for e in r["hard_scenes"]]
    return rows + [("stability: NaN in any output", str(r["nan_anywhere"]), "False")]
