/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair gran/fazekas/history: the MEMBRANE contact law (membrane_contact.h)
   in a hand-written loop on LAMMPS's granular history machinery
   (FixNeighHistory, inherited from pair gran/hooke/history), with
   per-type-pair coefficients.
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "membrane_compile.h"    // first: applies to all code below

#include "pair_gran_fazekas_history.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_dummy.h"
#include "fix_membrane_contacts.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using MembraneContact::Coeffs;

static const char cite_membrane[] =
    "MEMBRANE package contact law (Fazekas, Toeroek, Kertesz, Wolf):\n\n"
    "@InProceedings{Fazekas05,\n"
    " author = {S. Fazekas and J. T\\\"or\\\"ok and J. Kert\\'esz and D. E. Wolf},\n"
    " title = {Computer simulation of three dimensional shearing of granular materials:\n"
    "          formation of shear bands}\n}\n\n";

/* ---------------------------------------------------------------------- */

PairGranFazekasHistory::PairGranFazekasHistory(LAMMPS *lmp) :
    PairGranHookeHistory(lmp), params(nullptr), tdamp(MembraneContact::BODY), contacts(nullptr),
    dt_last(0.0), dt_renew(0), tshare(1.0), dissipation_flag(0), dissipated(0.0),
    dissipated_total(0.0)
{
  size_history = MembraneContact::NHISTORY;
  single_extra = 6;
  // write_data writes the coefficients (pair ii: per type; pair ij: all
  // pairs, which this law needs when there are cross types: no mixing rule)
  writedata = 1;
  // compute pair gran/fazekas/history: the energy dissipated so far
  nextra = 1;
  pvector = new double[nextra];
  pvector[0] = 0.0;
}

/* ----------------------------------------------------------------------
   The ID of the FixNeighHistory that holds the contact history carries the
   pair's instance number (NEIGH_HISTORY_HH<instance_me>), counted over the
   whole process (Pair::instance_me, LAMMPS 4Feb2025).  After 'clear', or in
   a second LAMMPS instance of a library process, the reader's number
   differs from the writer's, and read_restart then drops the history
   without a warning (the log only says "Unused restart file peratom fix
   info").  The restart file therefore carries the writer's number, and
   read_restart_settings() gives it to this pair (before its history fix is
   created from the dummy at the first init).  instance_me keeps LAMMPS's
   own unique numbering otherwise: Neighbor::init() tells a new pair from the
   one it replaced by its address *and* its instance number, and a pair that
   took the place of its predecessor in memory with the same number kept no
   neighbor list (null list: segfault in FixNeighHistory::post_neighbor).
------------------------------------------------------------------------- */

void PairGranFazekasHistory::use_history_id(int k)
{
  if (k == instance_me || fix_history) return;
  const std::string dummy = "NEIGH_HISTORY_HH_DUMMY" + std::to_string(k);
  if (modify->get_fix_by_id(dummy) ||
      modify->get_fix_by_id("NEIGH_HISTORY_HH" + std::to_string(k))) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Pair style gran/fazekas/history: the restart file's contact history "
                     "belongs to fix NEIGH_HISTORY_HH{}, an ID in use: the history is not read",
                     k);
    return;
  }
  modify->delete_fix("NEIGH_HISTORY_HH_DUMMY" + std::to_string(instance_me));
  instance_me = k;
  fix_dummy = dynamic_cast<FixDummy *>(modify->add_fix(dummy + " all DUMMY"));
  // the pairs created after this one must not get its number (a restart
  // written after 'clear's carries a number this process has not counted to)
  if (instance_total <= k) instance_total = k + 1;
}

PairGranFazekasHistory::~PairGranFazekasHistory()
{
  memory->destroy(params);
  delete[] pvector;
}

/* ---------------------------------------------------------------------- */

void PairGranFazekasHistory::update_rigid_masses()
{
  if (!fix_rigid || neighbor->ago != 0) return;
  int tmp;
  int *body = (int *) fix_rigid->extract("body", tmp);
  auto *mass_body = (double *) fix_rigid->extract("masstotal", tmp);
  if (atom->nmax > nmax) {
    memory->destroy(mass_rigid);
    nmax = atom->nmax;
    memory->create(mass_rigid, nmax, "pair:mass_rigid");
  }
  for (int i = 0; i < atom->nlocal; i++) mass_rigid[i] = body[i] >= 0 ? mass_body[body[i]] : 0.0;
  comm->forward_comm(this);
}

/* ---------------------------------------------------------------------- */

void PairGranFazekasHistory::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  update_rigid_masses();
  note_dt();
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  dissipated += compute_loop_energy(
      0, list->inum, atom->f, atom->torque,
      [&](int i, int j, const double *fij, const double *del, double evdwl) {
        if (evflag)
          ev_tally_xyz(i, j, nlocal, newton_pair, evdwl, 0.0, fij[0], fij[1], fij[2], del[0],
                       del[1], del[2]);
      },
      [acc = contacts_acc()](int k) {
        ++acc[k];
      });
  sum_dissipated();
}

// whether dt changed since the last force computation (fix dt/reset)
void PairGranFazekasHistory::note_dt()
{
  dt_renew = dt != dt_last;
  dt_last = dt;
}

const double *PairGranFazekasHistory::contacts_w() const
{
  return contacts->w;
}

int *PairGranFazekasHistory::contacts_acc() const
{
  return contacts ? contacts->acc : nullptr;
}

/* ----------------------------------------------------------------------
   the energy dissipated so far over all ranks, for compute pair (which sums
   pvector over the ranks: rank 0 holds it) and the restart file (written
   by rank 0); one reduction per step, only while it is tallied
------------------------------------------------------------------------- */

void PairGranFazekasHistory::sum_dissipated()
{
  if (dissipation_flag)
    MPI_Allreduce(&dissipated, &dissipated_total, 1, MPI_DOUBLE, MPI_SUM, world);
  pvector[0] = comm->me == 0 ? dissipated_total : 0.0;
}

/* ----------------------------------------------------------------------
   pair_style gran/fazekas/history [tdamp body|stable|literal] [tshare N] [dissipation yes|no]
------------------------------------------------------------------------- */

void PairGranFazekasHistory::settings(int narg, char **arg)
{
  // the default: each body's own contacts share its inertia (tdamp body);
  // tshare N alone means tdamp stable with N
  tdamp = MembraneContact::BODY;
  tshare = 1.0;
  dissipation_flag = 0;
  int share_given = 0, tdamp_given = 0;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "tshare") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style gran/fazekas/history tshare", error);
      tshare = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(tshare >= 1.0))
        error->all(FLERR, "Pair style gran/fazekas/history: tshare must be >= 1, not {}",
                   arg[iarg + 1]);
      share_given = 1;
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "dissipation") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style gran/fazekas/history dissipation", error);
      dissipation_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
      continue;
    }
    if (strcmp(arg[iarg], "tdamp") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style gran/fazekas/history tdamp", error);
      if (strcmp(arg[iarg + 1], "stable") == 0)
        tdamp = MembraneContact::STABLE;
      else if (strcmp(arg[iarg + 1], "literal") == 0)
        tdamp = MembraneContact::LITERAL;
      else if (strcmp(arg[iarg + 1], "body") == 0)
        tdamp = MembraneContact::BODY;
      else
        error->all(FLERR,
                   "Pair style gran/fazekas/history: unknown tdamp value {} (stable, literal or "
                   "body)",
                   arg[iarg + 1]);
      tdamp_given = 1;
      iarg += 2;
    } else
      error->all(FLERR, "Pair style gran/fazekas/history: unknown keyword {}", arg[iarg]);
  }
  if (share_given && !tdamp_given) tdamp = MembraneContact::STABLE;
  if (share_given && tdamp != MembraneContact::STABLE)
    error->all(FLERR, "Pair style gran/fazekas/history: tshare needs tdamp stable");
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn gn kt gt mu
------------------------------------------------------------------------- */

void PairGranFazekasHistory::allocate_params()
{
  if (!allocated) allocate();
  if (!params) {
    const int n = atom->ntypes;
    memory->create(params, n + 1, n + 1, "pair:params");
    for (int i = 0; i <= n; i++)
      for (int j = 0; j <= n; j++) params[i][j] = {0.0, 0.0, 0.0, 0.0, 0.0};
  }
}

void PairGranFazekasHistory::coeff(int narg, char **arg)
{
  if (narg != 7)
    error->all(FLERR,
               "Pair coeff for gran/fazekas/history: expected 'I J kn gn kt gt mu', got {} "
               "arguments",
               narg);
  allocate_params();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  Coeffs c;
  c.kn = utils::numeric(FLERR, arg[2], false, lmp);
  c.gn = utils::numeric(FLERR, arg[3], false, lmp);
  c.kt = utils::numeric(FLERR, arg[4], false, lmp);
  c.gt = utils::numeric(FLERR, arg[5], false, lmp);
  c.mu = utils::numeric(FLERR, arg[6], false, lmp);
  if (c.kn <= 0.0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: kn must be > 0, got {}", c.kn);
  if (c.gn < 0.0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: gn must be >= 0, got {}", c.gn);
  if (c.kt <= 0.0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: kt must be > 0, got {}", c.kt);
  if (c.gt < 0.0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: gt must be >= 0, got {}", c.gt);
  if (c.mu < 0.0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: mu must be >= 0, got {}", c.mu);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      params[i][j] = params[j][i] = c;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0)
    error->all(FLERR, "Pair coeff for gran/fazekas/history: no type pair in {} {}", arg[0], arg[1]);
}

/* ---------------------------------------------------------------------- */

void PairGranFazekasHistory::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag)
    error->all(FLERR,
               "Pair style gran/fazekas/history requires atom attributes radius, rmass "
               "and omega (e.g. atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair style gran/fazekas/history requires ghost atoms to store velocity: "
               "use 'comm_modify vel yes'");
  if (lmp->citeme) lmp->citeme->add(cite_membrane);
  PairGranHookeHistory::init_style();
  contacts = nullptr;
  if (tdamp == MembraneContact::BODY) {
    // a body's mass is its atom's (a frozen atom's mobility is 0): a rigid
    // body would need its own mobility in fix MEMBRANE_CONTACTS
    if (fix_rigid)
      error->all(FLERR,
                 "Pair style gran/fazekas/history: tdamp body does not support rigid bodies "
                 "(use tdamp stable)");
    contacts = FixMembraneContacts::use(lmp);
  }
}

double PairGranFazekasHistory::init_one(int i, int j)
{
  if (setflag[i][j] == 0)
    error->all(FLERR,
               "Pair style gran/fazekas/history: coefficients for types {} {} are not set "
               "(this law has no mixing rule)",
               i, j);
  params[j][i] = params[i][j];
  return PairGranHookeHistory::init_one(i, j);
}

/* ---------------------------------------------------------------------- */

// restart settings: a code, tdamp + RESTART_CODE (the format version in
// the code: tdamp is 0, 1 or 2), then the dissipation flag, the energy
// dissipated so far (summed over the ranks; rank 0 carries it on), the
// number of the history fix's ID (see use_history_id()) and tshare.  The
// code was tdamp + 0, 16 and 32 in versions 1-3, which this build refuses.
static constexpr int RESTART_VERSION = 4;
static constexpr int RESTART_CODE = 64;

void PairGranFazekasHistory::write_restart_settings(FILE *fp)
{
  const int code = tdamp + RESTART_CODE;
  fwrite(&code, sizeof(int), 1, fp);
  fwrite(&dissipation_flag, sizeof(int), 1, fp);
  fwrite(&dissipated_total, sizeof(double), 1, fp);
  fwrite(&instance_me, sizeof(int), 1, fp);
  fwrite(&tshare, sizeof(double), 1, fp);
}

void PairGranFazekasHistory::read_restart_settings(FILE *fp)
{
  int code = 0, history_id = 0;
  double total = 0.0, share = 1.0;
  if (comm->me == 0) utils::sfread(FLERR, &code, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&code, 1, MPI_INT, 0, world);
  const int mode = code - RESTART_CODE;
  if (mode != MembraneContact::STABLE && mode != MembraneContact::LITERAL &&
      mode != MembraneContact::BODY) {
    if (code >= 0 && code < 16 * (RESTART_VERSION - 1) && code % 16 < 2)
      error->all(FLERR,
                 "Pair style gran/fazekas/history: restart data of format version {}; this build "
                 "reads only version {}",
                 code / 16 + 1, RESTART_VERSION);
    error->all(FLERR,
               "Pair style gran/fazekas/history: restart data of an unknown format (code {}); "
               "this build reads only version {}",
               code, RESTART_VERSION);
  }
  tdamp = mode;
  if (comm->me == 0) {
    utils::sfread(FLERR, &dissipation_flag, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &total, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &history_id, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &share, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(&share, 1, MPI_DOUBLE, 0, world);
  tshare = share;
  MPI_Bcast(&dissipation_flag, 1, MPI_INT, 0, world);
  MPI_Bcast(&history_id, 1, MPI_INT, 0, world);
  use_history_id(history_id);
  MPI_Bcast(&total, 1, MPI_DOUBLE, 0, world);
  dissipated_total = total;
  dissipated = comm->me == 0 ? total : 0.0;
  pvector[0] = comm->me == 0 ? total : 0.0;
}

void PairGranFazekasHistory::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&params[i][j], sizeof(Coeffs), 1, fp);
    }
}

void PairGranFazekasHistory::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate_params();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) utils::sfread(FLERR, &params[i][j], sizeof(Coeffs), 1, fp, nullptr, error);
        MPI_Bcast(&params[i][j], 5, MPI_DOUBLE, 0, world);
        params[j][i] = params[i][j];
      }
    }
}

// write_data's default 'pair ii': the per-type coefficients at full
// precision (LAMMPS warns there that cross-type pairs need 'pair ij')
void PairGranFazekasHistory::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++) {
    const Coeffs &c = params[i][i];
    fprintf(fp, "%d %.17g %.17g %.17g %.17g %.17g\n", i, c.kn, c.gn, c.kt, c.gt, c.mu);
  }
}

void PairGranFazekasHistory::write_data_all(FILE *fp)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const Coeffs &c = params[i][j];
      fprintf(fp, "%d %d %.17g %.17g %.17g %.17g %.17g\n", i, j, c.kn, c.gn, c.kt, c.gt, c.mu);
    }
}

/* ----------------------------------------------------------------------
   for compute pair/local: the force of the stored contact, no update;
   svector = tangential force (3), |F_t|, normal force, overlap
------------------------------------------------------------------------- */

double PairGranFazekasHistory::single(int i, int j, int itype, int jtype, double rsq,
                                      double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  for (int m = 0; m < single_extra; m++) svector[m] = 0.0;
  fforce = 0.0;
  const double *radius = atom->radius;
  const double radsum = radius[i] + radius[j];
  if (rsq >= radsum * radsum) return 0.0;

  // find the history of this pair in i's neighbor list, from the entry after
  // the last one found (neighprev): compute pair/local asks for the pairs in
  // the list's order, so the search usually takes one step
  double xi[MembraneContact::NHISTORY] = {0.0, 0.0, 0.0, 0.0, 0.0};
  const int jnum = list->numneigh[i];
  const int *jlist = list->firstneigh[i];
  const double *allhistory = fix_history->firstvalue[i];
  for (int n = 0; n < jnum; n++) {
    if (++neighprev >= jnum) neighprev = 0;
    if ((jlist[neighprev] & NEIGHMASK) == j) {
      for (int k = 0; k < MembraneContact::NHISTORY; k++)
        xi[k] = allhistory[MembraneContact::NHISTORY * neighprev + k];
      break;
    }
  }

  double **x = atom->x;
  const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  double fij[3], tori[3], torj[3], fn, fs[3];
  const MembraneContact::Coeffs &c = params[itype][jtype];
  // tdamp body: the dashpot of the contact's last 1/m_t (renewed on the
  // local copy of its history), the current counts' for a new contact
  const double gteff = tdamp == MembraneContact::BODY
      ? MembraneContact::contact_damping_body(c.gt, dt, 1, xi, contacts->w[i] + contacts->w[j])
      : MembraneContact::tangential_damping(c.gt, pair_meff(i, j), dt, tdamp, tshare);
  MembraneContact::pair_contact(c, gteff, dt, 0, del, rsq, radius[i], radius[j], atom->v[i],
                                atom->v[j], atom->omega[i], atom->omega[j], xi, fij, tori, torj, fn,
                                fs);
  const double r = sqrt(rsq);
  fforce = fn / r;
  svector[0] = fs[0];
  svector[1] = fs[1];
  svector[2] = fs[2];
  svector[3] = sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
  svector[4] = fn;
  svector[5] = radsum - r;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void *PairGranFazekasHistory::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "tdamp") == 0) return (void *) &tdamp;
  return nullptr;
}
