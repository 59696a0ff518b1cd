/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(membrane,BondMembrane);
// clang-format on
#else

#ifndef LMP_BOND_MEMBRANE_H
#define LMP_BOND_MEMBRANE_H

#include "bond.h"

namespace LAMMPS_NS {

class BondMembrane : public Bond {
 public:
  BondMembrane(class LAMMPS *);
  ~BondMembrane() override;
  void compute(int, int) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void born_matrix(int, double, int, int, double &, double &) override;
  void *extract(const char *, int &) override;

  // the force law, written once: returns fbond such that the force on
  // atom 1 is fbond * del, del = x1 - x2, dot = del . (v1 - v2)
  static inline double fbond_membrane(double ks, double gs, double rsq, double dot)
  {
    return (rsq > 0.0) ? -ks - gs * dot / rsq : 0.0;
  }

 protected:
  double *ks, *gs;

  virtual void allocate();
};

}    // namespace LAMMPS_NS

#endif
#endif
