#!/usr/bin/python3
"""Energy balance of a triaxial run from the file written by
examples/triaxial/in.energy (in.run -var energy yes, or the hardening scene).

    tools/energy_balance.py energy.run_c.dat [--dt 1e-6] [--plot out.png]

Balance (all terms since the first line of the file):
    stored = kinetic energy of the atoms (translation + rotation) and of the
             platens + elastic energy of the grain contacts, the platen
             contacts and the membrane springs
    dissipated = pair contacts + platen contacts + membrane dashpots
    work = pressure forces + platen drives + seals
    residual = d(stored) + dissipated - work
Prints the terms at the end and the largest |residual| relative to the energy
turned over (|work| + dissipated); with --plot, the terms against the step.
"""

import argparse
import sys

import numpy as np

COLS = ("step ke erot epair ebond dpair pbond wpress pV bot_ke bot_w bot_el bot_d bot_seal "
        "top_ke top_w top_el top_d top_seal").split()


def load(path):
    """the file as a dict of columns, and the steps between its lines"""
    e = np.loadtxt(path, comments="#", ndmin=2)
    # a continued run appends; a line repeated at a restart is kept once
    _, keep = np.unique(e[:, 0], return_index=True)
    e = e[np.sort(keep)]
    every = int(np.median(np.diff(e[:, 0]))) if len(e) > 1 else 1
    return {k: e[:, i] for i, k in enumerate(COLS)}, every


def stored(e):
    return (e["ke"] + e["erot"] + e["epair"] + e["ebond"] + e["bot_el"] + e["top_el"]
            + e["bot_ke"] + e["top_ke"])


def bond_dissipated(e, dt, every):
    """the membrane dashpots' dissipation since the first line: each line holds
    the power averaged over the `every` steps that end at it (every = 1: the
    power at that step, integrated with the trapezoid rule)"""
    p, steps = e["pbond"], e["step"]
    if every == 1:
        inc = 0.5 * (p[1:] + p[:-1]) * dt * np.diff(steps)
    else:
        inc = p[1:] * dt * np.diff(steps)
    return np.concatenate(([0.0], np.cumsum(inc)))


def balance(e, dt, every):
    S = stored(e) - stored(e)[0]
    D = {"pair": e["dpair"] - e["dpair"][0], "membrane": bond_dissipated(e, dt, every),
         "platens": (e["bot_d"] + e["top_d"]) - (e["bot_d"] + e["top_d"])[0]}
    W = {"pressure": e["wpress"] - e["wpress"][0],
         "drives": (e["bot_w"] + e["top_w"]) - (e["bot_w"] + e["top_w"])[0],
         "seals": (e["bot_seal"] + e["top_seal"]) - (e["bot_seal"] + e["top_seal"])[0]}
    Dsum, Wsum = sum(D.values()), sum(W.values())
    resid = S + Dsum - Wsum
    scale = np.abs(Wsum).max() + Dsum[-1]
    return {"stored": S, "dissipated": D, "work": W, "residual": resid, "scale": scale,
            "rel": np.abs(resid).max() / scale if scale > 0 else float("inf")}


def summary(b):
    D, W = b["dissipated"], b["work"]
    return (f"stored {b['stored'][-1]:+.4e} J; dissipated pair {D['pair'][-1]:.4e}, membrane "
            f"{D['membrane'][-1]:.4e}, platens {D['platens'][-1]:.4e} J; work pressure "
            f"{W['pressure'][-1]:+.4e}, drives {W['drives'][-1]:+.4e}, seals {W['seals'][-1]:+.4e} J; "
            f"max |residual| {np.abs(b['residual']).max():.3e} J = {b['rel']:.3e} of the energy "
            f"turned over ({b['scale']:.4e} J)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--dt", type=float, default=1e-6, help="time step (s; default 1e-6)")
    ap.add_argument("--plot", help="PNG file of the terms against the step")
    a = ap.parse_args()
    e, every = load(a.file)
    dt = a.dt
    b = balance(e, dt, every)
    print(f"{a.file}: steps {int(e['step'][0])} to {int(e['step'][-1])}: " + summary(b))
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.5))
        s = e["step"]
        ax.plot(s, b["stored"], label="stored (kinetic + elastic)")
        for k, v in b["dissipated"].items():
            ax.plot(s, v, label=f"dissipated: {k}")
        for k, v in b["work"].items():
            ax.plot(s, v, "--", label=f"work: {k}")
        ax.plot(s, b["residual"], "k", lw=2, label="residual")
        ax.set_xlabel("step")
        ax.set_ylabel("energy since the first line (J)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)
        print(f"wrote {a.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
