"""How far the inner envelope of the membrane's node spheres lies beyond the
node surface less the node radius (doc/triaxial_paths.rst, Void ratio):
spheres of radius r on a triangular lattice of spacing a (a flat patch of
the membrane); at a point of the plane at distance rho from the nearest
node the envelope lies r - sqrt(r^2 - rho^2) deeper than the tangent plane
at depth r.  Prints the mean (over the lattice cell) and the largest depth
for a = 0.5 mm (the initial spacing) and stretched spacings, r = 0.5 mm,
and writes bench/results/envelope_depth.json.
    /usr/bin/python3 bench/membrane/envelope_depth.py"""
import json, os
import numpy as np


def depth(a, r, n=400):
    """mean and largest envelope depth over a unit cell (metres in, out)"""
    h = a * np.sqrt(3.0) / 2.0
    X, Y = np.meshgrid((np.arange(n) + 0.5) * a / n, (np.arange(n) + 0.5) * h / n)
    nodes = [(0, 0), (a, 0), (a / 2, h), (-a / 2, h), (3 * a / 2, h)]
    rho = np.min([np.hypot(X - x, Y - y) for x, y in nodes], axis=0)
    d = r - np.sqrt(np.maximum(r * r - rho * rho, 0.0))
    return float(d.mean()), float(d.max())


if __name__ == "__main__":
    r = 0.5e-3
    out = {"r_m": r, "spacings": []}
    for a in (0.5e-3, 0.55e-3, 0.6e-3):
        m, x = depth(a, r)
        out["spacings"].append({"a_m": a, "mean_depth_m": m, "max_depth_m": x})
        print("a = %.2f mm: mean depth %.4f mm, largest %.4f mm" % (1e3 * a, 1e3 * m, 1e3 * x))
    here = os.path.dirname(os.path.abspath(__file__))
    json.dump(out, open(os.path.join(here, "..", "results", "envelope_depth.json"), "w"), indent=1)
