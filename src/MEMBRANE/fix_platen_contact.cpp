/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   The contacts of a rigid wall with finite-size spheres through LAMMPS's
   GranularModel (contact_type WALL): the sphere of radius r at signed
   distance d from the wall has overlap r - d, R_eff = r (the cylinder:
   R_eff of a sphere inside a cylinder of radius R_c, as fix wall/gran
   zcylinder), m_eff = m_i; the wall point's velocity is that of the wall at
   the contact point, the wall's angular velocity its own.
------------------------------------------------------------------------- */

#include "fix_platen_contact.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_membrane_contacts.h"
#include "gran_sub_mod.h"
#include "gran_sub_mod_normal.h"
#include "gran_sub_mod_tangential.h"
#include "granular_model.h"
#include "group.h"
#include "math_extra.h"
#include "membrane_contact.h"
#include "memory.h"
#include "neighbor.h"
#include "respa.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace Granular_NS;
using namespace MathExtra;

/* signed distance of the centre xi from the wall, > 0 on the sample's side:
   (xi - p).n for a plane through the pivot p, p[2] - rho for the cylinder of
   radius p[2] about (p[0], p[1]) (rx, ry: xi - p in x and y; rho only for
   the cylinder).  The one formula of the contact loop, the candidates'
   scan and the elastic energy */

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

/* ---------------------------------------------------------------------- */

FixPlatenContact::FixPlatenContact(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), model(nullptr), history_one(nullptr), nextra_exchange(0), cand(nullptr),
    ncand(0), maxcand(0), cand_valid(0), callbacks(0)
{
  if (narg < 5) utils::missing_cmd_args(FLERR, std::string("fix ") + style, error);

  if (!atom->radius_flag || !atom->omega_flag || !atom->rmass_flag)
    error->all(FLERR, "Fix {} requires atoms with radius, rmass and omega (e.g. atom_style sphere)",
               style);
  if (domain->dimension != 3) error->all(FLERR, "Fix {} requires a 3d simulation", style);
  if (domain->zperiodic)
    error->all(FLERR, "Fix {} cannot be used with a periodic z dimension", style);

  create_attribute = 1;
  // the fix integrates no atoms (a moving wall its own rigid body):
  // time_integrate stays 0
  global_freq = 1;
  // the scalar: the elastic energy of the contacts, added to the potential
  // energy with fix_modify energy yes
  scalar_flag = 1;
  extscalar = 1;
  energy_global_flag = 1;

  model = new GranularModel(lmp);
  model->contact_type = WALL;

  cyl = 0;
  dt = update->dt;
  nlevels_respa = 0;
  x0 = y0 = zp = vz = 0.0;
  normal[0] = normal[1] = normal[2] = 0.0;
  omega[0] = omega[1] = omega[2] = 0.0;
  fplaten[0] = fplaten[1] = fplaten[2] = 0.0;
  tplaten[0] = tplaten[1] = tplaten[2] = 0.0;
  ncontact = nlost = 0.0;
  overlap_local = overlap_all = 0.0;
  overlap_reduced = 1;
  use_history = size_history = 0;
  scan_all = 0;
  edissip = 0.0;
  energy_tally = energy_warned = xi_index = 0;
  dissip_flag = 0;
  kn_e = kt_e = 0.0;
}

/* ---------------------------------------------------------------------- */

FixPlatenContact::~FixPlatenContact()
{
  if (copymode) return;
  if (callbacks) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  delete model;
  memory->destroy(history_one);
  memory->destroy(cand);
}

/* ----------------------------------------------------------------------
   the keywords both walls take: granular (the contact law), center,
   dissipation, scan.  Returns the index after the keyword's arguments,
   iarg if arg[iarg] is none of them
------------------------------------------------------------------------- */

int FixPlatenContact::parse_keyword(int narg, char **arg, int iarg, int &have_model)
{
  const std::string fix = std::string("fix ") + style;
  if (strcmp(arg[iarg], "granular") == 0) {
    if (have_model) error->all(FLERR, "Fix {}: granular keyword given twice", style);
    have_model = 1;
    return parse_model(model, narg, arg, iarg + 1);
  }
  if (strcmp(arg[iarg], "center") == 0) {
    if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, fix + " center", error);
    x0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    y0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
    return iarg + 3;
  }
  if (strcmp(arg[iarg], "dissipation") == 0) {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, fix + " dissipation", error);
    dissip_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    return iarg + 2;
  }
  if (strcmp(arg[iarg], "scan") == 0) {
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, fix + " scan", error);
    if (strcmp(arg[iarg + 1], "near") == 0)
      scan_all = 0;
    else if (strcmp(arg[iarg + 1], "all") == 0)
      scan_all = 1;
    else
      error->all(FLERR, "Fix {}: scan must be near or all, not {}", style, arg[iarg + 1]);
    return iarg + 2;
  }
  return iarg;
}

/* ----------------------------------------------------------------------
   granular sub-models from arg[iarg] (the normal model) on, as in fix
   wall/gran's granular form, up to the first word that is not a sub-model
   keyword; default damping viscoelastic as in fix wall/gran
------------------------------------------------------------------------- */

int FixPlatenContact::parse_model(GranularModel *gm, int narg, char **arg, int iarg)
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
      error->all(FLERR, "Fix {} does not support a heat sub-model", style);
    } else if (strcmp(arg[iarg], "limit_damping") == 0) {
      gm->limit_damping = 1;
      iarg++;
    } else
      break;    // a keyword of the fix
  }
  if (!gm->damping_model) gm->construct_sub_model("viscoelastic", DAMPING);
  gm->init();
  return iarg;
}

/* ----------------------------------------------------------------------
   after the keywords: the history's layout, its per-atom arrays (with
   nextra further per-atom values of the derived style in the exchange) and
   the atom callbacks
------------------------------------------------------------------------- */

void FixPlatenContact::start_history(int nextra)
{
  nextra_exchange = nextra;
  allocate_history();
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  callbacks = 1;
}

void FixPlatenContact::allocate_history()
{
  memory->destroy(history_one);
  size_history = model->size_history;
  if (model->beyond_contact) size_history += 1;    // touch flag
  use_history = restart_peratom = (size_history > 0) ? 1 : 0;
  maxexchange = size_history + nextra_exchange;
  FixPlatenContact::grow_arrays(atom->nmax);
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
}

/* ----------------------------------------------------------------------
   fix_modify ID dissipation yes|no, fix_modify ID granular ...: a new
   contact law, e.g. friction on after the preparation; the per-atom
   history is kept if it has the same layout, else cleared
------------------------------------------------------------------------- */

int FixPlatenContact::modify_param(int narg, char **arg)
{
  const std::string cmd = std::string("fix_modify ") + style;
  if (strcmp(arg[0], "dissipation") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, cmd + " dissipation", error);
    dissip_flag = utils::logical(FLERR, arg[1], false, lmp);
    return 2;
  }
  if (strcmp(arg[0], "granular") == 0) {
    if (narg < 2) utils::missing_cmd_args(FLERR, cmd + " granular", error);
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
    if (!same) allocate_history();
    use_counts();
    return n;
  }
  return 0;
}

/* ----------------------------------------------------------------------
   tangential fazekas/body needs the bodies' contact counts: created here
   (after the constructor, or by fix_modify), not in the constructor (no
   fix may be added while one is being added) nor in init() (Modify::init
   would not list a fix added while it initialises the others)
------------------------------------------------------------------------- */

void FixPlatenContact::post_constructor()
{
  use_counts();
}

void FixPlatenContact::use_counts()
{
  if (model->tangential_model->name == "fazekas/body") FixMembraneContacts::use(lmp);
}

/* ---------------------------------------------------------------------- */

void FixPlatenContact::init()
{
  dt = update->dt;
  model->dt = dt;

  // with rRESPA the wall lives on the outermost level, with the full step
  nlevels_respa = 0;
  if (utils::strmatch(update->integrate_style, "^respa"))
    nlevels_respa = (dynamic_cast<Respa *>(update->integrate))->nlevels;

  // every atom of the group must be a sphere with a radius and a mass
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && (atom->radius[i] <= 0.0 || atom->rmass[i] <= 0.0)) bad++;
  int allbad;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR, "Fix {}: {} atoms in group {} are not finite-size spheres (radius 0)", style,
               allbad, group->names[igroup]);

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

void FixPlatenContact::set_energy_model()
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
                     "Fix {} {}: the contacts' energy (elastic and dissipated) is tallied only "
                     "for normal fazekas with tangential fazekas or fazekas/literal and no "
                     "rolling or twisting; it stays 0 with this granular model",
                     style, id);
    energy_warned = 1;
  }
}

/* energy of the tangential spring in a history that is forgotten */

double FixPlatenContact::lost_spring_energy(const double *h) const
{
  if (!energy_tally) return 0.0;
  const double *xi = h + xi_index;
  if (xi[0] == 0.0 && xi[1] == 0.0 && xi[2] == 0.0) return 0.0;    // the usual case
  return 0.5 * kt_e * (xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
}

/* ----------------------------------------------------------------------
   contact forces between the wall and the spheres of the group, added to
   the atoms; fplaten, tplaten, ncontact, nlost and edissip anew (one
   MPI_Allreduce)
------------------------------------------------------------------------- */

void FixPlatenContact::contact_forces()
{
  model->history_update = update->setupflag ? 0 : 1;

  // sums on this rank: force on the wall (3), torque about the pivot (3),
  // counts (2), energy dissipated in this step
  double sums[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  overlap_local = (energy_tally && dissip_flag) ? contact_loop<true>(sums)
                                                : contact_loop<false>(sums);
  overlap_reduced = 0;

  double all[9];
  MPI_Allreduce(sums, all, 9, MPI_DOUBLE, MPI_SUM, world);
  copy3(all, fplaten);
  copy3(all + 3, tplaten);
  ncontact = all[6];
  if (all[7] > nlost && comm->me == 0)
    error->warning(FLERR, "Fix {} {}: {} atoms have passed through the {}", style, id, all[7],
                   cyl ? "cylinder" : "platen");
  nlost = all[7];
  edissip += all[8];
}

/* ----------------------------------------------------------------------
   the loop over the atoms near the wall; ETALLY: the dissipated energy is
   tallied (sums[8]); returns the largest r - d of the group's atoms that
   touch the wall or have passed through it
------------------------------------------------------------------------- */

template <bool ETALLY> double FixPlatenContact::contact_loop(double *sums)
{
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
  const int update_step = model->history_update;
  const int spinning = (omega[0] != 0.0 || omega[1] != 0.0);

  const double pivot[3] = {x0, y0, zp};
  double vwall[3], rc[3], rel[3], tmp[3];
  model->vj = vwall;
  model->omegaj = omega;

  // the scan over the atoms is the cost of this fix: only the candidates
  // (build_candidates()) when they are valid, else all; raw contiguous
  // arrays, the wall distance first, everything else only near the wall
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

  // a wall of radius -2 R_c for the granular model (R_eff of a sphere inside
  // a cylinder, as fix wall/gran zcylinder), a flat one for the platen
  model->radj = cyl ? -2.0 * zp : 0.0;

  double worst = 0.0;

  for (int k = 0; k < nscan; k++) {
    const int i = idx ? idx[k] : k;
    const double ri = radius[i];
    double rx, ry, rho = 0.0;
    const double d = wall_distance(&xx[3 * i], pivot, nl, cyl, rx, ry, rho);

    // far from the wall (or through it): no contact, history cleared.  An
    // atom leaves a contact at d = r, so a history can only be non-zero for
    // d < 2r (all atoms are checked at setup); read before write
    if (d <= 0.0 || (!beyond && d >= ri)) {
      if (!(mask[i] & groupbit)) continue;
      if (d <= 0.0) {
        sums[7] += 1.0;
        worst = std::max(worst, ri - d);
      }
      if (use_history && (full_clear || d < 2.0 * ri)) {
        double *h = history_one[i];
        if (ETALLY) sums[8] += lost_spring_energy(h);    // the opened contact's spring
        for (int m = 0; m < size_history; m++)
          if (h[m] != 0.0) h[m] = 0.0;
      }
      continue;
    }
    if (!(mask[i] & groupbit)) continue;
    if (d < ri) worst = std::max(worst, ri - d);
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
        if (ETALLY) sums[8] += lost_spring_energy(history_one[i]);
        for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
      }
      continue;
    }
    if (beyond) history_one[i][0] = 1;

    // velocity of the wall at the contact point xc = x - d n (the cylinder
    // does not move: omega = 0, vz = 0)
    scaleadd3(-d, nc, rel, rc);
    cross3(omega, rc, vwall);
    vwall[2] += vz;

    model->i = i;
    model->meff = rmass[i];
    model->vi = v[i];
    model->omegai = atomomega[i];
    if (use_history) model->history = history_one[i];
    const double *xi = ETALLY ? history_one[i] + xi_index : nullptr;
    const double xi2old = (ETALLY && update_step) ? lensq3(xi) : 0.0;
    model->calculate_forces();

    if (ETALLY && update_step) {
      // dissipated in the step: the power of the contact force on both
      // bodies (the sphere and the wall, whose torque is about the pivot)
      // minus the springs' change.  Written with the model's vtr, the power
      // of fs is fs.(vtr + vn n + delta omega_wall x n): the force on the
      // wall acts at the centre x_i, the wall point at x_i - d n, and the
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

    // reaction on the wall: -F, and the torque about the pivot that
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
  return worst;
}

/* ----------------------------------------------------------------------
   the largest overlap with the wall in the last force evaluation over all
   ranks (0 without contacts); called on every rank, as global output is
------------------------------------------------------------------------- */

double FixPlatenContact::largest_overlap()
{
  if (!overlap_reduced) {
    MPI_Allreduce(&overlap_local, &overlap_all, 1, MPI_DOUBLE, MPI_MAX, world);
    overlap_reduced = 1;
  }
  return overlap_all;
}

/* ----------------------------------------------------------------------
   the forces at the setup of a run, on the outermost rRESPA level if any
------------------------------------------------------------------------- */

void FixPlatenContact::setup_forces(int vflag)
{
  cand_valid = 0;
  if (nlevels_respa == 0) {
    post_force(vflag);
  } else {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(nlevels_respa - 1);
    post_force(vflag);
    respa->copy_f_flevel(nlevels_respa - 1);
  }
}

void FixPlatenContact::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == nlevels_respa - 1) post_force(vflag);
}

/* ----------------------------------------------------------------------
   atoms were exchanged, sorted or moved more than skin/2: candidates anew
------------------------------------------------------------------------- */

void FixPlatenContact::post_neighbor()
{
  cand_valid = 0;
}

/* ----------------------------------------------------------------------
   elastic energy in the contacts, 2/5 kn delta^(5/2) + 1/2 kt |xi|^2, as
   of the last force evaluation (positions, wall and histories are those of
   post_force() until the next step's initial_integrate()); on all ranks.
   Computed when read, so that a run that does not read it does not pay
------------------------------------------------------------------------- */

double FixPlatenContact::elastic_energy()
{
  if (!energy_tally) return 0.0;
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double pivot[3] = {x0, y0, zp};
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

/* scalar: the elastic energy in the contacts */

double FixPlatenContact::compute_scalar()
{
  return elastic_energy();
}

/* ----------------------------------------------------------------------
   the local atoms with d < 2 r + skin.  Until the next reneighboring no
   atom moves more than skin/2 (neighbor's check) and the contact loop makes
   the list anew when the plane moves more than skin/2 at any local atom, so
   an atom left out stays at d > 2 r: out of contact, with a cleared history
------------------------------------------------------------------------- */

void FixPlatenContact::build_candidates()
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

void FixPlatenContact::reset_dt()
{
  dt = update->dt;
  model->dt = dt;
}

/* ----------------------------------------------------------------------
   per-atom arrays: the contact history (exchanged and in the restart file)
------------------------------------------------------------------------- */

double FixPlatenContact::memory_usage()
{
  double bytes = 0.0;
  if (use_history) bytes += (double) atom->nmax * size_history * sizeof(double);
  bytes += (double) maxcand * sizeof(int);
  return bytes;
}

void FixPlatenContact::grow_arrays(int nmax)
{
  if (use_history) memory->grow(history_one, nmax, size_history, "platen:history_one");
}

void FixPlatenContact::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int m = 0; m < size_history; m++) history_one[j][m] = history_one[i][m];
}

void FixPlatenContact::set_arrays(int i)
{
  for (int m = 0; m < size_history; m++) history_one[i][m] = 0.0;
}

int FixPlatenContact::pack_exchange(int i, double *buf)
{
  for (int m = 0; m < size_history; m++) buf[m] = history_one[i][m];
  return size_history;
}

int FixPlatenContact::unpack_exchange(int nlocal, double *buf)
{
  for (int m = 0; m < size_history; m++) history_one[nlocal][m] = buf[m];
  return size_history;
}

int FixPlatenContact::pack_restart(int i, double *buf)
{
  if (!use_history) return 0;
  // buf[0] is the record length, as all fixes with per-atom restart data do
  buf[0] = size_history + 1;
  for (int m = 0; m < size_history; m++) buf[m + 1] = history_one[i][m];
  return size_history + 1;
}

void FixPlatenContact::unpack_restart(int nlocal, int nth)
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

int FixPlatenContact::maxsize_restart()
{
  return use_history ? size_history + 1 : 0;
}

int FixPlatenContact::size_restart(int /*nlocal*/)
{
  return use_history ? size_history + 1 : 0;
}
