"""Shared helpers of the MEMBRANE benchmarks (run with /usr/bin/python3)."""
import json, os, platform, re, statistics, subprocess, sys, time

BENCH = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(BENCH)
BUILD = os.path.join(BENCH, "build")          # large data files, logs (git-ignored)
RESULTS = os.path.join(BENCH, "results")
LMP = os.environ.get("LMP", os.path.join(ROOT, "build", "lmp"))
MPIENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
          "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_MCA_mpi_yield_when_idle": "1",
          "OMPI_MCA_hwloc_base_binding_policy": "none"}


def machine():
    cpu = ""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip(); break
    except OSError:
        pass
    try:
        with open("/proc/loadavg") as f:
            load = f.read().split()[:3]
    except OSError:
        load = []
    return {"uname": " ".join(platform.uname()), "nproc": os.cpu_count(), "cpu": cpu,
            "loadavg_at_start": load}


def commit():
    try:
        h = subprocess.check_output(["git", "rev-parse", "HEAD"], cwd=ROOT, text=True).strip()
        dirty = subprocess.call(["git", "diff", "--quiet", "HEAD", "--", "src"], cwd=ROOT) != 0
        return h + ("-dirty(src)" if dirty else "")
    except Exception:
        return "unknown"


def lammps(infile, logfile, np=1, nthreads=1, variables=None, cwd=BUILD, check=True, extra=None):
    """run LAMMPS; returns (command string, wall seconds); with check=False
    a failed run returns (command string, -returncode) instead of exiting"""
    cmd = []
    if np > 1:
        cmd += ["mpirun", "-np", str(np)]
    cmd += [LMP, "-in", infile, "-log", logfile, "-screen", "none"] + list(extra or [])
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    env = dict(os.environ, OMP_NUM_THREADS=str(nthreads), **MPIENV)
    t0 = time.time()
    r = subprocess.run(cmd, cwd=cwd, env=env)
    dt = time.time() - t0
    if r.returncode != 0 and not check:
        return " ".join(cmd), -abs(r.returncode)
    if r.returncode != 0:
        sys.exit("LAMMPS failed (%d): %s\nsee %s" % (r.returncode, " ".join(cmd), logfile))
    return " ".join(cmd), dt


LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
CPU = re.compile(r"^([0-9.]+)% CPU use with (\d+) MPI tasks x (\d+) OpenMP threads")
SECT = re.compile(r"^(Pair|Bond|Kspace|Neigh|Comm|Output|Modify|Other)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)\s*\|\s*([0-9.eE+-]+)")


def parse_runs(logfile):
    """list of runs {label, loop, procs, steps, atoms, sections{avg}, neigh_builds, dangerous}
    a run is labelled by the last line '@BENCH label' printed before it"""
    runs, label, cur = [], None, None
    with open(logfile, errors="replace") as f:
        lines = f.readlines()
    for line in lines:
        if line.startswith("@BENCH "):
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


def interleaved(items, reps):
    """(rep, item) for reps repetitions of items, the order reversed every
    other repetition, so that a drift of the shared machine's speed falls on
    every item alike"""
    for rep in range(reps):
        for item in (items if rep % 2 == 0 else items[::-1]):
            yield rep, item


def stats(values):
    v = sorted(values)
    return {"median": statistics.median(v), "min": v[0], "max": v[-1], "n": len(v),
            "values": [round(x, 5) for x in values]}


def write_json(name, data):
    os.makedirs(RESULTS, exist_ok=True)
    path = os.path.join(RESULTS, name)
    with open(path, "w") as f:
        json.dump(data, f, indent=1)
    return path


def plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as p
    return p
