/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen/zcylinder: the fixed cylinder of radius R_c about the z axis
   through (x0, y0).  A sphere at distance rho from the axis is at distance
   d = R_c - rho from the wall; the granular model sees a wall of radius
   -2 R_c (R_eff of a sphere inside a cylinder), as fix wall/gran zcylinder,
   and both give the same numbers.
------------------------------------------------------------------------- */

#include "fix_platen_zcylinder.h"

#include "comm.h"
#include "error.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int NVALUES = 7;    // length of the global output vector
// doubles in the global restart record after its length: the format
// version, the dissipated energy (vector 6)
static constexpr int NRESTART = 2;
static constexpr int RESTART_VERSION = 1;

/* ---------------------------------------------------------------------- */

FixPlatenZCylinder::FixPlatenZCylinder(LAMMPS *lmp, int narg, char **arg) :
    FixPlatenContact(lmp, narg, arg)
{
  cyl = 1;
  // the radius, kept in zp: the wall distance reads it there
  zp = utils::numeric(FLERR, arg[3], false, lmp);
  if (zp <= 0.0) error->all(FLERR, "Fix platen/zcylinder: radius must be > 0, not {}", zp);

  restart_global = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;

  int have_model = 0;
  int iarg = 4;
  while (iarg < narg) {
    const int next = parse_keyword(narg, arg, iarg, have_model);
    if (next == iarg) error->all(FLERR, "Fix platen/zcylinder: unknown keyword {}", arg[iarg]);
    iarg = next;
  }
  if (!have_model)
    error->all(FLERR, "Fix platen/zcylinder: missing granular keyword (the contact law)");
  start_history(0);
}

/* ---------------------------------------------------------------------- */

int FixPlatenZCylinder::setmask()
{
  int mask = 0;
  mask |= POST_FORCE;
  mask |= POST_NEIGHBOR;
  mask |= POST_FORCE_RESPA;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixPlatenZCylinder::setup(int vflag)
{
  setup_forces(vflag);
}

/* ---------------------------------------------------------------------- */

void FixPlatenZCylinder::post_force(int /*vflag*/)
{
  contact_forces();
}

/* ----------------------------------------------------------------------
   global output: 1-3 contact force on the cylinder, 4 number of contacts,
   5 elastic energy in the contacts now, 6 energy dissipated in the
   contacts since the fix was defined, 7 the largest overlap of a sphere
   with the cylinder
------------------------------------------------------------------------- */

double FixPlatenZCylinder::compute_vector(int n)
{
  switch (n) {
    case 0:
    case 1:
    case 2:
      return fplaten[n];
    case 3:
      return ncontact;
    case 4:
      return elastic_energy();
    case 5:
      return edissip;
    case 6:
      return largest_overlap();
    default:
      return 0.0;
  }
}

/* ----------------------------------------------------------------------
   global state in the restart file: the format version and the dissipated
   energy (the contact history is per atom: FixPlatenContact)
------------------------------------------------------------------------- */

void FixPlatenZCylinder::write_restart(FILE *fp)
{
  double list[NRESTART + 1] = {(double) NRESTART, (double) RESTART_VERSION, edissip};
  if (comm->me == 0) {
    int size = (NRESTART + 1) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NRESTART + 1, fp);
  }
}

void FixPlatenZCylinder::restart(char *buf)
{
  auto *list = (double *) buf;
  if ((int) list[0] != NRESTART || list[1] != RESTART_VERSION)
    error->all(FLERR,
               "Fix platen/zcylinder {}: restart data of an unknown format ({} values); this "
               "build reads only version {}",
               id, (int) list[0], RESTART_VERSION);
  edissip = list[2];
}
