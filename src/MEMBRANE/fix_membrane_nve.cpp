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
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixMembraneNVE::FixMembraneNVE(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix {} command: it takes no arguments", style);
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
}

void FixMembraneNVE::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

/* ----------------------------------------------------------------------
   initial: the first half kick and the drift; final: the second half kick;
   per-atom or per-type mass
------------------------------------------------------------------------- */

void FixMembraneNVE::initial_integrate(int /*vflag*/)
{
  if (atom->rmass)
    update_atoms<true, true>();
  else
    update_atoms<false, true>();
}

void FixMembraneNVE::final_integrate()
{
  if (atom->rmass)
    update_atoms<true, false>();
  else
    update_atoms<false, false>();
}

template <bool RMASS, bool DRIFT> void FixMembraneNVE::update_atoms()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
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
  }
}

double FixMembraneNVE::memory_usage()
{
  return atoms.memory_usage();
}
