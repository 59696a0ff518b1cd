/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   The sealed end ring of fix platen: each atom of the seal group is put on
   the plane at its x, y (z = zp - (n_x (x - x0) + n_y (y - y0)) / n_z) with
   that z's rate of change as the atom moves (dn/dt = omega x n, and
   -(n_x v_x + n_y v_y) / n_z for the atom's own motion along a tilted
   plane).  fix platen calls apply() after the other fixes' initial_integrate
   (setz = 1: position and velocity at the force computation) and
   final_integrate (setz = 0: the velocity at the end of the step).
------------------------------------------------------------------------- */

#include "platen_seal.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "math_extra.h"
#include "memory.h"
#include "neighbor.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace MathExtra;

/* ---------------------------------------------------------------------- */

PlatenSeal::PlatenSeal(LAMMPS *lmp) :
    Pointers(lmp), group_index(-1), bit(0), state(nullptr), work_base(0.0), work_local(0.0)
{
}

PlatenSeal::~PlatenSeal()
{
  memory->destroy(state);
}

/* ----------------------------------------------------------------------
   seal GROUP | none
------------------------------------------------------------------------- */

void PlatenSeal::set_group(const char *name)
{
  ring.invalidate();
  if (strcmp(name, "none") == 0) {
    group_index = -1;
    bit = 0;
    return;
  }
  group_index = group->find(name);
  if (group_index < 0) error->all(FLERR, "Fix platen: seal group {} does not exist", name);
  // the seal's loops keep a list of the group's atoms between neighbour builds
  if (group->dynamic[group_index])
    error->all(FLERR, "Fix platen: seal group {} must not be a dynamic group", name);
  bit = group->bitmask[group_index];
}

/* ----------------------------------------------------------------------
   the seal's atoms must not also touch the platen (they sit on its plane)
------------------------------------------------------------------------- */

void PlatenSeal::check(int groupbit, int igroup)
{
  ring.invalidate();    // a new run (neighbor->ncalls starts again) or another group
  if (!bit) return;
  int both = 0, allboth;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && (atom->mask[i] & bit)) both++;
  MPI_Allreduce(&both, &allboth, 1, MPI_INT, MPI_SUM, world);
  if (allboth)
    error->all(FLERR,
               "Fix platen: {} atoms are both in the contact group {} and in the seal group {}",
               allboth, group->names[igroup], group->names[group_index]);
}

/* ----------------------------------------------------------------------
   the seal's atoms: z and vz at the start of a run, for the work per step
------------------------------------------------------------------------- */

void PlatenSeal::start()
{
  if (!bit) return;
  double **x = atom->x;
  double **v = atom->v;
  for (const int i : ring.get(atom, neighbor, bit)) {
    state[i][0] = x[i][2];
    state[i][1] = v[i][2];
    state[i][2] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

void PlatenSeal::apply(int setz, const double *pivot, const double *normal, const double *omega,
                       double vz)
{
  if (!bit) return;
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double mvv2e = force->mvv2e;
  double dn[3];
  cross3(omega, normal, dn);
  const double nz = normal[2];
  double w = 0.0;
  for (const int i : ring.get(atom, neighbor, bit)) {
    const double rx = x[i][0] - pivot[0], ry = x[i][1] - pivot[1];
    const double h = normal[0] * rx + normal[1] * ry;
    double *s = state[i];
    // the seal's work on the atom's z motion in a step: the change of
    // 1/2 m vz^2 from the end of the last step (or the run's start) to the
    // end of this one minus the work of the atom's z force over its dz by
    // the trapezoid rule (fz of the last step, still in f after
    // initial_integrate, and of this step, at the end of the step), as
    // velocity Verlet kicks with them
    if (setz) {
      s[2] = f[i][2];
      x[i][2] = pivot[2] - h / nz;
    }
    v[i][2] = vz - (dn[0] * rx + dn[1] * ry) / nz + h * dn[2] / (nz * nz) -
        (normal[0] * v[i][0] + normal[1] * v[i][1]) / nz;
    if (!setz) {
      w += 0.5 * mvv2e * rmass[i] * (v[i][2] * v[i][2] - s[1] * s[1]) -
          0.5 * (s[2] + f[i][2]) * (x[i][2] - s[0]);
      s[0] = x[i][2];
      s[1] = v[i][2];
    }
  }
  work_local += w;
}

/* the seal's work since the fix was defined, on all ranks */

double PlatenSeal::work()
{
  double all = 0.0;
  MPI_Allreduce(&work_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return work_base + all;
}

/* ----------------------------------------------------------------------
   per-atom state, grown, copied and exchanged with fix platen's arrays
------------------------------------------------------------------------- */

void PlatenSeal::grow(int nmax)
{
  memory->grow(state, nmax, NSTATE, "platen:sealstate");
}

void PlatenSeal::copy(int i, int j)
{
  for (int m = 0; m < NSTATE; m++) state[j][m] = state[i][m];
}

void PlatenSeal::clear(int i)
{
  for (int m = 0; m < NSTATE; m++) state[i][m] = 0.0;
}

void PlatenSeal::pack(int i, double *buf) const
{
  for (int m = 0; m < NSTATE; m++) buf[m] = state[i][m];
}

void PlatenSeal::unpack(int i, const double *buf)
{
  for (int m = 0; m < NSTATE; m++) state[i][m] = buf[m];
}

double PlatenSeal::memory_usage() const
{
  return (double) atom->nmax * NSTATE * sizeof(double) + ring.memory_usage();
}
