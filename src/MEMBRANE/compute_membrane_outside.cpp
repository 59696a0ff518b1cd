/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   compute membrane/outside: the atoms of a group (the grains) that have
   left a sample bounded by a membrane and two platens: farther from the
   sample's axis (the vertical line through the lower platen's pivot)
   than the farthest membrane node, or with their
   centre beyond a platen's plane by more than their radius.  Output: the
   number of them and the nodes' largest axis distance.
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "compute_membrane_outside.h"

#include "atom.h"
#include "error.h"
#include "fix_platen.h"
#include "group.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group membrane/outside nodes-group lower-platen-ID upper-platen-ID
------------------------------------------------------------------------- */

ComputeMembraneOutside::ComputeMembraneOutside(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), platen{nullptr, nullptr}
{
  if (narg != 6)
    error->all(FLERR,
               "Compute membrane/outside: expected 'compute ID group membrane/outside "
               "nodes-group lower-platen-ID upper-platen-ID', got {} arguments",
               narg);
  if (!atom->radius_flag)
    error->all(FLERR,
               "Compute membrane/outside requires atom attribute radius (atom_style sphere)");
  inodes = group->find(arg[3]);
  if (inodes < 0)
    error->all(FLERR, "Compute membrane/outside: node group {} does not exist", arg[3]);
  nodebit = group->bitmask[inodes];
  idplaten[0] = arg[4];
  idplaten[1] = arg[5];

  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  vector = new double[size_vector];
  vector[0] = vector[1] = 0.0;
}

ComputeMembraneOutside::~ComputeMembraneOutside()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneOutside::init()
{
  for (int k = 0; k < 2; k++) {
    Fix *f = modify->get_fix_by_id(idplaten[k]);
    if (!f)
      error->all(FLERR, "Compute membrane/outside: platen fix ID {} does not exist", idplaten[k]);
    platen[k] = dynamic_cast<FixPlaten *>(f);
    if (!platen[k])
      error->all(FLERR, "Compute membrane/outside: fix {} is a fix {}, not a fix platen",
                 idplaten[k], f->style);
  }
  if (group->count(inodes) == 0)
    error->all(FLERR, "Compute membrane/outside: node group {} has no atoms", group->names[inodes]);
}

/* ---------------------------------------------------------------------- */

void ComputeMembraneOutside::compute_vector()
{
  invoked_vector = update->ntimestep;

  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  // each platen's plane: a point on it (the pivot) and the outward unit
  // normal; the axis is the vertical through the lower platen's pivot
  double p[2][3], u[2][3];
  for (int k = 0; k < 2; k++) {
    double n[3];
    platen[k]->plane(p[k], n);
    for (int d = 0; d < 3; d++) u[k][d] = -n[d];
  }
  const double ax = p[0][0], ay = p[0][1];
  auto axis_distance = [ax, ay](const double *xi) {
    return sqrt((xi[0] - ax) * (xi[0] - ax) + (xi[1] - ay) * (xi[1] - ay));
  };

  double rmax = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & nodebit) rmax = std::max(rmax, axis_distance(x[i]));
  double rmax_all = 0.0;
  MPI_Allreduce(&rmax, &rmax_all, 1, MPI_DOUBLE, MPI_MAX, world);

  double count = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *xi = x[i];
    bool out = axis_distance(xi) > rmax_all;
    for (int k = 0; k < 2; k++)
      out = out ||
          u[k][0] * (xi[0] - p[k][0]) + u[k][1] * (xi[1] - p[k][1]) + u[k][2] * (xi[2] - p[k][2]) >
              radius[i];
    if (out) count += 1.0;
  }
  double count_all = 0.0;
  MPI_Allreduce(&count, &count_all, 1, MPI_DOUBLE, MPI_SUM, world);
  vector[0] = count_all;
  vector[1] = rmax_all;
}
