/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/fazekas/history,PairGranFazekasHistory);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_FAZEKAS_HISTORY_H
#define LMP_PAIR_GRAN_FAZEKAS_HISTORY_H

#include "atom.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "membrane_contact.h"
#include "neigh_list.h"
#include "pair_gran_hooke_history.h"
#include "update.h"

namespace LAMMPS_NS {

class PairGranFazekasHistory : public PairGranHookeHistory {
 public:
  PairGranFazekasHistory(class LAMMPS *);
  ~PairGranFazekasHistory() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;

 protected:
  MembraneContact::Coeffs **params;       // per type pair
  int tdamp;                              // MembraneContact::STABLE, LITERAL or BODY
  class FixMembraneContacts *contacts;    // the bodies' contact counts (BODY)
  double dt_last;                         // dt of the last compute()
  int dt_renew;                           // 1: dt changed since the last compute()
  double tshare;                          // inertia shared by N contacts (STABLE)
  int dissipation_flag;                   // 1: tally the dissipated energy
  double dissipated;                      // energy dissipated by this rank's contacts
  double dissipated_total;                // the sum over all ranks (pvector[0] on rank 0)

  void sum_dissipated();

  void allocate_params();
  void update_rigid_masses();
  void use_history_id(int);
  void note_dt();
  const double *contacts_w() const;    // fix MEMBRANE_CONTACTS's w
  int *contacts_acc() const;           // its counts of this step

  // effective mass of a pair; a frozen partner (fix freeze) counts as infinite
  double pair_meff(int i, int j) const
  {
    double mi = atom->rmass[i], mj = atom->rmass[j];
    if (fix_rigid) {
      if (mass_rigid[i] > 0.0) mi = mass_rigid[i];
      if (mass_rigid[j] > 0.0) mj = mass_rigid[j];
    }
    const int *mask = atom->mask;
    if (mask[i] & freeze_group_bit) return mj;
    if (mask[j] & freeze_group_bit) return mi;
    return mi * mj / (mi + mj);
  }

  // the pair loop over ilist[iifrom..iito), written once for the serial and
  // the OpenMP style; f and torque are the (per-thread) accumulators and
  // tally(i, j, fij, del, evdwl) does the energy/virial bookkeeping.  With
  // ENERGY, evdwl is the contact's stored energy (0 otherwise) and the loop
  // returns the energy its contacts dissipated in this step (each pair once
  // over all ranks: half of a pair with a ghost when newton_pair is off).
  // NEWTON is newton_pair, a template argument as in LAMMPS's /omp pair
  // styles, so that the test of newton_pair is not in the inner loop
  // (bench/README.md, the pair loop).  With tdamp body, count(k) adds a
  // contact to atom k's count (an atomic add in the OpenMP style)
  template <bool ENERGY, bool NEWTON, class Tally, class Count>
  double compute_loop(int iifrom, int iito, double *const *f, double *const *torque, Tally tally,
                      Count count)
  {
    const int update_history = update->setupflag ? 0 : 1;
    // the setup of a run recomputes the cached dashpots (contact_damping()),
    // and tdamp body's after a change of dt (contact_damping_body())
    const int renew = !update_history || dt_renew;
    double *const *x = atom->x;
    double *const *v = atom->v;
    double *const *omega = atom->omega;
    const double *radius = atom->radius;
    const int *type = atom->type;
    const int nlocal = atom->nlocal;
    const double *special_lj = force->special_lj;
    const int *ilist = list->ilist;
    const int *numneigh = list->numneigh;
    int **firstneigh = list->firstneigh;
    int **firsttouch = fix_history->firstflag;
    double **firsthistory = fix_history->firstvalue;
    // members copied to locals: the stores through double pointers below
    // would otherwise force a reload of each of them for every contact
    const double dtl = dt;
    const int mode = tdamp;
    const double share = tshare;
    const double *wbody = mode == MembraneContact::BODY ? contacts_w() : nullptr;
    constexpr int NH = MembraneContact::NHISTORY;
    double del[3], fij[3], tori[3], torj[3], fn;
    double dissip = 0.0;
    MembraneContact::Energy en = {0.0, 0.0};

    for (int ii = iifrom; ii < iito; ii++) {
      const int i = ilist[ii];
      const double xtmp = x[i][0], ytmp = x[i][1], ztmp = x[i][2];
      const double radi = radius[i];
      const MembraneContact::Coeffs *ci = params[type[i]];
      int *touch = firsttouch[i];
      double *allhistory = firsthistory[i];
      const int *jlist = firstneigh[i];
      const int jnum = numneigh[i];
      // i's force and torque summed here, added once after its neighbours
      double fi[3] = {0.0, 0.0, 0.0}, ti[3] = {0.0, 0.0, 0.0};

      for (int jj = 0; jj < jnum; jj++) {
        int j = jlist[jj];
        // special bits only on bonded pairs whose factor is neither 0 nor 1
        // (the neighbor list drops those with 0 and stores those with 1 without
        // bits): the table is read for them alone
        double factor_lj = 1.0;
        if (j & ~NEIGHMASK) {
          factor_lj = special_lj[sbmask(j)];
          j &= NEIGHMASK;
          if (factor_lj == 0.0) continue;
        }

        del[0] = xtmp - x[j][0];
        del[1] = ytmp - x[j][1];
        del[2] = ztmp - x[j][2];
        const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
        const double radj = radius[j];
        const double radsum = radi + radj;
        double *history = &allhistory[NH * jj];
        if (rsq >= radsum * radsum) {
          if (touch[jj]) {    // the contact just opened: forget it
            touch[jj] = 0;
            // the tangential spring's energy is lost with it
            if (ENERGY && update_history)
              dissip += (NEWTON || j < nlocal ? 0.5 : 0.25) * ci[type[j]].kt *
                  (history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
            for (int k = 0; k < NH; k++) history[k] = 0.0;
          }
          continue;
        }
        touch[jj] = 1;

        const MembraneContact::Coeffs &c = ci[type[j]];
        double gteff;
        if (wbody) {
          gteff =
              MembraneContact::contact_damping_body(c.gt, dtl, renew, history, wbody[i] + wbody[j]);
          count(i);
          if (NEWTON || j < nlocal) count(j);
        } else {
          auto meff = [&]() {
            return pair_meff(i, j);
          };
          gteff = MembraneContact::contact_damping(c.gt, dtl, mode, renew, history, meff, share);
        }
        MembraneContact::pair_contact(c, gteff, dtl, update_history, del, rsq, radi, radj, v[i],
                                      v[j], omega[i], omega[j], history, fij, tori, torj, fn,
                                      nullptr, ENERGY ? &en : nullptr);
        if (ENERGY) {
          const double w = (NEWTON || j < nlocal) ? factor_lj : 0.5 * factor_lj;
          dissip += w * en.dissipated;
          en.dissipated = 0.0;
          en.elastic *= factor_lj;
        }
        if (factor_lj != 1.0)
          for (int k = 0; k < 3; k++) {
            fij[k] *= factor_lj;
            tori[k] *= factor_lj;
            torj[k] *= factor_lj;
          }
        fi[0] += fij[0];
        fi[1] += fij[1];
        fi[2] += fij[2];
        ti[0] += tori[0];
        ti[1] += tori[1];
        ti[2] += tori[2];
        if (NEWTON || j < nlocal) {
          f[j][0] -= fij[0];
          f[j][1] -= fij[1];
          f[j][2] -= fij[2];
          torque[j][0] += torj[0];
          torque[j][1] += torj[1];
          torque[j][2] += torj[2];
        }
        tally(i, j, fij, del, en.elastic);
      }
      f[i][0] += fi[0];
      f[i][1] += fi[1];
      f[i][2] += fi[2];
      torque[i][0] += ti[0];
      torque[i][1] += ti[1];
      torque[i][2] += ti[2];
    }
    return dissip;
  }

  // the loop with or without the energy bookkeeping; returns the energy
  // dissipated (0 unless the dissipation is tallied)
  template <class Tally, class Count>
  double compute_loop_energy(int iifrom, int iito, double *const *f, double *const *torque,
                             Tally tally, Count count)
  {
    const bool newton = force->newton_pair;
    const bool energy = dissipation_flag || eflag_either;
    double d;
    if (energy)
      d = newton ? compute_loop<true, true>(iifrom, iito, f, torque, tally, count)
                 : compute_loop<true, false>(iifrom, iito, f, torque, tally, count);
    else
      d = newton ? compute_loop<false, true>(iifrom, iito, f, torque, tally, count)
                 : compute_loop<false, false>(iifrom, iito, f, torque, tally, count);
    return dissipation_flag ? d : 0.0;
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
