/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen: a rigid, infinite, flat platen that touches finite-size
   spheres through LAMMPS's GranularModel (any normal/damping/tangential/
   rolling/twisting sub-model) with per-atom contact history
   (FixPlatenContact).  The platen is either fixed or a rigid body of mass M
   that translates along z only and tilts about horizontal axes through its
   pivot (x0,y0,z) with inertia I.  Modes: fixed; velocity vz (strain
   control); force Fz (stress control), tilt free or frozen, switchable with
   fix_modify between runs; optionally a sealed end ring (PlatenSeal).
   See doc/fix_platen.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(platen,FixPlaten);
// clang-format on
#else

#ifndef LMP_FIX_PLATEN_H
#define LMP_FIX_PLATEN_H

#include "fix_platen_contact.h"

namespace LAMMPS_NS {

class FixPlaten : public FixPlatenContact {
 public:
  FixPlaten(class LAMMPS *, int, char **);
  ~FixPlaten() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void post_integrate() override;
  void end_of_step() override;
  void final_integrate() override;
  void initial_integrate_respa(int, int, int) override;
  void final_integrate_respa(int, int) override;
  int modify_param(int, char **) override;
  double compute_vector(int) override;
  // the plane of the platen: its pivot and its unit normal into the sample
  void plane(double *point, double *n) const
  {
    point[0] = x0;
    point[1] = y0;
    point[2] = zp;
    for (int k = 0; k < 3; k++) n[k] = normal[k];
  }

  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

  enum { FIXED = 0, VELOCITY = 1, FORCE = 2 };

 protected:
  int side;          // +1: platen below the grains (lo), -1: above (hi)
  int mode;          // FIXED, VELOCITY or FORCE
  int tiltflag;      // 1 if the tilt is free, 0 if frozen
  double mass;       // platen mass M
  double inertia;    // tilting moment of inertia I about horizontal axes
  double area;       // area for the stress output

  // prescribed value (vz in VELOCITY, Fz in FORCE) as number or variable
  double target;
  char *tstr;
  int tvar;
  double fapplied;    // applied vertical force in FORCE mode at that time

  class PlatenSeal *seal;

  // the drive's work since the fix was defined (vector 21) and the pivot's
  // z change in this step's drift
  double edrive, dzstep;
  double platen_ke() const;

  int parse_mode(int, char **);
  void kick();
  void drift();
  double eval_target();
};

}    // namespace LAMMPS_NS

#endif
#endif
