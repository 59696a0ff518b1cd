#!/usr/bin/python3
"""The stable tangential dashpot's strength per contact kind (issue 20):

    /usr/bin/python3 bench/contact/gteff_table.py [--dts 1e-6,2e-6,3e-6,4e-6,5e-6]
        [--z-grain 5.6] [--z-node 1]

g_t,eff / g_t = (1 - exp(-x)) / x, x = g_t dt / m_t (membrane_contact.h,
tangential_damping()), from potentials/fazekas2005.params, for the contacts
grain-grain (two grains of d_mean), grain-platen (the platen a wall),
grain-node (a node of d_node, rho_node):
  * tshare N (the package's scheme): m_t = (2/7) m_eff / N, m_eff of the
    pair (the wall's mass infinite), N = 1 (the default) and 3 (the triaxial
    inputs' -var tshare 3);
  * tdamp body (fix MEMBRANE_CONTACTS): 1/m_t = n_i k_i / m_i + n_j k_j / m_j
    with k = 7/2 (1/m + R^2/I of a solid sphere) for every body, 0 for a
    wall, and n the body's contacts: z-grain for a grain (default 5.6, the
    contacts per grain of the paper-scale sample in bench/README.md,
    membrane), z-node for a node (at least 1; that sample has fewer than
    one per node);
  * per body with k = 1 for a node (it does not rotate: fix nve), not
    implemented: what the node's true mobility would give.
Writes bench/results/gteff.json and prints the table."""
import math, os, sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import ROOT, arguments, read_vars, stamp, write_json  # noqa: E402


def ratio(gt, dt, mt):
    """g_t,eff / g_t of the stable dashpot for the tangential mass mt"""
    x = gt * dt / mt
    return -math.expm1(-x) / x if x > 1e-8 else 1.0


def main():
    ap = arguments(__doc__)
    ap.add_argument("--dts", default="1e-6,2e-6,3e-6,4e-6,5e-6")
    ap.add_argument("--z-grain", type=float, default=5.6)
    ap.add_argument("--z-node", type=float, default=1.0)
    a = ap.parse_args()
    p = {k: float(v) for k, v in read_vars(os.path.join(ROOT, "potentials", "fazekas2005.params")).items()
         if k in ("d_mean", "rho_g", "d_node", "rho_node", "gt")}
    mg = p["rho_g"] * math.pi / 6 * p["d_mean"] ** 3
    mn = p["rho_node"] * math.pi / 6 * p["d_node"] ** 3
    zg, zn = a.z_grain, max(1.0, a.z_node)
    meff = {"grain-grain": mg / 2, "grain-platen": mg, "grain-node": mg * mn / (mg + mn)}
    # per body: sum over both bodies of n k / m
    inv_body = {"grain-grain": 2 * zg * 3.5 / mg, "grain-platen": zg * 3.5 / mg,
                "grain-node": zg * 3.5 / mg + zn * 3.5 / mn}
    inv_node1 = dict(inv_body, **{"grain-node": zg * 3.5 / mg + zn * 1.0 / mn})
    rows = []
    for dt in [float(x) for x in a.dts.split(",")]:
        for kind in meff:
            rows.append({"dt": dt, "contact": kind,
                         "tshare1": ratio(p["gt"], dt, 2 / 7 * meff[kind]),
                         "tshare3": ratio(p["gt"], dt, 2 / 7 * meff[kind] / 3),
                         "body": ratio(p["gt"], dt, 1 / inv_body[kind]),
                         "per_body_node_k1": ratio(p["gt"], dt, 1 / inv_node1[kind])})
    res = dict(stamp(), params={"m_grain": mg, "m_node": mn, "gt": p["gt"]}, z_grain=zg, z_node=zn,
               definitions=__doc__, rows=rows)
    print("%-8s %-13s %9s %9s %9s %9s" % ("dt", "contact", "tshare 1", "tshare 3", "body", "node k 1"))
    for r in rows:
        print("%-8g %-13s %9.4f %9.4f %9.4f %9.4f" % (r["dt"], r["contact"], r["tshare1"], r["tshare3"], r["body"],
                                                      r["per_body_node_k1"]))
    print("wrote", write_json("gteff.json", res))


if __name__ == "__main__":
    main()
