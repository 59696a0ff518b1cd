#!/usr/bin/python3
"""Pair times of an A/B log (ab_input.py): per style the mean, the ratio to
gran/hertz/history segment by segment, and for every pair of variants the
ratio segment by segment (median, values, how many below 1).
  ab_parse.py log.ab [--json NAME [--command "how the log was made"]]
--json NAME: also bench/results/NAME.json with the ratios, the commit, the
machine and the command."""
import os
import statistics as st
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from benchlib import arguments, labelled, parse_runs, stamp, write_json  # noqa: E402

ap = arguments(__doc__)
ap.add_argument("log")
ap.add_argument("--json", metavar="NAME")
ap.add_argument("--command")
a = ap.parse_args()
# the Pair time of each segment '@AB style rep' (the run 0 after it has no breakdown)
res = {s: {k: r["sections"]["Pair"] for k, r in d.items()}
       for s, d in labelled([r for r in parse_runs(a.log, "@AB") if "Pair" in r["sections"]]).items()}
ref = res["hz"]
for s, d in res.items():
    rr = [d[k] / ref[k] for k in d]
    print("%-8s pair mean %.3f s, / gran/hertz/history median %.3f [%s]"
          % (s, st.mean(d.values()), st.median(rr), " ".join("%.2f" % x for x in rr)))
out = {"log": os.path.abspath(a.log), "segments": {s: [d[k] for k in sorted(d)] for s, d in res.items()},
       "ratios": {}}
names = list(res)
for x in names:    # every ordered pair: x's pair time over y's, segment by segment
    for y in names:
        if x == y:
            continue
        rr = [res[x][k] / res[y][k] for k in res[y]]
        out["ratios"]["%s/%s" % (x, y)] = {"median": st.median(rr), "min": min(rr), "max": max(rr),
                                          "below_1": sum(v < 1 for v in rr), "n": len(rr)}
        if y == "hz" or (x != "hz" and names.index(x) > names.index(y)):
            print("%s / %s median %.3f [%.3f, %.3f], below 1 in %d of %d"
                  % (x, y, st.median(rr), min(rr), max(rr), sum(v < 1 for v in rr), len(rr)))
if a.json:
    out.update(stamp(note="pair time of 100-step segments, styles interleaved in one process "
                     "(bench/contact/ab); ratios segment by segment", command=a.command))
    write_json(a.json + ".json", out)
