/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(membrane/outside,ComputeMembraneOutside);
// clang-format on
#else

#ifndef LMP_COMPUTE_MEMBRANE_OUTSIDE_H
#define LMP_COMPUTE_MEMBRANE_OUTSIDE_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class FixPlaten;

class ComputeMembraneOutside : public Compute {
 public:
  ComputeMembraneOutside(class LAMMPS *, int, char **);
  ~ComputeMembraneOutside() override;
  void init() override;
  void compute_vector() override;

 private:
  int inodes, nodebit;
  std::string idplaten[2];
  FixPlaten *platen[2];
};

}    // namespace LAMMPS_NS

#endif
#endif
