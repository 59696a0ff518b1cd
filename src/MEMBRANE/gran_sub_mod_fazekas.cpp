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

#include "error.h"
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
