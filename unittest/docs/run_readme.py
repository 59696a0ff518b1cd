#!/usr/bin/python3
"""Run the shell commands of README.md as written, from the repository root.

Every line of every fenced code block marked ```sh, ```bash or ```shell
(a line ending in a backslash continues on the next) is one command.  Each
runs with `bash -o pipefail -c` in the repository root, one after the other,
the way a new user pastes them after `bash tools/setup.sh demo`; the test
fails if any of them exits with a non-zero status or prints a LAMMPS ERROR
line, if the README has no command left to run, or if a ```lammps block
differs from the input file that the heading above it names (the README
shows examples/membrane/in.minimal, and a command runs that file).

Skipped, each with its reason printed (SKIP below): the setup commands
themselves and the demo.  Only fenced blocks count: commands quoted inline in
the prose are not run.

As root, Open MPI refuses to start without OMPI_ALLOW_RUN_AS_ROOT=1 and
OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1: the README says so, and this script sets
them (and OMPI_MCA_hwloc_base_binding_policy=none, which the README also
recommends) when they are not set, as a root user following the README does.

usage: run_readme.py [--root DIR] [--list] [--timeout S]
  --root DIR   the repository root (default: two levels above this script)
  --list       print what would run and what is skipped, run nothing
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import time

# command (its words, comments dropped) -> why it is not run here
SKIP = {
    "bash tools/setup.sh demo":
        "the setup itself (apt, the LAMMPS build, then the demo): it has run "
        "before this test can, and building again from a test would recurse",
    "bash tools/setup.sh test":
        "the setup and the whole ctest suite: running it from a ctest test "
        "would recurse into this test",
    "bash examples/triaxial/run.sh demo":
        "the demo takes about 4 minutes on 2 cores, most of it the preparation, "
        "and the README gives no way to shorten it; ctest's triaxial_demo runs "
        "this script with the same arguments (in a fresh output folder)",
}
SHELL_TAGS = {"sh", "bash", "shell"}


def blocks(text):
    """Yield (info string, first line number, lines, heading) of each fenced block."""
    lines = text.split("\n")
    i, heading = 0, ""
    while i < len(lines):
        line = lines[i]
        if line.startswith("#") and not line.startswith("#!"):
            heading = line
        m = re.match(r"^```\s*([A-Za-z0-9_+-]*)\s*$", line)
        if m:
            tag, start, body = m.group(1).lower(), i + 2, []
            i += 1
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            yield tag, start, body, heading
        i += 1


def commands(body, start):
    """Join continued lines; yield (line number, command) for non-empty, non-comment lines."""
    cmd, first = "", None
    for n, line in enumerate(body, start):
        if first is None:
            first = n
        if line.endswith("\\"):
            cmd += line[:-1] + " "
            continue
        cmd += line
        if cmd.strip() and not cmd.strip().startswith("#"):
            yield first, cmd.strip()
        cmd, first = "", None


def words(cmd):
    try:
        return " ".join(shlex.split(cmd, comments=True))
    except ValueError:
        return cmd


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root", default=os.path.dirname(os.path.dirname(
        os.path.dirname(os.path.abspath(__file__)))))
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--timeout", type=float, default=900.0)
    a = ap.parse_args()
    root = os.path.abspath(a.root)
    readme = os.path.join(root, "README.md")
    text = open(readme, encoding="utf-8").read()

    env = dict(os.environ)
    if os.geteuid() == 0:
        for k in ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"):
            env.setdefault(k, "1")
    env.setdefault("OMPI_MCA_hwloc_base_binding_policy", "none")

    failures, ran, skipped, seen = [], 0, 0, set()
    for tag, start, body, heading in blocks(text):
        if tag == "lammps":
            m = re.search(r"`([^`]+/in\.[^`/]+)`", heading)
            if not m:
                failures.append("README.md:%d: a ```lammps block under a heading that names "
                                "no input file (%r)" % (start, heading))
                continue
            path = os.path.join(root, m.group(1))
            want = open(path, encoding="utf-8").read().rstrip("\n").split("\n") \
                if os.path.exists(path) else None
            if want != body:
                failures.append("README.md:%d: the ```lammps block is not %s as committed"
                                % (start, m.group(1)))
            else:
                print("same    README.md:%d  the ```lammps block is %s" % (start, m.group(1)))
            continue
        if tag not in SHELL_TAGS:
            continue
        for n, cmd in commands(body, start):
            key = words(cmd)
            if key in SKIP:
                seen.add(key)
                skipped += 1
                print("SKIPPED README.md:%d  %s\n        reason: %s" % (n, cmd, SKIP[key]))
                continue
            if a.list:
                print("would run README.md:%d  %s" % (n, cmd))
                ran += 1
                continue
            print("run     README.md:%d  %s" % (n, cmd), flush=True)
            t0 = time.time()
            try:
                p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=root, env=env,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                   timeout=a.timeout)
                out, rc = p.stdout.decode("utf-8", "replace"), p.returncode
            except subprocess.TimeoutExpired as e:
                out = (e.stdout or b"").decode("utf-8", "replace")
                rc = "timeout after %g s" % a.timeout
            ran += 1
            errors = [l for l in out.split("\n") if l.startswith("ERROR")]
            if rc != 0 or errors:
                tail = "\n".join(out.rstrip("\n").split("\n")[-25:])
                print("        FAILED (exit status %s)%s\n%s" % (
                    rc, ", prints an ERROR line" if errors else "", tail))
                failures.append("README.md:%d: %s (exit status %s)" % (n, cmd, rc))
            else:
                print("        ok, %.1f s" % (time.time() - t0))
    for key in sorted(set(SKIP) - seen):
        print("note: the skip list names %r, which the README no longer has" % key)
    if ran == 0:
        failures.append("README.md: no command to run (are the code blocks still ```sh?)")
    print("README commands: %d %s, %d skipped, %d failed" % (
        ran, "listed" if a.list else "run", skipped, len(failures)))
    for f in failures:
        print("FAILED: " + f)
    if failures:
        return 1
    print("README commands OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
