/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix membrane/nve: velocity-Verlet (NVE) integration of the group's atoms
   as point masses (no rotation), the update of fix nve, or with keyword
   sphere as finite-size spheres (their rotation too), the update of fix
   nve/sphere, over the list of the group's owned atoms
   (MembraneGroupAtoms) instead of a mask test of every atom: for the
   membrane's nodes among many more grains, and for the grains among the
   nodes.  The same arithmetic in the same order as fix nve and fix
   nve/sphere, so the run is the same to the last bit.  See
   doc/fix_membrane_nve.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/nve,FixMembraneNVE);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_NVE_H
#define LMP_FIX_MEMBRANE_NVE_H

#include "fix.h"
#include "membrane_group_atoms.h"

namespace LAMMPS_NS {

class FixMembraneNVE : public Fix {
 public:
  FixMembraneNVE(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double memory_usage() override;

 private:
  double dtv, dtf;
  int sphere;    // 1: keyword sphere, the angular velocity too
  MembraneGroupAtoms atoms;

  template <bool RMASS, bool DRIFT, bool SPHERE> void update_atoms();
};

}    // namespace LAMMPS_NS

#endif
#endif
