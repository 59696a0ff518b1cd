/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/fazekas/history/omp,PairGranFazekasHistoryOMP);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_FAZEKAS_HISTORY_OMP_H
#define LMP_PAIR_GRAN_FAZEKAS_HISTORY_OMP_H

#include "pair_gran_fazekas_history.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class PairGranFazekasHistoryOMP : public PairGranFazekasHistory, public ThrOMP {
 public:
  PairGranFazekasHistoryOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
