#!/usr/bin/env python3
"""Initial grain configuration of the triaxial preparation (Fazekas et al.).

Random sequential placement of N spheres with Gaussian diameters (mean 0.9 mm,
sd 0.025 mm, truncated at +-4 sd) inside a vertical cylinder of radius Rc
(the hard cylinder of the preparation, axis = z axis) between z = 0 and z = Hc
(about three times the final height).  A new sphere is accepted when it is
fully inside the cylinder and its overlap with every sphere already placed is
at most `--max-overlap` (default 0.01) of the pair's mean diameter.

Writes a LAMMPS data file for `atom_style hybrid sphere bond`
(atom-ID type x y z diameter density molecule-ID), molecule 0, with zero
velocities (the input script sets the contraction velocity v_c z / H0), and
the header counts for the bonds of the membrane read later with read_data
add append (atom types, bond types).

    /usr/bin/python3 tools/triaxial_sample.py --grains 422 --radius 2.625e-3 \
        --height 34.5e-3 -o data.grains

Prints N, the diameters' statistics and the overlap actually reached.
"""
import argparse
import math
import sys

import numpy as np


def truncated_normal(rng, n, mean, sd, cut):
    out = np.empty(0)
    while out.size < n:
        x = rng.normal(mean, sd, size=2 * (n - out.size) + 16)
        x = x[np.abs(x - mean) <= cut * sd]
        out = np.concatenate([out, x])
    return out[:n]


def read_psd(path):
    """a grain-size distribution file: lines 'diameter(m) cumulative-fraction'
    (the fraction passing, 0 to 1, rising with the diameter; '#' comments)"""
    try:
        d = np.loadtxt(path, comments="#", ndmin=2)
    except (OSError, ValueError) as e:
        sys.exit(f"triaxial_sample.py: ERROR: cannot read the grain-size distribution file "
                 f"{path}: {e}")
    if d.shape[1] < 2 or d.shape[0] < 2:
        sys.exit(f"triaxial_sample.py: ERROR: {path}: need two columns (diameter, cumulative "
                 f"fraction) and at least two lines")
    x, F = d[:, 0], d[:, 1]
    if np.any(x <= 0) or np.any(np.diff(x) <= 0) or np.any(np.diff(F) < 0) or F[0] < 0 or \
            abs(F[-1] - 1.0) > 1e-9:
        sys.exit(f"triaxial_sample.py: ERROR: {path}: diameters must be > 0 and rising, the "
                 f"cumulative fraction non-decreasing from >= 0 to 1")
    return x, F


def sample_psd(rng, n, x, F, basis):
    """n diameters from a cumulative distribution F(x), linear between its
    points; basis 'mass': F is the fraction of the mass (as a sieve curve),
    turned into the number distribution (number density = mass density / d^3)
    on a fine grid; 'number': F is the fraction of the grains"""
    if basis == "number":
        return np.interp(rng.random(n), F, x)
    g = np.linspace(x[0], x[-1], 4001)
    Fm = np.interp(g, x, F)
    dn = np.diff(Fm) / (0.5 * (g[1:] + g[:-1])) ** 3
    Fn = np.concatenate([[0.0], np.cumsum(dn)])
    Fn /= Fn[-1]
    return np.interp(rng.random(n), Fn, g)


def diameters(rng, a):
    """the grains' diameters of the arguments a: --distribution gauss (the
    paper's, --mean --sd --cut), uniform (--dmin --dmax), or psd (--psd FILE,
    --psd-basis mass|number)"""
    if a.distribution == "gauss":
        return truncated_normal(rng, a.grains, a.mean, a.sd, a.cut)
    if a.distribution == "uniform":
        if not (0 < a.dmin < a.dmax):
            sys.exit(f"triaxial_sample.py: ERROR: uniform needs 0 < --dmin < --dmax, not "
                     f"{a.dmin}, {a.dmax}")
        return rng.uniform(a.dmin, a.dmax, a.grains)
    if not a.psd:
        sys.exit("triaxial_sample.py: ERROR: --distribution psd needs --psd FILE")
    x, F = read_psd(a.psd)
    return sample_psd(rng, a.grains, x, F, a.psd_basis)


def place(rng, diam, rc, hc, max_overlap, maxtry):
    n = diam.size
    dmax = diam.max()
    cell = dmax
    nx = int(math.ceil(2 * rc / cell)) + 1
    nz = int(math.ceil(hc / cell)) + 1
    grid = {}
    pos = np.zeros((n, 3))
    # place the large ones first: RSA converges faster
    order = np.argsort(-diam)
    for count, i in enumerate(order):
        r = 0.5 * diam[i]
        ok = False
        for _ in range(maxtry):
            rho = (rc - r) * math.sqrt(rng.random())
            phi = 2 * math.pi * rng.random()
            x, y = rho * math.cos(phi), rho * math.sin(phi)
            z = r + (hc - 2 * r) * rng.random()
            ix = int((x + rc) / cell)
            iy = int((y + rc) / cell)
            iz = int(z / cell)
            ok = True
            for jx in (ix - 1, ix, ix + 1):
                for jy in (iy - 1, iy, iy + 1):
                    for jz in (iz - 1, iz, iz + 1):
                        for j in grid.get((jx, jy, jz), ()):
                            dx = pos[j, 0] - x
                            dy = pos[j, 1] - y
                            dz = pos[j, 2] - z
                            dm = 0.5 * (diam[i] + diam[j])
                            if dm - math.sqrt(dx * dx + dy * dy + dz * dz) > max_overlap * dm:
                                ok = False
                                break
                        if not ok:
                            break
                    if not ok:
                        break
                if not ok:
                    break
            if ok:
                break
        if not ok:
            sys.exit(f"triaxial_sample.py: could not place grain {count + 1} of {n} "
                     f"in {maxtry} tries: the cylinder is too full")
        pos[i] = (x, y, z)
        grid.setdefault((ix, iy, iz), []).append(i)
    return pos


def max_rel_overlap(pos, diam):
    n = len(diam)
    worst = 0.0
    cell = diam.max()
    keys = np.floor(pos / cell).astype(int)
    grid = {}
    for i, k in enumerate(map(tuple, keys)):
        grid.setdefault(k, []).append(i)
    for i, (kx, ky, kz) in enumerate(keys):
        for jx in (kx - 1, kx, kx + 1):
            for jy in (ky - 1, ky, ky + 1):
                for jz in (kz - 1, kz, kz + 1):
                    for j in grid.get((jx, jy, jz), ()):
                        if j <= i:
                            continue
                        dm = 0.5 * (diam[i] + diam[j])
                        d = np.linalg.norm(pos[i] - pos[j])
                        worst = max(worst, (dm - d) / dm)
    return worst


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--grains", type=int, required=True)
    p.add_argument("--radius", type=float, required=True, help="hard cylinder radius Rc (m)")
    p.add_argument("--height", type=float, required=True, help="height of the loose column (m)")
    p.add_argument("--mean", type=float, default=0.9e-3)
    p.add_argument("--sd", type=float, default=0.025e-3)
    p.add_argument("--cut", type=float, default=4.0, help="truncation in sd")
    p.add_argument("--distribution", choices=["gauss", "uniform", "psd"], default="gauss",
                   help="gauss (--mean, --sd, --cut: the paper's), uniform (--dmin, --dmax), "
                        "psd (--psd FILE)")
    p.add_argument("--dmin", type=float, default=0.0)
    p.add_argument("--dmax", type=float, default=0.0)
    p.add_argument("--psd", type=str, default=None,
                   help="grain-size distribution file: diameter (m), cumulative fraction")
    p.add_argument("--psd-basis", choices=["mass", "number"], default="mass",
                   help="the file's fraction: of the mass (a sieve curve, default) or of the grains")
    p.add_argument("--density", type=float, default=7.5e3)
    p.add_argument("--max-overlap", type=float, default=0.01)
    p.add_argument("--maxtry", type=int, default=100000)
    p.add_argument("--seed", type=int, default=20051)
    p.add_argument("--atom-types", type=int, default=2)
    p.add_argument("--bond-types", type=int, default=1)
    p.add_argument("--box", type=str, default=None,
                   help="xlo,xhi,ylo,yhi,zlo,zhi (default: cylinder + 1.5 mm, z from -1 mm)")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()

    rng = np.random.default_rng(a.seed)
    diam = diameters(rng, a)
    pos = place(rng, diam, a.radius, a.height, a.max_overlap, a.maxtry)
    worst = max_rel_overlap(pos, diam)
    vol = np.sum(np.pi / 6 * diam ** 3)
    frac = vol / (np.pi * a.radius ** 2 * a.height)

    if a.box:
        box = [float(v) for v in a.box.split(",")]
    else:
        m = a.radius + 1.5e-3
        box = [-m, m, -m, m, -1e-3, a.height + 1e-3]
    with open(a.output, "w") as f:
        f.write(f"LAMMPS data file: triaxial grains, N={a.grains} Rc={a.radius} Hc={a.height} "
                + (f"d={a.mean}+-{a.sd}" if a.distribution == "gauss" else
                   f"d {a.distribution} {a.psd or ''} {a.dmin or ''} {a.dmax or ''}".strip())
                + f" seed={a.seed} (tools/triaxial_sample.py)\n\n")
        f.write(f"{a.grains} atoms\n{a.atom_types} atom types\n0 bonds\n{a.bond_types} bond types\n\n")
        f.write(f"{box[0]:.10g} {box[1]:.10g} xlo xhi\n{box[2]:.10g} {box[3]:.10g} ylo yhi\n"
                f"{box[4]:.10g} {box[5]:.10g} zlo zhi\n\n")
        f.write("Masses\n\n")
        for t in range(1, a.atom_types + 1):
            f.write(f"{t} 1.0\n")
        f.write("\nAtoms # hybrid\n\n")
        for i in range(a.grains):
            f.write(f"{i + 1} 1 {pos[i, 0]:.12g} {pos[i, 1]:.12g} {pos[i, 2]:.12g} "
                    f"{diam[i]:.12g} {a.density:.10g} 0\n")
    print(f"triaxial_sample.py: {a.grains} grains, d = {diam.mean():.6g} +- {diam.std():.4g} "
          f"[{diam.min():.6g}, {diam.max():.6g}], column fraction {frac:.4f}, "
          f"max overlap {100 * worst:.3f} % of the mean diameter -> {a.output}")


if __name__ == "__main__":
    main()
