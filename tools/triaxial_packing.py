#!/usr/bin/env python3
"""Volume fraction of a prepared triaxial sample, whole and in its core.

    /usr/bin/python3 tools/triaxial_packing.py OUTDIR [--json PATH] [--layers 2]

Reads OUTDIR/prep.data (write_data of in.prepare: atom_style hybrid sphere
bond, grains of type 1, membrane nodes of type 2) and OUTDIR/prep.vars (H0).
The sample: the cylinder of radius Rc = (the nodes' mean axis distance) -
d_node/2 (the membrane's inner side) between the platens, z in [0, H0].
Reports
  f_sample  grain volume / (pi Rc^2 H0)
  f_core    the grains' volume inside the core cylinder r < Rc - L d,
            L d < z < H0 - L d (d the mean grain diameter, L = --layers),
            over the core's volume: the packing away from the walls, where
            the membrane and the platens order and thin the first layers
  profile   the volume fraction in 10 radial shells of equal width, over
            L d < z < H0 - L d
The grains' volume inside a region is exact for the grains wholly inside or
outside it and sampled (4000 random points per grain, the same seed every
time) for the grains the region's boundary cuts."""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from triaxial_analysis import read_vars  # noqa: E402


def read_data(path):
    with open(path) as f:
        lines = f.readlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("Atoms"))
    rows = []
    for l in lines[i + 2:]:
        if not l.strip():
            if rows:
                break
            continue
        v = l.split()
        rows.append([float(v[1]), float(v[2]), float(v[3]), float(v[4]), float(v[5])])
    return np.array(rows)   # type x y z diameter


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--json", default=None)
    ap.add_argument("--layers", type=float, default=2.0)
    a = ap.parse_args()
    atoms = read_data(os.path.join(a.outdir, "prep.data"))
    pv = read_vars(os.path.join(a.outdir, "prep.vars"))
    H0 = pv["H0"]
    g = atoms[atoms[:, 0] == 1]
    n = atoms[atoms[:, 0] == 2]
    xg, rg = g[:, 1:4], 0.5 * g[:, 4]
    d = 2 * rg.mean()
    Rc = np.hypot(n[:, 1], n[:, 2]).mean() - 0.5 * n[:, 4].mean()
    gen = np.random.default_rng(20051)
    u = gen.normal(size=(4000, 3))
    u *= (gen.random(4000) ** (1 / 3) / np.linalg.norm(u, axis=1))[:, None]
    vg = 4.0 / 3.0 * np.pi * rg ** 3

    def region_fraction(rlo, rhi, zlo, zhi):
        rho = np.hypot(xg[:, 0], xg[:, 1])
        whole = (rho - rg >= rlo) & (rho + rg <= rhi) & (xg[:, 2] - rg >= zlo) & (xg[:, 2] + rg <= zhi)
        out = (rho + rg <= rlo) | (rho - rg >= rhi) | (xg[:, 2] + rg <= zlo) | (xg[:, 2] - rg >= zhi)
        cut = ~whole & ~out

        def inside(p):
            rp = np.hypot(p[:, 0], p[:, 1])
            return (rp >= rlo) & (rp <= rhi) & (p[:, 2] >= zlo) & (p[:, 2] <= zhi)
        vol = vg[whole].sum() + sum(np.count_nonzero(inside(c + rr * u)) / len(u) * v
                                    for c, rr, v in zip(xg[cut], rg[cut], vg[cut]))
        return vol / (np.pi * (rhi ** 2 - rlo ** 2) * (zhi - zlo))

    L = a.layers * d
    res = {"H0": H0, "Rc": float(Rc), "d_mean": float(d), "layers": a.layers,
           "n_grains": int(len(g)),
           "f_sample": float(vg.sum() / (np.pi * Rc ** 2 * H0)),
           "f_core": float(region_fraction(0.0, Rc - L, L, H0 - L)),
           "f0_prep_vars": pv.get("f0"), "f0mem_prep_vars": pv.get("f0mem")}
    edges = np.linspace(0.0, Rc, 11)
    res["profile"] = {"r_mid": [float(0.5 * (edges[k] + edges[k + 1])) for k in range(10)],
                      "f": [float(region_fraction(edges[k], edges[k + 1], L, H0 - L)) for k in range(10)]}
    print("f_sample %.4f  f_core %.4f (%g d from the walls)  radial: %s" % (
        res["f_sample"], res["f_core"], a.layers, " ".join("%.3f" % v for v in res["profile"]["f"])))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
