#!/usr/bin/python3
"""LAMMPS input for the A/B harness: the plugins of build_variant.sh and
gran/hertz/history on the 27,000-grain periodic packing, segments of STEPS
steps interleaved (order reversed every other repetition), each segment
labelled '@AB style rep' for ab_parse.py.

  ab_input.py newton|off REPS STEPS TAG[,TAG...] [PLUGINDIR] [DATA] > in.ab
  build/bare/lmp -in in.ab -log log.ab -screen none
  ab_parse.py log.ab
With AB_GRANULAR=1 pair granular with the fazekas sub-models runs too (use
build/lmp, which has them, instead of build/bare/lmp).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
newton, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
tags = sys.argv[4].split(",")
pdir = sys.argv[5] if len(sys.argv) > 5 else os.path.join(ROOT, "bench", "build", "ab")
data = sys.argv[6] if len(sys.argv) > 6 else os.path.join(ROOT, "bench", "build", "data.box.27000")
S = {t: ("gran/%s/history" % t, "* * 1e6 1.0 1e4 1.0 0.5") for t in tags}
S["hz"] = ("gran/hertz/history 6.67e7 NULL 4.7e7 NULL 0.5 1", "* *")
if os.environ.get("AB_GRANULAR"):    # pair granular with the fazekas sub-models (needs a LAMMPS with MEMBRANE)
    S["gf"] = ("granular", "* * fazekas 1e6 1.0 damping fazekas tangential fazekas 1e4 1.0 0.5")
L = ["units si", "atom_style sphere", "atom_modify map array", "comm_modify vel yes",
     "newton %s" % newton, "boundary p p p"]
L += ["plugin load %s" % os.path.join(pdir, "ab_%s.so" % t) for t in tags]
L += ["read_data %s" % data, "timestep 1e-6", "neighbor 0.1e-3 bin",
      "neigh_modify delay 0 every 1 check yes", "fix nve all nve/sphere",
      "thermo %d" % steps, "thermo_style custom step ke press",
      "pair_style %s" % S[tags[0]][0], "pair_coeff %s" % S[tags[0]][1], "run %d" % steps]
order = list(S)
for r in range(reps):
    for s in (order if r % 2 == 0 else order[::-1]):
        # a run without a pair style between two pair styles (see bench_contact.py)
        L += ["pair_style none", "run 0 post no", "pair_style %s" % S[s][0], "pair_coeff %s" % S[s][1],
              "print '@AB %s %d'" % (s, r), "run %d" % steps]
print("\n".join(L))
