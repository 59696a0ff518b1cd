#!/usr/bin/python3
"""LAMMPS input for the pair_bench harness (pair_bench.cpp): the styles
together in pair_style hybrid/scaled (the same neighbour pairs for all;
the first style moves the grains, the others have factor 0 and follow with
histories of their own laws), WARM steps run (the histories build up),
then 'pair_bench N REF': N rounds of one timed compute() per style from the
same state, the styles alternating.  Result lines '@PB index style min_ms
median_ms ratio_to_ref median [10 %, 90 %] ...'; REF from $PB_REF (0).
Place 0 costs a few % more than the others for the same code: pad it with
a copy (see bench/README.md).

  pb_input.py WARM N TAG[,TAG...] [PLUGINDIR] [DATA] > in.pb
  build/bare/lmp -in in.pb -log log.pb -screen none
TAG: a plugin of build_variant.sh (gran/TAG/history), or hz
(gran/hertz/history), or faz (the built-in gran/fazekas/history; build/lmp).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
warm, n = int(sys.argv[1]), int(sys.argv[2])
ref = int(os.environ.get("PB_REF", "0"))    # the index of the style the ratios are to
tags = [t for t in sys.argv[3].split(",") if t]
pdir = sys.argv[4] if len(sys.argv) > 4 else os.path.join(ROOT, "bench", "build", "ab")
data = sys.argv[5] if len(sys.argv) > 5 else os.path.join(ROOT, "bench", "build", "data.box.27000")
FAZ = "1e6 1.0 1e4 1.0 0.5"
HZ = "6.67e7 NULL 4.7e7 NULL 0.5 1"
HZK = "6.67e7 4.39e8 4.7e7 NULL 0.5 1"    # a tag hz* other than hz: a copy of gran/hertz/history
S = {"hz": ("gran/hertz/history " + HZ, ""), "faz": ("gran/fazekas/history", FAZ)}
L = ["plugin load %s" % os.path.join(pdir, "pair_bench.so")]
L += ["plugin load %s" % os.path.join(pdir, "ab_%s.so" % t) for t in tags if t not in S]
L += ["units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes",
      "newton %s" % os.environ.get("PB_NEWTON", "on"), "boundary p p p", "read_data %s" % data, "timestep 1e-6",
      "neighbor 0.1e-3 bin", "neigh_modify delay 0 every 1 check yes",
      "fix nve all nve/sphere", "thermo %d" % max(warm, 1), "thermo_style custom step ke press"]


def style(t):
    if t in S:
        return S[t]
    if t.startswith("hzk"):    # kt matched: kt sqrt(Reff delta) = 1e4 N/m at the packing's mean overlap
        return ("gran/%s/history %s" % (t, HZK), "")
    return ("gran/%s/history %s" % (t, HZ), "") if t.startswith("hz") else ("gran/%s/history" % t, FAZ)


styles = [style(t) for t in tags]
# hybrid/scaled: the first style moves the grains, the others (factor 0)
# follow the same trajectory with histories of their own laws
L += ["pair_style hybrid/scaled " + " ".join("%s %s" % ("1.0" if k == 0 else "0.0", s[0])
                                             for k, s in enumerate(styles))]
L += ["pair_coeff * * %s %s" % (s[0].split()[0], s[1]) for s in styles]
L += ["run %d" % warm, "run 0 post no"]
nst = int(os.environ.get("PB_STATES", "0"))    # > 0: rounds cycle through that many states, a step apart
L += ["run 1 pre no post no", "pair_bench save"] * nst
L += ["pair_bench %d %d%s" % (n, ref, " states" if nst else "")]
print("\n".join(L))
