/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "fix_membrane_nve.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "neighbor.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixMembraneNVE::FixMembraneNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), sphere(0)
{
  if (narg > 4)
    error->all(FLERR, "Illegal fix {} command: at most one keyword (sphere), got {}", style,
               narg - 3);
  if (narg == 4 && strcmp(arg[3], "sphere") != 0)
    error->all(FLERR, "Illegal fix {} command: unknown keyword {} (the only one is sphere)", style,
               arg[3]);
  sphere = (narg == 4);
  if (sphere && !(atom->radius_flag && atom->rmass_flag && atom->omega_flag && atom->torque_flag))
    error->all(FLERR,
               "Fix {} sphere requires atom attributes radius, rmass, omega and torque "
               "(atom_style sphere)",
               style);
  time_integrate = 1;
}

int FixMembraneNVE::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

void FixMembraneNVE::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix {} does not support run_style respa", style);
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  atoms.invalidate();
  // as fix nve/sphere: no point particles
  if (sphere) {
    bigint zero = 0, allzero = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && atom->radius[i] == 0.0) zero++;
    MPI_Allreduce(&zero, &allzero, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (allzero)
      error->all(FLERR,
                 "Fix {} sphere requires extended particles: {} atoms of group {} have radius 0",
                 style, allzero, group->names[igroup]);
  }
}

void FixMembraneNVE::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

/* ----------------------------------------------------------------------
   initial: the first half kick and the drift; final: the second half kick;
   per-atom or per-type mass; with sphere (per-atom mass) the angular
   velocity's half kicks, d omega/dt = torque / (2/5 m r^2)
------------------------------------------------------------------------- */

void FixMembraneNVE::initial_integrate(int /*vflag*/)
{
  if (sphere)
    update_atoms<true, true, true>();
  else if (atom->rmass)
    update_atoms<true, true, false>();
  else
    update_atoms<false, true, false>();
}

void FixMembraneNVE::final_integrate()
{
  if (sphere)
    update_atoms<true, false, true>();
  else if (atom->rmass)
    update_atoms<true, false, false>();
  else
    update_atoms<false, false, false>();
}

template <bool RMASS, bool DRIFT, bool SPHERE> void FixMembraneNVE::update_atoms()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const double dtfrotate = dtf / 0.4;    // a solid sphere's inertia 2/5 m r^2
  for (const int i : atoms.get(atom, neighbor, groupbit)) {
    const double dtfm = dtf / (RMASS ? rmass[i] : mass[type[i]]);
    v[i][0] += dtfm * f[i][0];
    v[i][1] += dtfm * f[i][1];
    v[i][2] += dtfm * f[i][2];
    if (DRIFT) {
      x[i][0] += dtv * v[i][0];
      x[i][1] += dtv * v[i][1];
      x[i][2] += dtv * v[i][2];
    }
    if (SPHERE) {
      const double dtirotate = dtfrotate / (radius[i] * radius[i] * rmass[i]);
      omega[i][0] += dtirotate * torque[i][0];
      omega[i][1] += dtirotate * torque[i][1];
      omega[i][2] += dtirotate * torque[i][2];
    }
  }
}

double FixMembraneNVE::memory_usage()
{
  return atoms.memory_usage();
}
