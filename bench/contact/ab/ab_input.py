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
sys.path[:0] = [os.path.join(ROOT, "bench"), os.path.join(ROOT, "bench", "contact")]
from benchlib import interleaved  # noqa: E402
from bench_contact import STYLES, scene_lines, segment_lines  # noqa: E402

if len(sys.argv) < 5:
    sys.exit(__doc__)
newton, reps, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
tags = sys.argv[4].split(",")
pdir = sys.argv[5] if len(sys.argv) > 5 else os.path.join(ROOT, "bench", "build", "ab")
data = sys.argv[6] if len(sys.argv) > 6 else os.path.join(ROOT, "bench", "build", "data.box.27000")
S = {t: ("gran/%s/history" % t, STYLES["fazekas"][1]) for t in tags}
S["hz"] = STYLES["hertz_history"]
if os.environ.get("AB_GRANULAR"):    # pair granular with the fazekas sub-models (needs a LAMMPS with MEMBRANE)
    S["gf"] = STYLES["granular_fazekas"]
L = scene_lines(data, steps, newton, ["plugin load %s" % os.path.join(pdir, "ab_%s.so" % t) for t in tags])
L += ["pair_style %s" % S[tags[0]][0], "pair_coeff %s" % S[tags[0]][1], "run %d" % steps]
for r, s in interleaved(list(S), reps):
    L += segment_lines(*S[s], "@AB %s %d" % (s, r), steps)
print("\n".join(L))
