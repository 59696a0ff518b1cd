"""Does a run reproduce its committed reference within the noise between seeds?
    /usr/bin/python3 examples/paths/compare.py OUT REFERENCE [ENSEMBLE.json]
OUT and REFERENCE are folders with path.run_c.dat (an out-PATH-SCALE of
run.sh and a reference-PATH-SCALE).  For every number of plot_paths.summary()
that ENSEMBLE.json (ensemble.py; default ensemble-small/ensemble.json) gives a
sample sd between seeds for this path, the difference out - reference is
compared with the sd of the difference of two realisations, sqrt(2) sd: within
K = 3 of it passes.  The servo's own errors are held to the issue's limits
instead: the inner volume within 0.1 % for undrained, for meanp p within 1 %
in its median and in every mean over 0.5 % of strain (doc/triaxial_paths.rst,
the servo).  Prints one line per number; exit status 1 if any fails, 2 if
nothing could be compared."""
import json, math, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_paths import read_path, summary  # noqa: E402

K = 3.0
LIMITS = {"undrained": {"max_abs_vin_rel": 1e-3},
          "meanp": {"median_abs_p_rel": 0.01, "max_abs_p_rel_window": 0.01}}
SERVO = {"max_abs_epsv", "max_abs_vin_rel", "median_abs_p_rel", "max_abs_p_rel_window"}


def path_name(folder):
    """strain, undrained, ... from reference-PATH-SCALE[-...] or out-PATH-SCALE"""
    name = os.path.basename(os.path.normpath(folder))
    for pre in ("reference-", "out-"):
        if name.startswith(pre):
            name = name[len(pre):]
    return name.split("-")[0]


def compare(p, out, ref, ens, k=K):
    """rows (key, out, ref, sd, z, ok) for the summaries out and ref of path p,
    and the overall verdict"""
    stats = ens.get("paths", {}).get(p, {})
    rows = []
    for key, lim in LIMITS.get(p, {}).items():
        v = out.get(key)
        rows.append((key, v, ref.get(key), None, None, v is not None and abs(v) < lim))
    for key, st in stats.items():
        if key in SERVO or not isinstance(st, dict) or st.get("sd") in (None, 0):
            continue
        if out.get(key) is None or ref.get(key) is None:
            continue
        z = (out[key] - ref[key]) / (math.sqrt(2) * st["sd"])
        rows.append((key, out[key], ref[key], st["sd"], z, abs(z) <= k))
    # no verdict without a number compared with the noise
    return rows, with_noise(rows) and all(r[5] for r in rows)


def with_noise(rows):
    """whether any row compares a number with the noise between seeds"""
    return any(r[3] for r in rows)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    here = os.path.dirname(os.path.abspath(__file__))
    epath = argv[2] if len(argv) > 2 else os.path.join(here, "ensemble-small", "ensemble.json")
    ens = json.load(open(epath))
    out, ref = summary(read_path(argv[0])), summary(read_path(argv[1]))
    rows, ok = compare(path_name(argv[1]), out, ref, ens)
    print("%-22s %12s %12s %10s %7s" % ("number", "out", "reference", "sd seeds", "z"))
    for key, o, r, sd, z, good in rows:
        print("%-22s %12.5g %12.5g %10s %7s %s" % (
            key, o if o is not None else float("nan"), r if r is not None else float("nan"),
            "%.3g" % sd if sd else "limit", "%.2f" % z if z is not None else "", "ok" if good
            else "FAILED"))
    if not with_noise(rows):
        print("compare.py: no number of path %s has a noise in %s" % (path_name(argv[1]), epath))
        return 2
    print("compare.py: %s reproduces %s within %g sd of two seeds: %s" % (
        argv[0], argv[1], K, "yes" if ok else "NO"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
