"""Bad-input cases of the MEMBRANE package for run_bad_input.py.

Each case is an input (a scene below plus the bad lines) or the arguments of
tools/membrane_lattice.py, the regex the ERROR line must match (the problem)
and the regex that must name the command (on the ERROR line or LAMMPS's
"Last command:" line; for errors found at "run" the ERROR line itself).
Cases tagged "np2" also run on 2 MPI ranks (error->one vs error->all).
Cases already covered in-process by unittest/*/test_*_errors.cpp are not
repeated here (those check the message; these the process: exit status,
no crash, no hang, and the MPI behaviour).
"""

import os
import re


class Case:
    def __init__(self, group, name, text, regex, names, tags=(), kind="lmp", args=()):
        self.group, self.name, self.text, self.regex, self.names = group, name, text, regex, names
        self.tags, self.kind, self.args = tuple(tags), kind, tuple(args)


# ---- scenes -------------------------------------------------------------

SPHERE = """units si
atom_style sphere
boundary f f f
comm_modify vel yes
region box block -0.01 0.01 -0.01 0.01 0 0.02
create_box 2 box
create_atoms 1 single 0 0 0.0005
create_atoms 2 single 0 0 0.0016
set type * diameter 1e-3
set type * density 2500
"""
LAW = "fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 0.5"
PAIR = "pair_style gran/fazekas/history\npair_coeff * * 1e6 1 1e4 1 0.5\n"
RUN = "fix nve all nve/sphere\ntimestep 1e-7\n"
SPHERE_RUN = SPHERE + PAIR + RUN
PLATEN_OK = "fix bot all platen lo 0.0 radius 5e-3 granular " + LAW + "\n"

MEM_HEAD = """units si
atom_style hybrid sphere bond
atom_modify map array
boundary f f f
comm_modify vel yes
newton on
region box block -4e-3 4e-3 -4e-3 4e-3 -1e-3 7e-3
create_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12
"""
MEM_FIX = "fix press all membrane/pressure 500.0\n"
MEM_TAIL = """mass * 1.0
bond_style membrane
bond_coeff 1 0.5 1e-3
pair_style zero 1e-3
pair_coeff * *
special_bonds lj 1 1 1
neigh_modify exclude molecule/intra all
timestep 1e-6
fix nve all nve
"""


def mem(fix=MEM_FIX, data="membrane.data", read=None, head=MEM_HEAD, tail=MEM_TAIL, end="run 0\n"):
    if read is None:
        read = f"read_data {data} add append fix press facets Facets\n"
    return head + fix + read + tail + end


MEM_OK = mem(end="")

# ---- data files (written into the work directory) --------------------------


def write_data_files(work, source):
    """membrane.data from tools/membrane_lattice.py, and broken variants"""
    import subprocess
    import sys
    tool = os.path.join(source, "tools", "membrane_lattice.py")
    good = os.path.join(work, "membrane.data")
    subprocess.run([sys.executable, tool, "--radius", "3e-3", "--height", "6e-3", "--spacing",
                    "0.5e-3", "--box=-4e-3,4e-3,-4e-3,4e-3,-1e-3,7e-3", "-o", good], check=True)
    text = open(good).read()
    head, rest = text.split("\nFacets\n\n")
    flines = rest.strip("\n").split("\n")
    nf = len(flines)

    def put(name, s):
        with open(os.path.join(work, name), "w") as f:
            f.write(s)

    def facets(lines, header=None, h=head):
        if header is not None:
            h = h.replace(f"\n{nf} facets\n", f"\n{header}\n")
        return h + "\nFacets\n\n" + "\n".join(lines) + "\n"

    f = list(flines)
    f[3] = "4 5 6 99999"
    put("facet_missing_atom.data", facets(f))
    f = list(flines)
    f[5] = "6 7 8"
    put("facet_short.data", facets(f))
    f = list(flines)
    f[5] = "6 7 x8 9"
    put("facet_nonnumeric.data", facets(f))
    f = list(flines)
    f[5] = "6 7 8 9 10"
    put("facet_long.data", facets(f))
    put("facet_header_more.data", facets(flines, header=f"{nf + 3} facets"))
    put("facet_header_less.data", facets(flines, header=f"{nf - 3} facets"))
    put("facet_header_word.data", facets(flines, header=f"{nf} facet"))
    put("facet_header_negative.data", facets([], header="-3 facets"))
    # atom 1 is a node of FACETMAX + 1 = 13 facets (ids only, never computed)
    many = [f"{k} 1 {k + 1} {k + 2}" for k in range(1, 14)]
    put("facet_too_many.data", facets(many, header="13 facets"))
    # a bond naming an atom that does not exist
    put("bond_missing_atom.data", text.replace("\nBonds\n\n1 1 1 2\n", "\nBonds\n\n1 1 1 99999\n"))
    # facets in the data file, but read_data without the fix keyword
    put("facets_no_fix.data", text)
    # a membrane with only the springs
    put("nofacets.data", head.replace(f"\n{nf} facets\n", "\n"))


# ---- the cases ------------------------------------------------------------

CASES = []


def add(group, name, text, regex, names, tags=()):
    CASES.append(Case(group, name, text, regex, names, tags))


def lattice(name, args, regex):
    CASES.append(Case("lattice", name, None, regex, r"membrane_lattice\.py", kind="lattice",
                      args=args))


P = r"[Pp]air.*gran/fazekas/history"
# pair_style / pair_coeff gran/fazekas/history (more in test_contact_errors.cpp)
add("pair", "pair_coeff_types_only", SPHERE + "pair_style gran/fazekas/history\npair_coeff * *\n",
    r"gran/fazekas/history: expected 'I J kn gn kt gt mu', got 2 arguments", P)
add("pair", "pair_coeff_nonnumeric_kt", SPHERE + "pair_style gran/fazekas/history\n"
    "pair_coeff * * 1e6 1 x1e4 1 0.5\n", r"Expected floating point parameter instead of 'x1e4'",
    r"pair_coeff")
add("pair", "pair_coeff_type_zero", SPHERE + "pair_style gran/fazekas/history\n"
    "pair_coeff 0 1 1e6 1 1e4 1 0.5\n", r"Invalid range string: 0", r"pair_coeff", ["np2"])
add("pair", "pair_style_tdamp_extra", SPHERE + "pair_style gran/fazekas/history tdamp literal 5\n",
    r"gran/fazekas/history: unknown keyword 5", P)
add("pair", "pair_style_dissipation_missing", SPHERE + "pair_style gran/fazekas/history dissipation\n",
    r"Illegal pair_style gran/fazekas/history dissipation command: missing argument", P)
add("pair", "pair_style_dissipation_not_boolean", SPHERE +
    "pair_style gran/fazekas/history dissipation maybe\n", r"Expected boolean parameter", P)
add("pair", "pair_no_ghost_velocity_hybrid", mem(head=MEM_HEAD.replace("comm_modify vel yes",
    "comm_modify vel no cutoff 2e-3"), tail=MEM_TAIL.replace("pair_style zero 1e-3\npair_coeff * *",
    "pair_style gran/fazekas/history\npair_coeff * * 1e6 1 1e4 1 0.5")),
    r"requires ghost atoms to store velocity: use 'comm_modify vel yes'", P, ["np2"])

# fix membrane/nve (the messages also in unittest/membrane/test_membrane_nve.cpp)
N = r"[Ff]ix membrane/nve"
add("nve", "membrane_nve_argument", SPHERE + PAIR + "fix n all membrane/nve spheres\n",
    r"Illegal fix membrane/nve command: unknown keyword spheres \(the only one is sphere\)", N, ["np2"])
add("nve", "membrane_nve_sphere_point", SPHERE + PAIR + "set atom 1 diameter 0.0\nfix n all membrane/nve sphere\n"
    "run 0\n", r"Fix membrane/nve sphere requires extended particles: 1 atoms of group all have radius 0", N,
    ["np2"])
add("nve", "membrane_nve_respa", SPHERE + PAIR + "fix n all membrane/nve\nrun_style respa 2 2\n"
    "timestep 1e-7\nrun 1\n", r"Fix membrane/nve does not support run_style respa", N, ["np2"])

# granular sub-models fazekas in pair granular and fix wall/gran
W = r"[Gg]ranular .*fazekas|fix wall/gran|pair_coeff"
add("submodel", "wallgran_normal_negative_kn", SPHERE_RUN +
    "fix w all wall/gran granular fazekas -1e6 1 damping fazekas tangential fazekas 1e4 1 0.5 "
    "zplane 0 NULL\n", r"normal model fazekas: kn must be > 0", r"[Gg]ranular normal model fazekas")
add("submodel", "wallgran_damping_needs_fazekas", SPHERE_RUN +
    "fix w all wall/gran granular hertz 1e6 1 damping fazekas tangential fazekas 1e4 1 0.5 "
    "zplane 0 NULL\nrun 0\n", r"damping model fazekas requires normal model fazekas, not hertz",
    r"[Gg]ranular damping model fazekas", ["np2"])
add("submodel", "wallgran_tangential_negative_mu", SPHERE_RUN +
    "fix w all wall/gran granular fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 -0.5 "
    "zplane 0 NULL\n", r"tangential model fazekas: kt must be > 0, gt >= 0 and mu >= 0",
    r"[Gg]ranular tangential model fazekas")
add("submodel", "wallgran_tangential_missing_coeff", SPHERE_RUN +
    "fix w all wall/gran granular fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 "
    "zplane 0 NULL\n", r"floating point parameter instead of 'zplane'|[Ii]llegal|coefficients",
    r"fix w all wall/gran")
add("submodel", "pair_granular_normal_missing_coeff", SPHERE + "pair_style granular\n"
    "pair_coeff * * fazekas 1e6 damping fazekas tangential fazekas 1e4 1 0.5\n",
    r"floating point parameter instead of 'damping'", r"pair_coeff \* \* fazekas")
add("submodel", "pair_granular_literal_zero_kt", SPHERE + "pair_style granular\n"
    "pair_coeff * * fazekas 1e6 1 damping fazekas tangential fazekas/literal 0 1 0.5\n",
    r"tangential model fazekas/literal: kt must be > 0", r"[Gg]ranular tangential model fazekas")
add("submodel", "pair_granular_no_tangential", SPHERE + "pair_style granular\n"
    "pair_coeff * * fazekas 1e6 1 damping fazekas\n", r"[Tt]angential", r"pair_coeff|[Gg]ranular")
add("submodel", "pair_granular_nonnumeric_gn", SPHERE + "pair_style granular\n"
    "pair_coeff * * fazekas 1e6 one damping fazekas tangential fazekas 1e4 1 0.5\n",
    r"floating point parameter instead of 'one'", r"pair_coeff \* \* fazekas")

# bond_style / bond_coeff membrane (more in test_membrane_errors.cpp)
B = r"[Bb]ond style membrane|bond_coeff"
add("bond", "bond_coeff_extra", mem(tail=MEM_TAIL.replace("bond_coeff 1 0.5 1e-3",
    "bond_coeff 1 0.5 1e-3 7"), end=""), r"bond style membrane expects 'type ks gs'", B)
add("bond", "bond_coeff_nonnumeric", mem(tail=MEM_TAIL.replace("bond_coeff 1 0.5 1e-3",
    "bond_coeff 1 stiff 1e-3"), end=""), r"floating point parameter instead of 'stiff'", B)
add("bond", "bond_coeff_type_out_of_range", mem(tail=MEM_TAIL.replace("bond_coeff 1 0.5 1e-3",
    "bond_coeff 2 0.5 1e-3"), end=""), r"Numeric index 2 is out of bounds", B, ["np2"])
add("bond", "bond_style_without_bonds", SPHERE + "bond_style membrane\n",
    r"[Bb]ond_style command when no bonds allowed|no bonds", r"bond_style membrane")
add("bond", "bond_coeff_unset_type", mem(tail=MEM_TAIL.replace("bond_coeff 1 0.5 1e-3\n", "")),
    r"[Aa]ll bond coeffs are not set|[Bb]ond coeff", r"[Bb]ond")
add("bond", "bond_names_missing_atom", mem(data="bond_missing_atom.data"),
    r"[Bb]ond atoms? .*missing|[Ii]nvalid atom ID in Bonds", r"read_data|[Bb]ond", ["np2"])

# fix membrane/pressure (more in test_membrane_errors.cpp)
F = r"membrane/pressure"
add("pressure", "pressure_missing_value", mem(fix="fix press all membrane/pressure\n", end=""),
    r"Illegal fix membrane/pressure command: missing argument", F)
add("pressure", "pressure_nonnumeric", mem(fix="fix press all membrane/pressure 5e2Pa\n", end=""),
    r"floating point parameter instead of '5e2Pa'", F)
add("pressure", "pressure_work_missing", mem(fix="fix press all membrane/pressure 500 work\n",
    end=""), r"Illegal fix membrane/pressure work command: missing argument", F)
add("pressure", "pressure_work_not_boolean", mem(fix="fix press all membrane/pressure 500 work 2\n",
    end=""), r"Expected boolean parameter", F)
add("pressure", "pressure_caps_missing_zhi", mem(fix="fix press all membrane/pressure 500 caps 0\n",
    end=""), r"Illegal fix membrane/pressure caps command: missing argument", F)
add("pressure", "pressure_variable_atom_style", "variable p atom 500.0*z\n" +
    mem(fix="fix press all membrane/pressure v_p\n"),
    r"Variable p for fix membrane/pressure pressure must be an equal-style variable", F, ["np2"])
add("pressure", "pressure_variable_string_style", "variable p string 500\n" +
    mem(fix="fix press all membrane/pressure v_p\n"),
    r"Variable p for fix membrane/pressure pressure must be an equal-style variable", F)
add("pressure", "pressure_caps_variable_missing", "variable lo equal 0\n" +
    mem(fix="fix press all membrane/pressure 500 caps v_lo v_hi\n"),
    r"Variable hi for fix membrane/pressure caps zhi does not exist", F)
add("pressure", "pressure_wrong_atom_style", SPHERE + "fix press all membrane/pressure 500\n",
    r"requires atom IDs and an atom map", F)
add("pressure", "pressure_2d", "dimension 2\n" + MEM_HEAD.replace("boundary f f f",
    "boundary f f p").replace("-1e-3 7e-3", "-1e-3 1e-3") + "fix press all membrane/pressure 500\n",
    r"membrane/pressure requires a 3d system", F)
add("pressure", "facets_without_fix_header", mem(read="read_data membrane.data add append\n"),
    r"[Uu]nknown identifier in data file: \d+ facets", r"read_data")
add("pressure", "facet_names_missing_atom", mem(data="facet_missing_atom.data"),
    r"facet 5 6 99999 in Facets section names an atom that does not exist", F, ["np2"])
add("pressure", "facet_too_few_columns", mem(data="facet_short.data"),
    r"Incorrect format of Facets section for fix membrane/pressure", F, ["np2"])
add("pressure", "facet_too_many_columns", mem(data="facet_long.data"),
    r"Incorrect format of Facets section for fix membrane/pressure: .*too many", F)
add("pressure", "facet_nonnumeric", mem(data="facet_nonnumeric.data"),
    r"Incorrect format of Facets section for fix membrane/pressure", F, ["np2"])
add("pressure", "facet_header_word", mem(data="facet_header_word.data"),
    r"[Uu]nknown identifier in data file|Invalid read_data header line for fix membrane/pressure",
    r"read_data|membrane/pressure")
add("pressure", "facet_header_negative", mem(data="facet_header_negative.data"),
    r"Invalid read_data header line for fix membrane/pressure", F, ["np2"])
add("pressure", "facet_header_count_too_large", mem(data="facet_header_more.data"),
    r"Facets|[Uu]nexpected end of data file|Incorrect format|Unknown", r"read_data|membrane/pressure")
add("pressure", "facet_header_count_too_small", mem(data="facet_header_less.data"),
    r"[Uu]nknown identifier in data file|Incorrect format", r"read_data|membrane/pressure")
add("pressure", "facet_atom_in_too_many_facets", mem(data="facet_too_many.data"),
    r"atom 1 is a node of more than 12 facets", F, ["np2"])
add("pressure", "facet_zero_area_after_set", mem(end="set atom 2 x 3e-3 y 0 z 0\nrun 0\n"),
    r"membrane/pressure press: 1 degenerate facets \(zero area or a repeated node\)", F, ["np2"])
add("pressure", "facet_atoms_beyond_ghost_cutoff",
    mem(head=MEM_HEAD.replace("comm_modify vel yes", "comm_modify vel yes cutoff 1e-4"),
        tail=MEM_TAIL.replace("pair_style zero 1e-3", "pair_style zero 1e-5") +
        "neighbor 1e-5 bin\n"),
    r"membrane/pressure press: facet atoms .* missing on proc|[Bb]ond atoms .* missing", F + "|[Bb]ond",
    ["np2", "only_np2"])

# fix platen (+ fix_modify); more in unittest/platen/test_platen.cpp
PL = r"[Ff]ix platen|platen|fix_modify"
add("platen", "platen_missing_z0", SPHERE_RUN + "fix top all platen hi\n",
    r"Illegal fix platen command: missing argument", PL)
add("platen", "platen_dissipation_not_boolean", SPHERE_RUN +
    "fix top all platen hi 0.01 dissipation often granular " + LAW + "\n",
    r"Expected boolean parameter", PL)
add("platen", "platen_bad_side", SPHERE_RUN + "fix top all platen up 0.01 granular " + LAW + "\n",
    r"side must be lo or hi, not up", PL)
add("platen", "platen_nonnumeric_z0", SPHERE_RUN + "fix top all platen hi top granular " + LAW + "\n",
    r"floating point parameter instead of 'top'", PL)
add("platen", "platen_no_granular", SPHERE_RUN + "fix top all platen hi 0.01 mass 1\n",
    r"missing granular keyword", PL)
add("platen", "platen_granular_twice", SPHERE_RUN + "fix top all platen hi 0.01 granular " + LAW +
    " granular " + LAW + "\n", r"granular keyword given twice", PL)
add("platen", "platen_negative_mass", SPHERE_RUN + "fix top all platen hi 0.01 mass -1 granular " +
    LAW + "\n", r"mass must be >= 0, not -1", PL)
add("platen", "platen_zero_radius", SPHERE_RUN + "fix top all platen hi 0.01 radius 0 granular " +
    LAW + "\n", r"radius must be > 0, not 0", PL)
add("platen", "platen_force_without_mass", SPHERE_RUN + "fix top all platen hi 0.01 mode force -1 "
    "granular " + LAW + "\nrun 0\n", r"mode force requires a mass > 0", PL, ["np2"])
# "mode fixed" after "tilt free" in one fix command (it used to freeze the
# platen silently; the other order is an error too)
add("platen", "platen_tilt_free_then_mode_fixed", SPHERE_RUN + "fix top all platen hi 0.01 inertia 1 "
    "tilt free mode fixed granular " + LAW + "\nrun 0\n",
    r"mode fixed contradicts tilt free", PL)
add("platen", "platen_mode_fixed_then_tilt_free", SPHERE_RUN + "fix top all platen hi 0.01 inertia 1 "
    "mode fixed tilt free granular " + LAW + "\nrun 0\n",
    r"tilt free requires mode velocity or force, not fixed", PL, ["np2"])
add("platen", "platen_tilt_free_no_inertia", SPHERE_RUN + "fix top all platen hi 0.01 mode velocity "
    "-0.01 tilt free granular " + LAW + "\nrun 0\n", r"tilt free requires an inertia > 0", PL)
add("platen", "platen_tilt_free_periodic_x", SPHERE_RUN.replace("boundary f f f", "boundary p f f") +
    "fix top all platen hi 0.01 inertia 1 mode velocity -0.01 tilt free granular " + LAW +
    "\nrun 0\n", r"tilt free requires non-periodic x and y", PL)
add("platen", "platen_periodic_z", SPHERE_RUN.replace("boundary f f f", "boundary f f p") +
    "fix top all platen hi 0.01 granular " + LAW + "\n", r"cannot be used with a periodic z", PL)
add("platen", "platen_variable_atom_style", SPHERE_RUN + "variable vz atom -0.01*z\n"
    "fix top all platen hi 0.01 mode velocity v_vz granular " + LAW + "\nrun 0\n",
    r"variable vz must be an equal-style variable", PL, ["np2"])
add("platen", "platen_variable_missing", SPHERE_RUN + "fix top all platen hi 0.01 mass 1 "
    "mode force v_load granular " + LAW + "\nrun 0\n", r"variable load does not exist", PL)
add("platen", "platen_unknown_mode", SPHERE_RUN + "fix top all platen hi 0.01 mode push granular " +
    LAW + "\n", r"unknown mode push \(use fixed, velocity or force\)", PL)
add("platen", "platen_velocity_missing_value", SPHERE_RUN + "fix top all platen hi 0.01 granular " +
    LAW + " mode velocity\n", r"Illegal fix platen mode velocity command: missing argument", PL)
add("platen", "platen_bad_tilt", SPHERE_RUN + "fix top all platen hi 0.01 tilt maybe granular " +
    LAW + "\n", r"tilt must be free or frozen, not maybe", PL)
add("platen", "platen_unknown_keyword", SPHERE_RUN + "fix top all platen hi 0.01 granular " + LAW +
    " speed 3\n", r"unknown keyword speed", PL)
add("platen", "platen_heat_model", SPHERE_RUN + "fix top all platen hi 0.01 granular " + LAW +
    " heat area 1\n", r"does not support a heat sub-model", PL)
add("platen", "platen_wrong_atom_style", "units si\natom_style atomic\nregion box block 0 1 0 1 0 1\n"
    "create_box 1 box\nfix top all platen hi 0.5 granular " + LAW + "\n",
    r"requires atoms with radius, rmass and omega", PL)
add("platen", "platen_no_ghost_velocity", SPHERE.replace("comm_modify vel yes", "") + PAIR + RUN +
    PLATEN_OK + "run 0\n", r"comm_modify vel yes", r"gran/fazekas/history|[Ff]ix platen")
add("platen", "fix_modify_tilt_free_mode_fixed", SPHERE_RUN + "fix top all platen hi 0.01 inertia 1 "
    "mode velocity -0.01 tilt free granular " + LAW + "\nrun 0\nfix_modify top mode fixed tilt free\n"
    "run 0\n", r"tilt free requires mode velocity or force, not fixed", PL, ["np2"])
add("platen", "fix_modify_force_without_mass", SPHERE_RUN + PLATEN_OK.replace("bot", "top").replace(
    " lo 0.0", " hi 0.01") + "run 0\nfix_modify top mode force -1\nrun 0\n",
    r"mode force requires a mass > 0", PL)
add("platen", "fix_modify_mode_missing", SPHERE_RUN + PLATEN_OK + "fix_modify bot mode\n",
    r"Illegal fix platen mode command: missing argument", PL)
add("platen", "fix_modify_granular_bad_model", SPHERE_RUN + PLATEN_OK +
    "fix_modify bot granular fazekas 1e6 1 damping fazekas tangential fazekas -1e4 1 0.5\n",
    r"tangential model fazekas: kt must be > 0", r"[Gg]ranular tangential model fazekas")
add("platen", "fix_modify_unknown_keyword", SPHERE_RUN + PLATEN_OK + "fix_modify bot speed 1\n",
    r"Fix bot platen does not support fix_modify speed command", PL)

# tools/membrane_lattice.py
lattice("lattice_too_few_nodes", ["--nodes-per-ring", "2", "-o", "x.data"], r"lattice too small")
lattice("lattice_nonnumeric_radius", ["--radius", "3mm", "-o", "x.data"],
        r"argument --radius: invalid float value: '3mm'")
lattice("lattice_box_five_numbers", ["--box=-1,1,-1,1,0", "-o", "x.data"],
        r"--box needs 6 comma-separated numbers")
lattice("lattice_box_nonnumeric", ["--box=-1,1,-1,1,0,top", "-o", "x.data"],
        r"--box needs 6 comma-separated numbers")
lattice("lattice_type_beyond_types", ["--atom-type", "3", "--atom-types", "2", "-o", "x.data"],
        r"atom/bond type larger than the number of types")
lattice("lattice_unknown_option", ["--radios", "3e-3", "-o", "x.data"],
        r"unrecognized arguments: --radios")
lattice("lattice_zero_spacing", ["--spacing", "0", "-o", "x.data"], r"--spacing must be > 0")
lattice("lattice_negative_radius", ["--radius=-3e-3", "-o", "x.data"], r"--radius must be > 0")
lattice("lattice_zero_diameter", ["--diameter", "0", "-o", "x.data"], r"--diameter must be > 0")
lattice("lattice_one_ring", ["--rings", "1", "-o", "x.data"], r"lattice too small")
lattice("lattice_zero_type", ["--atom-type", "0", "-o", "x.data"], r"--atom-type must be >= 1")
lattice("lattice_unwritable_output", ["-o", "no/such/dir/x.data"], r"cannot write no/such/dir/x.data")
lattice("lattice_box_too_small", ["--radius", "3e-3", "--box=-1e-3,1e-3,-1e-3,1e-3,0,1e-2",
                                  "-o", "x.data"], r"--box does not contain the membrane")
