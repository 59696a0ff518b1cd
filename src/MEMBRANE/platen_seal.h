/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   PlatenSeal: the sealed end ring of fix platen (keyword seal).  The atoms
   of a group, the membrane's end ring, are kept on the platen's plane: each
   at its own x, y, with the z and vz of the plane there; x, y and their
   velocities stay with the atoms' own integrator.  The atoms' vertical
   forces act on nothing (the ring is held, not pressed, see
   doc/fix_platen.rst).  The work the seal does on the atoms is tallied.
------------------------------------------------------------------------- */

#ifndef LMP_PLATEN_SEAL_H
#define LMP_PLATEN_SEAL_H

#include "membrane_group_atoms.h"
#include "pointers.h"

namespace LAMMPS_NS {

class PlatenSeal : protected Pointers {
 public:
  // per-atom values: z, vz at the end of the last step, fz of it
  static constexpr int NSTATE = 3;

  PlatenSeal(class LAMMPS *);
  ~PlatenSeal() override;

  void set_group(const char *);
  int active() const { return bit != 0; }
  void check(int groupbit, int igroup);
  void start();
  // the platen's pivot (x0, y0, zp), unit normal, angular velocity, vz
  void apply(int setz, const double *pivot, const double *normal, const double *omega, double vz);
  double work();
  void set_work(double w)
  {
    work_base = w;
    work_local = 0.0;
  }

  void grow(int nmax);
  void copy(int i, int j);
  void clear(int i);
  void pack(int i, double *buf) const;
  void unpack(int i, const double *buf);
  double memory_usage() const;

 private:
  int group_index, bit;
  double **state;
  MembraneGroupAtoms ring;    // the seal's owned atoms
  // the seal's work since the fix was defined: from the restart file (all
  // ranks) and on this rank's atoms since, reduced when read
  double work_base, work_local;
};

}    // namespace LAMMPS_NS

#endif
