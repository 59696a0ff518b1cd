/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix membrane/servo: an integral controller.  Every step it reads a
   measured quantity X (an equal-style variable) and integrates its output
   u by du/dt = K (X - X0) / |X0|, clamped to [min, max]; other commands read
   u as f_ID (e.g. the pressure of fix membrane/pressure through an
   equal-style variable).  With X the sample's volume and u the confining
   pressure it is the undrained (constant-volume) triaxial test.
   See doc/fix_membrane_servo.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/servo,FixMembraneServo);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_SERVO_H
#define LMP_FIX_MEMBRANE_SERVO_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMembraneServo : public Fix {
 public:
  FixMembraneServo(class LAMMPS *, int, char **);
  ~FixMembraneServo() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  char *xstr;        // name of the measured variable
  int xvar;          // its index
  int x0_initial;    // 1: the target is the measured value at the first setup
  int x0_set;        // 1 once the target is known
  double x0;         // the target X0
  double gain;       // K
  double out0;       // the output at the start (the command's)
  double out;        // the output u
  double lo, hi;     // clamp of u
  double err;        // (X - X0) / |X0| of the last step

  double measure();
};

}    // namespace LAMMPS_NS

#endif
#endif
