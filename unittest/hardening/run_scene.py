#!/usr/bin/python3
"""Whole-scene checks of the MEMBRANE package (issue 7, items 2 and 3) on the
scene of in.scene (a demo-scale triaxial cell with every stateful fix).

  run_scene.py restart --np N --how write_restart,restart_cmd
      continuous run (n1 + n2 steps, two run commands) vs. a restart written
      at step n1 and continued in a new process: bitwise equal (final per-atom
      state, platen, stress curve) on 1 rank, and on more ranks for
      write_restart between runs; for the restart command inside a run on
      more ranks (atoms come back in another order, sums in another order)
      within 10x the round-off envelope (see ranks).
  run_scene.py data [--np N]
      write_data at step n1 / read_data: (a) the state read back equals the
      state written (x, v, omega, radius exactly; mass to 2 ulp: the data file
      stores density); (b) with friction off (mu 0) and the tilt frozen the
      continued run equals the continuous one within the round-off envelope
      (see ranks); (c) with friction and free tilt it does not (the contact
      history and the platen's tilt are not in a data file): printed only.
  run_scene.py ranks --nps 1,2,4 [--tiled]
      the scene on 1, 2 and 4 ranks (and on 2 ranks with comm_style tiled and
      fix balance rcb, and with the triaxial scripts' fix balance shift xyz):
      the curves sigma(t), tilt(t) agree with the 1-rank run
      within 10x the envelope of a 1-rank run whose grains were all moved by
      up to 1e-18 m (a few ulp of their coordinates), i.e. within what
      round-off alone does to this chaotic system over the same steps.

Common options: --lmp LMP --source SRC --mpiexec MPIEXEC --n1 N --n2 M --keep
Exit status 0 when every check passes; every measured number is printed.
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np


def lmp_run(a, work, out, np_=1, **var):
    cmd = [a.lmp, "-in", os.path.join(a.source, "unittest", "hardening", "in.scene"),
           "-var", "src", a.source, "-var", "out", out, "-echo", "none", "-screen", "none",
           "-log", out + ".log", "-nocite"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    if np_ > 1:
        cmd = [a.mpiexec, "-n", str(np_)] + cmd
    t0 = time.time()
    p = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=a.timeout)
    dt = time.time() - t0
    log = open(os.path.join(work, out + ".log")).read() if os.path.exists(
        os.path.join(work, out + ".log")) else ""
    if p.returncode != 0 or "ERROR" in log:
        print(p.stdout[-3000:], log[-3000:])
        raise SystemExit(f"run_scene: {out} failed (exit {p.returncode})")
    scene = [s for s in log.splitlines() if s.startswith("SCENE ")][-1].split()
    info = {scene[k]: scene[k + 1] for k in range(2, len(scene) - 1, 2)}
    print(f"  ran {out:14s} on {np_} rank(s): {dt:5.1f} s, step {info['step']}, "
          f"sigma {info['sigma']} Pa, ztop {info['ztop']} m")
    return info


def state(work, out):
    """per-atom final state sorted by id: columns id type x y z vx vy vz wx wy wz radius mass"""
    lines = open(os.path.join(work, out + ".state")).read().splitlines()
    k = lines.index([s for s in lines if s.startswith("ITEM: ATOMS")][0])
    return np.array([[float(v) for v in s.split()] for s in lines[k + 1:]])


def curve(work, out):
    return np.loadtxt(os.path.join(work, out + ".curve"))


def diffs(s1, s2):
    """max |difference| of positions, velocities, angular velocities, radius, mass"""
    assert s1.shape == s2.shape and np.all(s1[:, 0] == s2[:, 0])
    d = np.abs(s1 - s2)
    return {"x": d[:, 2:5].max(), "v": d[:, 5:8].max(), "omega": d[:, 8:11].max(),
            "radius": d[:, 11].max(), "mass_rel": (d[:, 12] / np.abs(s1[:, 12])).max()}


def fmt(d):
    return ", ".join(f"{k} {v:.3g}" for k, v in d.items())


class Checks:
    def __init__(self):
        self.n = self.failed = 0

    def __call__(self, ok, what):
        self.n += 1
        self.failed += 0 if ok else 1
        print(f"{'ok  ' if ok else 'FAIL'} {what}")


def curve_gap(c1, c2, col):
    """max |c1 - c2| of column col over the common steps, and the scale max |c1|"""
    n = min(len(c1), len(c2))
    assert np.all(c1[:n, 0] == c2[:n, 0])
    return np.abs(c1[:n, col] - c2[:n, col]).max(), np.abs(c1[:n, col]).max()


def do_restart(a, work, check):
    np_ = a.np
    n1, n2 = a.n1, a.n2
    hows = a.how.split(",")
    print(f"restart ({a.how}) on {np_} rank(s): continuous {n1}+{n2} steps vs. restart at {n1}")
    ref = lmp_run(a, work, "ref", np_, n1=n1, n2=n2)
    cr = curve(work, "ref")
    env = None
    for how in hows:
        p1, p2 = f"{how}1", f"{how}2"
        if how == "restart_cmd":
            # 'restart n1 file' during a run of n1 + 100 steps: written at step n1, inside the run
            lmp_run(a, work, p1, np_, n1=n1 + 100, n2=0, rcmd=n1)
        else:
            # write_restart after a run of n1 steps
            lmp_run(a, work, p1, np_, n1=n1, n2=0, wrestart=1)
        # 'restart N file' appends the step to a name without '*'
        rfile = [f for f in os.listdir(work) if f.startswith(p1 + ".restart")]
        if len(rfile) != 1:
            raise SystemExit(f"run_scene: expected one restart file, found {rfile}")
        part2 = lmp_run(a, work, p2, np_, mode="restart", file=rfile[0], n1=n2, n2=0)
        d = diffs(state(work, "ref"), state(work, p2))
        print(f"  {how}: final state, continuous - restarted: {fmt(d)}")
        c2 = curve(work, p2)
        tail, c2 = cr[cr[:, 0] > n1], c2[c2[:, 0] > n1]
        m = min(len(tail), len(c2))
        if np_ == 1 or how == "write_restart":
            # write_restart between runs stores each rank's atoms in their order
            # and read_restart gives them back in that order to the same ranks,
            # so every sum is done in the same order: bitwise (1 rank: both ways)
            check(all(v == 0.0 for v in d.values()),
                  f"restart {how} np{np_}: per-atom state bitwise equal")
            check(ref["sigma"] == part2["sigma"] and ref["ztop"] == part2["ztop"]
                  and ref["contacts"] == part2["contacts"],
                  f"restart {how} np{np_}: platen stress, height and contacts equal "
                  f"({ref['sigma']} / {part2['sigma']} Pa)")
            check(m > 0 and np.array_equal(tail[:m], c2[:m]),
                  f"restart {how} np{np_}: curve (ztop, sigma, tilt, V) of the {m} outputs after "
                  f"step {n1} bitwise equal")
            continue
        # restart command inside a run, several ranks: the file holds the atoms
        # as they were at step n1 (not yet migrated), read_restart gives them to
        # the ranks in another order than the continuous run's exchange at the
        # run boundary, so forces are summed in another order: equal to
        # round-off, amplified by the dynamics.  The envelope: the same scene
        # on 1 rank, unperturbed and with every grain moved by <= 1e-18 m (~5 ulp)
        if env is None:
            lmp_run(a, work, "env_a", 1, n1=n1, n2=n2)
            lmp_run(a, work, "env_b", 1, n1=n1, n2=n2, perturb=1e-15)
            env = (diffs(state(work, "env_a"), state(work, "env_b")), curve(work, "env_a"),
                   curve(work, "env_b"))
            print(f"  envelope (1 rank, grains moved by <= 1e-18 m): {fmt(env[0])}")
        de, ea, eb = env
        ok = all(d[k] <= max(10 * de[k], 4 * np.finfo(float).eps) for k in ("x", "v", "omega"))
        check(ok and d["radius"] == 0 and d["mass_rel"] == 0,
              f"restart {how} np{np_}: per-atom state within 10x the round-off envelope "
              f"(x {d['x']:.3g} vs {de['x']:.3g} m, v {d['v']:.3g} vs {de['v']:.3g} m/s)")
        for col, name in [(2, "sigma"), (3, "tiltx"), (4, "tilty"), (5, "V")]:
            g = np.abs(tail[:m, col] - c2[:m, col]).max()
            ge = curve_gap(ea, eb, col)[0]
            check(m > 0 and g <= max(10 * ge, 8 * np.finfo(float).eps * np.abs(tail[:m, col]).max()),
                  f"restart {how} np{np_}: {name} curve after step {n1} within 10x the envelope "
                  f"({g:.3g} vs {ge:.3g})")
        check(m > 0 and np.array_equal(tail[:m, 1], c2[:m, 1]),
              f"restart {how} np{np_}: platen height bitwise equal (velocity mode)")


def do_data(a, work, check):
    np_ = a.np
    n1, n2 = a.n1, a.n2
    print(f"write_data/read_data on {np_} rank(s) at step {n1}")
    # (a) round trip of the state
    lmp_run(a, work, "w", np_, n1=n1, n2=0, wdata=1)
    zt = open(os.path.join(work, "w.ztop")).read().strip()
    lmp_run(a, work, "r0", np_, mode="data", file="w.data", ztop=zt, n1=0, n2=0)
    d = diffs(state(work, "w"), state(work, "r0"))
    print(f"  written - read back: {fmt(d)}")
    check(d["x"] == 0 and d["v"] == 0 and d["omega"] == 0 and d["radius"] == 0,
          f"data np{np_}: x, v, omega, radius read back exactly")
    check(d["mass_rel"] <= 4.5e-16, f"data np{np_}: mass read back to 2 ulp (density in the file), "
          f"max relative difference {d['mass_rel']:.3g}")
    # (b) no history-dependent force (mu = 0), tilt frozen: the continuation follows
    # the continuous run within the round-off envelope (mass round-off is its seed)
    ref = lmp_run(a, work, "ref0", np_, n1=n1, n2=n2, mu=0.0, tilt="frozen")
    env = lmp_run(a, work, "env0", np_, n1=n1, n2=n2, mu=0.0, tilt="frozen", perturb=1e-15)
    lmp_run(a, work, "w0", np_, n1=n1, n2=0, wdata=1, mu=0.0, tilt="frozen")
    zt = open(os.path.join(work, "w0.ztop")).read().strip()
    r = lmp_run(a, work, "r0b", np_, mode="data", file="w0.data", ztop=zt, n1=n2, n2=0, mu=0.0,
                tilt="frozen")
    sref, senv, sr = state(work, "ref0"), state(work, "env0"), state(work, "r0b")
    dr, de = diffs(sref, sr), diffs(sref, senv)
    print(f"  mu 0, tilt frozen: continuous - data continuation: {fmt(dr)}")
    print(f"  mu 0, tilt frozen: continuous - grains moved by <= 1e-18 m: {fmt(de)}")
    dsig = abs(float(ref["sigma"]) - float(r["sigma"]))
    dsig_env = abs(float(ref["sigma"]) - float(env["sigma"]))
    print(f"  sigma: continuous {ref['sigma']}, data {r['sigma']}, perturbed {env['sigma']}")
    check(dr["x"] <= max(10 * de["x"], 1e-15) and dr["v"] <= max(10 * de["v"], 1e-12),
          f"data np{np_}: mu 0, tilt frozen: positions/velocities within 10x the round-off "
          f"envelope ({dr['x']:.3g} m vs {de['x']:.3g} m)")
    check(dsig <= max(10 * dsig_env, 1e-9 * abs(float(ref["sigma"]))),
          f"data np{np_}: mu 0, tilt frozen: sigma within 10x the envelope "
          f"({dsig:.3g} vs {dsig_env:.3g} Pa)")
    # (c) with friction and free tilt: what is lost, measured (not a pass criterion)
    ref = lmp_run(a, work, "ref1", np_, n1=n1, n2=n2)
    lmp_run(a, work, "w1", np_, n1=n1, n2=0, wdata=1)
    zt = open(os.path.join(work, "w1.ztop")).read().strip()
    r = lmp_run(a, work, "r1", np_, mode="data", file="w1.data", ztop=zt, n1=n2, n2=0)
    d1 = diffs(state(work, "ref1"), state(work, "r1"))
    print(f"  mu 0.5, tilt free (history and tilt lost): continuous - data continuation: {fmt(d1)}; "
          f"sigma {ref['sigma']} vs {r['sigma']} Pa")


def do_ranks(a, work, check):
    nps = [int(x) for x in a.nps.split(",")]
    n = a.n1 + a.n2
    print(f"rank invariance over {n} steps ({a.n1} + {a.n2}) on {nps} ranks"
          + (", and comm_style tiled + fix balance rcb, brick + fix balance shift on 2 ranks"
             if a.tiled else ""))
    runs = {}
    for p in nps:
        runs[f"np{p}"] = lmp_run(a, work, f"np{p}", p, n1=a.n1, n2=a.n2)
    runs["pert"] = lmp_run(a, work, "pert", 1, n1=a.n1, n2=a.n2, perturb=1e-15)
    if a.tiled:
        runs["tiled"] = lmp_run(a, work, "tiled", 2, n1=a.n1, n2=a.n2, comm="tiled")
        # the triaxial scripts' recipe: brick + fix balance shift (in.run, in.prepare)
        runs["shift"] = lmp_run(a, work, "shift", 2, n1=a.n1, n2=a.n2, comm="shift")
    base = f"np{nps[0]}"
    cb = curve(work, base)
    sb = state(work, base)
    env = {}
    for col, name in [(2, "sigma"), (3, "tiltx"), (4, "tilty"), (5, "V"), (1, "ztop")]:
        env[name] = curve_gap(cb, curve(work, "pert"), col)
    de = diffs(sb, state(work, "pert"))
    print(f"  envelope (1 rank, grains moved by <= 1e-18 m): final state {fmt(de)}")
    print("  envelope curves: " + ", ".join(f"{k} {v[0]:.3g} (of {v[1]:.3g})" for k, v in env.items()))
    others = [f"np{p}" for p in nps[1:]] + (["tiled", "shift"] if a.tiled else [])
    if a.tiled:
        # fix balance (rcb; shift) did balance: the last Nlocal line of the run
        import re
        for o, how in (("tiled", "rcb"), ("shift", "shift xyz")):
            nl = re.findall(r"^Nlocal:\s+(\S+) ave\s+(\S+) max\s+(\S+) min", open(
                os.path.join(work, o + ".log")).read(), re.M)[-1]
            ave, mx, mn = (float(v) for v in nl)
            check(mx <= 1.05 * ave, f"ranks {o}: fix balance {how} balanced the atoms "
                  f"(Nlocal ave {ave:g}, max {mx:g}, min {mn:g}; threshold 1.05)")
    for o in others:
        co = curve(work, o)
        d = diffs(sb, state(work, o))
        gaps = {name: curve_gap(cb, co, col)[0]
                for col, name in [(2, "sigma"), (3, "tiltx"), (4, "tilty"), (5, "V"), (1, "ztop")]}
        print(f"  {o} - {base}: final state {fmt(d)}")
        print(f"  {o} - {base}: curves " + ", ".join(f"{k} {v:.3g}" for k, v in gaps.items()))
        # round-off floor: a few ulp of the largest value of each curve
        ok = all(gaps[k] <= max(10 * env[k][0], 64 * np.finfo(float).eps * env[k][1]) for k in gaps)
        check(ok, f"ranks {o} vs {base}: sigma, tilt, V, ztop curves within 10x the round-off "
              f"envelope (sigma {gaps['sigma']:.3g} vs {env['sigma'][0]:.3g} Pa of {env['sigma'][1]:.4g})")


# ---- energy (issue 7, items 5 and 6): tools/energy_balance.py ----

def energy_tools(a):
    sys.path.insert(0, os.path.join(a.source, "tools"))
    import energy_balance
    return energy_balance


def do_conservation(a, work, check):
    """closed scene, no dashpots, no friction, platens at rest: kinetic + elastic
    + p V is conserved to second order in dt"""
    eb = energy_tools(a)
    closed = dict(energy=1, gn=0, gt=0, gs=0, mu=0, u0=0, tilt="frozen")
    steps = a.n1 + a.n2
    print(f"conservation: closed scene (gn = gt = gs = mu = 0, platens at rest, sealed rings, "
          f"p = 500 Pa), {steps} steps of 1 us and {2 * steps} of 0.5 us")
    err, kemax = {}, None
    for dt, n in ((1e-6, steps), (0.5e-6, 2 * steps)):
        out = f"closed{dt:g}"
        lmp_run(a, work, out, a.np, dt=dt, n1=n, n2=0, **closed)
        e, _ = eb.load(os.path.join(work, out + ".energy"))
        total = eb.stored(e) + e["pV"]
        ekin0 = e["ke"][0]
        kemax = (e["ke"] + e["erot"]).max()    # the energy the scene moves around
        err[dt] = np.abs(total - total[0]).max()
        tallies = max(np.abs(e[k]).max() for k in ("dpair", "pbond", "bot_d", "top_d", "bot_w",
                                                    "top_w", "bot_seal", "top_seal"))
        print(f"  dt {dt:g}: E0 {total[0]:.6e} J (kinetic {ekin0:.4e}, up to {kemax:.4e}), max "
              f"|E - E0| {err[dt]:.3e} J = {err[dt] / kemax:.3e} of the largest kinetic energy; "
              f"pV varies by {np.ptp(e['pV']):.3e} J, springs by {np.ptp(e['ebond']):.3e} J; contact energy max "
              f"{(e['epair'] + e['bot_el'] + e['top_el']).max():.3e} J, platen contacts max "
              f"{(e['bot_el'] + e['top_el']).max():.3e} J; dissipation/work tallies max {tallies:.1e}")
        # exactly 0 in the default build; with FMA (-march=native) the terms
        # cancel to round-off only (1e-22 J measured, 1e-18 of kemax)
        check(tallies <= 1e-12 * kemax, f"conservation dt {dt:g}: nothing dissipated, no work by "
              f"the platens (tallies {tallies:.1e} J <= 1e-12 of the largest kinetic energy)")
    r = err[1e-6] / err[0.5e-6]
    check(err[1e-6] < 1e-3 * kemax, f"conservation: max |E - E0| {err[1e-6] / kemax:.2e} of the "
          f"largest kinetic energy at dt 1 us (< 1e-3)")
    check(2.8 < r < 5.5, f"conservation: second order, the error falls {r:.2f}x when dt halves "
          f"(2.8 .. 5.5)")


def do_balance(a, work, check):
    """the scene as it is (dashpots, friction, the upper platen driven at 2 u0 with
    free tilt, sealed rings, p = 500 Pa): stored + dissipated energy = work of the
    pressure, the platens' drives and the seals.  Over the same time (n1 + n2
    steps of 1 us) at the time steps --dts (default 0.5 and 0.25 us): the
    tallies are accurate once a grain's contact with a membrane node is
    resolved in time; at 1 us the pair's dissipation tally is not (see
    doc/hardening.rst), so 1 us is measured and printed, not checked."""
    eb = energy_tools(a)
    dts = [float(x) for x in a.dts.split(",")]
    T = (a.n1 + a.n2) * 1e-6
    print(f"balance: the whole scene over {T * 1e3:g} ms at dt {dts} (and 1 us, printed only)")
    rel = {}
    for dt in [1e-6] + dts:
        out = f"bal{dt:g}"
        lmp_run(a, work, out, a.np, dt=dt, n1=int(round(T / dt)), n2=0, energy=1)
        e, every = eb.load(os.path.join(work, out + ".energy"))
        b = eb.balance(e, dt, every)
        rel[dt] = b["rel"]
        print(f"  dt {dt:g}: " + eb.summary(b))
        if dt == 1e-6:
            continue
        D = b["dissipated"]
        check(all(D[k][-1] > 0 for k in D), f"balance dt {dt:g}: each dissipation tally > 0 "
              f"(pair, membrane, platens)")
        check(rel[dt] < a.tol, f"balance dt {dt:g}: residual {rel[dt]:.2e} of the energy turned "
              f"over (< {a.tol:g})")
    check(rel[dts[-1]] < rel[dts[0]], f"balance: the residual falls with dt ({rel[dts[0]]:.2e} at "
          f"{dts[0]:g} s, {rel[dts[-1]]:.2e} at {dts[-1]:g} s)")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["restart", "data", "ranks", "conservation", "balance"])
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--nps", default="1,2,4")
    ap.add_argument("--tiled", action="store_true")
    ap.add_argument("--how", default="write_restart",
                    help="write_restart, restart_cmd or both, comma-separated")
    ap.add_argument("--n1", type=int, default=1500)
    ap.add_argument("--n2", type=int, default=1500)
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--dts", default="5e-7,2.5e-7", help="balance: time steps (s)")
    ap.add_argument("--tol", type=float, default=0.01, help="balance: largest residual")
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    a.lmp, a.source = os.path.abspath(a.lmp), os.path.abspath(a.source)
    work = tempfile.mkdtemp(prefix=f"membrane-scene-{a.what}-")
    check = Checks()
    t0 = time.time()
    {"restart": do_restart, "data": do_data, "ranks": do_ranks, "conservation": do_conservation,
     "balance": do_balance}[a.what](a, work, check)
    print(f"run_scene {a.what}: {check.n - check.failed} of {check.n} checks passed in "
          f"{time.time() - t0:.1f} s")
    if a.keep or check.failed:
        print(f"run_scene: files kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if check.failed or check.n == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
