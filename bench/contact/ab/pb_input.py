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
sys.path[:0] = [os.path.join(ROOT, "bench"), os.path.join(ROOT, "bench", "contact")]
from bench_contact import STYLES, coefficients, hybrid_lines, scene_lines  # noqa: E402

warm, n = int(sys.argv[1]), int(sys.argv[2])
ref = int(os.environ.get("PB_REF", "0"))    # the index of the style the ratios are to
tags = [t for t in sys.argv[3].split(",") if t]
pdir = sys.argv[4] if len(sys.argv) > 4 else os.path.join(ROOT, "bench", "build", "ab")
data = sys.argv[5] if len(sys.argv) > 5 else os.path.join(ROOT, "bench", "build", "data.box.27000")
FAZ = coefficients("fazekas")
HZ = STYLES["hertz_history"][0].split(None, 1)[1]
HZK = "6.67e7 4.39e8 4.7e7 NULL 0.5 1"    # a tag hz* other than hz: a copy of gran/hertz/history
S = {"hz": (STYLES["hertz_history"][0], ""), "faz": (STYLES["fazekas"][0], FAZ)}
L = ["plugin load %s" % os.path.join(pdir, "pair_bench.so")]
L += ["plugin load %s" % os.path.join(pdir, "ab_%s.so" % t) for t in tags if t not in S]
L += scene_lines(data, max(warm, 1), os.environ.get("PB_NEWTON", "on"))


def style(t):
    if t in S:
        return S[t]
    if t.startswith("hzk"):    # kt matched: kt sqrt(Reff delta) = 1e4 N/m at the packing's mean overlap
        return ("gran/%s/history %s" % (t, HZK), "")
    return ("gran/%s/history %s" % (t, HZ), "") if t.startswith("hz") else ("gran/%s/history" % t, FAZ)


L += hybrid_lines([style(t) for t in tags])
L += ["run %d" % warm, "run 0 post no"]
nst = int(os.environ.get("PB_STATES", "0"))    # > 0: rounds cycle through that many states, a step apart
L += ["run 1 pre no post no", "pair_bench save"] * nst
L += ["pair_bench %d %d%s" % (n, ref, " states" if nst else "")]
print("\n".join(L))
