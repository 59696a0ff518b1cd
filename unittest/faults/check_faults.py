#!/usr/bin/python3
"""Faults survived by the triaxial inputs (issue 22), at the demo scale.

    check_faults.py --lmp LMP --work DIR CASE [--seed N]

CASE (one ctest test each, doc/hardening.rst "Faults survived"):

  prepare  empties DIR and makes the demo preparation (examples/triaxial
           gen.sh + in.prepare) in DIR/prep: the other cases copy its
           prep.restart and prep.vars.
  kill     run (c) to 3 % strain with a restart every 0.5 %, uninterrupted,
           and the same run killed with SIGKILL at three random moments
           (steps drawn with --seed, printed) and started again with the same
           command each time: the curve of the killed run must equal the
           uninterrupted one line for line, every column as written (1 rank:
           a restart between two runs is bitwise, doc/hardening.rst
           Restarts), but for at most one averaging window per resumption
           (fix ave/time skips the window that straddles the restart step),
           and end at the same step.
  write    a kill while the restart file is being written: the run goes on
           from the restart of 0.5 % under a file-size limit (RLIMIT_FSIZE)
           below the restart's size, so the kernel kills LAMMPS (SIGXFSZ) in
           the middle of write_restart; the old restart must be there byte
           for byte and the next launch must continue from it to 1 %, equal
           to the uninterrupted run.
  disk     a restart that cannot be written: (1) its temporary file cannot
           be opened (a directory in its place), (2) the disk is full
           (the temporary file is /dev/full: ENOSPC), (3) the file system
           stops the file inside the last stdio buffer, which LAMMPS writes
           at fclose() without checking (RLIMIT_FSIZE with SIGXFSZ ignored:
           EFBIG); a control shows that write_restart alone then exits with
           status 0 and a file without its end marker.  Each must end with an ERROR line and a non-zero
           exit status, the last good restart unchanged, and a launch after
           the cause is removed must reach 1 %.
  balance  run (c) to 2.5 % strain (about 21,700 steps, fix balance every
           1000 steps shifting the cuts as the sample shortens) on 1, 2 and
           4 ranks: every atom and every bond of the prepared sample must be
           in the final restart, no ERROR, no lost atom or bond.

Each case prints "FAULTS <case>: pass" at the end or "FAULTS <case>: FAIL
..." lines (exit status 1).
"""

import argparse
import hashlib
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TRI = os.path.normpath(os.path.join(HERE, "..", "..", "examples", "triaxial"))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_hwloc_base_binding_policy="none", OMPI_MCA_rmaps_base_oversubscribe="1",
           OMPI_MCA_mpi_yield_when_idle="1", OMPI_MCA_btl_vader_single_copy_mechanism="none",
           OMP_NUM_THREADS="1")
RUN = "c"
# in.run at the demo scale as the project runs it (dt 3e-6, tshare 3), no
# dumps, a restart every 0.5 % of strain
RUNVARS = ["-var", "scale", "demo", "-var", "run", RUN, "-var", "dt", "3e-6", "-var", "tshare",
           "3", "-var", "dstrain", "0.005", "-var", "dump_every", "1000"]

failures = []


def check(ok, what):
    print("  %s: %s" % ("ok  " if ok else "FAIL", what), flush=True)
    if not ok:
        failures.append(what)
    return ok


def frozen_inputs(work):
    """in.prepare, in.run and their includes copied once (freeze.sh)."""
    d = os.path.join(work, "frozen", "inputs")
    if not os.path.isfile(os.path.join(d, "in.run")):
        subprocess.run(["bash", os.path.join(TRI, "freeze.sh"), work, "demo", "inputs"], check=True,
                       stdout=subprocess.DEVNULL)
    return d


def lmp_cmd(a, np, args):
    if np == 1:
        return [a.lmp] + args
    return ["mpirun", "-np", str(np), a.lmp] + args


def run_args(a, out, strain):
    return RUNVARS + ["-var", "out", out, "-var", "pdir", frozen_inputs(a.work), "-var",
                      "strain_max", str(strain), "-in", "in.run"]


def run_in(a, out, strain, np=1, tag="run", preexec=None, fsize=None):
    """in.run to strain; returns (exit status, output).  fsize: a file-size
    limit (RLIMIT_FSIZE) set on the running LAMMPS once it has opened its log
    (not before: MPI's start-up writes files larger than the limit)"""
    log = os.path.join(out, "log.%s" % tag)
    p = subprocess.Popen(lmp_cmd(a, np, run_args(a, out, strain) + ["-log", log]),
                         cwd=frozen_inputs(a.work), env=ENV, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, preexec_fn=preexec)
    if fsize is not None:
        limit_once_logging(p, log, fsize)
    text = p.communicate()[0]
    return p.returncode, text


def limit_once_logging(p, log, fsize):
    """RLIMIT_FSIZE = fsize on process p as soon as it has created its log"""
    while p.poll() is None:
        if os.path.isfile(log):
            resource.prlimit(p.pid, resource.RLIMIT_FSIZE, (fsize, fsize))
            return
        time.sleep(0.002)


def fresh_out(a, name):
    out = os.path.join(a.work, name)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    prep = os.path.join(a.work, "prep")
    for f in ("prep.restart", "prep.vars"):
        shutil.copy(os.path.join(prep, f), out)
    return out


def curve_lines(path):
    """the curve file's lines by step, the last line of each step kept (a
    resumed run writes the steps after its restart again)"""
    lines = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            w = line.split()
            lines[int(w[0])] = w
    return lines


def compare_curves(ref, got, resumptions):
    r = curve_lines(ref)
    g = curve_lines(got)
    missing = sorted(set(r) - set(g))
    extra = sorted(set(g) - set(r))
    common = sorted(set(r) & set(g))
    differ = [s for s in common if r[s] != g[s]]
    print("  curve: %d lines uninterrupted, %d after the faults, %d in common, %d missing %s, "
          "%d extra, %d differ" % (len(r), len(g), len(common), len(missing), missing[:6],
                                   len(extra), len(differ)))
    if differ:
        s = differ[0]
        print("  first differing step %d:\n    %s\n    %s" % (s, " ".join(r[s]), " ".join(g[s])))
    check(not differ, "every common line of the curve equal as written")
    check(len(missing) <= resumptions,
          "at most one window per resumption missing (%d <= %d)" % (len(missing), resumptions))
    check(not extra, "no line that the uninterrupted run lacks")
    check(max(r) == max(g), "same last step (%d, %d)" % (max(r), max(g)))


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def ends_with_marker(path):
    with open(path, "rb") as f:
        f.seek(-16, os.SEEK_END)
        return f.read(15) == b"LammpS RestartT"


def count_atoms_bonds(a, restart):
    inp = os.path.join(a.work, "in.count")
    with open(inp, "w") as f:
        f.write("read_restart %s\nprint \"COUNT atoms $(atoms) bonds $(bonds)\"\n" % restart)
    p = subprocess.run([a.lmp, "-in", inp, "-log", "none", "-echo", "none"], env=ENV,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    for line in p.stdout.splitlines():
        if line.startswith("COUNT"):
            w = line.split()
            return int(w[2]), int(w[4])
    print(p.stdout[-2000:])
    return None


def logs_clean(out):
    bad = []
    for f in sorted(os.listdir(out)):
        if f.startswith("log."):
            t = open(os.path.join(out, f), errors="replace").read()
            for word in ("Unused restart file", "Lost atoms", "Bond atoms missing"):
                if word in t:
                    bad.append("%s in %s" % (word, f))
            if re.search(r"\bnan\b", t):    # a number, not the fix guard_nan
                bad.append("nan in %s" % f)
    return check(not bad, "no 'Unused restart file', lost atom or bond, nan in the logs %s" %
                 (bad if bad else ""))


# ---------------------------------------------------------------------------


def case_prepare(a):
    # a fresh work folder: no earlier case's output reaches the new ones
    for f in os.listdir(a.work):
        shutil.rmtree(os.path.join(a.work, f), ignore_errors=True)
    prep = os.path.join(a.work, "prep")
    os.makedirs(prep)
    subprocess.run(["bash", os.path.join(TRI, "gen.sh"), "demo", "/usr/bin/python3", prep],
                   check=True, env=dict(ENV, SEED="20051"), stdout=subprocess.DEVNULL)
    d = frozen_inputs(a.work)
    p = subprocess.run([a.lmp, "-var", "scale", "demo", "-var", "out", prep, "-var", "pdir", d,
                        "-in", "in.prepare", "-log", os.path.join(prep, "log.prepare")],
                       cwd=d, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       text=True)
    check(p.returncode == 0, "in.prepare exit status 0 (%d)" % p.returncode)
    check(os.path.isfile(os.path.join(prep, "prep.restart")), "prep.restart written")
    check(ends_with_marker(os.path.join(prep, "prep.restart")), "prep.restart complete")


def case_kill(a):
    strain = 0.03
    ref = fresh_out(a, "kill-ref")
    t0 = time.time()
    rc, _ = run_in(a, ref, strain, tag="ref")
    tref = time.time() - t0
    check(rc == 0, "uninterrupted run exit status 0 (%d), %.1f s" % (rc, tref))
    rcurve = os.path.join(ref, "curve.run_%s.dat" % RUN)
    last = max(curve_lines(rcurve))
    rng = random.Random(a.seed)
    targets = sorted(rng.randint(int(0.08 * last), int(0.92 * last)) for _ in range(3))
    print("  seed %d: SIGKILL when the curve file reaches the steps %s of %d" %
          (a.seed, targets, last))
    out = fresh_out(a, "kill-run")
    cfile = os.path.join(out, "curve.run_%s.dat" % RUN)
    kills = 0
    for n, target in enumerate(targets):
        p = subprocess.Popen(lmp_cmd(a, 1, run_args(a, out, strain) +
                                     ["-log", os.path.join(out, "log.launch%d" % n)]),
                             cwd=frozen_inputs(a.work), env=ENV, stdout=subprocess.DEVNULL,
                             stderr=subprocess.STDOUT, start_new_session=True)
        reached = -1
        while p.poll() is None:
            try:
                reached = max(curve_lines(cfile))
            except (OSError, ValueError):
                pass
            if reached >= target:
                os.killpg(p.pid, signal.SIGKILL)
                break
            time.sleep(0.005)
        rc = p.wait()
        restart = os.path.join(out, "restart.run_%s" % RUN)
        step = "-"
        print("  launch %d: %s at curve step %d (rc %d); restart.run_%s %s, .tmp %s" %
              (n, "killed" if rc == -signal.SIGKILL else "ended", reached, rc, RUN,
               "complete" if os.path.isfile(restart) and ends_with_marker(restart) else "absent",
               "present" if os.path.exists(restart + ".tmp") else "absent"), flush=True)
        kills += rc == -signal.SIGKILL
    check(kills == 3, "three launches killed with SIGKILL (%d)" % kills)
    rc, _ = run_in(a, out, strain, tag="final")
    check(rc == 0, "the launch after the kills ends with exit status 0 (%d)" % rc)
    compare_curves(rcurve, cfile, resumptions=3)
    logs_clean(out)


def restart_at_half_percent(a, name):
    """a folder whose run stopped at 0.5 %: (folder, restart path, its sha)"""
    out = fresh_out(a, name)
    rc, _ = run_in(a, out, 0.005, tag="first")
    check(rc == 0, "%s: run to 0.5 %% exit status 0 (%d)" % (name, rc))
    restart = os.path.join(out, "restart.run_%s" % RUN)
    return out, restart, sha(restart)


def short_limit(path, size):
    """a file-size limit inside the last stdio buffer of a file of that size:
    glibc buffers st_blksize bytes and writes the rest at fclose()"""
    tail = size % os.stat(os.path.dirname(path)).st_blksize
    return size - max(1, tail // 2)


def ignore_xfsz():
    # ignored signals stay ignored across exec: a write past the limit then
    # fails with EFBIG instead of killing the process
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def reference_1pct(a):
    """the uninterrupted run to 1 %: its curve, and the size of its restart
    of 1 %, which a run resumed from 0.5 % writes again byte for byte"""
    ref = os.path.join(a.work, "ref-1pct")
    if not os.path.isfile(os.path.join(ref, "done")):
        ref = fresh_out(a, "ref-1pct")
        rc, _ = run_in(a, ref, 0.01, tag="ref")
        check(rc == 0, "uninterrupted run to 1 %% exit status 0 (%d)" % rc)
        open(os.path.join(ref, "done"), "w").close()
    return (os.path.join(ref, "curve.run_%s.dat" % RUN),
            os.path.getsize(os.path.join(ref, "restart.run_%s" % RUN)))


def case_write(a):
    rcurve, size1 = reference_1pct(a)
    out, restart, h = restart_at_half_percent(a, "write")
    limit = size1 // 2
    rc, _ = run_in(a, out, 0.01, tag="killed", fsize=limit)
    tmp = restart + ".tmp"
    print("  restart of 1 %%: %d bytes; file-size limit %d bytes: rc %d, .tmp %s bytes" %
          (size1, limit, rc, os.path.getsize(tmp) if os.path.exists(tmp) else "absent"))
    check(rc == -signal.SIGXFSZ, "LAMMPS killed by SIGXFSZ while writing the restart (rc %d)" % rc)
    check(os.path.isfile(tmp) and os.path.getsize(tmp) == limit,
          "the partial file is the temporary one, cut at the limit")
    check(sha(restart) == h, "the restart of 0.5 % unchanged, byte for byte")
    rc, _ = run_in(a, out, 0.01, tag="resumed")
    check(rc == 0, "the next launch continues to 1 %% (exit status %d)" % rc)
    check(not os.path.exists(tmp), "no temporary file left")
    compare_curves(rcurve, os.path.join(out, "curve.run_%s.dat" % RUN), resumptions=2)
    logs_clean(out)


def case_disk(a):
    rcurve, size1 = reference_1pct(a)
    out, restart, h = restart_at_half_percent(a, "disk")
    tmp = restart + ".tmp"

    def attempt(what, **kw):
        rc, text = run_in(a, out, 0.01, tag=what.split()[0], **kw)
        # LAMMPS's own error lines and in.save's; Open MPI may add ORTE_ERROR_LOG
        # lines of its own after an abort
        err = [l for l in text.splitlines() if l.startswith("ERROR")]
        print("  %s: rc %d, %s" % (what, rc, err[-1] if err else "no ERROR line"))
        check(rc != 0, "%s: non-zero exit status" % what)
        check(bool(err), "%s: an ERROR line" % what)
        check(sha(restart) == h, "%s: the last good restart unchanged" % what)
        return err[-1] if err else ""

    os.makedirs(tmp)
    e = attempt("unwritable (a directory in place of the temporary file)")
    check("restart" in e, "the ERROR names the restart file")
    os.rmdir(tmp)
    os.symlink("/dev/full", tmp)
    attempt("full (the temporary file is /dev/full)")
    os.remove(tmp)
    lim = short_limit(restart, size1)
    e = attempt("short (EFBIG %d bytes before the end, in the buffer written at fclose)" %
                (size1 - lim), preexec=ignore_xfsz, fsize=lim)
    check("in.save" in e, "the short file caught by in.save's end-marker check")
    if os.path.lexists(tmp):
        os.remove(tmp)
    control_plain_write_restart(a, restart)
    rc, _ = run_in(a, out, 0.01, tag="resumed")
    check(rc == 0, "after the cause is removed the run reaches 1 %% (exit status %d)" % rc)
    compare_curves(rcurve, os.path.join(out, "curve.run_%s.dat" % RUN), resumptions=4)
    logs_clean(out)


def control_plain_write_restart(a, restart):
    """why in.save checks the end marker: LAMMPS's write_restart alone,
    stopped 2000 bytes short by the same limit, exits with status 0 and
    leaves a file without its end marker"""
    inp = os.path.join(a.work, "in.control")
    ctl = os.path.join(a.work, "control.restart")
    with open(inp, "w") as f:
        f.write("read_restart %s\nwrite_restart %s\n" % (restart, ctl))

    def once(fsize):
        for f in (ctl, os.path.join(a.work, "log.control")):
            if os.path.exists(f):
                os.remove(f)
        log = os.path.join(a.work, "log.control")
        p = subprocess.Popen([a.lmp, "-in", inp, "-log", log], env=ENV, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, preexec_fn=ignore_xfsz)
        if fsize is not None:
            limit_once_logging(p, log, fsize)
        text = p.communicate()[0]
        return p.returncode, text

    rc, text = once(None)
    if not check(rc == 0 and os.path.isfile(ctl), "control: write_restart alone, no limit"):
        print(text[-3000:])
        return
    full = os.path.getsize(ctl)
    lim = short_limit(ctl, full)
    rc, text = once(lim)
    print("  control, write_restart alone (%d bytes) stopped %d bytes short: rc %d, %d bytes, "
          "end marker %s, ERROR lines %d" % (full, full - lim, rc, os.path.getsize(ctl),
                                             ends_with_marker(ctl),
                                             text.count("ERROR")))
    check(rc == 0 and not ends_with_marker(ctl) and "ERROR" not in text,
          "control: without in.save's check the short file passes for a restart (status 0)")


def case_balance(a):
    prep = count_atoms_bonds(a, os.path.join(a.work, "prep", "prep.restart"))
    check(prep is not None, "prep.restart counted: %s atoms, bonds" % (prep,))
    for np in (1, 2, 4):
        out = fresh_out(a, "balance-np%d" % np)
        t0 = time.time()
        rc, text = run_in(a, out, 0.025, np=np, tag="np%d" % np)
        steps = [l for l in text.splitlines() if l.startswith("PROGRESS")]
        print("  %d ranks: rc %d, %.1f s, %s" % (np, rc, time.time() - t0,
                                                 steps[-1][:60] if steps else "no PROGRESS"))
        check(rc == 0 and "ERROR" not in text, "%d ranks: exit status 0, no ERROR" % np)
        got = count_atoms_bonds(a, os.path.join(out, "restart.run_%s" % RUN))
        check(got == prep, "%d ranks: atoms and bonds at 2.5 %% %s = prepared %s" % (np, got, prep))
        logs_clean(out)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case", choices=["prepare", "kill", "write", "disk", "balance"])
    p.add_argument("--lmp", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--seed", type=int, default=None)
    a = p.parse_args()
    a.lmp = os.path.abspath(a.lmp)
    a.work = os.path.abspath(a.work)
    if a.seed is None:
        a.seed = int.from_bytes(os.urandom(3), "little")
    os.makedirs(a.work, exist_ok=True)
    print("FAULTS %s (work %s)" % (a.case, a.work), flush=True)
    t0 = time.time()
    globals()["case_" + a.case](a)
    if failures:
        print("FAULTS %s: FAIL, %d checks failed (%.0f s)" % (a.case, len(failures),
                                                             time.time() - t0))
        sys.exit(1)
    print("FAULTS %s: pass (%.0f s)" % (a.case, time.time() - t0))


if __name__ == "__main__":
    main()
