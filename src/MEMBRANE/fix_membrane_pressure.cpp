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
   of a membrane (the facets: FixMembraneFacets).  Facet (a,b,c) is
   oriented so that its area vector N = (b-a) x (c-a) = 2 A n_out points
   OUT of the sample; each of its three nodes gets the force

     f = -p A n_out / 3 = -p N / 6

   which points into the sample for p > 0.  Global sums (force, area,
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
#include "input.h"
#include "modify.h"
#include "respa.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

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
    FixMembraneFacets(lmp, narg, arg), pstr(nullptr)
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

  restart_global = 1;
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
  dynamic_group_allow = 0;
  respa_level_support = 1;
  ilevel_respa = 0;

  for (int k = 0; k < 7; k++) local[k] = global[k] = 0.0;
  reduced = 1;
  checked = 0;
  start_facets();
}

/* ---------------------------------------------------------------------- */

FixMembranePressure::~FixMembranePressure()
{
  if (copymode) return;

  delete[] pstr;
  delete[] capstr[0];
  delete[] capstr[1];
  delete[] capid[0];
  delete[] capid[1];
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
  init_facets();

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

void FixMembranePressure::min_setup(int vflag)
{
  pre_neighbor();
  if (!checked) check_facets();
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   degenerate facets (a repeated node or zero area) and facets oriented
   inward are an error
------------------------------------------------------------------------- */

void FixMembranePressure::check_facets()
{
  check_degenerate();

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
  auto dist = [&](int side, const double *p) {
    return normal[side][0] * (p[0] - point[side][0]) + normal[side][1] * (p[1] - point[side][1]) +
        normal[side][2] * (p[2] - point[side][2]);
  };
  // the flux through the polygon v[0..n-1] (a fan from v[0]) and, with close,
  // through the caps' triangles of its edges
  auto polygon_flux = [&](const double *const *v, int n) {
    double flux = 0.0;
    for (int i = 1; i < n - 1; i++) flux += tri_flux(v[0], v[i], v[i + 1]);
    if (!close) return flux;
    for (int i = 0; i < n; i++) {
      const double *p = v[i];
      const double *q = v[(i + 1) % n];
      // p + q, not (p + q) in another order: the reversed edge gets the same midpoint
      const double mid[3] = {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
      const int side = (dist(0, mid) <= dist(1, mid)) ? 0 : 1;
      flux += tri_flux(point[side], q, p);
    }
    return flux;
  };

  // a facet on the sample's side of both planes (all but the few at the
  // platens) is its own clipped polygon: the clipping below would return it
  // unchanged, so it is skipped, with the same result to the last bit
  const double *tri[3] = {a, b, c};
  bool inside = true;
  for (int side = 0; side < 2 && inside; side++)
    for (int i = 0; i < 3 && inside; i++) inside = dist(side, tri[i]) >= 0.0;
  if (inside) return polygon_flux(tri, 3);

  double poly[2][8][3];
  int n = 3;
  for (int k = 0; k < 3; k++) {
    poly[0][0][k] = a[k];
    poly[0][1][k] = b[k];
    poly[0][2][k] = c[k];
  }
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
  const double *v[8];
  for (int i = 0; i < n; i++) v[i] = poly[cur][i];
  return polygon_flux(v, n);
}

/* ---------------------------------------------------------------------- */

/* ---------------------------------------------------------------------- */

void FixMembranePressure::post_force(int vflag)
{
  evaluate_variables();
  v_init(vflag);
  const double p = pvalue / force->nktv2p;    // pressure * area -> force units
  const double pf = -p / 6.0;                 // node force = -p N / 6
  // work of the forces over the step that led here: f . v dt with the
  // half-step velocities (none at the setup of a run)
  if (workflag && !update->setupflag)
    work_local += apply_pressure<true>(pf) * update->dt;
  else
    apply_pressure<false>(pf);
  reduced = 0;
}

/* ----------------------------------------------------------------------
   the force pf N on the local nodes of every listed facet, and the virial;
   WORK: returns the power sum f . v of these forces
------------------------------------------------------------------------- */

template <bool WORK> double FixMembranePressure::apply_pressure(double pf)
{
  double **x = atom->x;
  double **f = atom->f;
  double **v = atom->v;
  imageint *image = atom->image;
  const int nlocal = atom->nlocal;
  double power = 0.0;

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
      if (WORK) power += fn[0] * v[i][0] + fn[1] * v[i][1] + fn[2] * v[i][2];
      if (evflag) {
        double xu[3];
        domain->unmap(x[i], image[i], xu);
        double vir[6] = {xu[0] * fn[0], xu[1] * fn[1], xu[2] * fn[2],
                         xu[0] * fn[1], xu[0] * fn[2], xu[1] * fn[2]};
        v_tally(i, vir);
      }
    }
  }
  return power;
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
// restart: the global state (the per-atom facets: FixMembraneFacets)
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
