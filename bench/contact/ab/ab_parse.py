#!/usr/bin/python3
"""Pair times of an A/B log (ab_input.py): per style the mean, the ratio to
gran/hertz/history segment by segment, and for every pair of variants the
ratio segment by segment (median, values, how many below 1).
  ab_parse.py log.ab [--json NAME [--command "how the log was made"]]
--json NAME: also bench/results/NAME.json with the ratios, the commit, the
machine and the command."""
import os
import re
import statistics as st
import sys

lab, res = None, {}
for line in open(sys.argv[1]):
    m = re.match(r"@AB (\S+) (\d+)", line)
    if m:
        lab = (m.group(1), int(m.group(2)))
        continue
    m = re.match(r"Pair\s+\|\s+\S+\s+\|\s+(\S+)", line)
    if m and lab:
        res.setdefault(lab[0], {})[lab[1]] = float(m.group(1))
        lab = None
ref = res["hz"]
for s, d in res.items():
    rr = [d[k] / ref[k] for k in d]
    print("%-8s pair mean %.3f s, / gran/hertz/history median %.3f [%s]"
          % (s, st.mean(d.values()), st.median(rr), " ".join("%.2f" % x for x in rr)))
out = {"log": os.path.abspath(sys.argv[1]), "segments": {s: [d[k] for k in sorted(d)] for s, d in res.items()},
       "ratios": {}}
names = list(res)
for a in names:    # every ordered pair: a's pair time over b's, segment by segment
    for b in names:
        if a == b:
            continue
        rr = [res[a][k] / res[b][k] for k in res[b]]
        out["ratios"]["%s/%s" % (a, b)] = {"median": st.median(rr), "min": min(rr), "max": max(rr),
                                          "below_1": sum(x < 1 for x in rr), "n": len(rr)}
        if b == "hz" or (a != "hz" and names.index(a) > names.index(b)):
            print("%s / %s median %.3f [%.3f, %.3f], below 1 in %d of %d"
                  % (a, b, st.median(rr), min(rr), max(rr), sum(x < 1 for x in rr), len(rr)))
if "--json" in sys.argv:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    from benchlib import commit, machine, write_json
    out.update({"commit": commit(), "machine": machine(), "note": "pair time of 100-step segments, styles "
                "interleaved in one process (bench/contact/ab); ratios segment by segment",
                "command": sys.argv[sys.argv.index("--command") + 1] if "--command" in sys.argv else None})
    write_json(sys.argv[sys.argv.index("--json") + 1] + ".json", out)
