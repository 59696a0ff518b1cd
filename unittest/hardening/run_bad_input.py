#!/usr/bin/python3
"""Bad-input runner for the MEMBRANE package (issue 7, item 1).

Runs every case of bad_input_cases.py (an input snippet, or arguments of
tools/membrane_lattice.py, plus the regex its error line must match) as its
own process and checks, for each:
  * it ends within the timeout (no hang, e.g. an error->all reached by only
    some ranks);
  * its exit status is non-zero and it did not die of a signal (no SIGSEGV,
    SIGABRT, ASan/UBSan report, Python traceback);
  * an "ERROR" line (LAMMPS: "ERROR: ..." or "ERROR on proc N: ...";
    the lattice tool: "membrane_lattice.py: error: ...") matches the case's
    regex (the problem), and the command is named on that line or on the
    input line LAMMPS echoed last before it (-echo screen).

usage: run_bad_input.py --lmp LMP --source SRC [--mpiexec MPIEXEC] [--np N]
                        [--group G] [--only NAME,...] [--subset np2] [--list] [-v]
Exit status 0 when every selected case passes.  Data files are written to a
temporary directory (kept with --keep).
"""

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bad_input_cases as cases  # noqa: E402

CRASH = re.compile(r"Segmentation fault|signal \d+|Signal: |core dumped|Aborted|"
                   r"AddressSanitizer|runtime error:|Traceback \(most recent call last\)|"
                   r"terminate called|free\(\): |double free|stack smashing")
ERRLINE = re.compile(r"^(ERROR(?: on proc \d+)?: .*|membrane_lattice\.py: error: .*)$", re.M)


def run_case(c, a, work):
    """returns (ok, why, output, seconds)"""
    np_ = a.np
    if c.kind == "lattice":
        cmd = [sys.executable, os.path.join(a.source, "tools", "membrane_lattice.py")] + \
            list(c.args)
    else:
        inp = os.path.join(work, f"in.{c.name}")
        with open(inp, "w") as f:
            f.write(c.text)
        cmd = [a.lmp, "-in", inp, "-log", "none", "-echo", "screen", "-nocite"]
        if np_ > 1:
            cmd = [a.mpiexec, "-n", str(np_)] + cmd
    t0 = time.time()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, cwd=work,
                         start_new_session=True, text=True, errors="replace")
    try:
        out, _ = p.communicate(timeout=a.timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        return False, f"hang: no exit within {a.timeout} s", out, time.time() - t0
    dt = time.time() - t0
    rc = p.returncode
    if rc < 0:
        return False, f"killed by signal {-rc}", out, dt
    if rc == 0:
        return False, "exit status 0", out, dt
    m = CRASH.search(out)
    if m:
        return False, f"crash marker in output: '{m.group(0)}'", out, dt
    errs = ERRLINE.findall(out)
    if not errs:
        return False, f"exit status {rc} but no ERROR line", out, dt
    hit = [e for e in errs if re.search(c.regex, e)]
    if not hit:
        return False, f"no ERROR line matches /{c.regex}/ (got: {errs[0]})", out, dt
    # the command: on the ERROR line, or the input line LAMMPS echoed last
    # before it (-echo screen; LAMMPS 4Feb2025 prints no "Last command:")
    where = hit[0]
    if c.kind != "lattice":
        cmds = {s.strip() for s in c.text.splitlines() if s.strip()}
        before = out[:out.index(hit[0])].splitlines()
        echoed = [s for s in before if s.strip() in cmds]
        if echoed:
            where += "\n" + echoed[-1]
    if not re.search(c.names, where):
        return False, f"the ERROR does not name the command /{c.names}/: {hit[0]}", out, dt
    return True, hit[0], out, dt


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--source", required=True, help="MEMBRANE source tree")
    ap.add_argument("--mpiexec", default="mpiexec")
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--group", help="only the cases of this group")
    ap.add_argument("--subset", help="only the cases tagged with this (e.g. np2)")
    ap.add_argument("--only", help="comma-separated case names")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--pending", action="store_true",
                    help="also the cases that fail until a noted patch is applied")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args()
    a.lmp, a.source = os.path.abspath(a.lmp), os.path.abspath(a.source)

    sel = [c for c in cases.CASES if a.pending or "pending" not in c.tags]
    if a.group:
        sel = [c for c in sel if c.group == a.group]
    if a.subset:
        sel = [c for c in sel if a.subset in c.tags]
    if a.only:
        names = set(a.only.split(","))
        sel = [c for c in sel if c.name in names]
    if a.np > 1:
        sel = [c for c in sel if c.kind != "lattice"]
    else:
        sel = [c for c in sel if "only_np2" not in c.tags]
    if a.list:
        for c in sel:
            print(f"{c.group:10s} {c.name:36s} /{c.regex}/")
        print(f"{len(sel)} cases")
        return 0
    if not sel:
        print("run_bad_input: no case selected")
        return 1

    work = tempfile.mkdtemp(prefix="membrane-bad-input-")
    cases.write_data_files(work, a.source)
    nfail = 0
    t0 = time.time()
    for c in sel:
        ok, why, out, dt = run_case(c, a, work)
        status = "ok  " if ok else "FAIL"
        print(f"{status} np{a.np} {c.group:9s} {c.name:36s} {dt:5.1f} s  {why}")
        if not ok:
            nfail += 1
            print("---- output (last 25 lines) ----")
            print("\n".join(out.splitlines()[-25:]))
            print("--------------------------------")
        elif a.verbose:
            print("\n".join("    " + s for s in out.splitlines()[-6:]))
    print(f"run_bad_input: {len(sel) - nfail} of {len(sel)} cases passed on {a.np} rank(s) "
          f"in {time.time() - t0:.1f} s")
    if a.keep or nfail:
        print(f"run_bad_input: inputs kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if nfail else 0


if __name__ == "__main__":
    sys.exit(main())
