/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers

   Bond style membrane: zero-rest-length linear spring with a dashpot on
   the rate of elongation (membrane springs of Fazekas et al.)

     F_1 = -ks * l * rhat - gs * (rhat . dv) * rhat = fbond * del
     fbond = -ks - gs * (del . dv) / l^2,   del = x1 - x2, dv = v1 - v2
     E = 0.5 * ks * l^2          (the dashpot stores no energy)

   The conservative part -ks*del needs no division and vanishes at l = 0;
   the dashpot part is bounded by gs*|dv| and is set to zero at l == 0,
   where its direction is undefined.
------------------------------------------------------------------------- */

#include "bond_membrane.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

BondMembrane::BondMembrane(LAMMPS *_lmp) : Bond(_lmp), ks(nullptr), gs(nullptr)
{
  born_matrix_enable = 1;
  // compute bond/local b1: the power the dashpot dissipates
  single_extra = 1;
  svector = new double[single_extra];
}

/* ---------------------------------------------------------------------- */

BondMembrane::~BondMembrane()
{
  if (copymode) return;
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(ks);
    memory->destroy(gs);
  }
}

/* ---------------------------------------------------------------------- */

void BondMembrane::compute(int eflag, int vflag)
{
  double ebond = 0.0;
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;

  for (int n = 0; n < nbondlist; n++) {
    const int i1 = bondlist[n][0];
    const int i2 = bondlist[n][1];
    const int type = bondlist[n][2];

    const double delx = x[i1][0] - x[i2][0];
    const double dely = x[i1][1] - x[i2][1];
    const double delz = x[i1][2] - x[i2][2];
    const double rsq = delx * delx + dely * dely + delz * delz;
    const double dot =
        delx * (v[i1][0] - v[i2][0]) + dely * (v[i1][1] - v[i2][1]) + delz * (v[i1][2] - v[i2][2]);

    const double fbond = fbond_membrane(ks[type], gs[type], rsq, dot);
    if (eflag) ebond = 0.5 * ks[type] * rsq;

    if (newton_bond || i1 < nlocal) {
      f[i1][0] += delx * fbond;
      f[i1][1] += dely * fbond;
      f[i1][2] += delz * fbond;
    }

    if (newton_bond || i2 < nlocal) {
      f[i2][0] -= delx * fbond;
      f[i2][1] -= dely * fbond;
      f[i2][2] -= delz * fbond;
    }

    if (evflag) ev_tally(i1, i2, nlocal, newton_bond, ebond, fbond, delx, dely, delz);
  }
}

/* ---------------------------------------------------------------------- */

void BondMembrane::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;

  memory->create(ks, np1, "bond:ks");
  memory->create(gs, np1, "bond:gs");

  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_coeff N ks gs
------------------------------------------------------------------------- */

void BondMembrane::coeff(int narg, char **arg)
{
  if (narg != 3)
    error->all(FLERR,
               "Incorrect args for bond coefficients: bond style membrane expects 'type ks gs'");
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);

  const double ks_one = utils::numeric(FLERR, arg[1], false, lmp);
  const double gs_one = utils::numeric(FLERR, arg[2], false, lmp);
  if (ks_one < 0.0)
    error->all(FLERR, "Bond style membrane: spring constant ks must be >= 0, got {}", ks_one);
  if (gs_one < 0.0)
    error->all(FLERR, "Bond style membrane: damping constant gs must be >= 0, got {}", gs_one);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    ks[i] = ks_one;
    gs[i] = gs_one;
    setflag[i] = 1;
    count++;
  }

  if (count == 0) error->all(FLERR, "Incorrect args for bond coefficients (bond style membrane)");
}

/* ----------------------------------------------------------------------
   the dashpot needs the velocities of ghost atoms
------------------------------------------------------------------------- */

void BondMembrane::init_style()
{
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Bond style membrane requires ghost atoms that store velocities: use 'comm_modify "
               "vel yes'");
}

/* ----------------------------------------------------------------------
   zero rest length
------------------------------------------------------------------------- */

double BondMembrane::equilibrium_distance(int /*i*/)
{
  return 0.0;
}

/* ----------------------------------------------------------------------
   proc 0 writes out coeffs to restart file
------------------------------------------------------------------------- */

void BondMembrane::write_restart(FILE *fp)
{
  fwrite(&ks[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&gs[1], sizeof(double), atom->nbondtypes, fp);
}

/* ----------------------------------------------------------------------
   proc 0 reads coeffs from restart file, bcasts them
------------------------------------------------------------------------- */

void BondMembrane::read_restart(FILE *fp)
{
  allocate();

  if (comm->me == 0) {
    utils::sfread(FLERR, &ks[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
    utils::sfread(FLERR, &gs[1], sizeof(double), atom->nbondtypes, fp, nullptr, error);
  }
  MPI_Bcast(&ks[1], atom->nbondtypes, MPI_DOUBLE, 0, world);
  MPI_Bcast(&gs[1], atom->nbondtypes, MPI_DOUBLE, 0, world);

  for (int i = 1; i <= atom->nbondtypes; i++) setflag[i] = 1;
}

/* ----------------------------------------------------------------------
   proc 0 writes to data file
------------------------------------------------------------------------- */

void BondMembrane::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++) fprintf(fp, "%d %.15g %.15g\n", i, ks[i], gs[i]);
}

/* ----------------------------------------------------------------------
   i,j are local indices (as passed by compute bond/local): the dashpot
   uses their current velocities.  svector[0] = the power the dashpot
   dissipates, gs (rhat . dv)^2 (0 at l = 0, as its force)
------------------------------------------------------------------------- */

double BondMembrane::single(int type, double rsq, int i, int j, double &fforce)
{
  double **x = atom->x;
  double **v = atom->v;
  double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  domain->minimum_image(del);
  const double dot =
      del[0] * (v[i][0] - v[j][0]) + del[1] * (v[i][1] - v[j][1]) + del[2] * (v[i][2] - v[j][2]);
  fforce = fbond_membrane(ks[type], gs[type], rsq, dot);
  svector[0] = rsq > 0.0 ? gs[type] * dot * dot / rsq : 0.0;
  return 0.5 * ks[type] * rsq;
}

/* ----------------------------------------------------------------------
   derivatives of the conservative part E = ks r^2 / 2
------------------------------------------------------------------------- */

void BondMembrane::born_matrix(int type, double rsq, int /*i*/, int /*j*/, double &du, double &du2)
{
  du = ks[type] * sqrt(rsq);
  du2 = ks[type];
}

/* ---------------------------------------------------------------------- */

void *BondMembrane::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "ks") == 0) return (void *) ks;
  if (strcmp(str, "gs") == 0) return (void *) gs;
  return nullptr;
}
