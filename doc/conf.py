# Sphinx configuration for the MEMBRANE documentation pages.
#
#   sphinx-build -W -b html doc build/doc-html     (Debian: python3-sphinx)
#
# The pages are written to go into LAMMPS's doc/src as they are, so they link
# LAMMPS's own pages with :doc:`fix_nve` etc.  Built here, without the rest of
# the LAMMPS manual, such a link resolves to docs.lammps.org, but only for the
# page names listed in LAMMPS_DOCS (each one checked against doc/src of the
# pinned LAMMPS 4Feb2025): a :doc: target that is neither a page here nor on
# that list is still a warning, i.e. an error with -W.
# No extensions: only what Sphinx itself provides.

from docutils import nodes
from pygments.lexer import RegexLexer, bygroups
from pygments.token import Comment, Keyword, Name, Number, String, Text

project = "MEMBRANE"
copyright = "MEMBRANE developers; LAMMPS is distributed under the GPL v2"
root_doc = "index"
extensions = []
# accel_styles.rst is a copy of LAMMPS's doc/src/accel_styles.rst, pulled into
# pair_gran_fazekas_history.rst by '.. include::' as in LAMMPS; not a page
exclude_patterns = ["accel_styles.rst", "_build"]
html_theme = "alabaster"
html_static_path = []
highlight_language = "none"

LAMMPS_URL = "https://docs.lammps.org/"
LAMMPS_DOCS = {
    "Build_package", "Run_options", "Speed_packages", "suffix",
    "atom_style", "balance", "bond_bpm_spring", "bond_coeff", "bond_harmonic",
    "comm_modify", "compute", "compute_pair_local", "compute_reduce",
    "displace_atoms", "fix", "fix_adapt", "fix_addforce", "fix_balance",
    "fix_cmap", "fix_freeze", "fix_halt", "fix_modify", "fix_move", "fix_nve",
    "fix_nve_sphere", "fix_rigid", "fix_wall_gran", "neigh_modify",
    "pair_coeff", "pair_gran", "pair_granular", "pair_modify", "read_data",
    "read_restart", "restart", "run", "run_style", "set", "thermo_style",
    "unfix", "write_data", "write_restart", "plugin", "Modify_requirements",
    "Modify_style", "compute_bond_local", "compute_born_matrix", "fix_ave_time",
    "minimize", "clear", "compute_pe_atom", "compute_pair", "delete_atoms",
    "fix_controller",
}


class LAMMPSLexer(RegexLexer):
    """Input-script highlighting: comments, the command word, variables."""

    name = "LAMMPS"
    aliases = ["LAMMPS", "lammps"]
    tokens = {
        "root": [
            (r"#.*?$", Comment),
            (r"^(\s*)([a-z_]+)", bygroups(Text, Keyword)),
            (r"\$\{[^}]*\}|\$[A-Za-z]|\b[vcfi]_\w+", Name.Variable),
            (r"\"[^\"\n]*\"|'[^'\n]*'", String),
            (r"[-+]?\d+\.?\d*([eE][-+]?\d+)?\b", Number),
            (r"\s+", Text),
            (r".", Text),
        ]
    }


def _lammps_doc(app, env, node, contnode):
    """Resolve :doc: links to LAMMPS's own pages (LAMMPS_DOCS) to docs.lammps.org."""
    if node.get("refdomain") != "std" or node.get("reftype") != "doc":
        return None
    target = node.get("reftarget", "")
    if target not in LAMMPS_DOCS:
        return None
    ref = nodes.reference("", "", internal=False, refuri=LAMMPS_URL + target + ".html")
    ref += contnode
    return ref


def setup(app):
    app.add_lexer("LAMMPS", LAMMPSLexer)
    app.connect("missing-reference", _lammps_doc)
