/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute membrane/guard: what a run-away guard checks, in one pass over
   the group's atoms and one over the pair style's own neighbour list: the
   number of atoms with a non-finite position or velocity, the largest
   speed, and the largest overlap r_i + r_j - r_ij of two spheres.  The
   pair style's list holds every pair that can touch (a granular pair style
   lists pairs by their radii plus the skin), so no list is built for it.
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "compute_membrane_guard.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group membrane/guard
------------------------------------------------------------------------- */

ComputeMembraneGuard::ComputeMembraneGuard(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR,
               "Compute membrane/guard: expected 'compute ID group membrane/guard', got {} "
               "arguments",
               narg);
  if (!atom->radius_flag)
    error->all(FLERR, "Compute membrane/guard requires atom attribute radius (atom_style sphere)");

  vector_flag = 1;
  size_vector = 3;
  extvector = 0;
  vector = new double[size_vector];
  vector[0] = vector[1] = vector[2] = 0.0;
}

ComputeMembraneGuard::~ComputeMembraneGuard()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneGuard::init()
{
  Pair *pair = force->pair;
  if (!pair) error->all(FLERR, "Compute membrane/guard requires a pair style");
  if (force->pair_match("^hybrid", 0))
    error->all(FLERR,
               "Compute membrane/guard does not work with pair style {}: it reads the pair "
               "style's own neighbor list",
               force->pair_style);
  if (!pair->finitecutflag)
    error->all(FLERR,
               "Compute membrane/guard requires a granular pair style (a neighbor list by the "
               "atoms' radii), not pair style {}",
               force->pair_style);
}

/* ----------------------------------------------------------------------
   1 atoms of the group with a non-finite x or v component, 2 the largest
   |v| in the group, 3 the largest overlap of two spheres of the group
------------------------------------------------------------------------- */

void ComputeMembraneGuard::compute_vector()
{
  invoked_vector = update->ntimestep;

  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double bad = 0.0, vsqmax = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *xi = x[i], *vi = v[i];
    if (!std::isfinite(xi[0] + xi[1] + xi[2] + vi[0] + vi[1] + vi[2])) {
      bad += 1.0;
      continue;
    }
    vsqmax = std::max(vsqmax, vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
  }

  double local[2] = {sqrt(vsqmax), largest_pair_overlap()}, all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&bad, &vector[0], 1, MPI_DOUBLE, MPI_SUM, world);
  vector[1] = all[0];
  vector[2] = all[1];
}

/* ----------------------------------------------------------------------
   the largest overlap of the pairs in the pair style's list on this rank
   (0 if none overlaps).  Pairs the pair style skips, bonded ones with a
   special factor of 0, are skipped here too.  The list is current: the
   compute runs during a run, after the step's neighbor build (LAMMPS keeps
   variables from invoking it between runs)
------------------------------------------------------------------------- */

double ComputeMembraneGuard::largest_pair_overlap()
{
  const NeighList *list = force->pair->list;
  if (!list)
    error->all(FLERR, "Compute membrane/guard: pair style {} has no neighbor list yet",
               force->pair_style);

  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const double *special_lj = force->special_lj;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  double worst = 0.0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const double *xi = x[i];
    const double radi = radius[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      int j = jlist[jj];
      if (j & ~NEIGHMASK) {
        if (special_lj[sbmask(j)] == 0.0) continue;
        j &= NEIGHMASK;
      }
      if (!(mask[j] & groupbit)) continue;
      const double dx = xi[0] - x[j][0], dy = xi[1] - x[j][1], dz = xi[2] - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double radsum = radi + radius[j];
      if (rsq < radsum * radsum) worst = std::max(worst, radsum - sqrt(rsq));
    }
  }
  return worst;
}
