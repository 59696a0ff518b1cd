#!/usr/bin/env python3
"""membrane_lattice.py: write a LAMMPS data file with a cylindrical
triangular-lattice membrane (MEMBRANE package).

The membrane is a stack of rings of nodes around the z axis.  Ring j sits at
height z0 + j*h and holds N nodes at angles 2*pi*(k + s_j)/N, with s_j = 0 for
even and 1/2 for odd rings, so neighbouring rings form a triangular lattice
wrapped around the cylinder (the seam k = N-1 -> 0 closes for any N).

  N     = round(2*pi*R / spacing)         (or --nodes-per-ring)
  h     = spacing * sqrt(3)/2             (ring distance)
  rings = ceil(H / h - 1e-9) + 1          (or --rings): the lattice covers
                                           at least the height H

The paper's sample (R = 11e-3 m node centres, H = 46e-3 m, spacing 0.5e-3 m)
gives N = 138, rings = 108: 14,904 nodes.  The lattice scales with the sample:
give the sample's radius and height.

Written sections:
  Atoms  (atom_style hybrid sphere bond: atom-ID type x y z diameter density
          molecule-ID; every node gets molecule ID --molecule)
  Velocities (zeros, or --velocity-jitter for tests)
  Bonds  every lattice neighbour pair once: ring neighbours (k,k+1) and the
         two neighbours in the ring above; 3 per node in the bulk,
         rings*N + 2*N*(rings-1) in all
  Facets every lattice triangle once, 2*N*(rings-1), for fix
         membrane/pressure; nodes ordered so that (b-a) x (c-a) points
         OUT of the cylinder
and the header counts, including "N facets" (the header keyword of fix
membrane/pressure).  Atom and bond types beyond the membrane's can be
reserved for the grains (--atom-types, --bond-types).  With --id-offset the
IDs start after the given number, which is what `read_data ... add append`
does anyway; the facet and bond IDs are then shifted too.

Usage in LAMMPS (the fix must exist before read_data reads its section):

  atom_style      hybrid sphere bond
  comm_modify     vel yes
  ...             (create_box / the grains)
  fix             press all membrane/pressure 500.0
  read_data       membrane.data add append fix press facets Facets
  neigh_modify    exclude molecule/intra membrane   # no node-node contacts

The nodes overlap by design: exclude their pair contacts, e.g. with
`neigh_modify exclude type M M` (M the membrane atom type) or
`neigh_modify exclude molecule/intra GROUP`.  Integrate them with fix nve
(not nve/sphere), so they do not rotate.
"""

import argparse
import math
import sys

import numpy as np


def lattice(radius, nring, rings, h, z0):
    """positions (rings*nring, 3), row-major by ring"""
    j = np.arange(rings)[:, None]
    k = np.arange(nring)[None, :]
    theta = 2.0 * math.pi * (k + 0.5 * (j % 2)) / nring
    x = radius * np.cos(theta)
    y = radius * np.sin(theta)
    z = np.broadcast_to(z0 + j * h, theta.shape)
    return np.stack([x, y, z], axis=-1).reshape(-1, 3)


def topology(nring, rings):
    """0-based bonds and outward-oriented facets"""
    def nid(j, k):
        return j * nring + (k % nring)

    bonds, facets = [], []
    for j in range(rings):
        for k in range(nring):
            bonds.append((nid(j, k), nid(j, k + 1)))
    for j in range(rings - 1):
        # ring j+1 node "above-right" of node (j,k): shifted +1/2 for even j,
        # -1/2 for odd j (then node k+1 of ring j+1 plays that role)
        up = 0 if j % 2 == 0 else 1
        for k in range(nring):
            a, b = nid(j, k), nid(j, k + 1)
            u, w = nid(j + 1, k + up), nid(j + 1, k + up + 1)
            bonds.append((a, u))
            bonds.append((b, u))
            facets.append((a, b, u))    # up triangle
            facets.append((u, b, w))    # down triangle
    return bonds, facets


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("-o", "--output", default="-", help="data file (default: stdout)")
    p.add_argument("--radius", type=float, default=11e-3, help="radius of the node centres [11e-3]")
    p.add_argument("--height", type=float, default=46e-3, help="height to cover [46e-3]")
    p.add_argument("--spacing", type=float, default=0.5e-3, help="lattice spacing [0.5e-3]")
    p.add_argument("--nodes-per-ring", type=int, help="override round(2 pi R / spacing)")
    p.add_argument("--rings", type=int, help="override ceil(H/h)+1")
    p.add_argument("--ring-distance", type=float, help="override h = spacing*sqrt(3)/2")
    p.add_argument("--diameter", type=float, default=1e-3, help="node diameter [1e-3]")
    p.add_argument("--density", type=float, default=100.0, help="node density [100]")
    p.add_argument("--z0", type=float, default=0.0, help="height of the first ring [0]")
    p.add_argument("--atom-type", type=int, default=1, help="atom type of the nodes [1]")
    p.add_argument("--bond-type", type=int, default=1, help="bond type of the springs [1]")
    p.add_argument("--atom-types", type=int, help="number of atom types in the header "
                   "[atom-type]; reserve types for the grains with it")
    p.add_argument("--bond-types", type=int, help="number of bond types [bond-type]")
    p.add_argument("--grains-types", type=int, default=0,
                   help="shortcut: N atom types reserved for grains before the membrane "
                   "type (sets --atom-type N+1 unless given)")
    p.add_argument("--molecule", type=int, default=1, help="molecule ID of every node [1]")
    p.add_argument("--id-offset", "--append-offset", type=int, default=0, dest="id_offset",
                   help="first atom/bond/facet ID is offset+1 [0]")
    p.add_argument("--box", metavar="XLO,XHI,YLO,YHI,ZLO,ZHI",
                   help="box bounds, comma separated (default: membrane extent plus one diameter)")
    p.add_argument("--jitter", type=float, default=0.0,
                   help="random displacement, fraction of the spacing (tests) [0]")
    p.add_argument("--velocity-jitter", type=float, default=0.0,
                   help="random velocities of this size (tests) [0]")
    p.add_argument("--seed", type=int, default=12345)
    p.add_argument("--no-facets", action="store_true",
                   help="leave out the facets header line and Facets section (springs only)")
    p.add_argument("--info", action="store_true", help="print the lattice numbers to stderr")
    a = p.parse_args(argv)

    for name in ("radius", "height", "spacing", "diameter", "density"):
        if not getattr(a, name) > 0.0:    # also catches nan
            p.error(f"--{name} must be > 0, got {getattr(a, name)}")
    for name in ("ring_distance",):
        if getattr(a, name) is not None and not getattr(a, name) > 0.0:
            p.error(f"--{name.replace('_', '-')} must be > 0, got {getattr(a, name)}")
    for name in ("atom_type", "bond_type", "atom_types", "bond_types", "molecule"):
        if getattr(a, name) is not None and getattr(a, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be >= 1, got {getattr(a, name)}")
    for name in ("grains_types", "id_offset"):
        if getattr(a, name) < 0:
            p.error(f"--{name.replace('_', '-')} must be >= 0, got {getattr(a, name)}")
    if a.jitter < 0.0 or a.velocity_jitter < 0.0:
        p.error("--jitter and --velocity-jitter must be >= 0")
    if a.grains_types and a.atom_type == 1:
        a.atom_type = a.grains_types + 1
    nring = a.nodes_per_ring or int(round(2.0 * math.pi * a.radius / a.spacing))
    h = a.ring_distance or a.spacing * math.sqrt(3.0) / 2.0
    rings = a.rings or int(math.ceil(a.height / h - 1e-9)) + 1
    if nring < 3 or rings < 2:
        p.error(f"lattice too small: {nring} nodes per ring, {rings} rings")
    atypes = a.atom_types or a.atom_type
    btypes = a.bond_types or a.bond_type
    if a.atom_type > atypes or a.bond_type > btypes:
        p.error("atom/bond type larger than the number of types")

    x = lattice(a.radius, nring, rings, h, a.z0)
    rng = np.random.default_rng(a.seed)
    if a.jitter > 0.0:
        x = x + rng.uniform(-1.0, 1.0, x.shape) * a.jitter * a.spacing
    v = np.zeros_like(x)
    if a.velocity_jitter > 0.0:
        v = rng.uniform(-1.0, 1.0, x.shape) * a.velocity_jitter
    bonds, facets = topology(nring, rings)
    off = a.id_offset

    if a.box:
        try:
            box = [float(b) for b in a.box.split(",")]
        except ValueError:
            box = []
        if len(box) != 6:
            p.error(f"--box needs 6 comma-separated numbers, got '{a.box}'")
        lo, hi = x.min(axis=0), x.max(axis=0)
        if not all(box[2 * k] <= lo[k] and hi[k] < box[2 * k + 1] for k in range(3)):
            p.error(f"--box does not contain the membrane (node centres span "
                    f"{lo[0]:g}..{hi[0]:g} {lo[1]:g}..{hi[1]:g} {lo[2]:g}..{hi[2]:g})")
    else:
        m = a.radius + a.diameter
        box = [-m, m, -m, m, a.z0 - a.diameter, a.z0 + (rings - 1) * h + a.diameter]

    n = len(x)
    if a.info:
        chord = 2.0 * a.radius * math.sin(math.pi / nring)
        diag = math.hypot(h, 2.0 * a.radius * math.sin(0.5 * math.pi / nring))
        vol = (rings - 1) * h * nring * a.radius**2 / 3.0 * (
            math.sin(2.0 * math.pi / nring) + math.sin(math.pi / nring))
        print(f"membrane_lattice: {nring} nodes per ring x {rings} rings = {n} nodes, "
              f"{len(bonds)} bonds, {len(facets)} facets; ring distance {h:.6g}, "
              f"ring chord {chord:.6g}, diagonal {diag:.6g}, height {(rings - 1) * h:.6g}, "
              f"enclosed volume {vol:.10g}", file=sys.stderr)

    try:
        out = sys.stdout if a.output == "-" else open(a.output, "w")
    except OSError as e:
        p.error(f"cannot write {a.output}: {e.strerror}")
    w = out.write
    w(f"LAMMPS data file: cylindrical membrane, R={a.radius:g} spacing={a.spacing:g} "
      f"{nring} nodes/ring x {rings} rings (tools/membrane_lattice.py)\n\n")
    w(f"{n} atoms\n{atypes} atom types\n{len(bonds)} bonds\n{btypes} bond types\n")
    if not a.no_facets:
        w(f"{len(facets)} facets\n")
    w("\n")
    w(f"{box[0]:.16g} {box[1]:.16g} xlo xhi\n{box[2]:.16g} {box[3]:.16g} ylo yhi\n"
      f"{box[4]:.16g} {box[5]:.16g} zlo zhi\n")
    w("\nAtoms # hybrid\n\n")
    for i, (px, py, pz) in enumerate(x):
        w(f"{off + i + 1} {a.atom_type} {px:.16g} {py:.16g} {pz:.16g} {a.diameter:.16g} "
          f"{a.density:.16g} {a.molecule}\n")
    w("\nVelocities\n\n")
    for i, (vx, vy, vz) in enumerate(v):
        w(f"{off + i + 1} {vx:.16g} {vy:.16g} {vz:.16g} 0 0 0\n")
    w("\nBonds\n\n")
    for i, (b1, b2) in enumerate(bonds):
        w(f"{off + i + 1} {a.bond_type} {off + b1 + 1} {off + b2 + 1}\n")
    if not a.no_facets:
        w("\nFacets\n\n")
        for i, (f1, f2, f3) in enumerate(facets):
            w(f"{off + i + 1} {off + f1 + 1} {off + f2 + 1} {off + f3 + 1}\n")
    if out is not sys.stdout:
        out.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
