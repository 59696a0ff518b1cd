/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   OpenMP variant of pair gran/fazekas/history: the same loop
   (PairGranFazekasHistory::compute_loop) over a thread's share of the
   neighbor list with per-thread force and torque arrays.
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "membrane_compile.h"    // first: applies to all code below

#include "pair_gran_fazekas_history_omp.h"

#include "atom.h"
#include "comm.h"
#include "force.h"
#include "neigh_list.h"
#include "omp_compat.h"
#include "suffix.h"

using namespace LAMMPS_NS;

PairGranFazekasHistoryOMP::PairGranFazekasHistoryOMP(LAMMPS *lmp) :
    PairGranFazekasHistory(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

void PairGranFazekasHistoryOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  update_rigid_masses();
  note_dt();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);

    const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
    const double d = compute_loop_energy(
        ifrom, ito, thr->get_f(), thr->get_torque(),
        [&](int i, int j, const double *fij, const double *del, double evdwl) {
          if (evflag)
            ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, evdwl, 0.0, fij[0], fij[1], fij[2],
                             del[0], del[1], del[2], thr);
        },
        [acc = contacts_acc()](int k) {
#if defined(_OPENMP)
#pragma omp atomic
#endif
          ++acc[k];
        });
#if defined(_OPENMP)
#pragma omp atomic
#endif
    dissipated += d;

    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  sum_dissipated();
}

double PairGranFazekasHistoryOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairGranFazekasHistory::memory_usage();
  return bytes;
}
