#!/usr/bin/python3
"""Pair times of an A/B log (ab_input.py): per style the mean, the ratio to
gran/hertz/history segment by segment, and for every pair of variants the
ratio segment by segment (median, values, how many below 1).
  ab_parse.py log.ab"""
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
var = [s for s in res if s != "hz"]
for i, a in enumerate(var):
    for b in var[i + 1:]:
        rr = [res[b][k] / res[a][k] for k in res[a]]
        print("%s / %s median %.3f [%.3f, %.3f], below 1 in %d of %d"
              % (b, a, st.median(rr), min(rr), max(rr), sum(x < 1 for x in rr), len(rr)))
