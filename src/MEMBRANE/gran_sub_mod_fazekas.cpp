/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Granular sub-models "fazekas": the MEMBRANE contact law (membrane_contact.h)
   inside LAMMPS's GranularModel, for pair granular, fix wall/gran(/region)
   and fix platen.
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "gran_sub_mod_fazekas.h"

#include "atom.h"
#include "error.h"
#include "fix_membrane_contacts.h"
#include "force.h"
#include "granular_model.h"
#include "membrane_contact.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace Granular_NS;

/* ---------------------------------------------------------------------- */

// pair granular mixes the coefficients of cross types that pair_coeff did not
// set; the fazekas law has no mixing rule (as pair gran/fazekas/history,
// which refuses them too), so unset cross types are an error
static void refuse_mixing(LAMMPS *lmp, const std::string &model)
{
  lmp->error->all(FLERR,
                  "Pair granular with the {} model: coefficients for a pair of atom types not "
                  "set with pair_coeff (the fazekas law has no mixing rule): set every i j pair "
                  "explicitly",
                  model);
}

GranSubModNormalFazekas::GranSubModNormalFazekas(GranularModel *gm, LAMMPS *lmp) :
    GranSubModNormal(gm, lmp), k(0.0)
{
  num_coeffs = 2;
  // the overlap, for pair granular's single() (after its 12 values: p13 of
  // compute pair/local), as pair gran/fazekas/history gives it (p6)
  nsvector = 1;
}

void GranSubModNormalFazekas::coeffs_to_local()
{
  k = coeffs[0];
  damp = coeffs[1];
  if (k <= 0.0 || damp < 0.0)
    error->all(FLERR, "Granular normal model fazekas: kn must be > 0 and gn >= 0 (got {} {})", k,
               damp);
}

double GranSubModNormalFazekas::calculate_forces()
{
  if (gm->calculate_svector) gm->svector[index_svector] = gm->delta;
  // elastic part; damping fazekas adds the rest and clamps the sum
  return MembraneContact::normal_force(k, 0.0, gm->delta, 0.0);
}

/* ---------------------------------------------------------------------- */

GranSubModDampingFazekas::GranSubModDampingFazekas(GranularModel *gm, LAMMPS *lmp) :
    GranSubModDamping(gm, lmp), normal(nullptr)
{
  allow_cohesion = 0;
}

void GranSubModDampingFazekas::init()
{
  normal = dynamic_cast<GranSubModNormalFazekas *>(gm->normal_model);
  if (!normal)
    error->all(FLERR, "Granular damping model fazekas requires normal model fazekas, not {}",
               gm->normal_model->name);
  damp = normal->get_damp();
}

double GranSubModDampingFazekas::calculate_forces()
{
  damp_prefactor = damp * sqrt(gm->delta);
  const double fn = MembraneContact::normal_force(normal->get_k(), damp, gm->delta, gm->vnnr);
  return fn - gm->Fnormal;
}

/* ---------------------------------------------------------------------- */

void GranSubModNormalFazekas::mix_coeffs(double *, double *)
{
  refuse_mixing(lmp, "normal " + name);
}

/* ---------------------------------------------------------------------- */

void GranSubModTangentialFazekas::mix_coeffs(double *, double *)
{
  refuse_mixing(lmp, "tangential " + name);
}

/* ---------------------------------------------------------------------- */

GranSubModTangentialFazekas::GranSubModTangentialFazekas(GranularModel *gm, LAMMPS *lmp) :
    GranSubModTangential(gm, lmp), damping_mode(MembraneContact::STABLE), share(1.0)
{
  num_coeffs = 3;
  size_history = MembraneContact::NHISTORY;
}

void GranSubModTangentialFazekas::coeffs_to_local()
{
  k = coeffs[0];
  damp = coeffs[1];
  mu = coeffs[2];
  if (k <= 0.0 || damp < 0.0 || mu < 0.0)
    error->all(FLERR,
               "Granular tangential model {}: kt must be > 0, gt >= 0 and mu >= 0 (got {} {} {})",
               name, k, damp, mu);
}

void GranSubModTangentialFazekas::calculate_forces()
{
  double *h = &gm->history[history_index];
  auto meff = [&]() {
    return gm->meff;
  };
  // the setup of every run recomputes the cached dashpot (contact_damping()),
  // for pair granular, fix wall/gran(/region) and fix platen alike
  const double gteff = MembraneContact::contact_damping(damp, gm->dt, damping_mode,
                                                        update->setupflag, h, meff, share);
  MembraneContact::tangential_force(k, gteff, mu, gm->normal_model->get_fncrit(), gm->nx, gm->vtr,
                                    gm->dt, gm->history_update, h, gm->fs);
}

/* ---------------------------------------------------------------------- */

GranSubModTangentialFazekasLiteral::GranSubModTangentialFazekasLiteral(GranularModel *gm,
                                                                       LAMMPS *lmp) :
    GranSubModTangentialFazekas(gm, lmp)
{
  damping_mode = MembraneContact::LITERAL;
}

/* ---------------------------------------------------------------------- */

GranSubModTangentialFazekasShared::GranSubModTangentialFazekasShared(GranularModel *gm,
                                                                     LAMMPS *lmp) :
    GranSubModTangentialFazekas(gm, lmp)
{
  num_coeffs = 4;
}

void GranSubModTangentialFazekasShared::coeffs_to_local()
{
  GranSubModTangentialFazekas::coeffs_to_local();
  share = coeffs[3];
  if (!(share >= 1.0))
    error->all(FLERR, "Granular tangential model {}: N must be >= 1 (got {})", name, share);
}

/* ---------------------------------------------------------------------- */

GranSubModTangentialFazekasBody::GranSubModTangentialFazekasBody(GranularModel *gm, LAMMPS *lmp) :
    GranSubModTangentialFazekas(gm, lmp), contacts(nullptr), dt_last(0.0), dt_step(-1)
{
  damping_mode = MembraneContact::BODY;
}

// pair granular's pair_coeff (or read_restart): the counts are kept from
// here on.  Walls are initialised inside their fix's constructor, where no
// fix may be added: fix platen creates the counts in post_constructor(),
// fix wall/gran cannot
void GranSubModTangentialFazekasBody::init()
{
  if (gm->contact_type == PAIR) contacts = FixMembraneContacts::use(lmp);
}

void GranSubModTangentialFazekasBody::calculate_forces()
{
  if (!contacts) contacts = FixMembraneContacts::find(lmp);
  if (!contacts)
    error->one(FLERR,
               "Granular tangential model {}: no contact counts (fix {}); only pair granular and "
               "fix platen keep them",
               name, FixMembraneContacts::ID);
  // a change of dt (fix dt/reset) renews every contact's dashpot in that step
  if (gm->dt != dt_last) {
    dt_last = gm->dt;
    dt_step = update->ntimestep;
  }
  const int renew = update->setupflag || update->ntimestep == dt_step;
  // a run's evaluations are counted, its setup's too; not pair granular's
  // single() (the only caller that asks for the svector)
  const int counted = !gm->calculate_svector;
  const int i = gm->i;
  int *acc = contacts->acc;
  const double *w = contacts->w;
  double invmt;
  if (gm->contact_type == PAIR) {
    const int j = gm->j;
    invmt = w[i] + w[j];
    if (counted) {
      ++acc[i];
      if (force->newton_pair || j < atom->nlocal) ++acc[j];
    }
  } else {
    // a wall's side has no mobility; the caller must have set the atom
    if (i < 0 || i >= atom->nlocal || gm->vi != atom->v[i])
      error->one(FLERR,
                 "Granular tangential model {}: this wall does not pass its atom (fix wall/gran); "
                 "use fix platen or tangential fazekas/shared",
                 name);
    invmt = w[i];
    if (counted) ++acc[i];
  }
  double *h = &gm->history[history_index];
  const double gteff = MembraneContact::contact_damping_body(damp, gm->dt, renew, h, invmt);
  MembraneContact::tangential_force(k, gteff, mu, gm->normal_model->get_fncrit(), gm->nx, gm->vtr,
                                    gm->dt, gm->history_update, h, gm->fs);
}
