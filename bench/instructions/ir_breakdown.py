"""Instruction counts (valgrind --tool=callgrind) of the MEMBRANE styles
against LAMMPS's own, on the same inputs: a deterministic complement to the
timed benchmarks, which on this shared 2-core machine scatter by +-15 % and
more.  Instructions are not time (no cache misses, no latencies of sqrt and
divisions), so the timed ratios stay the reference; these numbers show where
the work is and whether a change removed any.

    /usr/bin/python3 bench/instructions/ir_breakdown.py [--lmp build/lmp]

Cases (each a separate valgrind run, a few minutes in all):
  contact  bench/contact packing (3,375 grains, periodic), 200 + 300 steps,
           pair gran/fazekas/history vs gran/hertz/history: Ir of the pair
           compute per neighbour pair and per contact-step
  platen   bench/platen/in.platen_cost (2,685 grains, 300 steps each of
           platens + cylinder, platens, none), the cylinder as fix wall/gran
           zcylinder and as fix platen/zcylinder: Ir per step of the platens
           and of the cylinder (inclusive of the granular model) in % of a step
  scene    examples/triaxial demo run (c) for 0.2 % strain from its
           preparation (examples/triaxial/out-demo/prep.restart must exist:
           bash examples/triaxial/run.sh demo): Ir share of each style
  platen_paper  the platen case on bench/membrane's paper-size sample (23,901
           grains), 100 steps per phase
  membrane_relaxed  the prepared paper-scale sample (out-paper/prep.restart),
           50 + 200 steps of run (c): with the membrane (B) against its nodes
           deleted and the hard cylinder (A): the membrane's cost on a
           relaxed state (bench/membrane/in.membrane_relaxed)
  membrane bench/membrane at the paper's scale, 100 + 200 steps:
           Ir of the integration with the membrane (B) against the grains in
           the hard cylinder (A), the cylinder both ways
Writes bench/results/instructions.json (--out: another name).
"""
import json, os, re, shutil, subprocess, sys, tempfile
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from benchlib import (BENCH, BUILD, RESULTS, ROOT, arguments, carve, lmp_command, packing, stamp,  # noqa: E402
                      write_json)


def annotate(out, inclusive):
    """total Ir and Ir per function of a callgrind output (callgrind_annotate)"""
    ann = subprocess.run(["callgrind_annotate", "--threshold=100",
                          "--inclusive=" + ("yes" if inclusive else "no"), out],
                         capture_output=True, text=True, check=True).stdout
    fns, total = {}, None
    for line in ann.split("\n"):
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(\S.*)", line)
        if not m:
            continue
        n = int(m.group(1).replace(",", ""))
        name = m.group(2)
        if "PROGRAM TOTALS" in name:
            total = n
            continue
        name = re.sub(r"^\?\?\?:", "", name.split(" [")[0])
        fns[name] = fns.get(name, 0) + n
    return total, fns


def callgrind(cmd, cwd, inclusive=False, both=False):
    """total Ir and Ir per function (exclusive, or inclusive of callees; both:
    total, exclusive, inclusive)"""
    out = tempfile.mktemp(prefix="cg.", dir=BUILD)
    subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + cmd,
                   cwd=cwd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    total, fns = annotate(out, False)
    incl = annotate(out, True)[1] if both or inclusive else None
    os.remove(out)
    return (total, fns, incl) if both else (total, incl if inclusive else fns)


def pick(fns, *keys):
    """the Ir of the functions whose names contain one of keys"""
    return sum(v for k, v in fns.items() if any(s in k for s in keys))


def parts(fns, groups):
    """{label: pick(fns, *keys)} of groups [(label, keys)]"""
    return {label: pick(fns, *keys) for label, keys in groups}


def log_value(log, pattern):
    """the last match of pattern in the log, as a float (None: no match)"""
    m = re.findall(pattern, open(log).read())
    return float(m[-1]) if m else None


def copy_prepared(prep, prefix):
    """a scratch folder with the prepared state of examples/triaxial (prep.restart,
    prep.vars), so that in.run's outputs do not land in out-<scale>/"""
    tmp = tempfile.mkdtemp(prefix=prefix, dir=BUILD)
    for f in ("prep.restart", "prep.vars"):
        shutil.copy(os.path.join(prep, f), tmp)
    return tmp


def platen_case(lmp, grains, ztop, R, nsteps, tag):
    """bench/platen/in.platen_cost (nsteps each of platens + cylinder, platens,
    none), the cylinder as fix wall/gran zcylinder and as fix platen/zcylinder:
    inclusive Ir per step of the two platens and of the cylinder, in % of the
    integration's Ir per step (Verlet::run over the 3 nsteps steps)"""
    pp, plat = {}, None
    for variant in ("wall", "platen"):
        log = os.path.join(BUILD, "log.ir.platen.%s.%s" % (tag, variant))
        _, fns = callgrind(lmp_command(os.path.join(BENCH, "platen", "in.platen_cost"), log, dict(
            grains=grains, ztop=ztop, R=R, nsteps=nsteps, nrep=1, cyl=variant), lmp=lmp), BUILD, inclusive=True)
        step = pick(fns, "Verlet::run") / (3.0 * nsteps)
        if variant == "wall":
            # the platens run in 2 nsteps steps (W2, W1), the cylinder in nsteps (W2)
            plat = pick(fns, "FixPlaten::post_force")
            pp["platens_percent_of_step"] = round(100 * plat / (2.0 * nsteps) / step, 2)
            cylr = pick(fns, "FixWallGran::post_force")
        else:
            cylr = pick(fns, "FixPlatenZCylinder::post_force")
        pp["cylinder_%s_percent_of_step" % variant] = round(100 * cylr / nsteps / step, 2)
    pp["platens_and_platen_cylinder_percent"] = round(
        pp["platens_percent_of_step"] + pp["cylinder_platen_percent_of_step"], 2)
    return pp


# the parts of the relaxed membrane case and of the demo scene: (label, function names)
RELAXED_PARTS = [("pair", ("PairGranFazekasHistory::",)), ("bond membrane", ("BondMembrane::",)),
                 ("fix membrane/pressure", ("FixMembranePressure::", "FixMembraneFacets::")),
                 ("fix platen (all)", ("FixPlaten", "PlatenSeal::")),
                 ("fix nve (nodes)", ("FixNVE::",)), ("fix nve/sphere", ("FixNVESphere::",)),
                 ("neighbor", ("NPair", "Neighbor::")), ("comm", ("CommBrick::", "AtomVec")),
                 ("memset (force clear, ...)", ("memset",))]
SCENE_PARTS = [("pair gran/fazekas/history", ("PairGranFazekasHistory::",)), ("bond membrane", ("BondMembrane::",)),
               ("fix membrane/pressure", ("FixMembranePressure::", "FixMembraneFacets::")),
               ("fix platen (2)", ("FixPlaten", "PlatenSeal::")),
               ("fix nve/sphere (grains)", ("FixNVESphere::",)), ("fix nve (nodes)", ("FixNVE::",)),
               ("fix move + atom-style variables (sealed rings, outputs)", ("FixMove::", "Variable::")),
               ("neighbor lists", ("NPair", "Neighbor::")), ("memset (force clear, ...)", ("memset",))]


def main():
    ap = arguments(__doc__, lmp=True)
    ap.add_argument("--cases", default="contact,platen,scene",
                    help="comma list of contact, platen, platen_paper, scene, membrane, membrane_relaxed (the paper-scale "
                         "membrane case takes about 30 min under valgrind)")
    ap.add_argument("--out", default="instructions.json",
                    help="the results file in bench/results/ (default instructions.json)")
    a = ap.parse_args()
    cases = a.cases.split(",")
    lmp = os.path.abspath(a.lmp)
    os.makedirs(BUILD, exist_ok=True)
    out = os.path.join(RESULTS, a.out)
    # results of cases not run this time are kept from the file
    res = json.load(open(out)) if os.path.exists(out) else {}
    res.update({"what": "valgrind callgrind instruction counts (Ir), deterministic", "lmp": lmp})

    # --- contact: same packing, same steps, two pair styles
    data = packing(3375) if "contact" in cases else None
    inp = os.path.join(HERE, "in.contact_ir")
    c = {}
    for ps in ("faz", "hz") if "contact" in cases else ():
        log = os.path.join(BUILD, "log.ir.contact." + ps)
        total, fns = callgrind(lmp_command(inp, log, dict(ps=ps, data=data), lmp=lmp), BUILD)
        pair = pick(fns, "PairGranFazekasHistory::compute" if ps == "faz"
                    else "PairGranHertzHistory::compute")
        npairs = log_value(log, r"Total # of neighbors = (\d+)")
        c[ps] = {"total_Ir": total, "pair_Ir": pair,
                 "pair_Ir_per_neighbour_pair_step": round(pair / (500 * npairs), 1)}
    if c:
        c["pair_Ir_ratio_fazekas_vs_hertz_history"] = round(c["faz"]["pair_Ir"] / c["hz"]["pair_Ir"], 4)
        res["contact"] = c
        print("contact: pair Ir fazekas/hertz_history = %.3f (%.0f vs %.0f Ir per neighbour pair-step)"
              % (c["pair_Ir_ratio_fazekas_vs_hertz_history"],
                 c["faz"]["pair_Ir_per_neighbour_pair_step"], c["hz"]["pair_Ir_per_neighbour_pair_step"]))

    # --- platens and cylinder, at 1/8 of the paper's scale and at its scale
    if "platen" in cases:
        cyl = carve(3375, 5.25e-3, 23e-3)[0]
        res["platen"] = platen_case(lmp, cyl, "0.023", "0.00525", 300, "quick")
        res["platen"]["grains"] = 2685
    grains = os.path.join(BUILD, "data.cylcut.27000.R0.0105.H0.046")
    if "platen_paper" in cases and os.path.exists(grains):
        res["platen_paper_scale"] = platen_case(lmp, grains, "0.046", "0.0105", 100, "paper")
        res["platen_paper_scale"]["grains"] = 23901
    for case, key, label in (("platen", "platen", "1/8 scale"),
                             ("platen_paper", "platen_paper_scale", "paper scale")):
        if case in cases and key in res:
            pp = res[key]
            print("platen (%s): two platens %.2f %% of a step; cylinder: fix wall/gran %.2f %%, "
                  "fix platen/zcylinder %.2f %%" % (label, pp["platens_percent_of_step"],
                                                   pp["cylinder_wall_percent_of_step"],
                                                   pp["cylinder_platen_percent_of_step"]))

    # --- the membrane's cost at the paper's scale (bench/membrane's samples,
    # made by run_all.py --only membrane): Ir of the integration (Verlet::run,
    # 100 + 200 steps) of B (grains + membrane + platens) against A (grains +
    # hard cylinder + platens), the cylinder as fix wall/gran and fix platen
    mem = os.path.join(BUILD, "data.membrane.R0.011.rings104")
    grains = os.path.join(BUILD, "data.cylcut.27000.R0.0105.H0.046")
    if "membrane" in cases and os.path.exists(mem) and os.path.exists(grains + ".hybrid"):
        m = {}
        for label, variant, cylv in (("A_wall", "A", "wall"), ("A_platen", "A", "platen"),
                                     ("B", "B", "wall")):
            log = os.path.join(BUILD, "log.ir.membrane." + label)
            _, fns = callgrind(lmp_command(os.path.join(BENCH, "membrane", "in.membrane_cost"), log, dict(
                variant=variant, cyl=cylv, grains=grains, hgrains=grains + ".hybrid", mem=mem, ztop="0.046",
                R="0.0105", nwarm=100, nsteps=200), lmp=lmp), BUILD, inclusive=True)
            m[label] = pick(fns, "Verlet::run")
        res["membrane_paper_scale"] = {
            "run_Ir": m,
            "B_on_top_of_A_wall_percent": round(100 * (m["B"] / m["A_wall"] - 1), 1),
            "B_on_top_of_A_platen_cylinder_percent": round(100 * (m["B"] / m["A_platen"] - 1), 1)}
        print("membrane (paper scale): B on top of A = %+.1f %% (cylinder fix wall/gran), %+.1f %% "
              "(cylinder fix platen/zcylinder)" % (res["membrane_paper_scale"]["B_on_top_of_A_wall_percent"],
                                                 res["membrane_paper_scale"]["B_on_top_of_A_platen_cylinder_percent"]))

    # --- the membrane's cost on a prepared (relaxed) sample of the paper's
    # scale (examples/triaxial/out-paper/prep.restart, written by in.prepare):
    # Ir of the integration (Verlet::run, nwarm + nsteps) of B (as in.run:
    # membrane, pressure, sealed rings) against A (the nodes deleted, the
    # grains in the hard cylinder fix platen/zcylinder), same state, same run
    prep = os.path.join(ROOT, "examples", "triaxial", "out-paper")
    if "membrane_relaxed" in cases and os.path.exists(os.path.join(prep, "prep.restart")):
        tmp = copy_prepared(prep, "ir.relaxed.")
        m, builds, extra = {}, {}, {}
        for variant in ("A", "B"):
            log = os.path.join(tmp, "log." + variant)
            _, fns, incl = callgrind(lmp_command(os.path.join(BENCH, "membrane", "in.membrane_relaxed"), log, dict(
                prep=tmp, scale="paper", variant=variant, nwarm=50, nsteps=200,
                skin="0.2e-3"), lmp=lmp),    # skin as measured (in.run: 0.1e-3)
                os.path.join(ROOT, "examples", "triaxial"), both=True)
            m[variant] = pick(incl, "Verlet::run")
            builds[variant] = int(log_value(log, r"Neighbor list builds = (\d+)"))
            extra[variant] = parts(fns, RELAXED_PARTS)
        shutil.rmtree(tmp)
        res["membrane_relaxed_paper_scale"] = {
            "state": "examples/triaxial/out-paper/prep.restart (27,000 grains, 14,904 nodes)",
            "steps": "50 + 200, run (c) set-up", "run_Ir": m,
            "neighbor_builds_last_200_steps": builds,
            "B_on_top_of_A_percent": round(100 * (m["B"] / m["A"] - 1), 1),
            # what B adds (exclusive Ir of each part, setup included), in % of A's integration
            "extra_percent_of_A": {k: round(100 * (extra["B"][k] - extra["A"][k]) / m["A"], 1)
                                   for k in extra["B"]}}
        print("membrane (relaxed paper-scale sample): B on top of A = %+.1f %%, neighbour builds "
              "in 200 steps A %d, B %d; what B adds (%% of A): %s" % (
                  res["membrane_relaxed_paper_scale"]["B_on_top_of_A_percent"], builds["A"], builds["B"],
                  res["membrane_relaxed_paper_scale"]["extra_percent_of_A"]))

    # --- the triaxial scene (demo scale)
    prep = os.path.join(ROOT, "examples", "triaxial", "out-demo")
    if "scene" in cases and os.path.exists(os.path.join(prep, "prep.restart")):
        tmp = copy_prepared(prep, "ir.scene.")
        total, fns = callgrind(lmp_command("in.run", os.path.join(tmp, "log"), dict(
            scale="demo", run="c", out=tmp, dstrain="0.002", strain_max="0.002"), lmp=lmp),
            os.path.join(ROOT, "examples", "triaxial"))
        shutil.rmtree(tmp)
        res["scene_demo_run_c"] = {"total_Ir": total, "percent": {
            k: round(100 * v / total, 2) for k, v in parts(fns, SCENE_PARTS).items()}}
        for k, v in res["scene_demo_run_c"]["percent"].items():
            print("scene: %-58s %6.2f %%" % (k, v))
    res.update(stamp(command="/usr/bin/python3 bench/instructions/ir_breakdown.py --lmp " +
                     os.path.relpath(lmp, ROOT) + " --cases " + a.cases + " --out " + a.out))
    print("wrote", write_json(a.out, res))


if __name__ == "__main__":
    main()
