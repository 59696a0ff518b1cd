/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef GRAN_SUB_MOD_CLASS
// clang-format off
GranSubModStyle(fazekas,GranSubModNormalFazekas,NORMAL);
GranSubModStyle(fazekas,GranSubModDampingFazekas,DAMPING);
GranSubModStyle(fazekas,GranSubModTangentialFazekas,TANGENTIAL);
GranSubModStyle(fazekas/literal,GranSubModTangentialFazekasLiteral,TANGENTIAL);
GranSubModStyle(fazekas/shared,GranSubModTangentialFazekasShared,TANGENTIAL);
GranSubModStyle(fazekas/body,GranSubModTangentialFazekasBody,TANGENTIAL);
// clang-format on
#else

#ifndef GRAN_SUB_MOD_FAZEKAS_H
#define GRAN_SUB_MOD_FAZEKAS_H

#include "gran_sub_mod_damping.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_tangential.h"

namespace LAMMPS_NS {
class FixMembraneContacts;
namespace Granular_NS {

  // normal: kn*delta^(3/2); coefficients kn gn (gn is used by damping fazekas)
  class GranSubModNormalFazekas : public GranSubModNormal {
   public:
    GranSubModNormalFazekas(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    double calculate_forces() override;
    double get_k() const { return k; }

   protected:
    double k;
  };

  // damping: -gn*delta^(1/2)*vn, with the total normal force clamped at zero
  class GranSubModDampingFazekas : public GranSubModDamping {
   public:
    GranSubModDampingFazekas(class GranularModel *, class LAMMPS *);
    void init() override;
    double calculate_forces() override;

   protected:
    class GranSubModNormalFazekas *normal;
  };

  // tangential: kt*xi + gt*vt with the xi and Coulomb caps; coefficients kt gt mu
  class GranSubModTangentialFazekas : public GranSubModTangential {
   public:
    GranSubModTangentialFazekas(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
    void mix_coeffs(double *, double *) override;
    void calculate_forces() override;

   protected:
    int damping_mode;
    double share;    // inertia shared by N contacts (stable dashpot), 1 here
  };

  // the same with the paper's explicit dashpot (may be unstable, see doc)
  class GranSubModTangentialFazekasLiteral : public GranSubModTangentialFazekas {
   public:
    GranSubModTangentialFazekasLiteral(class GranularModel *, class LAMMPS *);
  };

  // the stable dashpot with the inertia shared by N contacts (pair style
  // gran/fazekas/history tshare N); coefficients kt gt mu N
  class GranSubModTangentialFazekasShared : public GranSubModTangentialFazekas {
   public:
    GranSubModTangentialFazekasShared(class GranularModel *, class LAMMPS *);
    void coeffs_to_local() override;
  };

  // the stable dashpot of each body's own contacts (pair style
  // gran/fazekas/history tdamp body, fix MEMBRANE_CONTACTS); coefficients
  // kt gt mu.  For pair granular and fix platen (which pass the atoms'
  // indices), not fix wall/gran
  class GranSubModTangentialFazekasBody : public GranSubModTangentialFazekas {
   public:
    GranSubModTangentialFazekasBody(class GranularModel *, class LAMMPS *);
    void init() override;
    void calculate_forces() override;

   protected:
    FixMembraneContacts *contacts;
    double dt_last;    // dt of the last contact
    bigint dt_step;    // the step in which dt changed
  };

}    // namespace Granular_NS
}    // namespace LAMMPS_NS

#endif /*GRAN_SUB_MOD_FAZEKAS_H */
#endif /*GRAN_SUB_MOD_CLASS_H */
