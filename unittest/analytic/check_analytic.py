#!/usr/bin/python3
"""Analytic DEM tests of the MEMBRANE contact law (issue 22).

The community's analytic benchmarks for DEM contact laws, done for this
package's law (doc/pair_gran_fazekas_history.rst)

    F_n = max(0, kn d^1.5 - gn d^0.5 v_n),   F_t = -kt xi - gt v_t,  |F_t| <= mu F_n

with the paper's parameters (potentials/fazekas2005.params: d = 0.9 mm,
rho = 7500 kg/m^3, kn = 1e6 N/m^1.5, gn = 1 N s/m^1.5, kt = 1e4 N/m,
gt = 1 N s/m, mu = 0.5).  The cases follow

  * Chung & Ooi, Granular Matter 13, 643-656 (2011), "Benchmark tests for
    verifying discrete element modelling codes at particle impact level":
    tests 1 and 2 (elastic normal impact of two spheres, of a sphere on a
    wall), 3 (normal impact with damping: restitution), 4 (oblique impact on
    a wall at constant resultant speed, incidence 5-85 deg), 5 (constant
    normal speed, different tangential speeds), 6 (constant normal speed,
    different spins);
  * the MFiX DEM verification set (Garg, Galvin, Li, Pannala, NETL 2012):
    DEM01-02 (bouncing particle, restitution), DEM04 (a sphere sliding on a
    plane until it rolls);
  * LAMMPS's own analytic granular tests added after 4Feb2025
    (unittest/granular/test_analytic_models.cpp upstream: the
    collision_restitution, hertz_normal_impact, oblique_impact, spin_impact
    and slip_cessation models, which check the rigid-body sliding limits
    vz_out = e vz_in, vx_out = vx_in - mu (1+e) vz_in,
    omega_out = (5/2) mu (1+e) vz_in / r and the rolling limit 5/7).
No code is taken from them; the references here are derived for this law.

Cases (--case, one per ctest test; --case all runs every one):

  normal_<route>     route = wallgran | platen | pair | granular.  An elastic
                     probe (gn = 0, 0.8 m/s) and a damped one (gn = 1) at
                     0.8 and 0.05 m/s: contact duration and peak overlap
                     against Hertz theory (elastic), restitution, peak
                     overlap and duration against the 1-D ODE of the law
                     (damped), at dt = 1e-7 and 5e-8 s (error order) and at
                     the paper's dt = 1e-6 s.
  oblique_<route>_<tdamp>  route = wallgran | platen, tdamp = stable |
                     literal.  Sweeps of Chung & Ooi tests 4, 5, 6: normal
                     restitution, rebound velocity and spin against the
                     rigid-body limits where the contact slides throughout,
                     and against an independent integration of the
                     continuous law (reference_tangential) at every angle,
                     at each time step and extrapolated to dt = 0 from the
                     two (Richardson: the first-order term cancels).
  slide_<route>_<tdamp>  route = pair | granular: sphere-sphere oblique
                     impacts in the sliding regime: impulse ratio mu, the
                     relative rebound velocity, and the spin with the
                     torque's lever arm r - delta/2 of LAMMPS's
                     GranularModel (not the rigid-body r: the spin change
                     is 0.16 % (0.05 m/s) to 0.49 % (0.2 m/s) below the
                     rigid-body mu J_n r / I, a figure of its own).
  roll_<route>_<tdamp>   route = wallgran | platen: a sphere resting on the
                     wall under gravity, launched with speed u0 and spin w0,
                     slides until it rolls (MFiX DEM04, upstream
                     slip_cessation): time to rolling 2 v_c0 / (7 mu g),
                     final speed (5 u0 + 2 r w0)/7, spin u_f / r.

Usage: check_analytic.py --lmp LMP [--case CASE|all] [--keep DIR]
                         [--ref NAME=VALUE ...] [--run NAME=VALUE ...]
--ref overrides a parameter (d rho kn gn gn_el kt gt mu g) in the
references only, --run in the runs only: a wrong reference must make the
figures that depend on it fail (e.g. --ref mu=0.45; --run gt=0 for the
shape of the sticking branch, which no reference parameter sets).  Every figure is printed as

  FIG <case> <name>: measured M reference R error E tol T  pass|FAIL

(error relative to the reference, or to the scale named in the line); the
last line is "ANALYTIC <case>: all N figures pass" or "... K of N FAIL",
and the exit status is non-zero on any failure.  Tolerances and their
reasons are next to each figure below; velocity Verlet is second order in
dt for the conservative Hertz force and first order wherever a force
depends on the velocity (the dashpots and the friction act with the
half-step velocities, doc/pair_gran_fazekas_history.rst), and where the
test runs two time steps it prints the error ratio err(dt)/err(dt/2)
(about 4 for second order, 2 for first) and checks that the error falls.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
INPUT = os.path.join(HERE, "in.impact")

# the paper's parameters (potentials/fazekas2005.params); --ref changes the
# references' copy only
PAR = dict(d=0.9e-3, rho=7.5e3, kn=1e6, gn=1.0, gn_el=0.0, kt=1e4, gt=1.0, mu=0.5, g=9.81)
RUN = dict(PAR)   # what the runs use
REF = dict(PAR)   # what the references use

# integral_0^1 du / sqrt(1 - u^(5/2)) = sqrt(pi) Gamma(7/5) / Gamma(9/10):
# Hertz contact time t_c = 2 HERTZ_I d_max / v0, d_max = (5 m v0^2 / (4 kn))^(2/5)
HERTZ_I = math.sqrt(math.pi) * math.gamma(1.4) / math.gamma(0.9)


def mass(p):
    return p["rho"] * math.pi / 6.0 * p["d"] ** 3


# ---------------------------------------------------------------- references

def normal_ode(beta, n=20000):
    """The law's normal collision in units of d* = (m v0^2/kn)^(2/5) and
    tau = d*/v0: x'' = -max(0, x^1.5 + beta x^0.5 x'), x(0) = 0, x'(0) = 1
    (x the overlap; beta = gn v0/(kn d*) = gn kn^(-3/5) m^(-2/5) v0^(1/5), so
    the restitution depends on the impact speed as v0^(1/5), the
    Kuwabara-Kono / Brilliantov law of this viscoelastic dashpot).  Classic
    RK4 with n steps per elastic contact time; the force vanishes (clamp)
    when x + beta x' <= 0, after which the flight is free.  Converged to
    3e-9 in e, x_max and the duration at n = 20000 (against n = 40000 and
    80000: order 1.5, from the sqrt at x = 0).  Returns the restitution e,
    peak x_max, duration s_end, grid step h, the force f(s_k) and overlap
    x(s_k) on the grid up to the end, and int f x ds."""
    h = 2.0 * HERTZ_I * 1.25 ** 0.4 / n

    def acc(x, v):
        if x <= 0.0:
            return 0.0
        f = math.sqrt(x) * (x + beta * v)
        return -f if f > 0.0 else 0.0

    x, v, s, a = 0.0, 1.0, 0.0, 0.0
    xs, fs = [0.0], [0.0]
    xmax, fx = 0.0, 0.0
    while True:
        k1x, k1v = v, a
        k2x, k2v = v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v)
        k3x, k3v = v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x)
        vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)
        an = acc(xn, vn)
        if v > 0.0 >= vn:
            tau = v / (v - vn) * h
            xmax = x + v * tau + 0.5 * a * tau * tau
        g0, g1 = x + beta * v, xn + beta * vn
        if vn < 0.0 and (g1 <= 0.0 or xn <= 0.0):
            send = s + h * g0 / (g0 - g1)
            xs.append(0.0)
            fs.append(0.0)
            break
        fx += 0.5 * h * (x * (-a) + xn * (-an))
        x, v, a, s = xn, vn, an, s + h
        xs.append(x)
        fs.append(-a)
    t = np.arange(len(fs)) * h
    t[-1] = send
    return dict(e=-vn, xmax=xmax, send=send, s=t, f=np.array(fs), x=np.array(xs), fx=fx)


_normal_cache = {}


def reference_normal(meff, v0, gn, p):
    """dimensional normal collision of the law at impact speed v0 (m/s),
    effective mass meff: e, d_max (m), duration (s), the force history
    F(t) (N) on a grid, int F dt and int F d dt"""
    ds = (meff * v0 * v0 / p["kn"]) ** 0.4
    tau = ds / v0
    beta = gn * v0 / (p["kn"] * ds)
    key = round(beta, 15)
    if key not in _normal_cache:
        _normal_cache[key] = normal_ode(beta)
    r = _normal_cache[key]
    F0 = p["kn"] * ds ** 1.5
    return dict(e=r["e"], dmax=r["xmax"] * ds, tc=r["send"] * tau, t=r["s"] * tau,
                F=r["f"] * F0, J=meff * v0 * (1.0 + r["e"]), Jd=r["fx"] * F0 * ds * tau)


def hertz_elastic(meff, v0, p):
    dmax = (5.0 * meff * v0 * v0 / (4.0 * p["kn"])) ** 0.4
    return dmax, 2.0 * HERTZ_I * dmax / v0


def _expm2(A):
    """exp(A) of a 2x2 matrix: scaling and squaring with a Taylor series"""
    nrm = max(1e-300, np.abs(A).sum(axis=1).max())
    k = max(0, int(math.ceil(math.log2(nrm / 0.25))))
    B = A / 2.0 ** k
    E, T = np.eye(2), np.eye(2)
    for j in range(1, 16):
        T = T @ B / j
        E = E + T
    for _ in range(k):
        E = E @ E
    return E


def reference_tangential(u0, w0, hist, p):
    """Independent integration of the tangential law for a sphere on a flat
    wall (normal +z, contact point at -r z): contact-point velocity
    v = u - r w_y, tangential force F on the sphere in x, u' = F/m,
    w_y' = -r F/I, so v' = F/m_t with m_t = 2m/7 (the wall's torque lever
    arm is r in LAMMPS's GranularModel).  The law in continuous time:
    xi' = v while kt |xi| < mu F_n (else xi = mu F_n/kt sign, the spring
    slips), F = -kt xi - gt v capped at |F| <= mu F_n, with the normal force
    history F_n(t) of reference_normal.  Each step of the normal grid
    (h = t_c/20000, 4-7 ns) is integrated exactly in the phase the contact
    is in: sticking (the linear spring-dashpot: matrix exponential, exact
    for the stiff dashpot, gt/m_t = 1.2e6/s), the spring at its cap (the
    dashpot against a given force: exact exponential) or sliding (force
    mu F_n: exact for F_n linear in the step); the phase is chosen per step,
    so the switches cost O(h): converged to 1e-8 of the incident
    contact-point speed in the rebound velocity and spin (checked against
    h/2 and h/4 at five probes of the sweeps).  Not the scheme of
    the package (no time step dt, no stable-dashpot coefficient).
    Returns u_out, w_out and the tangential impulse."""
    m = mass(p)
    r = 0.5 * p["d"]
    inertia = 0.4 * m * r * r
    mt = 2.0 * m / 7.0
    kt, gt, mu = p["kt"], p["gt"], p["mu"]
    gam = gt / mt
    t, Fn = hist["t"], hist["F"]
    A = np.array([[0.0, 1.0], [-kt / mt, -gam]])
    E = _expm2(A * (t[1] - t[0]))
    xi, v, J = 0.0, u0 - r * w0, 0.0
    for k in range(len(t) - 1):
        h = t[k + 1] - t[k]
        Ek = E if k < len(t) - 2 else _expm2(A * h)
        capb = mu * Fn[k + 1]
        Fm = 0.5 * (Fn[k] + Fn[k + 1])
        # (a) sticking: exact linear spring-dashpot
        xs = Ek[0, 0] * xi + Ek[0, 1] * v
        vs = Ek[1, 0] * xi + Ek[1, 1] * v
        Fs = -kt * xs - gt * vs
        if abs(Fs) <= capb and kt * abs(xs) <= capb:
            J += mt * (vs - v)
            xi, v = xs, vs
            continue
        # (b) the spring at its cap, the dashpot acting on v against the
        # spring's force -sgn mu F_n (exact for F_n constant over the step)
        if kt * abs(xs) > capb:
            sg = 1.0 if xs > 0.0 else -1.0
            if gam * h > 1e-12:
                eh = math.exp(-gam * h)
                vb = v * eh - sg * mu * Fm / gt * (1.0 - eh)
            else:
                vb = v - sg * mu * Fm * h / mt
            Fb = -sg * capb - gt * vb
            if abs(Fb) <= capb * (1.0 + 1e-12):
                J += mt * (vb - v)
                xi, v = sg * capb / kt, vb
                continue
        # (c) sliding: |F| = mu F_n against the trial force's direction
        ft = -kt * xi - gt * v
        sg = 1.0 if ft > 0.0 else -1.0
        F = sg * mu * Fm
        vn = v + F * h / mt
        xi = xi + 0.5 * (v + vn) * h
        if kt * abs(xi) > capb:
            xi = math.copysign(capb / kt, xi)
        J += F * h
        v = vn
    return u0 + J / m, w0 - r * J / inertia, J


# ---------------------------------------------------------------- running

class Ctx:
    def __init__(self, lmp, work, case):
        self.lmp, self.work, self.case = lmp, work, case
        self.figs = []
        self.nrun = 0
        self.trun = 0.0

    def run(self, tag, **var):
        out = os.path.join(self.work, tag)
        cmd = [self.lmp, "-in", INPUT, "-log", "none", "-echo", "none", "-screen", "none",
               "-nocite", "-var", "out", out]
        law = dict(kn=RUN["kn"], gn=RUN["gn"], kt=RUN["kt"], gt=RUN["gt"], mu=RUN["mu"],
                   d=RUN["d"], rho=RUN["rho"])
        law.update(var)
        for k, v in law.items():
            # " -1": a leading "-" would make LAMMPS read a command-line switch
            vals = [repr(x) if isinstance(x, float) else str(x)
                    for x in (v if isinstance(v, (list, tuple)) else [v])]
            cmd += ["-var", k] + [" " + x if x.startswith("-") else x for x in vals]
        t0 = time.time()
        p = subprocess.run(cmd, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=120)
        self.trun += time.time() - t0
        self.nrun += 1
        if p.returncode != 0 or not os.path.exists(out + ".final"):
            print(p.stdout[-3000:])
            print(" ".join(cmd))
            raise SystemExit(f"ANALYTIC {self.case}: ERROR: LAMMPS run {tag} failed "
                             f"(exit {p.returncode})")
        return out

    def fig(self, name, meas, ref, tol, scale=None, note="", coef=None):
        """a figure: |meas - ref| / (scale or |ref|) <= tol; coef = (n, p):
        print the error's coefficient C = err n^p (n steps per contact)"""
        den = abs(ref) if scale is None else scale
        err = abs(meas - ref) / den if den > 0 else abs(meas - ref)
        if coef:
            note = (note + ", " if note else "") + f"n={coef[0]:.0f} C={err * coef[0] ** coef[1]:.3g}"
        ok = err <= tol and math.isfinite(meas)
        self.figs.append(ok)
        rel = "" if scale is None else f" (of {scale:.6g})"
        print(f"FIG {self.case} {name}: measured {meas:.10g} reference {ref:.10g} error "
              f"{err:.3e}{rel} tol {tol:.1e}  {'pass' if ok else 'FAIL'}{'  ' + note if note else ''}")
        return err

    def check(self, name, cond, what):
        self.figs.append(bool(cond))
        print(f"FIG {self.case} {name}: {what}  {'pass' if cond else 'FAIL'}")

    def order(self, name, e1, e2, p, floor):
        """error ratio err(dt)/err(dt/2): expected 2^p; checked only where
        err(dt) is well above the floor (round-off, the reference's error)"""
        if e1 <= 10.0 * floor:
            print(f"INFO {self.case} {name}: errors {e1:.3e} (dt), {e2:.3e} (dt/2): "
                  f"at the floor {floor:.0e}, order not checked")
            return
        ratio = e1 / max(e2, 1e-300)
        lo, hi = 2.0 ** p / 1.6, 2.0 ** p * 1.6
        self.check(name + " order", lo <= ratio <= hi,
                   f"err(dt)/err(dt/2) = {e1:.3e}/{e2:.3e} = {ratio:.2f}, expected "
                   f"{2 ** p:.0f} (order {p}), accepted {lo:.2f}..{hi:.2f}")


def read_final(out):
    lines = open(out + ".final").read().splitlines()
    k = [i for i, s in enumerate(lines) if s.startswith("ITEM: ATOMS")][0]
    return np.array([[float(v) for v in s.split()] for s in lines[k + 1:]])   # id x z vx vz wy


def read_trace(out, natoms):
    """frames of (id x z vx vz wy fx fz) for natoms atoms: array [frame, atom, 8] and steps"""
    lines = open(out + ".trace").read().splitlines()
    L = 9 + natoms
    nf = len(lines) // L
    steps = np.array([int(lines[f * L + 1]) for f in range(nf)])
    data = np.array([[float(v) for v in lines[f * L + 9 + a].split()]
                     for f in range(nf) for a in range(natoms)]).reshape(nf, natoms, 8)
    return steps, data


def crossing(t, g, k):
    """time where g falls through 0 between samples k-1 and k (linear)"""
    return t[k - 1] + (t[k] - t[k - 1]) * g[k - 1] / (g[k - 1] - g[k])


def peak(t, y):
    """maximum of the sampled y, refined by the parabola through the three
    samples around it (error O(dt^3) for a smooth peak)"""
    k = int(np.argmax(y))
    y0, y1, y2 = y[k - 1], y[k], y[k + 1]
    den = y0 - 2.0 * y1 + y2
    return y1 - 0.125 * (y2 - y0) ** 2 / den if den < 0 else y1


# ---------------------------------------------------------------- cases

def case_normal(c, route):
    """Chung & Ooi tests 1-3, MFiX DEM01-02, upstream collision_restitution
    and hertz_normal_impact: head-on impacts from touching at t = 0."""
    pair = route in ("pair", "granular")
    m = mass(RUN)
    meff = 0.5 * m if pair else m
    mref = 0.5 * mass(REF) if pair else mass(REF)
    r = 0.5 * RUN["d"]
    probes = [("elastic 0.8 m/s", 1, 0.8), ("damped 0.8 m/s", 2, 0.8), ("damped 0.05 m/s", 2, 0.05)]
    tmax = max(hertz_elastic(meff, v, RUN)[1] for _, _, v in probes)
    res = {}
    for dt in (1e-7, 5e-8, 1e-6):
        nst = int(1.1 * tmax / dt) + 20
        out = c.run(f"normal_{route}_{dt:g}", contact=route, gn=RUN["gn_el"], gn2=RUN["gn"],
                    dt=dt, nsteps=nst, trace="yes", vt=[0] * 3, vn=[p[2] for p in probes],
                    wy=[0] * 3, ty=[p[1] for p in probes])
        fin = read_final(out)
        steps, tr = read_trace(out, len(fin))
        t = steps * dt
        for j, (name, ty, v0) in enumerate(probes):
            gn = RUN["gn_el"] if ty == 1 else RUN["gn"]
            if pair:
                lo, up = 2 * j, 2 * j + 1
                delta = 2 * r - (tr[:, up, 2] - tr[:, lo, 2])
                w = tr[:, lo, 4] - tr[:, up, 4]          # approach speed
                sep = fin[up, 4] - fin[lo, 4]            # separation speed after
            else:
                delta = r - tr[:, j, 2]
                w = -tr[:, j, 4]
                sep = fin[j, 4]
            g = RUN["kn"] * delta + gn * w       # F_n > 0 iff g > 0 (and delta > 0)
            kp = int(np.argmax(delta))
            kend = kp + int(np.argmax((g[kp:] <= 0.0) | (delta[kp:] <= 0.0)))
            res[(dt, j)] = dict(tc=crossing(t, np.minimum(g, RUN["kn"] * delta), kend),
                                dmax=peak(t, delta), e=sep / v0)

    for j, (name, ty, v0) in enumerate(probes):
        if ty == 1:
            dmax, tc = hertz_elastic(mref, v0, REF)
            rf = dict(tc=tc, dmax=dmax, e=1.0)
            if REF["gn_el"] > 0:
                n = reference_normal(mref, v0, REF["gn_el"], REF)
                rf = dict(tc=n["tc"], dmax=n["dmax"], e=n["e"])
            src = "Hertz"
        else:
            n = reference_normal(mref, v0, REF["gn"], REF)
            rf = dict(tc=n["tc"], dmax=n["dmax"], e=n["e"])
            src = "ODE"
        # Tolerances, from the order of velocity Verlet: with n = t_c/dt
        # steps per contact the error is C/n^2 for the elastic (conservative)
        # collision and C/n for the damped one (the dashpot acts with the
        # half-step velocity: first order).  Measured C, the same on all
        # four routes and from n = 60 to 2800 (dt = 1e-6 ... 5e-8 s):
        # elastic duration 0.52, peak 0.47-0.50, 1 - e up to 0.11 (the
        # exit energy oscillates with the phase of the last step: no order
        # check); damped duration 0.015-0.043, peak 0.008-0.027, e up to
        # 0.007 (the first-order term of e nearly cancels between loading
        # and unloading: its error falls by 3.4-4.9 per halving, and changes
        # sign near dt = 2e-8 s; no order check).  Tolerance K/n^p with K =
        # 1.0, 1.0, 0.3 (elastic duration, peak, e) and 0.1, 0.1, 0.02
        # (damped): 2-3 times the largest C.  The ODE reference is good to
        # 1e-9 (case normal's n >= 60 gives tolerances >= 2e-6), Hertz
        # theory is exact.
        p = 2 if ty == 1 else 1
        for q, label, K in (("tc", "duration", 1.0 if p == 2 else 0.1),
                            ("dmax", "peak overlap", 1.0 if p == 2 else 0.1),
                            ("e", "restitution", 0.3 if p == 2 else 0.02)):
            errs = []
            for dt in (1e-7, 5e-8, 1e-6):
                nper = rf["tc"] / dt
                tol = K / nper ** p
                if q == "e" and ty == 1:
                    errs.append(c.fig(f"{name} {label} dt={dt:g}", res[(dt, j)][q], rf[q], tol,
                                      scale=1.0, note="energy conservation", coef=(nper, p)))
                else:
                    errs.append(c.fig(f"{name} {label} dt={dt:g}", res[(dt, j)][q], rf[q], tol,
                                      note=f"ref {src}", coef=(nper, p)))
            if q != "e":
                c.order(f"{name} {label}", errs[0], errs[1], p, 1e-9)


WALL_SWEEPS = {
    # Chung & Ooi test 4: constant resultant speed 0.8 m/s, incidence 5-85 deg
    "resultant": [(0.8 * math.sin(math.radians(a)), 0.8 * math.cos(math.radians(a)), 0.0)
                  for a in (5, 15, 30, 45, 60, 70, 80, 85)],
    # test 5: constant normal speed 0.2 m/s, tangential speeds (tan = vt/vn 0.1 ... 10)
    "normal": [(0.2 * tn, 0.2, 0.0) for tn in (0.1, 0.5, 1.5, 3.0, 5.0, 10.0)],
    # test 6: constant normal speed 0.2 m/s, no tangential speed, spins
    # r w = 0.045 ... 4.5 m/s
    "spin": [(0.0, 0.2, w) for w in (100.0, 1000.0, 2000.0, 5000.0, 10000.0)],
}


def sweep_probes():
    pr = []
    for sw, lst in WALL_SWEEPS.items():
        for k, (vt, vn, wy) in enumerate(lst):
            pr.append((sw, k, vt, vn, wy))
    return pr


def case_oblique(c, route, tdamp):
    """Chung & Ooi tests 4, 5, 6 on a wall; every probe of the three sweeps
    in one run per time step"""
    m = mass(RUN)
    r = 0.5 * RUN["d"]
    mref, rref = mass(REF), 0.5 * REF["d"]
    mt = 2.0 * mref / 7.0
    pr = sweep_probes()
    tmax = max(hertz_elastic(m, p[3], RUN)[1] for p in pr)
    meas = {}
    for dt in (1e-7, 5e-8):
        nst = int(1.05 * tmax / dt) + 20
        out = c.run(f"oblique_{route}_{tdamp}_{dt:g}", contact=route, tdamp=tdamp, dt=dt,
                    nsteps=nst, vt=[p[2] for p in pr], vn=[p[3] for p in pr],
                    wy=[p[4] for p in pr], ty=[1] * len(pr))
        meas[dt] = read_final(out)
    print(f"INFO {c.case}: sweep    vt_in    vn_in     w_in  |    e     theta_in theta_out "
          f"r w_out    Psi1     Psi2    (dt = 1e-7 s)")
    # Tolerances, per probe (n = t_c/dt steps per contact, a = gt dt/m_t):
    #  * e against the ODE: the damped normal impact of case normal,
    #    first order, 0.02/n (n = 700-1500 here at 1e-7 s: 1.3e-5 to 3e-5);
    #  * |J_t/J_n| = mu where the contact slides throughout: the discrete
    #    law caps |F_t| at mu F_n at every step, so the ratio is exact up
    #    to the round-off of the velocity differences: 1e-9;
    #  * u_out and r w_out against the rigid-body sliding limit (upstream
    #    oblique_impact / spin_impact): exact given e, so their error is
    #    mu vn (2.5 mu vn for r w) times the error of e, relative to the
    #    incident contact-point speed |v_c,in|: 2.5 mu vn e (0.02/n)/|v_c,in|;
    #  * u_out and r w_out against the continuous law, relative to
    #    |v_c,in|: the stick phases depend on the tangential dashpot, which
    #    acts with half-step velocities (literal) or through gt_eff = m_t
    #    (1 - exp(-a))/dt (stable, a = 0.12 at 1e-7 s): first order in a;
    #    measured up to 5.7e-3 a (stable), 2.9e-3 a (literal): tol 0.02 a
    #    (2.4e-3 at 1e-7 s); the reference is good to 1e-8.
    #  * the same, extrapolated (Richardson) to dt = 0 from the two runs:
    #    2 M(dt/2) - M(dt) cancels the first-order term, leaving the O(a^2)
    #    one.  Measured |2 M(dt/2) - M(dt) - ref| / |v_c,in| over all 19
    #    probes with dt = 2e-7, 1e-7, 5e-8, 2.5e-8 s: it falls by 2.7 and
    #    3.7 per halving (stable: second order), C2 = err / a^2 (a at the
    #    larger dt) 6e-4, 9.2e-4, 1.0e-3 for the three pairs (stable, r w
    #    at 5 deg), up to 2.8e-4 (literal, whose second-order term changes
    #    sign); tol 3e-3 a^2 (4.5e-5 at a = 0.122), 3 times the largest C2.  This is the figure that sees
    #    the sticking branch's dashpot: a 10 % error in gt moves the
    #    reference by up to 1.5e-3 of |v_c,in| (inside 0.02 a above), kt
    #    by at most 5e-5 (the paper's tangential dashpot is 5.5 x critical
    #    for m_t: the spring hardly stretches, kt is nearly unobservable
    #    in the rebound; measured with --ref, see doc/hardening.rst).
    worst = {}
    table = []
    for i, (sw, k, vt, vn, wy) in enumerate(pr):
        nref = reference_normal(mref, vn, REF["gn"], REF)
        e_ref = nref["e"]
        u_ref, w_ref, _ = reference_tangential(vt, wy, nref, REF)
        vc_in = vt - r * wy
        sc = abs(vc_in)
        # rigid-body sliding limit: the contact point slides throughout iff
        # |v_c,in| >= (7/2) mu (1 + e) vn (for a solid sphere, I = 2/5 m r^2)
        slides = sc > 3.5 * REF["mu"] * (1.0 + e_ref) * vn * 1.05
        sgn = 1.0 if vc_in > 0 else -1.0
        u_rb = vt - sgn * REF["mu"] * (1.0 + e_ref) * vn
        w_rb = wy + sgn * 2.5 * REF["mu"] * (1.0 + e_ref) * vn / rref
        for dt in (1e-7, 5e-8):
            f = meas[dt][i]
            e, u, w = f[4] / vn, f[3], f[5]
            Jn, Jt = m * (f[4] + vn), m * (u - vt)
            tol_e = 0.02 / (nref["tc"] / dt)
            a = REF["gt"] * dt / mt
            figs = dict(e=(e, e_ref, tol_e, None), u=(u, u_ref, 0.02 * a, sc),
                        w=(r * w, rref * w_ref, 0.02 * a, sc))
            if slides:
                tol_rb = 2.5 * REF["mu"] * vn * e_ref * tol_e / sc
                figs.update(ratio=(abs(Jt / Jn), REF["mu"], 1e-9, None),
                            urb=(u, u_rb, tol_rb, sc), wrb=(r * w, rref * w_rb, tol_rb, sc))
            for q, (mv, rv, tol, scale) in figs.items():
                err = abs(mv - rv) / (scale if scale else abs(rv))
                wq = worst.setdefault((sw, dt, q), dict(err=0.0, x=-1.0))
                wq["maxerr"] = max(wq.get("maxerr", 0.0), err)
                if err / tol >= wq["x"]:
                    wq.update(err=err, x=err / tol, fig=(mv, rv, tol, scale, vt, vn, wy))
            if dt == 5e-8:
                f1 = meas[1e-7][i]
                a1 = REF["gt"] * 1e-7 / mt
                for q, mv, rv in (("uR", 2.0 * u - f1[3], u_ref),
                                  ("wR", 2.0 * r * w - r * f1[5], rref * w_ref)):
                    tol = 3e-3 * a1 * a1
                    err = abs(mv - rv) / sc
                    wq = worst.setdefault((sw, 0.0, q), dict(err=0.0, x=-1.0))
                    if err / tol >= wq["x"]:
                        wq.update(err=err, x=err / tol, fig=(mv, rv, tol, sc, vt, vn, wy))
            if dt == 1e-7:
                th_in = math.degrees(math.atan2(vt, vn))
                th_out = math.degrees(math.atan2(u, f[4]))
                psi1 = 2.0 * vc_in / (REF["mu"] * (1.0 + e_ref) * vn)
                psi2 = 2.0 * (u - r * w) / (REF["mu"] * (1.0 + e_ref) * vn)
                table.append((psi1, psi2, slides))
                print(f"INFO {c.case}: {sw:9s}{vt:7.4f} {vn:7.4f} {wy:8.1f} | {e:.6f} "
                      f"{th_in:7.2f} {th_out:8.3f} {r * w:9.5f} {psi1:8.3f} {psi2:8.3f}"
                      f"{'  sliding' if slides else ''}")
    labels = (("e", "normal restitution vs ODE"), ("ratio", "sliding |J_t/J_n| = mu"),
              ("urb", "sliding u_out vs rigid body"), ("wrb", "sliding r w_out vs rigid body"),
              ("u", "u_out vs continuous law"), ("w", "r w_out vs continuous law"))
    for sw in WALL_SWEEPS:
        for dt in (1e-7, 5e-8):
            for q, label in labels:
                if (sw, dt, q) not in worst:
                    continue
                mv, rv, tol, scale, vt, vn, wy = worst[(sw, dt, q)]["fig"]
                c.fig(f"{sw} sweep {label} dt={dt:g}", mv, rv, tol, scale=scale,
                      note=f"worst probe vt={vt:.4g} vn={vn:.4g} w={wy:g}")
        for q, label in (("uR", "u_out extrapolated to dt=0 vs continuous law"),
                         ("wR", "r w_out extrapolated to dt=0 vs continuous law")):
            mv, rv, tol, scale, vt, vn, wy = worst[(sw, 0.0, q)]["fig"]
            c.fig(f"{sw} sweep {label} (2 M(5e-8) - M(1e-7))", mv, rv, tol, scale=scale,
                  note=f"worst probe vt={vt:.4g} vn={vn:.4g} w={wy:g}")
        for q in ("u", "w"):
            c.order(f"{sw} sweep {dict(labels)[q]} (largest error)",
                    worst[(sw, 1e-7, q)]["maxerr"], worst[(sw, 5e-8, q)]["maxerr"], 1, 1e-7)
    # Shape of the published curves (Chung & Ooi 2011, tests 4-6; Maw,
    # Barber & Fawcett 1976): in the normalised angles
    # Psi1 = 2 v_c,in/(mu (1+e) vn) and Psi2 = 2 v_c,out/(mu (1+e) vn)
    # the sliding branch is the line Psi2 = Psi1 - 7 (rigid body, here to
    # the O(dt) error of e: dPsi2 = 7 de/(1+e), tol 3.5 x 0.02/n = 1e-4 at
    # n >= 700); below |Psi1| = 7 the contact sticks
    # and rolls off: with the paper's strongly overdamped tangential
    # spring-dashpot (gt = 5.5 x critical for m_t) the contact point leaves
    # with |Psi2| < 0.05 |Psi1|, slightly reversed (Psi2 Psi1 <= 0: the
    # spring gives back its displacement), where an undamped Hertz-Mindlin
    # contact reverses by up to ~0.4 Psi1 (Maw et al.).
    slide_dev = max(abs(p2 - (p1 - 7.0 * math.copysign(1.0, p1))) for p1, p2, s in table if s)
    stick = [(p1, p2) for p1, p2, s in table if not s and abs(p1) < 6.0]
    stick_ratio = max(abs(p2 / p1) for p1, p2 in stick)
    reversed_ = all(p2 * p1 <= 0.0 for p1, p2 in stick)
    c.fig("shape: sliding branch Psi2 = Psi1 - 7 (max |deviation|)", slide_dev, 0.0, 1e-4,
          scale=1.0)
    c.check("shape: sticking branch rolls off (|Psi2/Psi1| < 0.05), reversed (Psi2 Psi1 <= 0)",
            stick_ratio < 0.05 and reversed_,
            f"max |Psi2/Psi1| = {stick_ratio:.4f} over {len(stick)} probes with |Psi1| < 6, "
            f"all reversed: {reversed_}")


def case_slide(c, route, tdamp):
    """Sphere-sphere impacts in the sliding regime, Chung & Ooi test 7
    style: two equal spheres at constant normal speed vn, both spinning
    with w about y, so that their contact points slide past each other at
    2 r w.  The law's claims checked: the contact slides at every step
    (|F_t| = mu F_n), each sphere's spin changes by mu int F_n (r -
    delta/2) dt / I (LAMMPS GranularModel's lever arm r - delta/2), which
    is less than the rigid-body mu J_n r / I by int F_n delta dt /
    (2 r J_n) (from the 1-D ODE: 0.16 % at 0.05 m/s, 0.49 % at 0.2 m/s).
    Unlike the wall, the line of centres turns during the contact as the
    spheres gain opposite tangential velocities (by 2.9e-3 rad at 0.05 m/s,
    8.8e-3 rad at 0.2 m/s), so the collision is not the 1-D impact of
    rigid-body theory: the normal impulse (-0.03 %, -0.10 %), e (+0.16 %,
    +0.49 %) and the tangential rebound (-0.2 %, -0.6 %) differ from it at
    first order in that angle (printed, not tested; the wall cases test
    them).  (Sliding driven
    by a tangential velocity would move the spheres past each other by ~10
    d_max: ~0.4 rad at 0.8 m/s.)"""
    m = mass(RUN)
    r = 0.5 * RUN["d"]
    mref, rref = mass(REF), 0.5 * REF["d"]
    iref = 0.4 * mref * rref * rref
    # slides throughout iff 2 r w > (7/2) mu (1+e) vn (the two spheres'
    # translation and rotation, lever arms ~r): w > 190/s at 0.05 m/s,
    # 760/s at 0.2 m/s
    pr = [(0.05, 300.0), (0.05, 1000.0), (0.2, 3000.0)]
    tmax = max(hertz_elastic(0.5 * m, vn, RUN)[1] for vn, _ in pr)
    for dt in (1e-7, 5e-8):
        nst = int(1.1 * tmax / dt) + 20
        out = c.run(f"slide_{route}_{tdamp}_{dt:g}", contact=route, tdamp=tdamp, dt=dt,
                    nsteps=nst, trace="yes", vt=[0] * len(pr), vn=[p[0] for p in pr],
                    wy=[p[1] for p in pr], ty=[1] * len(pr))
        fin = read_final(out)
        steps, tr = read_trace(out, len(fin))
        for k, (vn, w0) in enumerate(pr):
            lo, up = 2 * k, 2 * k + 1
            dx = tr[:, up, 1] - tr[:, lo, 1]
            dz = tr[:, up, 2] - tr[:, lo, 2]
            dist = np.hypot(dx, dz)
            nx, nz = dx / dist, dz / dist
            fx, fz = tr[:, up, 6], tr[:, up, 7]        # contact force on the upper sphere
            Fn = fx * nx + fz * nz
            Ft = np.abs(fx * nz - fz * nx)
            on = Fn > 0.0
            delta = 2 * r - dist
            # impulses: velocity Verlet kicks each step's force for dt in all
            Jn = np.sum(Fn[on]) * dt
            Jd = np.sum(Fn[on] * delta[on]) * dt
            slip = np.max(np.abs(Ft[on] - REF["mu"] * Fn[on]) / (REF["mu"] * Fn[on]))
            turn = math.atan2(nx[on][-1], nz[on][-1])
            n = reference_normal(0.5 * mref, vn, REF["gn"], REF)
            lab = f"vn={vn:g} w={w0:g}"
            nper = n["tc"] / dt
            # Tolerances.  Sliding at every contact step: the law caps |F_t|
            # at mu F_n exactly, but F_n and F_t are measured here against
            # the line of centres, and the law (as LAMMPS's linear_history)
            # leaves the spring xi unrotated while its normal component
            # changes the force by < 1e-10 mu F_n (membrane_contact.h): the
            # tangential force may lean out of the contact plane by that
            # much, so the measured |F_t|/(mu F_n) - 1 is bounded by
            # 1e-10 mu (+ round-off): tol 1e-10.  Measured 6e-16 to 9e-16
            # with the paper's gt (the dashpot, in the plane, dominates the
            # force), up to 2.5e-12 with --run gt=0 (the spring alone; an
            # earlier tol of 1e-12, "round-off", failed there although the
            # contact slides at every step).  The spin change
            # against the measured normal impulse with the law's lever arm:
            # exact for velocity Verlet's kicks, 1e-9.  The lever-arm
            # correction int F_n delta / (2 r J_n) (2e-3, 5e-3) against the
            # 1-D ODE: a ratio of two integrals of the force, where the
            # turn of the normal cancels at first order (measured: 2e-5
            # and 4e-5 of it at turns 2.9e-3 and 8.8e-3 rad, ~2 turn^2),
            # plus the first-order error of the damped impact (0.1/n, as
            # case normal's duration and peak): tol 0.1/n + 3 turn^2.
            for side, j in (("upper", up), ("lower", lo)):
                dw = w0 - fin[j, 5]
                c.fig(f"{lab} {side} spin change = mu int F_n (r - delta/2) dt / I dt={dt:g}", dw,
                      REF["mu"] * (rref * Jn - 0.5 * Jd) / iref, 1e-9)
            c.fig(f"{lab} sliding at every step max|F_t/(mu F_n) - 1| dt={dt:g}", slip, 0.0, 1e-10,
                  scale=1.0)
            corr = 0.5 * Jd / (r * Jn)
            corr_ref = 0.5 * n["Jd"] / (rref * n["J"])
            c.fig(f"{lab} lever-arm correction 1 - dw/dw_rigid dt={dt:g}", corr, corr_ref,
                  0.1 / nper + 3.0 * turn * turn, note=f"turn {turn:.1e} rad")
            vrx, vrz = fin[up, 3] - fin[lo, 3], fin[up, 4] - fin[lo, 4]
            e = (vrx * nx[on][-1] + vrz * nz[on][-1]) / vn
            ut = vrx * nz[on][-1] - vrz * nx[on][-1]
            print(f"INFO {c.case}: {lab} dt={dt:g}: normal impulse {Jn:.6e} (1-D {n['J']:.6e}, "
                  f"{(Jn / n['J'] - 1) * 100:+.3f} %), e {e:.6f} (1-D {n['e']:.6f}), relative "
                  f"tangential speed {ut:.6f} (rigid body {REF['mu'] * (1 + n['e']) * vn:.6f}), "
                  f"turn {turn:.2e} rad")


def case_roll(c, route, tdamp):
    """MFiX DEM04 / upstream slip_cessation: a sphere at rest on the wall
    under gravity (at its static overlap (m g/kn)^(2/3), so that the normal
    force is m g from the start) launched with speed u0 along x and spin w0
    about y.  Its contact point slides at v_c = u - r w, friction mu m g
    decelerates u by mu g and turns w by (5/2) mu g / r, v_c falls by
    (7/2) mu g until it stops at t = 2 |v_c0| / (7 mu g); then the sphere
    rolls with u = r w = (5 u0 + 2 r w0)/7 (the angular momentum about the
    contact point, m u + I w / r, is conserved: friction acts there)."""
    m = mass(RUN)
    r = 0.5 * RUN["d"]
    g = RUN["g"]
    ds = (m * g / RUN["kn"]) ** (2.0 / 3.0)
    # forward slip without spin, forward with backspin, backward slip
    probes = [(0.1, 0.0), (0.1, -100.0), (0.05, 300.0)]
    rref, gref, muref = 0.5 * REF["d"], REF["g"], REF["mu"]
    tmax = max(2.0 * abs(u - r * w) / (7.0 * RUN["mu"] * g) for u, w in probes)
    # one time step, the paper's: the results are exact at any dt (below)
    for dt in (1e-6,):
        nst = int(1.3 * tmax / dt)
        tev = 5
        out = c.run(f"roll_{route}_{tdamp}_{dt:g}", contact=route, tdamp=tdamp, dt=dt,
                    nsteps=nst, grav=g, dz=repr(ds), trace="yes", tevery=tev,
                    vt=[p[0] for p in probes], vn=[0] * 3, wy=[p[1] for p in probes], ty=[1] * 3)
        fin = read_final(out)
        steps, tr = read_trace(out, len(probes))
        t = steps * dt
        for j, (u0, w0) in enumerate(probes):
            u, w = tr[:, j, 3], tr[:, j, 5]
            vc = u - r * w
            s0 = 1.0 if u0 - r * w0 > 0 else -1.0
            # the sliding phase: samples from 5 % to 95 % of the way to the
            # stop (away from the start's first step and the stop itself);
            # v_c(t), u(t), w(t) are straight lines there
            sl = (s0 * vc > 0.05 * abs(vc[0])) & (s0 * vc < 0.95 * abs(vc[0])) & (t < tmax)
            pc = np.polyfit(t[sl], vc[sl], 1)
            pu = np.polyfit(t[sl], u[sl], 1)
            pw = np.polyfit(t[sl], r * w[sl], 1)
            vc0 = u0 - rref * w0
            lab = f"u0={u0:g} w0={w0:g}"
            # Tolerances.  While it slides the forces are constant (m g and
            # mu m g, the dashpot saturated from the first step) and
            # velocity Verlet integrates constant forces exactly: the slopes
            # and the stop of the fitted lines are exact to round-off
            # (measured 1e-13 to 1e-11): tol 1e-9.  The final state:
            # m u + I w / r is conserved exactly, and the slip left after
            # the stop decays through the overdamped tangential
            # spring-dashpot (measured |u - r w| < 1e-12 u0 at the end):
            # tol 1e-9 of u0.
            c.fig(f"{lab} sliding deceleration du/dt dt={dt:g}", pu[0], -s0 * muref * gref, 1e-9,
                  note="-mu g")
            c.fig(f"{lab} sliding spin-up r dw/dt dt={dt:g}", pw[0], s0 * 2.5 * muref * gref, 1e-9,
                  note="(5/2) mu g")
            c.fig(f"{lab} time to rolling dt={dt:g}", -pc[1] / pc[0],
                  2.0 * abs(vc0) / (7.0 * muref * gref), 1e-9, note="2|v_c0|/(7 mu g)")
            uref = (5.0 * u0 + 2.0 * rref * w0) / 7.0
            c.fig(f"{lab} final speed dt={dt:g}", fin[j, 3], uref, 1e-9, scale=u0,
                  note="(5 u0 + 2 r w0)/7")
            c.fig(f"{lab} final spin r w dt={dt:g}", r * fin[j, 5], uref, 1e-9, scale=u0,
                  note="rolling: r w = u")


def cases():
    cs = {}
    for rt in ("wallgran", "platen", "pair", "granular"):
        cs[f"normal_{rt}"] = (case_normal, (rt,))
    for rt in ("wallgran", "platen"):
        for td in ("stable", "literal"):
            cs[f"oblique_{rt}_{td}"] = (case_oblique, (rt, td))
            cs[f"roll_{rt}_{td}"] = (case_roll, (rt, td))
    for rt in ("pair", "granular"):
        for td in ("stable", "literal"):
            cs[f"slide_{rt}_{td}"] = (case_slide, (rt, td))
    return cs


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--case", default="all")
    ap.add_argument("--keep", default=None, help="keep the run files in this folder")
    ap.add_argument("--ref", action="append", default=[], help="NAME=VALUE for the references")
    ap.add_argument("--run", action="append", default=[], help="NAME=VALUE for the runs")
    a = ap.parse_args()
    for opt, dst in ((a.ref, REF), (a.run, RUN)):
        for s in opt:
            k, v = s.split("=")
            if k not in PAR:
                raise SystemExit(f"unknown parameter {k}; parameters: {' '.join(PAR)}")
            dst[k] = float(v)
            print(f"NOTE: parameter {k}: references {REF[k]}, runs {RUN[k]}")
    cs = cases()
    names = list(cs) if a.case == "all" else a.case.split(",")
    work = a.keep or tempfile.mkdtemp(prefix="analytic_")
    os.makedirs(work, exist_ok=True)
    nfail, ntot = 0, 0
    t0 = time.time()
    try:
        for name in names:
            if name not in cs:
                raise SystemExit(f"unknown case {name}; cases: {' '.join(cs)}")
            fn, args = cs[name]
            c = Ctx(os.path.abspath(a.lmp), work, name)
            tc = time.time()
            fn(c, *args)
            nf = c.figs.count(False)
            nfail += nf
            ntot += len(c.figs)
            print(f"INFO {name}: {c.nrun} LAMMPS runs {c.trun:.1f} s, case {time.time() - tc:.1f} s")
            if nf:
                print(f"ANALYTIC {name}: {nf} of {len(c.figs)} figures FAIL")
            else:
                print(f"ANALYTIC {name}: all {len(c.figs)} figures pass")
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)
    if len(names) > 1:
        print(f"ANALYTIC total: {ntot - nfail} of {ntot} figures pass, {time.time() - t0:.1f} s")
    sys.exit(1 if nfail else 0)


if __name__ == "__main__":
    main()
