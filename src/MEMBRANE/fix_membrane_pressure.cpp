/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers

   Fix membrane/pressure: a confining pressure p on the triangular facets
   of a membrane.  Facet (a,b,c) is oriented so that its area vector
   N = (b-a) x (c-a) = 2 A n_out points OUT of the sample; each of its
   three nodes gets the force

     f = -p A n_out / 3 = -p N / 6

   which points into the sample for p > 0.  The facets are owned by the
   fix in the pattern of fix cmap: every atom stores the facets it is a
   node of (the lists migrate with the atoms and go into restart files),
   the facet list is rebuilt with local/closest-image indices at every
   reneighboring, and each proc computes the facets that touch one of its
   own atoms, adding forces to its own atoms only (as with newton_bond
   off), so no reverse communication is needed.  Global sums (force, area,
   volume) count each facet on the proc that owns its first node.

   Volume: the flux of F = (x,y,0)/2 (div F = 1) through the membrane,
     V = sum_facets (c_x N_x + c_y N_y) / 4,  c = facet centroid,
   is exactly the volume enclosed by the membrane and any two planes
   z = const through its end rings (F is tangential to such planes, so
   the caps contribute nothing).  With caps (two horizontal planes, or the
   planes of two fix platen, tilted or not) every facet is first clipped
   to the sample's side of both planes, and the boundary of what is left
   is closed by flat caps in the planes: the flux through the cap is the
   sum, over the boundary's edges, of the flux through the triangle from
   the edge to a point of its plane.  Every facet adds that triangle for
   each of its clipped edges; an edge inside the membrane is added twice
   with opposite orientations and cancels, so only the boundary remains.
------------------------------------------------------------------------- */

#include "membrane_compile.h"    // first: applies to all code below

#include "fix_membrane_pressure.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_platen.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "respa.h"
#include "tokenizer.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int FACETMAX = 12;    // max # of facets one atom is a node of
static constexpr int LISTDELTA = 10000;
static constexpr double LB_FACTOR = 1.5;

/* ---------------------------------------------------------------------- */

static void parse_value(LAMMPS *lmp, const char *arg, double &value, char *&str)
{
  if (utils::strmatch(arg, "^v_")) {
    str = utils::strdup(arg + 2);
    value = 0.0;
  } else {
    str = nullptr;
    value = utils::numeric(FLERR, arg, false, lmp);
  }
}

/* ---------------------------------------------------------------------- */

FixMembranePressure::FixMembranePressure(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pstr(nullptr), num_facet(nullptr), facet_atom1(nullptr),
    facet_atom2(nullptr), facet_atom3(nullptr), facetlist(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix membrane/pressure", error);

  capstr[0] = capstr[1] = capid[0] = capid[1] = nullptr;
  capfix[0] = capfix[1] = nullptr;
  capvalue[0] = capvalue[1] = 0.0;
  pvar = capvar[0] = capvar[1] = -1;
  capflag = 0;
  workflag = 0;
  work_local = 0.0;

  parse_value(lmp, arg[3], pvalue, pstr);

  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "caps") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix membrane/pressure caps", error);
      if (strcmp(arg[iarg + 1], "platen") == 0) {
        if (iarg + 4 > narg)
          utils::missing_cmd_args(FLERR, "fix membrane/pressure caps platen", error);
        delete[] capid[0];
        delete[] capid[1];
        capid[0] = utils::strdup(arg[iarg + 2]);
        capid[1] = utils::strdup(arg[iarg + 3]);
        if (strcmp(capid[0], capid[1]) == 0)
          error->all(
              FLERR,
              "Fix membrane/pressure caps platen: two different platens needed, not {} twice",
              capid[0]);
        capflag = CAPS_PLATEN;
        iarg += 4;
      } else {
        parse_value(lmp, arg[iarg + 1], capvalue[0], capstr[0]);
        parse_value(lmp, arg[iarg + 2], capvalue[1], capstr[1]);
        capflag = CAPS_Z;
        iarg += 3;
      }
    } else if (strcmp(arg[iarg], "work") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/pressure work", error);
      workflag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix membrane/pressure keyword: {}", arg[iarg]);
  }
  if (capflag == CAPS_Z && !capstr[0] && !capstr[1] && capvalue[0] >= capvalue[1])
    error->all(FLERR, "Fix membrane/pressure caps: zlo {} must be below zhi {}", capvalue[0],
               capvalue[1]);

  if (!atom->tag_enable || (atom->map_style == Atom::MAP_NONE))
    error->all(FLERR,
               "Fix membrane/pressure requires atom IDs and an atom map: use a molecular atom "
               "style such as 'atom_style hybrid sphere bond' (or 'atom_modify map yes')");
  if (domain->dimension != 3) error->all(FLERR, "Fix membrane/pressure requires a 3d system");

  restart_global = 1;
  restart_peratom = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extscalar = 1;
  extvector = 0;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  thermo_energy = 0;
  thermo_virial = 0;
  wd_header = 1;
  wd_section = 1;
  dynamic_group_allow = 0;
  respa_level_support = 1;
  ilevel_respa = 0;

  nfacets = nfacets_file = 0;
  nmax_previous = 0;
  FixMembranePressure::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);

  nfacetlist = maxfacetlist = 0;
  for (int k = 0; k < 7; k++) local[k] = global[k] = 0.0;
  reduced = 1;
  checked = 0;
}

/* ---------------------------------------------------------------------- */

FixMembranePressure::~FixMembranePressure()
{
  if (copymode) return;

  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);

  delete[] pstr;
  delete[] capstr[0];
  delete[] capstr[1];
  delete[] capid[0];
  delete[] capid[1];

  memory->destroy(facetlist);
  memory->destroy(num_facet);
  memory->destroy(facet_atom1);
  memory->destroy(facet_atom2);
  memory->destroy(facet_atom3);
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::setmask()
{
  int mask = 0;
  mask |= PRE_NEIGHBOR;
  mask |= POST_FORCE;
  mask |= POST_FORCE_RESPA;
  mask |= MIN_PRE_NEIGHBOR;
  mask |= MIN_POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::init()
{
  count_facets();
  if (nfacets == 0)
    error->all(FLERR,
               "Fix membrane/pressure {} has no facets (pressure fix without its topology): read "
               "them with 'read_data FILE add append fix {} facets Facets'; after read_restart, "
               "define the fix before balance, displace_atoms or any other command that moves "
               "atoms between processors (they discard a restart's per-atom data of fixes not "
               "yet defined)",
               id, id);
  check_node_exclusion();

  auto check_var = [&](const char *str, int &ivar, const char *what) {
    if (!str) return;
    ivar = input->variable->find(str);
    if (ivar < 0)
      error->all(FLERR, "Variable {} for fix membrane/pressure {} does not exist", str, what);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Variable {} for fix membrane/pressure {} must be an equal-style variable",
                 str, what);
  };
  check_var(pstr, pvar, "pressure");
  check_var(capstr[0], capvar[0], "caps zlo");
  check_var(capstr[1], capvar[1], "caps zhi");

  if (capflag == CAPS_PLATEN) {
    for (int k = 0; k < 2; k++) {
      auto *ifix = modify->get_fix_by_id(capid[k]);
      if (!ifix)
        error->all(FLERR, "Fix membrane/pressure caps platen: fix {} does not exist", capid[k]);
      capfix[k] = dynamic_cast<FixPlaten *>(ifix);
      if (!capfix[k])
        error->all(FLERR,
                   "Fix membrane/pressure caps platen: fix {} is not a fix platen lo or hi (style "
                   "{})",
                   capid[k], ifix->style);
    }
  }

  if (utils::strmatch(update->integrate_style, "^respa")) {
    ilevel_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels - 1;
    if (respa_level >= 0) ilevel_respa = MIN(respa_level, ilevel_respa);
  }
}

/* ----------------------------------------------------------------------
   the facets are counted anew at every init: delete_atoms and read_data add
   change them.  Each facet is stored with each of its three nodes, so the
   copies are three times the facets counted at their first node; anything
   else means that some, not all, nodes of a facet were deleted, or that the
   per-atom facets were discarded for some atoms
------------------------------------------------------------------------- */

void FixMembranePressure::count_facets()
{
  const tagint *tag = atom->tag;
  bigint mine[2] = {0, 0}, all[2] = {0, 0};
  for (int i = 0; i < atom->nlocal; i++) {
    mine[0] += num_facet[i];
    for (int m = 0; m < num_facet[i]; m++)
      if (facet_atom1[i][m] == tag[i]) mine[1]++;
  }
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] != 3 * all[1])
    error->all(FLERR,
               "Fix membrane/pressure {}: {} facets but {} stored copies instead of 3 per "
               "facet: some nodes of a facet were deleted (delete_atoms must remove whole "
               "membranes), or the facets of some atoms were lost before the fix was defined",
               id, all[1], all[0]);
  nfacets = all[1];
}

/* ----------------------------------------------------------------------
   membrane nodes overlap their lattice neighbours (second neighbours at
   sqrt(3) a < d_node): a pair style whose contacts follow the atoms' radii
   (the granular styles, finitecutflag) would compute node-node contacts
   that blow the membrane apart.  Every pair of node types (the types of
   atoms that carry facets) must then be excluded from the neighbour lists
   by type, or by a group exclusion whose two groups hold every node
------------------------------------------------------------------------- */

void FixMembranePressure::check_node_exclusion()
{
  Pair *pair = force->pair;
  if (!pair || !pair->finitecutflag) return;

  const int ntypes = atom->ntypes;
  const int *type = atom->type;
  const int *mask = atom->mask;
  std::vector<int> mine(ntypes + 1, 0), all(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (num_facet[i] > 0) mine[type[i]] = 1;
  MPI_Allreduce(mine.data(), all.data(), ntypes + 1, MPI_INT, MPI_MAX, world);

  // a group exclusion covers the nodes when both its groups hold all of them
  // (its group bits: Neighbor::init() fills ex1_bit only after the fixes' init)
  int gx = 0;
  for (int k = 0; k < neighbor->nex_group && !gx; k++) {
    const int bit1 = group->bitmask[neighbor->ex1_group[k]];
    const int bit2 = group->bitmask[neighbor->ex2_group[k]];
    int miss = 0, anymiss = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if (num_facet[i] > 0 && !((mask[i] & bit1) && (mask[i] & bit2))) miss = 1;
    MPI_Allreduce(&miss, &anymiss, 1, MPI_INT, MPI_MAX, world);
    if (!anymiss) gx = 1;
  }
  if (gx) return;

  for (int t1 = 1; t1 <= ntypes; t1++)
    for (int t2 = t1; t2 <= ntypes; t2++) {
      if (!all[t1] || !all[t2]) continue;
      bool excluded = false;
      for (int k = 0; k < neighbor->nex_type; k++)
        if ((neighbor->ex1_type[k] == t1 && neighbor->ex2_type[k] == t2) ||
            (neighbor->ex1_type[k] == t2 && neighbor->ex2_type[k] == t1))
          excluded = true;
      if (!excluded)
        error->all(FLERR,
                   "Fix membrane/pressure {}: pair style {} would compute contacts between "
                   "membrane nodes of types {} and {}, which overlap their lattice neighbours; "
                   "exclude them: 'neigh_modify exclude type {} {}'",
                   id, force->pair_style, t1, t2, t1, t2);
    }
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::setup_pre_neighbor()
{
  pre_neighbor();
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::setup(int vflag)
{
  if (!checked) check_facets();
  if (utils::strmatch(update->integrate_style, "^verlet"))
    post_force(vflag);
  else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(ilevel_respa);
    post_force_respa(vflag, ilevel_respa, 0);
    respa->copy_f_flevel(ilevel_respa);
  }
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::min_pre_neighbor()
{
  pre_neighbor();
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::min_setup(int vflag)
{
  pre_neighbor();
  if (!checked) check_facets();
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   degenerate facets (a repeated node or zero area) are an error
------------------------------------------------------------------------- */

void FixMembranePressure::check_facets()
{
  double **x = atom->x;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int bad = 0;
  for (int n = 0; n < nfacetlist; n++) {
    const int i1 = facetlist[n][0], i2 = facetlist[n][1], i3 = facetlist[n][2];
    if (i1 >= nlocal) continue;
    double e1[3], e2[3], e3[3], nn[3];
    for (int k = 0; k < 3; k++) {
      e1[k] = x[i2][k] - x[i1][k];
      e2[k] = x[i3][k] - x[i1][k];
      e3[k] = x[i3][k] - x[i2][k];
    }
    nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const double n2 = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
    const double l2 = std::max(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2],
                               std::max(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2],
                                        e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]));
    if (!(n2 > 1.0e-20 * l2 * l2)) {
      if (!bad)
        error->warning(FLERR, "Fix membrane/pressure {}: degenerate facet {} {} {}", id, tag[i1],
                       tag[i2], tag[i3]);
      bad++;
    }
  }
  int allbad = 0;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR,
               "Fix membrane/pressure {}: {} degenerate facets (zero area or a repeated node)", id,
               allbad);

  // orientation: the enclosed volume of facets listed counter-clockwise seen
  // from outside is positive; inward facets give V < 0 and the pressure would
  // pull the membrane outward (a flat sheet has V = 0 and is accepted); the
  // pressure and the cap planes are set first, accumulate() uses them
  evaluate_variables();
  accumulate();
  const double vol = global[5], area = global[3];
  if (vol < -1.0e-10 * area * sqrt(area))
    error->all(FLERR,
               "Fix membrane/pressure {}: the facets are oriented inward (enclosed volume {:.6g} < "
               "0): list each facet's atoms counter-clockwise seen from outside the sample, e.g. "
               "swap the last two atom IDs of every line of the Facets section",
               id, vol);
  checked = 1;
}

/* ----------------------------------------------------------------------
   list of facets this proc computes, with local indices: a facet is
   listed once, by the lowest-index local atom among its nodes
------------------------------------------------------------------------- */

void FixMembranePressure::pre_neighbor()
{
  if (maxfacetlist == 0) {
    if (comm->nprocs == 1)
      maxfacetlist = nfacets;
    else
      maxfacetlist = static_cast<int>(LB_FACTOR * 3 * nfacets / comm->nprocs);
    maxfacetlist = MAX(maxfacetlist, 1);
    memory->create(facetlist, maxfacetlist, 3, "membrane/pressure:facetlist");
  }

  const int nlocal = atom->nlocal;
  // the slots past the local atoms (ghosts, free slots, the scratch slot of
  // atom sorting) hold no facets: an atom created there later starts with none
  for (int i = nlocal; i < nmax_previous; i++) num_facet[i] = 0;
  nfacetlist = 0;
  auto safe_map = [&](tagint t) {
    return ((t > 0) && (t <= atom->map_tag_max)) ? atom->map(t) : -1;
  };

  for (int i = 0; i < nlocal; i++) {
    for (int m = 0; m < num_facet[i]; m++) {
      int a1 = safe_map(facet_atom1[i][m]);
      int a2 = safe_map(facet_atom2[i][m]);
      int a3 = safe_map(facet_atom3[i][m]);
      if (a1 < 0 || a2 < 0 || a3 < 0)
        error->one(FLERR,
                   "Fix membrane/pressure {}: facet atoms {} {} {} missing on proc {} at step {} "
                   "(is the ghost cutoff large enough? see comm_modify cutoff)",
                   id, facet_atom1[i][m], facet_atom2[i][m], facet_atom3[i][m], comm->me,
                   update->ntimestep);
      a1 = domain->closest_image(i, a1);
      a2 = domain->closest_image(i, a2);
      a3 = domain->closest_image(i, a3);
      if (i <= a1 && i <= a2 && i <= a3) {
        if (nfacetlist == maxfacetlist) {
          maxfacetlist += LISTDELTA;
          memory->grow(facetlist, maxfacetlist, 3, "membrane/pressure:facetlist");
        }
        facetlist[nfacetlist][0] = a1;
        facetlist[nfacetlist][1] = a2;
        facetlist[nfacetlist][2] = a3;
        nfacetlist++;
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::evaluate_variables()
{
  if (pstr || capstr[0] || capstr[1]) {
    modify->clearstep_compute();
    if (pstr) pvalue = input->variable->compute_equal(pvar);
    for (int k = 0; k < 2; k++)
      if (capstr[k]) capvalue[k] = input->variable->compute_equal(capvar[k]);
    modify->addstep_compute(update->ntimestep + 1);
  }
  if (capflag == CAPS_PLATEN) {
    for (int k = 0; k < 2; k++) capfix[k]->plane(cappoint[k], capnormal[k]);
  } else if (capflag == CAPS_Z) {
    for (int k = 0; k < 2; k++) {
      cappoint[k][0] = cappoint[k][1] = 0.0;
      cappoint[k][2] = capvalue[k];
      capnormal[k][0] = capnormal[k][1] = 0.0;
      capnormal[k][2] = k ? -1.0 : 1.0;
    }
  }
}

/* ----------------------------------------------------------------------
   flux of F = (x,y,0)/2 through the part of the triangle (a,b,c) on the
   inner side n.(x - P) >= 0 of both planes (Sutherland-Hodgman clipping,
   then a fan from the first vertex; F is linear, so the flux through a
   triangle is F(centroid) . N / 2), plus the flux through the triangle
   (O, q, p) for each edge p -> q of that part, O the point of the plane
   nearer to the edge's midpoint (close = true).  Interior edges come
   twice, reversed, and cancel; what is left closes the boundary with flat
   caps when the boundary lies in the planes (cut edges, sealed end rings).
   For horizontal planes (close = false) no closure is needed: F is
   tangential to every horizontal cap, whatever the boundary's height.
------------------------------------------------------------------------- */

static inline double tri_flux(const double *p0, const double *p1, const double *p2)
{
  const double e1x = p1[0] - p0[0], e1y = p1[1] - p0[1], e1z = p1[2] - p0[2];
  const double e2x = p2[0] - p0[0], e2y = p2[1] - p0[1], e2z = p2[2] - p0[2];
  const double nx = e1y * e2z - e1z * e2y;
  const double ny = e1z * e2x - e1x * e2z;
  const double cx = (p0[0] + p1[0] + p2[0]) / 3.0;
  const double cy = (p0[1] + p1[1] + p2[1]) / 3.0;
  return 0.25 * (cx * nx + cy * ny);
}

double FixMembranePressure::capped_flux(const double *a, const double *b, const double *c,
                                        const double point[2][3], const double normal[2][3],
                                        bool close)
{
  double poly[2][8][3];
  int n = 3;
  for (int k = 0; k < 3; k++) {
    poly[0][0][k] = a[k];
    poly[0][1][k] = b[k];
    poly[0][2][k] = c[k];
  }
  auto dist = [&](int side, const double *p) {
    return normal[side][0] * (p[0] - point[side][0]) + normal[side][1] * (p[1] - point[side][1]) +
        normal[side][2] * (p[2] - point[side][2]);
  };
  int cur = 0;
  for (int side = 0; side < 2; side++) {
    int m = 0;
    for (int i = 0; i < n; i++) {
      const double *p = poly[cur][i];
      const double *q = poly[cur][(i + 1) % n];
      const double dp = dist(side, p), dq = dist(side, q);
      if (dp >= 0.0) {
        for (int k = 0; k < 3; k++) poly[1 - cur][m][k] = p[k];
        m++;
      }
      if ((dp >= 0.0) != (dq >= 0.0)) {
        const double t = dp / (dp - dq);
        for (int k = 0; k < 3; k++) poly[1 - cur][m][k] = p[k] + t * (q[k] - p[k]);
        m++;
      }
    }
    n = m;
    cur = 1 - cur;
    if (n < 3) return 0.0;
  }

  double flux = 0.0;
  const double *p0 = poly[cur][0];
  for (int i = 1; i < n - 1; i++) flux += tri_flux(p0, poly[cur][i], poly[cur][i + 1]);
  if (!close) return flux;
  for (int i = 0; i < n; i++) {
    const double *p = poly[cur][i];
    const double *q = poly[cur][(i + 1) % n];
    // p + q, not (p + q) in another order: the reversed edge gets the same midpoint
    const double mid[3] = {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
    const int side = (dist(0, mid) <= dist(1, mid)) ? 0 : 1;
    flux += tri_flux(point[side], q, p);
  }
  return flux;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::post_force(int vflag)
{
  evaluate_variables();
  v_init(vflag);

  double **x = atom->x;
  double **f = atom->f;
  imageint *image = atom->image;
  const int nlocal = atom->nlocal;
  const double p = pvalue / force->nktv2p;    // pressure * area -> force units
  const double pf = -p / 6.0;                 // node force = -p N / 6
  // work of the forces over the step that led here: f . v dt with the
  // half-step velocities (none at the setup of a run)
  const bool tally_work = workflag && !update->setupflag;
  double **v = atom->v;
  double work = 0.0;

  for (int n = 0; n < nfacetlist; n++) {
    const int nodes[3] = {facetlist[n][0], facetlist[n][1], facetlist[n][2]};
    const double *a = x[nodes[0]], *b = x[nodes[1]], *c = x[nodes[2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double nn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                          e1[0] * e2[1] - e1[1] * e2[0]};
    const double fn[3] = {pf * nn[0], pf * nn[1], pf * nn[2]};

    for (int j = 0; j < 3; j++) {
      const int i = nodes[j];
      if (i >= nlocal) continue;
      f[i][0] += fn[0];
      f[i][1] += fn[1];
      f[i][2] += fn[2];
      if (tally_work) work += fn[0] * v[i][0] + fn[1] * v[i][1] + fn[2] * v[i][2];
      if (evflag) {
        double xu[3];
        domain->unmap(x[i], image[i], xu);
        double v[6] = {xu[0] * fn[0], xu[1] * fn[1], xu[2] * fn[2],
                       xu[0] * fn[1], xu[0] * fn[2], xu[1] * fn[2]};
        v_tally(i, v);
      }
    }
  }
  if (tally_work) work_local += work * update->dt;
  reduced = 0;
}

/* ----------------------------------------------------------------------
   global sums, only when an output asks for them (positions, pressure
   and caps are those of the last post_force()); each facet is counted by
   the owner of its first node
------------------------------------------------------------------------- */

void FixMembranePressure::accumulate()
{
  double **x = atom->x;
  const int nlocal = atom->nlocal;
  const double p = pvalue / force->nktv2p;
  const bool clip = capflag != CAPS_NONE;

  for (int k = 0; k < 6; k++) local[k] = 0.0;
  for (int n = 0; n < nfacetlist; n++) {
    if (facetlist[n][0] >= nlocal) continue;
    const double *a = x[facetlist[n][0]], *b = x[facetlist[n][1]], *c = x[facetlist[n][2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double nn[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                          e1[0] * e2[1] - e1[1] * e2[0]};
    {
      local[0] -= 0.5 * p * nn[0];
      local[1] -= 0.5 * p * nn[1];
      local[2] -= 0.5 * p * nn[2];
      local[3] += 0.5 * sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
      // flux of (x,y,0)/2: F(centroid) . N/2, as volume_flux() without clipping
      const double vm = ((a[0] + b[0] + c[0]) * nn[0] + (a[1] + b[1] + c[1]) * nn[1]) / 12.0;
      local[5] += vm;
      if (clip)
        local[4] += capped_flux(a, b, c, cappoint, capnormal, capflag == CAPS_PLATEN);
      else
        local[4] += vm;
    }
  }
  local[6] = work_local;
  MPI_Allreduce(local, global, 7, MPI_DOUBLE, MPI_SUM, world);
  reduced = 1;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::min_post_force(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   energy of the pressure: p * V (V = volume of the membrane with its
   end-ring planes); the pressure forces are -grad(pV) for every node
   not on an end ring
------------------------------------------------------------------------- */

double FixMembranePressure::compute_scalar()
{
  if (!reduced) accumulate();
  return pvalue / force->nktv2p * global[5];
}

/* ----------------------------------------------------------------------
   1-3 total pressure force, 4 membrane area, 5 enclosed volume, 6 work of
   the pressure forces so far (with 'work yes')
------------------------------------------------------------------------- */

double FixMembranePressure::compute_vector(int n)
{
  if (!reduced) accumulate();
  return global[n == 5 ? 6 : n];
}

// ----------------------------------------------------------------------
// data file: header line "N facets", section "Facets" with lines
//   facet-ID atom-ID1 atom-ID2 atom-ID3
// read_data may scan the header twice: nfacets counts the facets stored
// by read_data_section (once per data file) instead
// ----------------------------------------------------------------------

void FixMembranePressure::read_data_header(char *line)
{
  ValueTokenizer values(line);
  try {
    nfacets_file = values.next_bigint();
    if ((values.count() != 2) || (values.next_string() != "facets"))
      throw TokenizerException("expected 'N facets'", utils::trim(line));
  } catch (std::exception &e) {
    error->all(FLERR, "Invalid read_data header line for fix membrane/pressure: {}", e.what());
  }
  if (nfacets_file < 0)
    error->all(FLERR, "Invalid read_data header line for fix membrane/pressure: {}",
               utils::trim(line));
}

/* ----------------------------------------------------------------------
   store each facet with every local atom that is one of its nodes
------------------------------------------------------------------------- */

void FixMembranePressure::read_data_section(char * /*keyword*/, int /*n*/, char *buf,
                                            tagint id_offset)
{
  auto lines = utils::split_lines(buf);
  if (lines.empty()) return;

  const int nlocal = atom->nlocal;
  std::vector<int> found;
  std::vector<tagint> ids;

  for (const auto &line : lines) {
    if (utils::trim_comment(line).find_first_not_of(" \t\r\n") == std::string::npos) continue;
    tagint t[3];
    try {
      ValueTokenizer values(utils::trim_comment(line));
      values.skip();
      for (auto &tk : t) tk = values.next_tagint();
      if (values.has_next()) throw TokenizerException("too many items", line);
    } catch (std::exception &e) {
      error->all(FLERR, "Incorrect format of Facets section for fix membrane/pressure: {}",
                 e.what());
    }
    for (auto &tk : t) tk += id_offset;
    if (t[0] == t[1] || t[0] == t[2] || t[1] == t[2])
      error->all(
          FLERR,
          "Fix membrane/pressure: degenerate facet {} {} {} in Facets section (repeated atom)",
          t[0], t[1], t[2]);
    int nfound = 0;
    for (const auto &tk : t) {
      if ((tk <= 0) || (tk > atom->map_tag_max)) continue;    // map() does not check this
      const int m = atom->map(tk);
      if ((m < 0) || (m >= nlocal)) continue;
      nfound++;
      if (num_facet[m] == FACETMAX)
        error->one(FLERR, "Fix membrane/pressure: atom {} is a node of more than {} facets", tk,
                   FACETMAX);
      facet_atom1[m][num_facet[m]] = t[0];
      facet_atom2[m][num_facet[m]] = t[1];
      facet_atom3[m][num_facet[m]] = t[2];
      num_facet[m]++;
    }
    found.push_back(nfound);
    ids.insert(ids.end(), t, t + 3);
  }

  // every node of every facet must exist on some proc

  std::vector<int> allfound(found.size());
  MPI_Allreduce(found.data(), allfound.data(), (int) found.size(), MPI_INT, MPI_SUM, world);
  for (size_t k = 0; k < allfound.size(); k++)
    if (allfound[k] != 3)
      error->all(FLERR,
                 "Fix membrane/pressure: facet {} {} {} in Facets section names an atom that "
                 "does not exist",
                 ids[3 * k], ids[3 * k + 1], ids[3 * k + 2]);
  nfacets += (bigint) found.size();
}

/* ---------------------------------------------------------------------- */

bigint FixMembranePressure::read_data_skip_lines(char * /*keyword*/)
{
  return nfacets_file;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::write_data_header(FILE *fp, int /*mth*/)
{
  utils::print(fp, "{} facets\n", nfacets);
}

/* ----------------------------------------------------------------------
   a facet is written by the owner of its first node
------------------------------------------------------------------------- */

void FixMembranePressure::write_data_section_size(int /*mth*/, int &nx, int &ny)
{
  tagint *tag = atom->tag;
  nx = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_facet[i]; m++)
      if (facet_atom1[i][m] == tag[i]) nx++;
  ny = 3;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::write_data_section_pack(int /*mth*/, double **buf)
{
  tagint *tag = atom->tag;
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_facet[i]; m++) {
      if (facet_atom1[i][m] != tag[i]) continue;
      buf[n][0] = ubuf(facet_atom1[i][m]).d;
      buf[n][1] = ubuf(facet_atom2[i][m]).d;
      buf[n][2] = ubuf(facet_atom3[i][m]).d;
      n++;
    }
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::write_data_section_keyword(int /*mth*/, FILE *fp)
{
  fprintf(fp, "\nFacets\n\n");
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::write_data_section(int /*mth*/, FILE *fp, int n, double **buf, int index)
{
  for (int i = 0; i < n; i++)
    utils::print(fp, "{} {} {} {}\n", index + i, ubuf(buf[i][0]).i, ubuf(buf[i][1]).i,
                 ubuf(buf[i][2]).i);
}

// ----------------------------------------------------------------------
// restart and migration of the per-atom facet lists
// ----------------------------------------------------------------------

// global state: -(nfacets + 1) and the work so far.  The code is negative
// to tell this format (version 2) from version 1, which held nfacets
// (>= 0) alone and is refused.  Called on every rank (the work is summed
// here), written by rank 0.

void FixMembranePressure::write_restart(FILE *fp)
{
  double work = 0.0;
  MPI_Allreduce(&work_local, &work, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    int size = sizeof(bigint) + sizeof(double);
    const bigint code = -(nfacets + 1);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&code, sizeof(bigint), 1, fp);
    fwrite(&work, sizeof(double), 1, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::restart(char *buf)
{
  const bigint code = *((bigint *) buf);
  if (code >= 0)
    error->all(FLERR,
               "Fix membrane/pressure {}: restart data of format version 1; this build reads "
               "only version 2",
               id);
  nfacets = -code - 1;
  double work;
  memcpy(&work, buf + sizeof(bigint), sizeof(double));
  work_local = comm->me == 0 ? work : 0.0;
  global[6] = work;
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::pack_restart(int i, double *buf)
{
  int n = 1;
  for (int m = 0; m < num_facet[i]; m++) {
    buf[n++] = ubuf(facet_atom1[i][m]).d;
    buf[n++] = ubuf(facet_atom2[i][m]).d;
    buf[n++] = ubuf(facet_atom3[i][m]).d;
  }
  buf[0] = n;    // other fixes unpack it this way
  return n;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int n = 0;
  for (int i = 0; i < nth; i++) n += static_cast<int>(extra[nlocal][n]);

  const int count = static_cast<int>(extra[nlocal][n++]);
  num_facet[nlocal] = (count - 1) / 3;
  for (int m = 0; m < num_facet[nlocal]; m++) {
    facet_atom1[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
    facet_atom2[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
    facet_atom3[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
  }
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::maxsize_restart()
{
  return 1 + FACETMAX * 3;
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::size_restart(int nlocal)
{
  return 1 + num_facet[nlocal] * 3;
}

/* ---------------------------------------------------------------------- */

void FixMembranePressure::grow_arrays(int nmax)
{
  memory->grow(num_facet, nmax, "membrane/pressure:num_facet");
  memory->grow(facet_atom1, nmax, FACETMAX, "membrane/pressure:facet_atom1");
  memory->grow(facet_atom2, nmax, FACETMAX, "membrane/pressure:facet_atom2");
  memory->grow(facet_atom3, nmax, FACETMAX, "membrane/pressure:facet_atom3");
  for (int i = nmax_previous; i < nmax; i++) num_facet[i] = 0;
  nmax_previous = nmax;
}

/* ---------------------------------------------------------------------- */

// delflag: slot i is vacated (delete_atoms, an atom leaving the proc): it
// must hold no facets for the atom that read_data or create_atoms may put
// there later (read_data calls set_arrays() only after the fix's own
// section, so create_attribute cannot reset the new atoms' facets)

void FixMembranePressure::copy_arrays(int i, int j, int delflag)
{
  num_facet[j] = num_facet[i];
  for (int m = 0; m < num_facet[j]; m++) {
    facet_atom1[j][m] = facet_atom1[i][m];
    facet_atom2[j][m] = facet_atom2[i][m];
    facet_atom3[j][m] = facet_atom3[i][m];
  }
  if (delflag && i != j) num_facet[i] = 0;
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::pack_exchange(int i, double *buf)
{
  int n = 0;
  buf[n++] = ubuf(num_facet[i]).d;
  for (int m = 0; m < num_facet[i]; m++) {
    buf[n++] = ubuf(facet_atom1[i][m]).d;
    buf[n++] = ubuf(facet_atom2[i][m]).d;
    buf[n++] = ubuf(facet_atom3[i][m]).d;
  }
  return n;
}

/* ---------------------------------------------------------------------- */

int FixMembranePressure::unpack_exchange(int nlocal, double *buf)
{
  int n = 0;
  num_facet[nlocal] = (int) ubuf(buf[n++]).i;
  for (int m = 0; m < num_facet[nlocal]; m++) {
    facet_atom1[nlocal][m] = (tagint) ubuf(buf[n++]).i;
    facet_atom2[nlocal][m] = (tagint) ubuf(buf[n++]).i;
    facet_atom3[nlocal][m] = (tagint) ubuf(buf[n++]).i;
  }
  return n;
}

/* ---------------------------------------------------------------------- */

double FixMembranePressure::memory_usage()
{
  const double nmax = atom->nmax;
  double bytes = nmax * sizeof(int);
  bytes += 3.0 * nmax * FACETMAX * sizeof(tagint);
  bytes += 3.0 * maxfacetlist * sizeof(int);
  return bytes;
}
