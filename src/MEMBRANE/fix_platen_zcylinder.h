/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen/zcylinder: a fixed, hard cylinder about the z axis through
   (x0, y0) that holds finite-size spheres inside it, with the contacts of
   fix platen (FixPlatenContact: LAMMPS's GranularModel, per-atom history,
   the scan of the atoms near the wall only).  The hard cylinder of the
   triaxial preparation.  See doc/fix_platen_zcylinder.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(platen/zcylinder,FixPlatenZCylinder);
// clang-format on
#else

#ifndef LMP_FIX_PLATEN_ZCYLINDER_H
#define LMP_FIX_PLATEN_ZCYLINDER_H

#include "fix_platen_contact.h"

namespace LAMMPS_NS {

class FixPlatenZCylinder : public FixPlatenContact {
 public:
  FixPlatenZCylinder(class LAMMPS *, int, char **);
  int setmask() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
