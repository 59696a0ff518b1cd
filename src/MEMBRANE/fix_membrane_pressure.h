/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(membrane/pressure,FixMembranePressure);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_PRESSURE_H
#define LMP_FIX_MEMBRANE_PRESSURE_H

#include "fix_membrane_facets.h"

namespace LAMMPS_NS {

class FixMembranePressure : public FixMembraneFacets {
 public:
  FixMembranePressure(class LAMMPS *, int, char **);
  ~FixMembranePressure() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;

  // flux of F = (x,y,0)/2 through the part of triangle (a,b,c) on the inner
  // side of two planes (point[k], unit normal[k] into the sample), plus, with
  // close, the flux through the triangle from each edge of that part to the
  // point of the plane nearer to the edge; summed over an oriented surface
  // this is the volume between the two planes inside it
  // (doc/fix_membrane_pressure.rst)
  static double capped_flux(const double *a, const double *b, const double *c,
                            const double point[2][3], const double normal[2][3], bool close);

 protected:
  // pressure and the cap planes: horizontal planes at heights that are a
  // constant or an equal-style variable each (caps zlo zhi), or the planes
  // of two fix platen, tilt included (caps platen ID1 ID2)
  enum { CAPS_NONE = 0, CAPS_Z = 1, CAPS_PLATEN = 2 };
  double pvalue, capvalue[2];
  char *pstr, *capstr[2], *capid[2];
  int pvar, capvar[2];
  int capflag;
  class FixPlaten *capfix[2];
  double cappoint[2][3], capnormal[2][3];    // the planes of the last post_force()
  int ilevel_respa;

  // force[3], area, volume (capped), membrane volume, work so far (global[6]:
  // the sum over the ranks at the last accumulate())
  double local[7], global[7];
  int workflag;         // 1: tally the pressure forces' work
  double work_local;    // work on this rank's nodes so far (rank 0: + restart)
  int reduced;
  int checked;

  void evaluate_variables();
  void accumulate();
  void check_facets();
  template <bool WORK> double apply_pressure(double pf);
};

}    // namespace LAMMPS_NS

#endif
#endif
