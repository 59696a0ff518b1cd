#!/usr/bin/python3
"""valgrind memcheck on a short run of the hardening scene (in.scene), serial:
  1. fresh scene, 30 steps, write_restart + write_data, 30 more steps;
  2. read_restart of that file, 30 steps;
  3. read_data of that file, 30 steps.
Every run must report "ERROR SUMMARY: 0 errors" (invalid reads/writes, use
of uninitialised values, invalid frees) and exit 0.  Leaks are reported
(--leak-check=full) and the blocks lost in MEMBRANE code are listed; a leak
allocated by MEMBRANE code fails the test.  Open MPI's own reports are
suppressed with its shipped suppression file.

usage: run_valgrind.py --valgrind VALGRIND --lmp LMP --source SRC [--keep]
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SUPP = "/usr/share/openmpi/openmpi-valgrind.supp"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--valgrind", default="valgrind")
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--steps", type=int, default=30)
    ap.add_argument("--keep", action="store_true")
    a = ap.parse_args()
    a.lmp, a.source = os.path.abspath(a.lmp), os.path.abspath(a.source)
    work = tempfile.mkdtemp(prefix="membrane-valgrind-")
    # leaks are listed but do not count as errors (Open MPI leaks at exit)
    vg = [a.valgrind, "--tool=memcheck", "--error-exitcode=99", "--leak-check=full",
          "--errors-for-leak-kinds=none", "--num-callers=30"]
    if os.path.exists(SUPP):
        vg.append(f"--suppressions={SUPP}")
    base = [a.lmp, "-in", os.path.join(a.source, "unittest", "hardening", "in.scene"), "-var",
            "src", a.source, "-var", "every", "10", "-echo", "none", "-screen", "none", "-nocite"]
    n = a.steps
    runs = [("fresh", ["-var", "n1", str(n), "-var", "n2", str(n), "-var", "wrestart", "1",
                       "-var", "wdata", "1"]),
            ("restart", ["-var", "mode", "restart", "-var", "file", "fresh.restart",
                         "-var", "n1", str(n), "-var", "n2", "0"]),
            ("data", ["-var", "mode", "data", "-var", "file", "fresh.data", "-var", "ztop",
                      "@ztop", "-var", "n1", str(n), "-var", "n2", "0"])]
    failed = 0
    t0 = time.time()
    for name, args in runs:
        if "@ztop" in args:
            args[args.index("@ztop")] = open(os.path.join(work, "fresh.ztop")).read().strip()
        cmd = vg + [f"--log-file={name}.vg"] + base + ["-var", "out", name, "-log", name + ".log"] \
            + args
        t1 = time.time()
        p = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
        rep = open(os.path.join(work, name + ".vg")).read()
        m = re.search(r"ERROR SUMMARY: (\d+) errors", rep)
        nerr = int(m.group(1)) if m else -1
        # leak records whose allocation stack passes through MEMBRANE sources
        records = re.split(r"\n==\d+== \n", rep)
        ours = [r for r in records if "are definitely lost" in r and re.search(
            r"BondMembrane|FixMembranePressure|FixPlaten|PairGranFazekas|GranSubMod\w*Fazekas|"
            r"(bond_membrane|fix_membrane_pressure|fix_platen|pair_gran_fazekas|"
            r"gran_sub_mod_fazekas)\.(cpp|h)", r)]
        lost = re.search(r"definitely lost: ([\d,]+) bytes in ([\d,]+) blocks", rep)
        ok = p.returncode == 0 and nerr == 0 and not ours
        failed += 0 if ok else 1
        print(f"{'ok  ' if ok else 'FAIL'} valgrind {name:8s} {time.time() - t1:6.1f} s: exit "
              f"{p.returncode}, {nerr} errors, definitely lost "
              f"{lost.group(1) + ' bytes in ' + lost.group(2) + ' blocks' if lost else '0 bytes'}"
              f" ({len(ours)} leak records from MEMBRANE code)")
        if not ok:
            print(rep[-6000:])
            print(p.stdout[-2000:])
            for r in ours[:5]:
                print(r)
    print(f"run_valgrind: {len(runs) - failed} of {len(runs)} runs clean in {time.time() - t0:.1f} s")
    if a.keep or failed:
        print(f"run_valgrind: files kept in {work}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
