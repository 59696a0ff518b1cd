/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen: rigid infinite flat platen in contact with finite-size
   spheres through LAMMPS's GranularModel (contact_type WALL: the sphere of
   radius r at signed distance d from the plane has overlap r - d,
   R_eff = r, m_eff = m_i; the wall point's velocity is that of the platen
   at the contact point, the wall's angular velocity the platen's).

   The platen is a rigid body with state
     P = (x0, y0, zp)    pivot: the platen's centre on the sample axis
     vz                  vertical velocity (translation along z only)
     n                   unit normal, pointing from the platen into the sample
     omega               angular velocity, horizontal (omega_z == 0 exactly)
   and obeys, for mode force, M dvz/dt = Fz_contact + F_applied, and for a
   free tilt I domega/dt = (tau_x, tau_y, 0), dn/dt = omega x n, with tau the
   contact torque about P.  The z component of the torque is taken by the
   constraint (no rotation about the vertical).  The state is advanced with
   the velocity-Verlet split of fix nve/sphere: half kick + drift in
   initial_integrate(), contact forces in post_force() (one MPI_Allreduce
   per step), second half kick in final_integrate().  The normal is turned by
   the exact rotation about omega by |omega| dt, so it stays a unit vector.
------------------------------------------------------------------------- */

#include "fix_platen.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "group.h"
#include "input.h"
#include "math_const.h"
#include "math_extra.h"
#include "membrane_contact.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace FixConst;
using namespace MathExtra;

/* signed distance of the centre xi from the wall, > 0 on the sample's side:
   (xi - p).n for a plane through the pivot p, p[2] - rho for the cylinder of
   radius p[2] about (p[0], p[1]) (rx, ry: xi - p in x and y; rho only for
   the cylinder).  The one formula of post_force() and build_candidates() */

static inline double wall_distance(const double *xi, const double *p, const double *n, int cyl,
                                   double &rx, double &ry, double &rho)
{
  rx = xi[0] - p[0];
  ry = xi[1] - p[1];
  if (cyl) {
    rho = sqrt(rx * rx + ry * ry);
    return p[2] - rho;
  }
  return rx * n[0] + ry * n[1] + (xi[2] - p[2]) * n[2];
}

static constexpr int NVALUES = 24;    // length of the global output vector
// doubles in the global restart record after its length: the state (12),
// the format version, the cumulative energies 21, 23, 24.  Version 1 (12
// doubles: the state alone) is refused.
static constexpr int NRESTART_V1 = 12;
static constexpr int NRESTART = 16;
static constexpr int RESTART_VERSION = 2;
static const char *const modename[] = {"fixed", "velocity", "force"};

/* ---------------------------------------------------------------------- */

FixPlaten::FixPlaten(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), model(nullptr), tstr(nullptr), history_one(nullptr), cand(nullptr),
    ncand(0), maxcand(0), cand_valid(0), sealstate(nullptr)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, "fix platen", error);

  if (!atom->radius_flag || !atom->omega_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Fix platen requires atoms with radius, rmass and omega (e.g. atom_style sphere)");
  if (domain->dimension != 3) error->all(FLERR, "Fix platen requires a 3d simulation");
  if (domain->zperiodic) error->all(FLERR, "Fix platen cannot be used with a periodic z dimension");

  if (strcmp(arg[3], "lo") == 0)
    side = 1;
  else if (strcmp(arg[3], "hi") == 0)
    side = -1;
  else if (strcmp(arg[3], "zcylinder") == 0)
    side = 0;
  else
    error->all(FLERR, "Fix platen: side must be lo, hi or zcylinder, not {}", arg[3]);
  // the plane's height; for the cylinder its radius (kept in zp: it never moves)
  zp = utils::numeric(FLERR, arg[4], false, lmp);
  if (side == 0 && zp <= 0.0)
    error->all(FLERR, "Fix platen zcylinder: radius must be > 0, not {}", zp);

  create_attribute = 1;
  // the fix integrates its own rigid body, not atoms: time_integrate stays 0
  restart_global = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  global_freq = 1;
  extvector = 0;
  // the scalar: the elastic energy of the contacts (vector 22), added to
  // the potential energy with fix_modify energy yes
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;

  model = new GranularModel(lmp);
  model->contact_type = WALL;

  mode = FIXED;
  tiltflag = 0;
  nlevels_respa = 0;
  target = 0.0;
  tvar = -1;
  mass = 0.0;
  inertia = 0.0;
  area = 0.0;
  x0 = y0 = 0.0;
  scan_all = 0;
  dissip_flag = 0;
  sealgroup = -1;
  sealbit = 0;
  double radius = 0.0;
  int have_model = 0;
  int tilt_free_given = 0;

  int iarg = 5;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "granular") == 0) {
      if (have_model) error->all(FLERR, "Fix platen: granular keyword given twice");
      have_model = 1;
      iarg = parse_model(model, narg, arg, iarg + 1);
    } else if (strcmp(arg[iarg], "center") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix platen center", error);
      x0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      y0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      iarg += 3;
    } else if (strcmp(arg[iarg], "mass") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen mass", error);
      mass = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (mass < 0.0) error->all(FLERR, "Fix platen: mass must be >= 0, not {}", mass);
      iarg += 2;
    } else if (strcmp(arg[iarg], "inertia") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen inertia", error);
      inertia = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (inertia < 0.0) error->all(FLERR, "Fix platen: inertia must be >= 0, not {}", inertia);
      iarg += 2;
    } else if (strcmp(arg[iarg], "radius") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen radius", error);
      radius = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (radius <= 0.0) error->all(FLERR, "Fix platen: radius must be > 0, not {}", radius);
      iarg += 2;
    } else if (strcmp(arg[iarg], "seal") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen seal", error);
      parse_seal(arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dissipation") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen dissipation", error);
      dissip_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "scan") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen scan", error);
      if (strcmp(arg[iarg + 1], "near") == 0)
        scan_all = 0;
      else if (strcmp(arg[iarg + 1], "all") == 0)
        scan_all = 1;
      else
        error->all(FLERR, "Fix platen: scan must be near or all, not {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "area") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix platen area", error);
      area = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (area <= 0.0) error->all(FLERR, "Fix platen: area must be > 0, not {}", area);
      iarg += 2;
    } else {
      int n = parse_mode(narg - iarg, &arg[iarg]);
      if (n == 0) error->all(FLERR, "Fix platen: unknown keyword {}", arg[iarg]);
      // "mode fixed" resets the tilt to frozen (as fix_modify documents);
      // after an explicit "tilt free" in the same command that is a contradiction
      if (strcmp(arg[iarg], "tilt") == 0) tilt_free_given = tiltflag;
      if ((strcmp(arg[iarg], "mode") == 0) && (mode == FIXED) && tilt_free_given)
        error->all(FLERR,
                   "Fix platen: mode fixed contradicts tilt free (a fixed platen does not tilt)");
      iarg += n;
    }
  }
  if (!have_model) error->all(FLERR, "Fix platen: missing granular keyword (the contact law)");
  if (side == 0 && (mode != FIXED || tiltflag))
    error->all(FLERR, "Fix platen zcylinder: the cylinder is fixed (mode fixed, tilt frozen)");
  if (side == 0 && sealbit) error->all(FLERR, "Fix platen zcylinder: no seal on a cylinder");
  if (area == 0.0 && radius > 0.0) area = MathConst::MY_PI * radius * radius;

  size_history = model->size_history;
  if (model->beyond_contact) size_history += 1;    // touch flag
  use_history = restart_peratom = (size_history > 0) ? 1 : 0;
  maxexchange = size_history + 3;    // history and the seal's state

  edrive = edissip = eseal_base = eseal_local = 0.0;
  energy_tally = energy_warned = xi_index = 0;
  kn_e = kt_e = dzstep = 0.0;

  // initial state: untilted, at rest (velocity mode sets vz in setup)
  normal[0] = normal[1] = 0.0;
  normal[2] = (double) side;
  omega[0] = omega[1] = omega[2] = 0.0;
  vz = 0.0;
  fplaten[0] = fplaten[1] = fplaten[2] = 0.0;
  tplaten[0] = tplaten[1] = tplaten[2] = 0.0;
  ncontact = nlost = fapplied = 0.0;

  FixPlaten::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
    for (int m = 0; m < 3; m++) sealstate[i][m] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

FixPlaten::~FixPlaten()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  delete model;
  delete[] tstr;
  memory->destroy(history_one);
  memory->destroy(cand);
  memory->destroy(sealstate);
}

/* ----------------------------------------------------------------------
   granular sub-models from arg[iarg] (the normal model) on, as in fix
   wall/gran's granular form, up to the first word that is not a sub-model
   keyword; default damping viscoelastic as in fix wall/gran
------------------------------------------------------------------------- */

int FixPlaten::parse_model(GranularModel *gm, int narg, char **arg, int iarg)
{
  gm->contact_type = WALL;
  iarg = gm->add_sub_model(arg, iarg, narg, NORMAL);
  while (iarg < narg) {
    if (strcmp(arg[iarg], "damping") == 0) {
      iarg = gm->add_sub_model(arg, iarg + 1, narg, DAMPING);
    } else if (strcmp(arg[iarg], "tangential") == 0) {
      iarg = gm->add_sub_model(arg, iarg + 1, narg, TANGENTIAL);
    } else if (strcmp(arg[iarg], "rolling") == 0) {
      iarg = gm->add_sub_model(arg, iarg + 1, narg, ROLLING);
    } else if (strcmp(arg[iarg], "twisting") == 0) {
      iarg = gm->add_sub_model(arg, iarg + 1, narg, TWISTING);
    } else if (strcmp(arg[iarg], "heat") == 0) {
      error->all(FLERR, "Fix platen does not support a heat sub-model");
    } else if (strcmp(arg[iarg], "limit_damping") == 0) {
      gm->limit_damping = 1;
      iarg++;
    } else
      break;    // a fix platen keyword
  }
  if (!gm->damping_model) gm->construct_sub_model("viscoelastic", DAMPING);
  gm->init();
  return iarg;
}

/* ----------------------------------------------------------------------
   parse "mode fixed|velocity V|force F" and "tilt free|frozen" at arg[0];
   shared by the fix command and fix_modify.  Returns the number of
   arguments used, 0 if arg[0] is neither keyword.
------------------------------------------------------------------------- */

int FixPlaten::parse_mode(int narg, char **arg)
{
  if (strcmp(arg[0], "mode") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix platen mode", error);
    int n = 2;
    delete[] tstr;
    tstr = nullptr;
    tvar = -1;
    target = 0.0;
    if (strcmp(arg[1], "fixed") == 0) {
      mode = FIXED;
      tiltflag = 0;
    } else if (strcmp(arg[1], "velocity") == 0 || strcmp(arg[1], "force") == 0) {
      mode = (strcmp(arg[1], "velocity") == 0) ? VELOCITY : FORCE;
      if (narg < 3) utils::missing_cmd_args(FLERR, std::string("fix platen mode ") + arg[1], error);
      if (utils::strmatch(arg[2], "^v_"))
        tstr = utils::strdup(arg[2] + 2);
      else
        target = utils::numeric(FLERR, arg[2], false, lmp);
      n = 3;
    } else
      error->all(FLERR, "Fix platen: unknown mode {} (use fixed, velocity or force)", arg[1]);
    return n;
  }
  if (strcmp(arg[0], "tilt") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix platen tilt", error);
    if (strcmp(arg[1], "free") == 0)
      tiltflag = 1;
    else if (strcmp(arg[1], "frozen") == 0)
      tiltflag = 0;
    else
      error->all(FLERR, "Fix platen: tilt must be free or frozen, not {}", arg[1]);
    return 2;
  }
  return 0;
}

/* ----------------------------------------------------------------------
   fix_modify ID mode ... tilt ...: change the mode between runs; position,
   velocity, tilt, angular velocity and contact history are kept.
------------------------------------------------------------------------- */

int FixPlaten::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "dissipation") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify platen dissipation", error);
    dissip_flag = utils::logical(FLERR, arg[1], false, lmp);
    return 2;
  }
  // a new contact law, e.g. friction on after the preparation: the per-atom
  // history is kept if it has the same layout, else cleared
  if (strcmp(arg[0], "granular") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify platen granular", error);
    auto *gm = new GranularModel(lmp);
    int n = 0;
    try {
      n = parse_model(gm, narg, arg, 1);
    } catch (...) {
      delete gm;
      throw;
    }
    int size_new = gm->size_history + (gm->beyond_contact ? 1 : 0);
    bool same = (size_new == size_history) && (gm->beyond_contact == model->beyond_contact);
    for (int i = 0; same && i < NSUBMODELS; i++)
      same = (gm->sub_models[i]->name == model->sub_models[i]->name);
    if (!same && energy_tally && dissip_flag) {
      // the tangential springs of the old law are dropped with its history
      double lost = 0.0, all = 0.0;
      for (int i = 0; i < atom->nlocal; i++) lost += lost_spring_energy(history_one[i]);
      MPI_Allreduce(&lost, &all, 1, MPI_DOUBLE, MPI_SUM, world);
      edissip += all;
    }
    delete model;
    model = gm;
    if (!same) {
      memory->destroy(history_one);
      size_history = size_new;
      use_history = restart_peratom = (size_history > 0) ? 1 : 0;
      maxexchange = size_history + 3;
      FixPlaten::grow_arrays(atom->nmax);
      for (int i = 0; i < atom->nlocal; i++)
        for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
    }
    return n;
  }
  if (strcmp(arg[0], "seal") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify platen seal", error);
    if (side == 0) error->all(FLERR, "Fix_modify {}: no seal on a zcylinder", id);
    parse_seal(arg[1]);
    return 2;
  }
  // a new mode may need a mass, inertia or variable: checked in init()
  const int n = parse_mode(narg, arg);
  if (n && side == 0 && (mode != FIXED || tiltflag))
    error->all(FLERR, "Fix_modify {}: the zcylinder is fixed (mode fixed, tilt frozen)", id);
  return n;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= POST_FORCE;
  mask |= POST_NEIGHBOR;
  mask |= POST_INTEGRATE;    // the sealed ring, if any
  mask |= END_OF_STEP;
  mask |= FINAL_INTEGRATE;
  mask |= INITIAL_INTEGRATE_RESPA;
  mask |= POST_FORCE_RESPA;
  mask |= FINAL_INTEGRATE_RESPA;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::init()
{
  dt = update->dt;
  model->dt = dt;

  // with rRESPA the platen lives on the outermost level, with the full step
  nlevels_respa = 0;
  if (utils::strmatch(update->integrate_style, "^respa"))
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;

  if (mode == FORCE && mass <= 0.0)
    error->all(FLERR, "Fix platen: mode force requires a mass > 0 (keyword mass)");
  if (tiltflag && mode == FIXED)
    error->all(FLERR, "Fix platen: tilt free requires mode velocity or force, not fixed");
  if (tiltflag && inertia <= 0.0)
    error->all(FLERR, "Fix platen: tilt free requires an inertia > 0 (keyword inertia)");
  if (tiltflag && (domain->xperiodic || domain->yperiodic))
    error->all(FLERR, "Fix platen: tilt free requires non-periodic x and y dimensions");

  if (tstr) {
    tvar = input->variable->find(tstr);
    if (tvar < 0) error->all(FLERR, "Fix platen: variable {} does not exist", tstr);
    if (!input->variable->equalstyle(tvar))
      error->all(FLERR, "Fix platen: variable {} must be an equal-style variable", tstr);
  }

  // every atom of the group must be a sphere with a radius and a mass
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && (atom->radius[i] <= 0.0 || atom->rmass[i] <= 0.0)) bad++;
  int allbad;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR, "Fix platen: {} atoms in group {} are not finite-size spheres (radius 0)",
               allbad, group->names[igroup]);

  if (sealbit) {
    // the seal's atoms must not also touch the platen (they sit on its plane)
    int both = 0, allboth;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & sealbit)) both++;
    MPI_Allreduce(&both, &allboth, 1, MPI_INT, MPI_SUM, world);
    if (allboth)
      error->all(FLERR,
                 "Fix platen: {} atoms are both in the contact group {} and in the seal group {}",
                 allboth, group->names[igroup], group->names[sealgroup]);
  }

  if (area == 0.0 && side != 0 && comm->me == 0)
    error->warning(FLERR, "Fix platen {}: no area or radius given, stress output is 0", id);

  // history indices, as in fix wall/gran
  int next_index = model->beyond_contact ? 1 : 0;
  for (int i = 0; i < NSUBMODELS; i++) {
    model->sub_models[i]->history_index = next_index;
    next_index += model->sub_models[i]->size_history;
  }
  set_energy_model();
}

/* ----------------------------------------------------------------------
   the contacts' energies are tallied for the package's law only: normal
   fazekas (F = kn delta^(3/2): the elastic energy 2/5 kn delta^(5/2)) with
   tangential fazekas(/literal) (the spring kt, xi in the history), no
   rolling or twisting (their torques' work is not tallied)
------------------------------------------------------------------------- */

void FixPlaten::set_energy_model()
{
  // by name, not dynamic_cast: membraneplugin.so has no sub-model classes
  // (their type information lives in a LAMMPS built with MEMBRANE)
  auto *nm = model->normal_model;
  auto *tm = model->tangential_model;
  energy_tally = nm->name == "fazekas" &&
      (tm->name == "fazekas" || tm->name == "fazekas/literal") &&
      model->sub_models[ROLLING]->name == "none" && model->sub_models[TWISTING]->name == "none" &&
      !model->beyond_contact;
  if (energy_tally) {
    kn_e = nm->coeffs[0];    // kn gn
    kt_e = tm->coeffs[0];    // kt gt mu
    xi_index = tm->history_index;
  } else {
    kn_e = kt_e = 0.0;
    if (!energy_warned && comm->me == 0)
      error->warning(FLERR,
                     "Fix platen {}: the contacts' energy (vector 22 and 23) is tallied only for "
                     "normal fazekas with tangential fazekas or fazekas/literal and no rolling "
                     "or twisting; it stays 0 with this granular model",
                     id);
    energy_warned = 1;
  }
}

/* energy of the tangential spring in a history that is forgotten */

double FixPlaten::lost_spring_energy(const double *h) const
{
  if (!energy_tally) return 0.0;
  const double *xi = h + xi_index;
  if (xi[0] == 0.0 && xi[1] == 0.0 && xi[2] == 0.0) return 0.0;    // the usual case
  return 0.5 * kt_e * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
}

/* kinetic energy of the platen body: 1/2 M vz^2 + 1/2 I |omega|^2 */

double FixPlaten::platen_ke() const
{
  return 0.5 * force->mvv2e * (mass * vz * vz + inertia * lensq3(omega));
}

/* ---------------------------------------------------------------------- */

double FixPlaten::eval_target()
{
  if (tvar < 0) return target;
  modify->clearstep_compute();
  double value = input->variable->compute_equal(tvar);
  modify->addstep_compute(update->ntimestep + 1);
  return value;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::setup(int vflag)
{
  cand_valid = 0;
  // a prescribed velocity is set by the drive: its kinetic energy is the
  // drive's work (as that of every later change of vz in mode velocity)
  const double ke0 = platen_ke();
  if (mode == FIXED) vz = 0.0;
  if (mode == VELOCITY) vz = eval_target();
  if (mode == FIXED || !tiltflag) omega[0] = omega[1] = omega[2] = 0.0;
  edrive += platen_ke() - ke0;
  dzstep = 0.0;

  // the seal's atoms: z and vz at the start, for the seal's work per step
  if (sealbit) {
    double **x = atom->x;
    double **v = atom->v;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->mask[i] & sealbit) {
        sealstate[i][0] = x[i][2];
        sealstate[i][1] = v[i][2];
        sealstate[i][2] = 0.0;
      }
  }
  if (nlevels_respa == 0) {
    post_force(vflag);
  } else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(nlevels_respa - 1);
    post_force(vflag);
    respa->copy_f_flevel(nlevels_respa - 1);
  }
}

/* ---------------------------------------------------------------------- */

void FixPlaten::initial_integrate_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) initial_integrate(vflag);
}

void FixPlaten::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) post_force(vflag);
}

void FixPlaten::final_integrate_respa(int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) final_integrate();
}

/* ----------------------------------------------------------------------
   half kick of vz (mode force) and omega (tilt free) with the forces and
   torques of the last post_force()
------------------------------------------------------------------------- */

void FixPlaten::kick()
{
  // force * time / mass -> velocity, as in fix nve/sphere (1 in si and lj)
  const double dth = 0.5 * dt * force->ftm2v;
  if (mode == FORCE) vz += dth * (fplaten[2] + fapplied) / mass;
  if (tiltflag) {
    omega[0] += dth * tplaten[0] / inertia;
    omega[1] += dth * tplaten[1] / inertia;
  }
  omega[2] = 0.0;
}

/* ----------------------------------------------------------------------
   drift: zp by vz dt, normal turned about omega by |omega| dt (Rodrigues)
------------------------------------------------------------------------- */

void FixPlaten::drift()
{
  zp += dt * vz;
  const double wlen = len3(omega);
  if (wlen == 0.0) return;
  const double theta = wlen * dt;
  double k[3] = {omega[0] / wlen, omega[1] / wlen, omega[2] / wlen};
  double kxn[3];
  cross3(k, normal, kxn);
  const double kn = dot3(k, normal);
  const double c = cos(theta), s = sin(theta);
  for (int d = 0; d < 3; d++) normal[d] = normal[d] * c + kxn[d] * s + k[d] * kn * (1.0 - c);
  norm3(normal);
}

/* ---------------------------------------------------------------------- */

void FixPlaten::initial_integrate(int /*vflag*/)
{
  dzstep = 0.0;
  if (mode == FIXED) {
    vz = 0.0;
    omega[0] = omega[1] = omega[2] = 0.0;
    return;
  }
  if (!tiltflag) omega[0] = omega[1] = omega[2] = 0.0;
  if (mode == VELOCITY) {
    const double ke0 = platen_ke();
    vz = eval_target();
    edrive += platen_ke() - ke0;
  }
  kick();
  const double z0 = zp;
  drift();
  dzstep = zp - z0;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::final_integrate()
{
  if (mode == FIXED) return;
  kick();
}

/* ----------------------------------------------------------------------
   contact forces between the platen and the spheres of the group
------------------------------------------------------------------------- */

void FixPlaten::post_force(int /*vflag*/)
{
  model->history_update = update->setupflag ? 0 : 1;

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **atomomega = atom->omega;
  double **torque = atom->torque;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int beyond = model->beyond_contact;

  // sums on this rank: force on platen (3), torque about pivot (3), counts
  // (2), energy dissipated in this step
  double sums[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  const int etally = energy_tally && dissip_flag;
  const int update_step = model->history_update;
  const int spinning = (omega[0] != 0.0 || omega[1] != 0.0);

  const double pivot[3] = {x0, y0, zp};
  double vwall[3], rc[3], rel[3], tmp[3];
  model->vj = vwall;
  model->omegaj = omega;

  // the scan over the atoms is the cost of this fix: only the candidates
  // (build_candidates()) when they are valid, else all; raw contiguous
  // arrays, the plane distance first, everything else only near the plane
  // (members copied to locals: the history stores below could alias them)
  const double *xx = (nlocal > 0) ? &x[0][0] : nullptr;
  const double nl[3] = {normal[0], normal[1], normal[2]};
  const int full_clear = update->setupflag;
  if (cand_valid) {
    // the most the plane can have moved at a local atom since the list was made
    double dn[3];
    sub3(normal, cand_normal, dn);
    if (fabs(zp - cand_zp) + len3(dn) * (cand_rmax + neighbor->skin) > 0.5 * neighbor->skin)
      cand_valid = 0;
  }
  // beyond-contact models (e.g. jkr) may touch at d >= r, and "scan all"
  // asks for it: all atoms then
  const int use_cand = !full_clear && !beyond && !scan_all;
  if (use_cand && !cand_valid) build_candidates();
  const int *idx = use_cand ? cand : nullptr;
  const int nscan = idx ? ncand : nlocal;

  const int cyl = (side == 0);
  // a wall of radius -2 R_c for the granular model (R_eff of a sphere inside
  // a cylinder, as fix wall/gran zcylinder), a flat one for the platen
  model->radj = cyl ? -2.0 * zp : 0.0;

  for (int k = 0; k < nscan; k++) {
    const int i = idx ? idx[k] : k;
    const double ri = radius[i];
    double rx, ry, rho = 0.0;
    const double d = wall_distance(&xx[3 * i], pivot, nl, cyl, rx, ry, rho);

    // far from the plane (or through it): no contact, history cleared.  An
    // atom leaves a contact at d = r, so a history can only be non-zero for
    // d < 2r (all atoms are checked at setup); read before write
    if (d <= 0.0 || (!beyond && d >= ri)) {
      if (!(mask[i] & groupbit)) continue;
      if (d <= 0.0) sums[7] += 1.0;
      if (use_history && (full_clear || d < 2.0 * ri)) {
        double *h = history_one[i];
        if (etally) sums[8] += lost_spring_energy(h);    // the opened contact's spring
        for (int m = 0; m < size_history; m++)
          if (h[m] != 0.0) h[m] = 0.0;
      }
      continue;
    }
    if (!(mask[i] & groupbit)) continue;
    sub3(x[i], pivot, rel);

    // from the contact point on the wall to the centre: d n, n the unit
    // normal into the sample (for the cylinder written as fix wall/gran
    // zcylinder writes it, so that both give the same numbers)
    double ncyl[3] = {0.0, 0.0, 0.0};
    if (cyl) {
      if (!(rho > 0.0)) continue;    // on the axis of a cylinder thinner than it: no normal
      const double s = -d / rho;
      model->dx[0] = s * rx;
      model->dx[1] = s * ry;
      model->dx[2] = 0.0;
      ncyl[0] = -rx / rho;
      ncyl[1] = -ry / rho;
    } else
      scale3(d, normal, model->dx);
    const double *nc = cyl ? ncyl : normal;
    model->radi = radius[i];
    if (beyond) model->touch = history_one[i][0];
    if (!model->check_contact()) {
      if (use_history) {
        if (etally) sums[8] += lost_spring_energy(history_one[i]);
        for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
      }
      continue;
    }
    if (beyond) history_one[i][0] = 1;

    // velocity of the platen at the contact point xc = x - d n (the
    // cylinder does not move: omega = 0, vz = 0)
    scaleadd3(-d, nc, rel, rc);
    cross3(omega, rc, vwall);
    vwall[2] += vz;

    model->meff = rmass[i];
    model->vi = v[i];
    model->omegai = atomomega[i];
    if (use_history) model->history = history_one[i];
    const double *xi = etally ? history_one[i] + xi_index : nullptr;
    const double xi2old = (etally && update_step) ? lensq3(xi) : 0.0;
    model->calculate_forces();

    if (etally && update_step) {
      // dissipated in the step: the power of the contact force on both
      // bodies (the sphere and the platen, whose torque is about the pivot)
      // minus the springs' change.  Written with the model's vtr, the power
      // of fs is fs.(vtr + vn n + delta omega_platen x n): the force on the
      // platen acts at the centre x_i, the wall point at x_i - d n, and the
      // sphere's torque lever arm is r_i as its velocity's (WALL contact).
      // The stored energy is computed when it is read (elastic_energy())
      const double *nx = model->nx;
      double wl[3];
      scale3(model->vnnr, nx, wl);
      if (spinning) {
        double wxn[3];
        cross3(omega, nx, wxn);
        scaleadd3(model->delta, wxn, wl, wl);
      }
      sums[8] +=
          MembraneContact::dissipated_energy(model->Fnormal, model->Fntot, model->vnnr, model->fs,
                                             model->vtr, wl, kt_e, lensq3(xi) - xi2old, dt);
    }

    const double *fi = model->forces;
    const double *ti = model->torquesi;
    add3(f[i], fi, f[i]);
    add3(torque[i], ti, torque[i]);

    // reaction on the platen: -F, and the torque about the pivot that
    // conserves angular momentum: -(x_i - P) x F - torque_i
    sums[0] -= fi[0];
    sums[1] -= fi[1];
    sums[2] -= fi[2];
    cross3(rel, fi, tmp);
    sums[3] -= tmp[0] + ti[0];
    sums[4] -= tmp[1] + ti[1];
    sums[5] -= tmp[2] + ti[2];
    sums[6] += 1.0;
  }

  double all[9];
  MPI_Allreduce(sums, all, 9, MPI_DOUBLE, MPI_SUM, world);
  // the drive's work in this step: its force (the applied force in mode
  // force; minus the contacts' z force in mode velocity, which keeps vz) by
  // the trapezoid rule over the drift dz, as the velocity-Verlet kicks use
  // the force before and after it (exact for a constant force)
  const double fz_old = fplaten[2], fa_old = fapplied;
  copy3(all, fplaten);
  copy3(all + 3, tplaten);
  ncontact = all[6];
  if (all[7] > nlost && comm->me == 0)
    error->warning(FLERR, "Fix platen {}: {} atoms have passed through the {}", id, all[7],
                   side ? "platen" : "cylinder");
  nlost = all[7];
  edissip += all[8];

  fapplied = (mode == FORCE) ? eval_target() : 0.0;
  if (!update->setupflag) {
    if (mode == FORCE)
      edrive += 0.5 * (fa_old + fapplied) * dzstep;
    else if (mode == VELOCITY)
      edrive -= 0.5 * (fz_old + fplaten[2]) * dzstep;
  }
}

/* ----------------------------------------------------------------------
   atoms were exchanged, sorted or moved more than skin/2: candidates anew
------------------------------------------------------------------------- */

void FixPlaten::post_neighbor()
{
  cand_valid = 0;
}

/* ----------------------------------------------------------------------
   seal GROUP | none: the group's atoms follow the platen's plane
------------------------------------------------------------------------- */

void FixPlaten::parse_seal(const char *name)
{
  if (strcmp(name, "none") == 0) {
    sealgroup = -1;
    sealbit = 0;
    return;
  }
  sealgroup = group->find(name);
  if (sealgroup < 0) error->all(FLERR, "Fix platen: seal group {} does not exist", name);
  sealbit = group->bitmask[sealgroup];
}

/* ----------------------------------------------------------------------
   the sealed ring: each atom of the seal group is put on the plane at its
   x, y (z = zp - (n_x (x - x0) + n_y (y - y0)) / n_z) with that z's rate of
   change as the atom moves (dn/dt = omega x n, and -(n_x v_x + n_y v_y) / n_z
   for the atom's own motion along a tilted plane); x, y and their
   velocities stay with the atoms' own integrator (fix nve).
   After the other fixes' initial_integrate (position and velocity at the
   force computation) and final_integrate (the velocity at the end of the
   step); the atoms' vertical forces are not applied to anything.
------------------------------------------------------------------------- */

void FixPlaten::post_integrate()
{
  if (sealbit) seal_atoms(1);
}

void FixPlaten::end_of_step()
{
  if (sealbit) seal_atoms(0);
}

void FixPlaten::seal_atoms(int setz)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double mvv2e = force->mvv2e;
  double dn[3];
  cross3(omega, normal, dn);
  const double nz = normal[2];
  double work = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & sealbit)) continue;
    const double rx = x[i][0] - x0, ry = x[i][1] - y0;
    const double h = normal[0] * rx + normal[1] * ry;
    double *s = sealstate[i];
    // the seal's work on the atom's z motion in a step: the change of
    // 1/2 m vz^2 from the end of the last step (or the run's start) to the
    // end of this one minus the work of the atom's z force over its dz by
    // the trapezoid rule (fz of the last step, still in f in
    // post_integrate, and of this step, in end_of_step), as velocity
    // Verlet kicks with them
    if (setz) {
      s[2] = f[i][2];
      x[i][2] = zp - h / nz;
    }
    v[i][2] = vz - (dn[0] * rx + dn[1] * ry) / nz + h * dn[2] / (nz * nz) -
        (normal[0] * v[i][0] + normal[1] * v[i][1]) / nz;
    if (!setz) {
      work += 0.5 * mvv2e * rmass[i] * (v[i][2] * v[i][2] - s[1] * s[1]) -
          0.5 * (s[2] + f[i][2]) * (x[i][2] - s[0]);
      s[0] = x[i][2];
      s[1] = v[i][2];
    }
  }
  eseal_local += work;
}

/* ----------------------------------------------------------------------
   elastic energy in the contacts, 2/5 kn delta^(5/2) + 1/2 kt |xi|^2, as
   of the last force evaluation (positions, plane and histories are those
   of post_force() until the next step's initial_integrate()); on all
   ranks.  Computed when read, so that a run that does not read it does
   not pay for it
------------------------------------------------------------------------- */

double FixPlaten::elastic_energy()
{
  if (!energy_tally) return 0.0;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double pivot[3] = {x0, y0, zp};
  const int cyl = (side == 0);
  const int *idx = (cand_valid && !scan_all) ? cand : nullptr;
  const int n = idx ? ncand : nlocal;
  double e = 0.0;
  for (int k = 0; k < n; k++) {
    const int i = idx ? idx[k] : k;
    if (!(mask[i] & groupbit)) continue;
    double rx, ry, rho = 0.0;
    const double d = wall_distance(x[i], pivot, normal, cyl, rx, ry, rho);
    if (d <= 0.0 || d >= radius[i] || (cyl && !(rho > 0.0))) continue;
    e += MembraneContact::elastic_energy(kn_e, kt_e, radius[i] - d, history_one[i] + xi_index);
  }
  double all = 0.0;
  MPI_Allreduce(&e, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* the seal's work since the fix was defined, on all ranks */

double FixPlaten::seal_work()
{
  double all = 0.0;
  MPI_Allreduce(&eseal_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return eseal_base + all;
}

/* ----------------------------------------------------------------------
   the local atoms with d < 2 r + skin.  Until the next reneighboring no
   atom moves more than skin/2 (neighbor's check) and post_force() makes the
   list anew when the plane moves more than skin/2 at any local atom, so an
   atom left out stays at d > 2 r: out of contact, with a cleared history
------------------------------------------------------------------------- */

void FixPlaten::build_candidates()
{
  const int nlocal = atom->nlocal;
  if (atom->nmax > maxcand) {
    memory->destroy(cand);
    maxcand = atom->nmax;
    memory->create(cand, maxcand, "platen:cand");
  }
  const double *xx = (nlocal > 0) ? &atom->x[0][0] : nullptr;
  const double *radius = atom->radius;
  const double skin = neighbor->skin;
  const double pivot[3] = {x0, y0, zp};
  const int cyl = (side == 0);
  double rmax2 = 0.0;
  ncand = 0;
  for (int i = 0; i < nlocal; i++) {
    double rx, ry, rho;
    const double d = wall_distance(&xx[3 * i], pivot, normal, cyl, rx, ry, rho);
    if (d < 2.0 * radius[i] + skin) cand[ncand++] = i;
    const double rz = xx[3 * i + 2] - zp;
    const double rr = rx * rx + ry * ry + rz * rz;
    if (rr > rmax2) rmax2 = rr;
  }
  cand_zp = zp;
  copy3(normal, cand_normal);
  cand_rmax = sqrt(rmax2);
  cand_valid = 1;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::reset_dt()
{
  dt = update->dt;
  model->dt = dt;
}

/* ----------------------------------------------------------------------
   global output:
    1 z of the pivot, 2 vz, 3-4 tilt angles about x and y (radians),
    5-7 contact force on the platen, 8 its compressive normal component
    -F.n, 9 stress = (8)/area, 10 number of contacts, 11-13 angular
    velocity (13 is always 0), 14-16 contact torque about the pivot (16 is
    taken by the constraint), 17-19 the platen's axis (unit normal pointing
    up, +z when untilted), 20 kinetic energy of the platen body, 21 work of
    the drive, 22 elastic energy in the contacts now, 23 energy dissipated
    in the contacts, 24 work of the seal (21, 23, 24 since the fix was
    defined)
------------------------------------------------------------------------- */

double FixPlaten::compute_vector(int n)
{
  const double ux = side * normal[0], uy = side * normal[1], uz = side * normal[2];
  switch (n) {
    case 0:
      return zp;
    case 1:
      return vz;
    case 2:
      return atan2(-uy, uz);
    case 3:
      return atan2(ux, uz);
    case 4:
    case 5:
    case 6:
      return fplaten[n - 4];
    case 7:
      return -dot3(fplaten, normal);
    case 8:
      return (area > 0.0) ? -dot3(fplaten, normal) / area : 0.0;
    case 9:
      return ncontact;
    case 10:
    case 11:
    case 12:
      return omega[n - 10];
    case 13:
    case 14:
    case 15:
      return tplaten[n - 13];
    case 16:
      return ux;
    case 17:
      return uy;
    case 18:
      return uz;
    case 19:
      return platen_ke();
    case 20:
      return edrive;
    case 21:
      return elastic_energy();
    case 22:
      return edissip;
    case 23:
      return seal_work();
    default:
      return 0.0;
  }
}

/* ----------------------------------------------------------------------
   scalar: the elastic energy in the platen's contacts (vector 22)
------------------------------------------------------------------------- */

double FixPlaten::compute_scalar()
{
  return elastic_energy();
}

/* ----------------------------------------------------------------------
   global state in the restart file: position, velocity, normal, angular
   velocity; mode and tilt are written for a consistency warning only;
   then the format version and the cumulative energies 21, 23, 24
------------------------------------------------------------------------- */

void FixPlaten::write_restart(FILE *fp)
{
  double list[NRESTART + 1];
  int n = 0;
  list[n++] = NRESTART;
  list[n++] = zp;
  list[n++] = vz;
  list[n++] = normal[0];
  list[n++] = normal[1];
  list[n++] = normal[2];
  list[n++] = omega[0];
  list[n++] = omega[1];
  list[n++] = omega[2];
  list[n++] = mode;
  list[n++] = tiltflag;
  list[n++] = x0;
  list[n++] = y0;
  list[n++] = RESTART_VERSION;
  list[n++] = edrive;
  list[n++] = edissip;
  list[n++] = seal_work();    // on all ranks: a reduction
  if (comm->me == 0) {
    int size = n * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), n, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixPlaten::restart(char *buf)
{
  auto *list = (double *) buf;
  const int nvalues = (int) list[0];
  if (nvalues == NRESTART_V1)
    error->all(FLERR,
               "Fix platen {}: restart data of format version 1; this build reads only version {}",
               id, RESTART_VERSION);
  if (nvalues != NRESTART || list[13] != RESTART_VERSION)
    error->all(FLERR,
               "Fix platen {}: restart data of an unknown format ({} values); this build reads "
               "only version {}",
               id, nvalues, RESTART_VERSION);
  edrive = list[14];
  edissip = list[15];
  eseal_base = list[16];
  eseal_local = 0.0;
  zp = list[1];
  vz = list[2];
  normal[0] = list[3];
  normal[1] = list[4];
  normal[2] = list[5];
  omega[0] = list[6];
  omega[1] = list[7];
  omega[2] = list[8];
  const int oldmode = (int) list[9];
  const int oldtilt = (int) list[10];
  if (comm->me == 0 && (oldmode != mode || oldtilt != tiltflag))
    error->warning(FLERR,
                   "Fix platen {}: restart file has mode {} tilt {}, using the command's mode {} "
                   "tilt {}",
                   id, modename[oldmode], oldtilt ? "free" : "frozen", modename[mode],
                   tiltflag ? "free" : "frozen");
  if (side != 0 && normal[2] * side <= 0.0)
    error->all(FLERR, "Fix platen: restart data is for the other side");
}

/* ---------------------------------------------------------------------- */

double FixPlaten::memory_usage()
{
  double bytes = 0.0;
  if (use_history) bytes += (double) atom->nmax * size_history * sizeof(double);
  bytes += (double) atom->nmax * 3 * sizeof(double);
  bytes += (double) maxcand * sizeof(int);
  return bytes;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::grow_arrays(int nmax)
{
  if (use_history) memory->grow(history_one, nmax, size_history, "platen:history_one");
  memory->grow(sealstate, nmax, 3, "platen:sealstate");
}

/* ---------------------------------------------------------------------- */

void FixPlaten::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int m = 0; m < size_history; m++) history_one[j][m] = history_one[i][m];
  for (int m = 0; m < 3; m++) sealstate[j][m] = sealstate[i][m];
}

/* ---------------------------------------------------------------------- */

void FixPlaten::set_arrays(int i)
{
  for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
  for (int m = 0; m < 3; m++) sealstate[i][m] = 0.0;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < size_history; m++) buf[m] = history_one[i][m];
  for (int m = 0; m < 3; m++) buf[size_history + m] = sealstate[i][m];
  return size_history + 3;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < size_history; m++) history_one[nlocal][m] = buf[m];
  for (int m = 0; m < 3; m++) sealstate[nlocal][m] = buf[size_history + m];
  return size_history + 3;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::pack_restart(int i, double *buf)
{
  if (!use_history) return 0;
  // buf[0] is the record length, as all fixes with per-atom restart data do
  buf[0] = size_history + 1;
  for (int m = 0; m < size_history; m++) buf[m + 1] = history_one[i][m];
  return size_history + 1;
}

/* ---------------------------------------------------------------------- */

void FixPlaten::unpack_restart(int nlocal, int nth)
{
  if (!use_history) return;
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  // a record of another contact law (different history layout): start empty
  const int n = static_cast<int>(extra[nlocal][m++]) - 1;
  for (int k = 0; k < size_history; k++)
    history_one[nlocal][k] = (n == size_history) ? extra[nlocal][m++] : 0.0;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::maxsize_restart()
{
  return use_history ? size_history + 1 : 0;
}

/* ---------------------------------------------------------------------- */

int FixPlaten::size_restart(int /*nlocal*/)
{
  return use_history ? size_history + 1 : 0;
}
