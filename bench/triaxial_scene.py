"""The triaxial scene of examples/triaxial for the benchmarks: initial data
files (as examples/triaxial/gen.sh, with a seed) and the prepared state
(examples/triaxial/in.prepare), kept in bench/build/tri-<scale>-s<seed>/."""
import json, os, re
from benchlib import BENCH, BUILD, ROOT, first_error, floats, lammps, parse_runs, python, read_vars

TRI = os.path.join(ROOT, "examples", "triaxial")


def scale_vars(scale):
    """the length factor s and the grain count of examples/triaxial/scale.<scale>"""
    v = read_vars(os.path.join(TRI, "scale." + scale))
    return float(v["s"]), int(v["Ngrains"])


def scene_vars(prep):
    """the -var options that put a LAMMPS input of the benchmarks onto the
    prepared state in prep: tri, out, and scale (from prep.vars, written by
    in.prepare) where it is not the inputs' default, demo; without it a
    sample of another scale would run with scale.demo's platens and rates"""
    prep = os.path.abspath(prep)
    with open(os.path.join(prep, "prep.vars")) as f:
        first = f.readline()
    scale = first.split("(scale")[1].split(")")[0].strip() if "(scale" in first else "demo"
    v = dict(tri=TRI, out=prep)
    if scale != "demo":
        v["scale"] = scale
    return v


def prepared(scale="demo", seed=20051, np=1, log=print):
    """directory with prep.restart / prep.vars of this scale and seed (made once)"""
    out = os.path.join(BUILD, "tri-%s-s%d" % (scale, seed))
    if os.path.exists(os.path.join(out, "prep.restart")):
        return out
    os.makedirs(out, exist_ok=True)
    s, N = scale_vars(scale)
    Rc, H = 10.5e-3 * s, 46e-3 * s
    Rm, Hc = Rc + 0.5e-3, 3 * H
    B, Z1 = 1.6 * Rm + 1e-3, 3 * H + 1e-3
    box = "--box=%.10g,%.10g,%.10g,%.10g,%.10g,%.10g" % (-B, B, -B, B, -1e-3, Z1)
    tools = os.path.join(ROOT, "tools")
    if not os.path.exists(os.path.join(out, "data.grains")):
        python(os.path.join(tools, "triaxial_sample.py"), "--grains", N, "--radius", repr(Rc), "--height", repr(Hc),
               box, "--seed", seed, "-o", os.path.join(out, "data.grains"), quiet=True)
    if not os.path.exists(os.path.join(out, "data.membrane")):
        python(os.path.join(tools, "membrane_lattice.py"), "--radius", repr(Rm), "--height", repr(H),
               "--grains-types", 1, box, "-o", os.path.join(out, "data.membrane"), quiet=True)
    extra = {"maxrelax": 30000} if scale == "demo" else {}
    log("  preparing the %s sample, seed %d (examples/triaxial/in.prepare, %d rank(s)) ..." % (scale, seed, np))
    lammps(os.path.join(TRI, "in.prepare"), os.path.join(out, "log.prepare"), np=np, cwd=TRI,
           variables=dict(scale=scale, out=out, **extra))
    return out


def with_tshare(tag, v, tshare):
    """the tag and -var options of a compression with the stable dashpot's
    tshare N (stored under ts<N>.<tag>; N may be "body", tdamp body);
    N = 1: tag and v as they are"""
    if tshare == 1:
        return tag, v
    return "ts%s.%s" % (tshare_str(tshare), tag), dict(v, tshare=tshare)


def tshare_str(tshare):
    """tshare as in.tshare takes it and file names carry it: 3 (not 3.0), body"""
    return "%g" % tshare if isinstance(tshare, (int, float)) else str(tshare)


def compress(prep, name, np=1, nthreads=1, extra=None, reuse=True, **v):
    """one run of bench/accuracy/in.compress from the prepared state in prep;
    v: its -var options (dt, tdamp, skin, seed, strain_max, nprint, ...).
    Returns a dict: ok, error (the LAMMPS ERROR line or the reason), run
    (parse_runs of the timed run: loop, cpu_s, sections, neigh_builds),
    final (strain, ratio, outside, atoms, ke), curve (list of rows:
    step strain sigma ratio epsv tiltx tilty), log, command.
    A run with the same options as a stored one (log.<name>.json) is not
    repeated unless BENCH_FRESH=1 (run_all.py --fresh)."""
    prep = os.path.abspath(prep)
    log = os.path.join(prep, "log." + name)
    cname = "curve." + name
    vv = dict(scene_vars(prep), cname=cname, label=name)
    vv.update(v)
    cache = log + ".json"
    key = [np, nthreads, extra, sorted((k, str(x)) for k, x in vv.items())]
    if reuse and os.environ.get("BENCH_FRESH") != "1" and os.path.exists(cache):
        with open(cache) as f:
            old = json.load(f)
        if old.get("key") == json.loads(json.dumps(key)):
            return old["res"]
    for f in (log, os.path.join(prep, cname)):
        if os.path.exists(f):
            os.remove(f)
    cmd, t = lammps(os.path.join(BENCH, "accuracy", "in.compress"), log, np=np, nthreads=nthreads,
                    variables=vv, cwd=prep, check=False, extra=extra)
    res = {"name": name, "command": cmd, "log": os.path.relpath(log, ROOT), "vars": v, "ok": t >= 0}
    txt = ""
    if os.path.exists(log):
        with open(log, errors="replace") as f:
            txt = f.read()
    res["error"] = first_error(txt) or ("exit code %d" % -t if t < 0 else None)
    runs = [r for r in parse_runs(log) if r["label"] == name] if txt else []
    res["run"] = runs[-1] if runs else None
    m = re.search(r"^COMPRESS \S+ done: strain (\S+) ratio (\S+) outside (\S+) atoms (\S+) ke (\S+)", txt, re.M)
    res["final"] = dict(zip(("strain", "ratio", "outside", "atoms", "ke"), (float(x) for x in m.groups()))) if m else None
    num = [l for l in txt.split("@BENCH")[-1].splitlines() if re.match(r"^\s*\d+\s", l) or l.startswith("COMPRESS")]
    res["nan"] = any(re.search(r"\b(nan|inf)\b", l, re.I) for l in num)
    cf = os.path.join(prep, cname)
    rows = []
    if os.path.exists(cf):
        with open(cf) as f:
            rows = [floats(line.split()) for line in f if not line.startswith("#")]
    res["curve"] = rows
    if any(x != x for r in rows for x in r):
        res["nan"] = True
    if res["ok"] and res["final"] and (res["final"]["outside"] > 0 or res["nan"]):
        res["ok"] = False
        res["error"] = "grains outside the membrane" if res["final"]["outside"] > 0 else "NaN in the output"
    with open(cache, "w") as f:
        json.dump({"key": key, "res": res}, f)
    return res
