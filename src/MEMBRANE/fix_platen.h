/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen: a rigid, infinite, flat platen that touches finite-size
   spheres through LAMMPS's GranularModel (any normal/damping/tangential/
   rolling/twisting sub-model) with per-atom contact history.  The platen is
   either fixed or a rigid body of mass M that translates along z only and
   tilts about horizontal axes through its pivot (x0,y0,z) with inertia I.
   Modes: fixed; velocity vz (strain control); force Fz (stress control),
   tilt free or frozen, switchable with fix_modify between runs.
   See doc/fix_platen.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(platen,FixPlaten);
// clang-format on
#else

#ifndef LMP_FIX_PLATEN_H
#define LMP_FIX_PLATEN_H

#include "fix.h"

namespace LAMMPS_NS {

namespace Granular_NS {
  class GranularModel;
}

class FixPlaten : public Fix {
 public:
  FixPlaten(class LAMMPS *, int, char **);
  ~FixPlaten() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void post_neighbor() override;
  void post_integrate() override;
  void end_of_step() override;
  void final_integrate() override;
  void initial_integrate_respa(int, int, int) override;
  void post_force_respa(int, int, int) override;
  void final_integrate_respa(int, int) override;
  void reset_dt() override;
  int modify_param(int, char **) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  // lo or hi: a plane (zcylinder: a cylinder)
  bool is_plane() const { return side != 0; }
  // the plane of the platen: its pivot and its unit normal into the sample
  void plane(double *point, double *n) const
  {
    point[0] = x0;
    point[1] = y0;
    point[2] = zp;
    for (int k = 0; k < 3; k++) n[k] = normal[k];
  }

  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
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

  enum { FIXED = 0, VELOCITY = 1, FORCE = 2 };

 protected:
  int side;          // +1: platen below the grains (lo), -1: above (hi)
  int mode;          // FIXED, VELOCITY or FORCE
  int tiltflag;      // 1 if the tilt is free, 0 if frozen
  double mass;       // platen mass M
  double inertia;    // tilting moment of inertia I about horizontal axes
  double area;       // area for the stress output
  double dt;
  int nlevels_respa;

  // prescribed value (vz in VELOCITY, Fz in FORCE) as number or variable
  double target;
  char *tstr;
  int tvar;

  // rigid-body state: pivot (x0,y0,zp), unit normal into the sample,
  // vertical velocity, angular velocity (horizontal: omega[2] == 0)
  double x0, y0, zp, vz;
  double normal[3], omega[3];

  // contact sums of the last force evaluation (force and torque about the
  // pivot acting on the platen, number of contacts), reduced over all ranks
  double fplaten[3], tplaten[3];
  double ncontact, nlost;
  double fapplied;    // applied vertical force in FORCE mode at that time

  int use_history, size_history;
  double **history_one;

  // candidates: the local atoms that can touch the platen before the next
  // reneighboring (d < 2 r + skin when the list was made), with the plane
  // and the largest pivot distance of a local atom at that time
  int *cand;
  int ncand, maxcand, cand_valid;
  double cand_zp, cand_normal[3], cand_rmax;
  int scan_all;    // 1: every local atom every step (keyword scan all)
  void build_candidates();

  // sealed end ring (keyword seal): atoms of this group kept on the plane
  int sealgroup, sealbit;
  void seal_atoms(int setz);

  // energy bookkeeping (global vector 20-24, doc/fix_platen.rst):
  // cumulative work of the drive, dissipation in the contacts and work of
  // the seal since the fix was defined (the seal's as a rank-local sum,
  // reduced when read), the elastic energy computed when read; the contact energies
  // only for the fazekas law (energy_tally), with its stiffnesses
  double edrive, edissip, eseal_base, eseal_local;
  int energy_tally, energy_warned, xi_index;
  int dissip_flag;    // 1: tally the contacts' dissipation (keyword dissipation yes)
  double kn_e, kt_e;
  double dzstep;         // the pivot's z change in this step's drift
  double **sealstate;    // per atom: z, vz at the end of the last step, fz of it
  double platen_ke() const;
  void set_energy_model();
  double lost_spring_energy(const double *h) const;
  double elastic_energy();
  double seal_work();
  void parse_seal(const char *);

  int parse_mode(int, char **);
  int parse_model(class Granular_NS::GranularModel *, int, char **, int);
  void kick();
  void drift();
  double eval_target();
};

}    // namespace LAMMPS_NS

#endif
#endif
