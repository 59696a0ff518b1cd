"""The strain cycles' numbers at the small scale (seed 20051, ehi 0.01, elo
0.005, 5 cycles, run to 1.5 %) against eturn, the strain over which the
platen's velocity reverses (in.run): per cycle sigma_1 at the top and the
bottom, the reloading's secant modulus and the work per cycle
(plot_paths.strain_cycles), from the mean of both platens' stresses and from
the upper platen's alone.
    /usr/bin/python3 bench/results/paths_cycles/turning.py"""
import os, shutil, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "examples", "paths"))
from plot_paths import cycles, read_path  # noqa: E402

for e in ("0.001", "0.0025", "0.005"):
    t = tempfile.mkdtemp()
    shutil.copy(os.path.join(HERE, "path.cyclic_strain_eturn%s.small.dat" % e),
                os.path.join(t, "path.run_c.dat"))
    d = read_path(t)
    for name in ("mean", "upper"):
        if name == "upper":
            d.pop("s1b")
        c = cycles(d)
        print("eturn %-6s %-5s top %s bottom %s secant (kPa) %s work (Pa) %s" % (
            e, name, [round(k["top_s1"]) for k in c[1:]], [round(k["bottom_s1"]) for k in c[1:]],
            [round(k["secant_modulus_Pa"] / 1e3) for k in c[1:]],
            [round(k["work_Pa"], 2) for k in c[1:]]))
    shutil.rmtree(t)
