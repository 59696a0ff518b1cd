/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   FixPlatenContact: the base of fix platen and fix platen/zcylinder, as
   FixWallGran is the base of LAMMPS's wall/gran family.  A rigid wall, a
   plane or a cylinder about z, touches the finite-size spheres of the
   group through LAMMPS's GranularModel (contact_type WALL) with per-atom
   contact history.  This class holds what both walls share: the granular
   keyword, the per-atom history with its exchange and restart, the scan of
   the atoms near the wall, the contact loop with its sums over the ranks,
   and the contacts' energies.  The derived styles give the wall's motion.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_PLATEN_CONTACT_H
#define LMP_FIX_PLATEN_CONTACT_H

#include "fix.h"

namespace LAMMPS_NS {

namespace Granular_NS {
  class GranularModel;
}

class FixPlatenContact : public Fix {
 public:
  FixPlatenContact(class LAMMPS *, int, char **);
  ~FixPlatenContact() override;
  void init() override;
  void post_neighbor() override;
  void post_force_respa(int, int, int) override;
  void reset_dt() override;
  int modify_param(int, char **) override;
  void post_constructor() override;
  double compute_scalar() override;

  double memory_usage() override;
  double largest_overlap();
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  class Granular_NS::GranularModel *model;

 protected:
  const char *style_name;    // "platen" or "platen/zcylinder", for messages
  int cyl;                   // 1: the cylinder, 0: a plane
  double dt;
  int nlevels_respa;    // rRESPA: the wall acts on the outermost level

  // the wall: a plane through the pivot (x0, y0, zp) with the unit normal
  // into the sample, moving with vz and turning with omega (horizontal); the
  // cylinder has its axis through (x0, y0), its radius in zp, and is fixed
  double x0, y0, zp, vz;
  double normal[3], omega[3];

  // contact sums of the last force evaluation (force and torque about the
  // pivot acting on the wall, number of contacts, atoms through the wall),
  // reduced over all ranks
  double fplaten[3], tplaten[3];
  double ncontact, nlost;

  // the largest overlap r - d of an atom of the group with the wall in the
  // last force evaluation (atoms through the wall included), on this rank;
  // reduced over the ranks only when it is read (largest_overlap())
  double overlap_local, overlap_all;
  int overlap_reduced;

  int use_history, size_history;
  double **history_one;
  int nextra_exchange;    // per-atom values a derived style adds to the exchange

  // candidates: the local atoms that can touch the wall before the next
  // reneighboring (d < 2 r + skin when the list was made), with the plane
  // and the largest pivot distance of a local atom at that time
  int *cand;
  int ncand, maxcand, cand_valid;
  double cand_zp, cand_normal[3], cand_rmax;
  int scan_all;    // 1: every local atom every step (keyword scan all)

  // the contacts' energies (doc/fix_platen.rst): the dissipation since the
  // fix was defined, tallied only with keyword dissipation yes and for the
  // fazekas law (energy_tally), whose stiffnesses are kn_e and kt_e; the
  // elastic energy is computed when read
  double edissip;
  int energy_tally, energy_warned, xi_index;
  int dissip_flag;
  double kn_e, kt_e;

  int parse_keyword(int, char **, int, int &);
  void start_history(int);
  void contact_forces();
  void setup_forces(int);
  double elastic_energy();
  double lost_spring_energy(const double *h) const;

 private:
  int callbacks;    // 1 once the atom callbacks are registered
  int parse_model(class Granular_NS::GranularModel *, int, char **, int);
  void allocate_history();
  void use_counts();
  void set_energy_model();
  void build_candidates();
  template <bool ETALLY> double contact_loop(double *sums);
};

}    // namespace LAMMPS_NS

#endif
