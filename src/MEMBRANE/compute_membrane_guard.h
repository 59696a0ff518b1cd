/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(membrane/guard,ComputeMembraneGuard);
// clang-format on
#else

#ifndef LMP_COMPUTE_MEMBRANE_GUARD_H
#define LMP_COMPUTE_MEMBRANE_GUARD_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeMembraneGuard : public Compute {
 public:
  ComputeMembraneGuard(class LAMMPS *, int, char **);
  ~ComputeMembraneGuard() override;
  void init() override;
  void compute_vector() override;

 private:
  double largest_pair_overlap();
};

}    // namespace LAMMPS_NS

#endif
#endif
