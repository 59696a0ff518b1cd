/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix MEMBRANE_CONTACTS (internal): each body's number of contacts, for the
   tangential dashpot "tdamp body" (pair_style gran/fazekas/history, the
   granular tangential model fazekas/body in pair granular and fix platen).
   The styles count the contacts of each force evaluation of a run (its
   setup's included, single()'s not) into acc; at the next step this fix
   makes them the bodies' counts n and gives every owned and ghost atom its
   tangential mobility weight

       w = max(n, 1) * 7/2 / m        (7/2 m^-1: a solid sphere's mobility
                                       at its surface, 1/m + R^2/I;
                                       0 for atoms of fix freeze)

   so that a contact's dashpot takes 1/m_t = w_i + w_j
   (MembraneContact::body_mass()).  Per step: one reverse communication
   of the counts (end_of_step, after every contact of the step is counted)
   and one forward communication of w (pre_force).  The counts travel with
   the atoms; the restart file needs none: a run's setup evaluates each
   contact with its own last 1/m_t (MembraneContact::contact_damping_body())
   and counts the contacts afresh.  See doc/pair_gran_fazekas_history.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(MEMBRANE_CONTACTS,FixMembraneContacts);
// clang-format on
#else

#ifndef LMP_FIX_MEMBRANE_CONTACTS_H
#define LMP_FIX_MEMBRANE_CONTACTS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMembraneContacts : public Fix {
 public:
  FixMembraneContacts(class LAMMPS *, int, char **);
  ~FixMembraneContacts() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void pre_force(int) override;
  void min_pre_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double memory_usage() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  // the instance of this LAMMPS object, created when absent (at command
  // or init_style time: not while another fix is being constructed)
  static FixMembraneContacts *use(class LAMMPS *);
  static FixMembraneContacts *find(class LAMMPS *);
  static constexpr const char *ID = "MEMBRANE_CONTACTS";

  int *acc;     // contacts of this step's force evaluation (owned and ghost)
  double *w;    // max(n, 1) * 7/2 / m (owned and ghost)

 private:
  int *count;        // n: the contacts of the previous step (owned)
  int frozenbits;    // the groups of fix freeze: w = 0 (no mobility)

  void make_weights();
  void sum_ghosts();
};

}    // namespace LAMMPS_NS

#endif
#endif
