/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   fix platen: rigid infinite flat platen in contact with finite-size
   spheres (the contacts: FixPlatenContact).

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
#include "input.h"
#include "math_const.h"
#include "math_extra.h"
#include "modify.h"
#include "platen_seal.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace MathExtra;

static constexpr int NVALUES = 25;    // length of the global output vector
// doubles in the global restart record after its length: the state (12),
// the format version, the cumulative energies 21, 23, 24.  Version 1 (12
// doubles: the state alone) is refused.
static constexpr int NRESTART_V1 = 12;
static constexpr int NRESTART = 16;
static constexpr int RESTART_VERSION = 2;
static const char *const modename[] = {"fixed", "velocity", "force"};

/* ---------------------------------------------------------------------- */

FixPlaten::FixPlaten(LAMMPS *lmp, int narg, char **arg) :
    FixPlatenContact(lmp, narg, arg), tstr(nullptr), seal(nullptr)
{
  if (strcmp(arg[3], "lo") == 0)
    side = 1;
  else if (strcmp(arg[3], "hi") == 0)
    side = -1;
  else if (strcmp(arg[3], "zcylinder") == 0)
    error->all(FLERR, "Fix platen: the hard cylinder is fix platen/zcylinder, not side zcylinder");
  else
    error->all(FLERR, "Fix platen: side must be lo or hi, not {}", arg[3]);
  zp = utils::numeric(FLERR, arg[4], false, lmp);

  restart_global = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;

  seal = new PlatenSeal(lmp);
  mode = FIXED;
  tiltflag = 0;
  target = 0.0;
  tvar = -1;
  mass = 0.0;
  inertia = 0.0;
  area = 0.0;
  double radius = 0.0;
  int have_model = 0;
  int tilt_free_given = 0;

  int iarg = 5;
  while (iarg < narg) {
    const int next = parse_keyword(narg, arg, iarg, have_model);
    if (next != iarg) {
      iarg = next;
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
      seal->set_group(arg[iarg + 1]);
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
  if (area == 0.0 && radius > 0.0) area = MathConst::MY_PI * radius * radius;

  edrive = dzstep = fapplied = 0.0;

  // initial state: untilted, at rest (velocity mode sets vz in setup)
  normal[2] = (double) side;

  // the history and the seal's state per atom
  start_history(PlatenSeal::NSTATE);
  seal->grow(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++) seal->clear(i);
}

/* ---------------------------------------------------------------------- */

FixPlaten::~FixPlaten()
{
  if (copymode) return;
  delete[] tstr;
  delete seal;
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
   fix_modify ID mode ... tilt ... seal ...: change the mode between runs;
   position, velocity, tilt, angular velocity and contact history are kept.
   The contact law and the dissipation tally: FixPlatenContact.
------------------------------------------------------------------------- */

int FixPlaten::modify_param(int narg, char **arg)
{
  const int n = FixPlatenContact::modify_param(narg, arg);
  if (n) return n;
  if (strcmp(arg[0], "seal") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify platen seal", error);
    seal->set_group(arg[1]);
    return 2;
  }
  // a new mode may need a mass, inertia or variable: checked in init()
  return parse_mode(narg, arg);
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

  FixPlatenContact::init();
  seal->check(groupbit, igroup);

  if (area == 0.0 && comm->me == 0)
    error->warning(FLERR, "Fix platen {}: no area or radius given, stress output is 0", id);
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
  // a prescribed velocity is set by the drive: its kinetic energy is the
  // drive's work (as that of every later change of vz in mode velocity)
  const double ke0 = platen_ke();
  if (mode == FIXED) vz = 0.0;
  if (mode == VELOCITY) vz = eval_target();
  if (mode == FIXED || !tiltflag) omega[0] = omega[1] = omega[2] = 0.0;
  edrive += platen_ke() - ke0;
  dzstep = 0.0;

  seal->start();
  setup_forces(vflag);
}

/* ---------------------------------------------------------------------- */

void FixPlaten::initial_integrate_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) initial_integrate(vflag);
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
   the contact forces, then the drive's work in this step: its force (the
   applied force in mode force; minus the contacts' z force in mode
   velocity, which keeps vz) by the trapezoid rule over the drift dz, as the
   velocity-Verlet kicks use the force before and after it (exact for a
   constant force)
------------------------------------------------------------------------- */

void FixPlaten::post_force(int /*vflag*/)
{
  const double fz_old = fplaten[2], fa_old = fapplied;
  contact_forces();
  fapplied = (mode == FORCE) ? eval_target() : 0.0;
  if (!update->setupflag) {
    if (mode == FORCE)
      edrive += 0.5 * (fa_old + fapplied) * dzstep;
    else if (mode == VELOCITY)
      edrive -= 0.5 * (fz_old + fplaten[2]) * dzstep;
  }
}

/* ----------------------------------------------------------------------
   the sealed ring follows the plane after the other fixes'
   initial_integrate and final_integrate
------------------------------------------------------------------------- */

void FixPlaten::post_integrate()
{
  const double pivot[3] = {x0, y0, zp};
  seal->apply(1, pivot, normal, omega, vz);
}

void FixPlaten::end_of_step()
{
  const double pivot[3] = {x0, y0, zp};
  seal->apply(0, pivot, normal, omega, vz);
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
    defined), 25 the largest overlap of a sphere with the platen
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
      return seal->work();
    case 24:
      return largest_overlap();
    default:
      return 0.0;
  }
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
  list[n++] = seal->work();    // on all ranks: a reduction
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
  seal->set_work(list[16]);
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
  if (normal[2] * side <= 0.0) error->all(FLERR, "Fix platen: restart data is for the other side");
}

/* ----------------------------------------------------------------------
   per-atom arrays: the contact history (FixPlatenContact), then the seal's
------------------------------------------------------------------------- */

double FixPlaten::memory_usage()
{
  return FixPlatenContact::memory_usage() + seal->memory_usage();
}

void FixPlaten::grow_arrays(int nmax)
{
  FixPlatenContact::grow_arrays(nmax);
  seal->grow(nmax);
}

void FixPlaten::copy_arrays(int i, int j, int delflag)
{
  FixPlatenContact::copy_arrays(i, j, delflag);
  seal->copy(i, j);
}

void FixPlaten::set_arrays(int i)
{
  FixPlatenContact::set_arrays(i);
  seal->clear(i);
}

int FixPlaten::pack_exchange(int i, double *buf)
{
  const int n = FixPlatenContact::pack_exchange(i, buf);
  seal->pack(i, buf + n);
  return n + PlatenSeal::NSTATE;
}

int FixPlaten::unpack_exchange(int nlocal, double *buf)
{
  const int n = FixPlatenContact::unpack_exchange(nlocal, buf);
  seal->unpack(nlocal, buf + n);
  return n + PlatenSeal::NSTATE;
}
