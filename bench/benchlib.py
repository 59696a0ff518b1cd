"""The one library of the MEMBRANE benchmarks (run with /usr/bin/python3):
paths, provenance and JSON, launching LAMMPS, reading its logs, statistics
of interleaved repetitions, the cut-cylinder scene's data files, plots."""
import argparse, json, os, platform, re, statistics, subprocess, sys, time

BENCH = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(BENCH)
BUILD = os.path.join(BENCH, "build")          # large data files, logs (git-ignored)
RESULTS = os.path.join(BENCH, "results")
PY = "/usr/bin/python3"                       # Debian's, with numpy and matplotlib
LMP = os.environ.get("LMP", os.path.join(ROOT, "build", "lmp"))
MPIENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
          "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_MCA_mpi_yield_when_idle": "1",
          "OMPI_MCA_hwloc_base_binding_policy": "none"}
SECTIONS = ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other")


# ---- provenance and result files

def machine():
    """uname, core count, CPU model and load average of this machine"""
    def read(path):
        """the text of path, empty where it cannot be read"""
        try:
            with open(path) as f:
                return f.read()
        except OSError:
            return ""
    cpu = [l.split(":", 1)[1].strip() for l in read("/proc/cpuinfo").splitlines() if l.startswith("model name")]
    return {"uname": " ".join(platform.uname()), "nproc": os.cpu_count(), "cpu": (cpu or [""])[0],
            "loadavg_at_start": read("/proc/loadavg").split()[:3]}


def commit():
    """the git commit of the tree, '-dirty(src)' when src/ has changes"""
    try:
        h = subprocess.check_output(["git", "rev-parse", "HEAD"], cwd=ROOT, text=True).strip()
        dirty = subprocess.call(["git", "diff", "--quiet", "HEAD", "--", "src"], cwd=ROOT) != 0
        return h + ("-dirty(src)" if dirty else "")
    except Exception:
        return "unknown"


def stamp(**extra):
    """what every result file records: commit, machine, then extra"""
    return dict(commit=commit(), machine=machine(), **extra)


def write_json(name, data, folder=RESULTS):
    """data as folder/name (indent 1); returns the path"""
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, name)
    with open(path, "w") as f:
        json.dump(data, f, indent=1)
    return path


def arguments(doc, lmp=False):
    """an argument parser whose help is doc; lmp: with --lmp (default $LMP or build/lmp)"""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    if lmp:
        ap.add_argument("--lmp", default=LMP, help="the LAMMPS binary (default: %(default)s)")
    return ap


# ---- launching

def lmp_command(infile, logfile, variables=None, extra=None, np=1, lmp=None):
    """the command line (a list) of a LAMMPS run: mpirun -np NP when NP > 1,
    -in, -log, no screen, extra, then -var NAME VALUE for each variable"""
    cmd = ["mpirun", "-np", str(np)] if np > 1 else []
    cmd += [lmp or LMP, "-in", infile, "-log", logfile, "-screen", "none"] + list(extra or [])
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    return cmd


def lmp_env(nthreads=1):
    """the environment of a LAMMPS run: OMP_NUM_THREADS and Open MPI's settings
    (root allowed, oversubscribed, no binding: jobs side by side do not share a core)"""
    return dict(os.environ, OMP_NUM_THREADS=str(nthreads), **MPIENV)


def lammps(infile, logfile, np=1, nthreads=1, variables=None, cwd=None, check=True, extra=None):
    """run LAMMPS in cwd (default BUILD); returns (command string, wall seconds);
    with check=False a failed run returns (command string, -returncode) instead of exiting"""
    cmd = lmp_command(infile, logfile, variables, extra, np)
    os.makedirs(cwd or BUILD, exist_ok=True)
    t0 = time.time()
    r = subprocess.run(cmd, cwd=cwd or BUILD, env=lmp_env(nthreads))
    dt = time.time() - t0
    if r.returncode != 0 and not check:
        return " ".join(cmd), -abs(r.returncode)
    if r.returncode != 0:
        sys.exit("LAMMPS failed (%d): %s\nsee %s" % (r.returncode, " ".join(cmd), logfile))
    return " ".join(cmd), dt


def python(script, *args, quiet=False):
    """run a Python script (PY) with args; stops on failure; quiet: no stdout"""
    subprocess.check_call([PY, script] + [str(a) for a in args],
                          stdout=subprocess.DEVNULL if quiet else None)


def shown(folder, cmd, strip=None, omp=None):
    """a command as the result files record it: 'cd FOLDER && [OMP_NUM_THREADS=N ]CMD',
    the prefix strip taken out of its paths"""
    return "cd %s && %s%s" % (folder, "OMP_NUM_THREADS=%d " % omp if omp is not None else "",
                              cmd.replace(strip, "") if strip else cmd)


# ---- LAMMPS's logs and variable files

LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU = re.compile(r"^([0-9.]+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads")
SECT = re.compile(r"^(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)")


def parse_runs(logfile, mark="@BENCH"):
    """list of runs {label, loop, procs, steps, atoms, cpu_percent, cpu_s,
    sections{avg}, neighbors, neigh_builds, dangerous}; a run is labelled by
    the last line 'MARK label' printed before it"""
    runs, label, cur = [], None, None
    with open(logfile, errors="replace") as f:
        lines = f.readlines()
    for line in lines:
        if line.startswith(mark + " "):
            label = line.split(None, 1)[1].strip()
            continue
        m = LOOP.match(line)
        if m:
            cur = {"label": label, "loop": float(m.group(1)), "procs": int(m.group(2)),
                   "steps": int(m.group(3)), "atoms": int(m.group(4)), "sections": {}}
            runs.append(cur)
            continue
        if cur is not None:
            m = CPU.match(line)
            if m:
                cur["cpu_percent"] = float(m.group(1))
                cur["cpu_s"] = cur["loop"] * float(m.group(1)) / 100.0 * int(m.group(2)) * int(m.group(3))
                continue
            m = SECT.match(line)
            if m and m.group(1) not in cur["sections"]:
                cur["sections"][m.group(1)] = float(m.group(3))
            elif line.startswith("Total # of neighbors"):
                cur["neighbors"] = int(line.split("=")[1])
            elif line.startswith("Neighbor list builds"):
                cur["neigh_builds"] = int(line.split("=")[1])
            elif line.startswith("Dangerous builds"):
                cur["dangerous"] = int(line.split("=")[1])
                cur = None
    return runs


def labelled(runs, skip=()):
    """the runs labelled 'NAME REP' as {NAME: {REP: run}} (the last of a label
    kept); unlabelled runs and the labels in skip left out"""
    out = {}
    for r in runs:
        if r["label"] and r["label"] not in skip:
            name, rep = r["label"].split()
            out.setdefault(name, {})[int(rep)] = r
    return out


def first_error(text):
    """the first line of text that starts with ERROR, or None"""
    return next((l for l in text.splitlines() if l.startswith("ERROR")), None)


def floats(words):
    """the words as floats; a row of NaN where one is not a number"""
    try:
        return [float(x) for x in words]
    except ValueError:
        return [float("nan")] * len(words)


def read_vars(path):
    """{NAME: VALUE} of the lines 'variable NAME STYLE VALUE ...' of a LAMMPS
    file (values as strings)"""
    with open(path) as f:
        return {w[1]: w[3] for w in (line.split() for line in f) if len(w) >= 4 and w[0] == "variable"}


# ---- interleaved repetitions and their statistics

def interleaved(items, reps):
    """(rep, item) for reps repetitions of items, the order reversed every
    other repetition, so that a drift of the shared machine's speed falls on
    every item alike"""
    for rep in range(reps):
        for item in (items if rep % 2 == 0 else items[::-1]):
            yield rep, item


def repeat(items, reps, one):
    """reps interleaved repetitions of items; one(item, rep) -> (command, run).
    Returns the runs of each item and its last command"""
    runs, cmds = {i: [] for i in items}, {}
    for rep, item in interleaved(items, reps):
        cmds[item], r = one(item, rep)
        runs[item].append(r)
    return runs, cmds


def stats(values):
    """median, min, max, n and the values (rounded to 5 digits)"""
    v = sorted(values)
    return {"median": statistics.median(v), "min": v[0], "max": v[-1], "n": len(v),
            "values": [round(x, 5) for x in values]}


def breakdown(runs, keys=SECTIONS):
    """stats of LAMMPS's timing breakdown (s) over runs, per section of keys"""
    return {k: stats([r["sections"].get(k, 0.0) for r in runs]) for k in keys}


def fmt(x, f="%.2f"):
    """stats x as 'median [min, max]' in the format f"""
    return ("%s [%s, %s]" % (f, f, f)) % (x["median"], x["min"], x["max"])


# ---- the cut-cylinder scene (membrane, platen, scaling, instructions)

def packing(N):
    """the dense periodic packing of N grains (bench/packing: seed_positions.py,
    then in.pack on 2 ranks; made once); returns its data file"""
    os.makedirs(BUILD, exist_ok=True)
    name = os.path.join(BUILD, "data.box.%d" % N)
    if not os.path.exists(name):
        seed = os.path.join(BUILD, "seed.box.%d" % N)
        if not os.path.exists(seed):
            python(os.path.join(BENCH, "packing", "seed_positions.py"), "box", N, seed)
        print("  making packing %s (LAMMPS, 2 ranks) ..." % name, flush=True)
        lammps(os.path.join(BENCH, "packing", "in.pack"), name + ".log", np=2,
               variables={"seed": seed, "out": name})
    return name


def carve(N, R, H):
    """grains in a cylinder of radius R (inner side of the membrane) and
    height H, cut from the dense periodic packing of N grains (tiled in z):
    every grain with its surface inside the cylinder.  Returns (path, ztop = H)"""
    import numpy as np
    box = packing(N)
    out = os.path.join(BUILD, "data.cylcut.%d.R%g.H%g" % (N, R, H))
    if not os.path.exists(out):
        txt = open(box).read()
        L = float([l for l in txt.splitlines() if l.endswith("xlo xhi")][0].split()[1])
        body = txt.split("Atoms # sphere")[1].split("Velocities")[0].strip().splitlines()
        a = np.array([[float(x) for x in l.split()[:7]] for l in body])
        d, x, y, z = a[:, 2], a[:, 4] - L / 2, a[:, 5] - L / 2, np.mod(a[:, 6], L)
        sel = []
        for k in range(int(np.ceil(H / L)) + 1):
            zk = z + k * L
            m = (np.hypot(x, y) + d / 2 <= R) & (zk - d / 2 >= 0) & (zk + d / 2 <= H)
            sel += [(dd, xx, yy, zz) for dd, xx, yy, zz in zip(d[m], x[m], y[m], zk[m])]
        with open(out, "w") as f:
            f.write("grains cut from %s: cylinder R=%g H=%g (bench/benchlib.py)\n\n%d atoms\n1 atom types\n\n"
                    % (os.path.basename(box), R, H, len(sel)))
            f.write("%g %g xlo xhi\n%g %g ylo yhi\n%g %g zlo zhi\n\nAtoms # sphere\n\n"
                    % (-R - 1e-3, R + 1e-3, -R - 1e-3, R + 1e-3, -1e-3, H + 1e-3))
            for i, (dd, xx, yy, zz) in enumerate(sel):
                f.write("%d 1 %.10g 7500 %.10g %.10g %.10g\n" % (i + 1, dd, xx, yy, zz))
    return out, H


def atoms(data):
    """the atom count of a LAMMPS data file"""
    with open(data) as f:
        return int(next(l for l in f if l.strip().endswith("atoms")).split()[0])


def hybrid(data):
    """the same grains as atom_style hybrid sphere bond (molecule 0)"""
    out = data + ".hybrid"
    if os.path.exists(out):
        return out
    sec, lines = None, []
    for line in open(data):
        s = line.strip()
        if s and s[0].isalpha() and not s[0].isdigit():
            sec = s.split()[0]
            if sec == "Atoms":
                line = "Atoms # hybrid\n"
            elif sec == "Pair":
                sec = "skip"; continue
        elif sec == "Atoms" and s:
            w = s.split()   # id type diameter density x y z [ix iy iz]
            line = " ".join([w[0], w[1], w[4], w[5], w[6], w[2], w[3], "0"] + w[7:]) + "\n"
        elif sec == "skip":
            continue
        lines.append(line)
    open(out, "w").writelines(lines)
    return out


def membrane_data(Rnode, ztop, offset):
    """membrane of the paper's spacing around the sample (tools/membrane_lattice.py):
    the end rings' nodes (radius 0.5 mm) clear both platens (z = 0 and ztop), free ends"""
    import math
    h = 0.5e-3 * math.sqrt(3) / 2
    z0 = 0.55e-3
    rings = int(math.floor((ztop - 0.55e-3 - z0) / h)) + 1
    out = os.path.join(BUILD, "data.membrane.R%g.rings%d" % (Rnode, rings))
    if not os.path.exists(out):
        python(os.path.join(ROOT, "tools", "membrane_lattice.py"), "--radius", repr(Rnode), "--rings", rings,
               "--z0", repr(z0), "--height", repr((rings - 1) * h), "--grains-types", 1, "--id-offset", offset,
               "--molecule", 1, "-o", out)
    return out


# ---- plots

def plt():
    """matplotlib.pyplot with the Agg backend (no display)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p


def figure(*args, **kw):
    """(figure, axes) of plt().subplots(*args, **kw)"""
    return plt().subplots(*args, **kw)


def save(fig, path, dpi=110):
    """fig laid out tight and written to path"""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)


def stacked(ax, names, parts, keys):
    """one bar per name, parts[name][key] stacked in the order of keys (a legend
    entry per key); returns the bars' tops"""
    top = [0.0] * len(names)
    for k in keys:
        vals = [parts[n][k] for n in names]
        ax.bar(names, vals, bottom=top, label=k)
        top = [t + v for t, v in zip(top, vals)]
    return top


def spread(xs, lo="min", hi="max"):
    """medians of the stats xs and their error bars [[median - lo], [hi - median]]"""
    med = [x["median"] for x in xs]
    return med, [[m - x[lo] for m, x in zip(med, xs)], [x[hi] - m for m, x in zip(med, xs)]]
