#!/usr/bin/env python3
"""Fabric of the contact normals in the dumps of in.run -var fabric yes
(contacts.run_X.NNN: the branch vector dx dy dz and the overlap of each
grain-grain neighbour pair; a pair is a contact where the overlap is > 0):

    /usr/bin/python3 tools/triaxial_fabric.py OUT/contacts.run_c.*

For each dump: the number of contacts, the fabric tensor phi_ij = <n_i n_j>
(unit normals n) and its axial anisotropy a = 15/2 (phi_zz - 1/3), the
coefficient of the contact-normal density E(n) = (1 + a (3 cos^2 theta -
1)/2)/(4 pi) (Rothenburg and Bathurst) for normals symmetric about z:
a > 0 more vertical contacts (the loading direction of the triaxial test).
Prints one JSON line per dump."""
import json, re, sys
import numpy as np


def read_local(path):
    """the numeric rows of a LAMMPS dump local file (ITEM: ENTRIES c_fab[1] ...)"""
    rows, inside = [], False
    for line in open(path):
        if line.startswith("ITEM:"):
            inside = line.startswith("ITEM: ENTRIES")
            continue
        if inside and line.strip():
            rows.append([float(v) for v in line.split()])
    return np.array(rows).reshape(-1, 4) if rows else np.zeros((0, 4))


def fabric(branch):
    """the fabric tensor of the branch vectors (one row each) and the
    anisotropy a = 15/2 (phi_zz - 1/3)"""
    n = branch / np.linalg.norm(branch, axis=1)[:, None]
    phi = n.T @ n / len(n)
    return phi, 7.5 * (phi[2, 2] - 1.0 / 3.0)


def main(paths):
    for p in paths:
        d = read_local(p)
        c = d[d[:, 3] > 0.0]
        phi, a = fabric(c[:, :3]) if len(c) else (np.full((3, 3), np.nan), np.nan)
        m = re.search(r"\.(\d+)$", p)
        print(json.dumps({"file": p, "strain_permille": int(m.group(1)) if m else None,
                          "contacts": int(len(c)), "phi_zz": float(phi[2, 2]),
                          "phi_xx_yy": float(0.5 * (phi[0, 0] + phi[1, 1])), "a": float(a)}))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
