/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "fix_membrane_contacts.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "membrane_contact.h"
#include "memory.h"
#include "modify.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixMembraneContacts::FixMembraneContacts(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), acc(nullptr), w(nullptr), count(nullptr), frozenbits(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix {} command: no arguments", style);
  if (!atom->rmass_flag) error->all(FLERR, "Fix {} requires per-atom masses (rmass)", style);
  nevery = 1;
  comm_forward = 1;
  comm_reverse = 1;
  maxexchange = 2;
  FixMembraneContacts::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) {
    acc[i] = count[i] = 0;
    w[i] = 0.0;
  }
}

FixMembraneContacts::~FixMembraneContacts()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(acc);
  memory->destroy(count);
  memory->destroy(w);
}

int FixMembraneContacts::setmask()
{
  return PRE_FORCE | MIN_PRE_FORCE | END_OF_STEP | POST_RUN;
}

// frozen atoms have no mobility: their side of a contact adds nothing
void FixMembraneContacts::init()
{
  frozenbits = 0;
  for (const auto *fix : modify->get_fix_by_style("^freeze")) frozenbits |= fix->groupbit;
}

FixMembraneContacts *FixMembraneContacts::find(LAMMPS *lmp)
{
  return dynamic_cast<FixMembraneContacts *>(lmp->modify->get_fix_by_id(ID));
}

FixMembraneContacts *FixMembraneContacts::use(LAMMPS *lmp)
{
  auto *fix = find(lmp);
  if (!fix)
    fix = dynamic_cast<FixMembraneContacts *>(lmp->modify->add_fix(std::string(ID) + " all " + ID));
  if (!fix) lmp->error->all(FLERR, "Could not create fix {}", ID);
  return fix;
}

/* ----------------------------------------------------------------------
   w of the owned atoms from their counts, then to the ghosts
------------------------------------------------------------------------- */

void FixMembraneContacts::make_weights()
{
  const int nlocal = atom->nlocal;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    const int n = count[i] > 1 ? count[i] : 1;
    w[i] = (rmass[i] > 0.0 && !(mask[i] & frozenbits))
        ? n * MembraneContact::SPHERE_MOBILITY / rmass[i]
        : 0.0;
  }
  comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   the counts of ghost atoms added to their owners and cleared: the
   second call in a row adds nothing (end_of_step, then post_run)
------------------------------------------------------------------------- */

void FixMembraneContacts::sum_ghosts()
{
  comm->reverse_comm(this);
  const int nall = atom->nlocal + atom->nghost;
  for (int i = atom->nlocal; i < nall; i++) acc[i] = 0;
}

/* ----------------------------------------------------------------------
   setup: w from the last counts (for contacts new at the setup; the others
   keep their own, contact_damping_body()), the setup's contacts counted
   for the first step
------------------------------------------------------------------------- */

void FixMembraneContacts::setup_pre_force(int /*vflag*/)
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) acc[i] = 0;
  make_weights();
}

// after the setup's forces: its ghost counts to their owners (the pair's,
// computed before every fix's setup; the walls count owned atoms only)
void FixMembraneContacts::setup(int /*vflag*/)
{
  sum_ghosts();
}

/* ----------------------------------------------------------------------
   a step: the last step's counts become n; the count starts again
------------------------------------------------------------------------- */

void FixMembraneContacts::pre_force(int /*vflag*/)
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nlocal; i++) count[i] = acc[i];
  for (int i = 0; i < nall; i++) acc[i] = 0;
  make_weights();
}

// a minimizer's evaluations: not accumulated over its iterations (n stays)
void FixMembraneContacts::min_pre_force(int /*vflag*/)
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) acc[i] = 0;
}

void FixMembraneContacts::end_of_step()
{
  sum_ghosts();
}

void FixMembraneContacts::post_run()
{
  sum_ghosts();
}

/* ---------------------------------------------------------------------- */

double FixMembraneContacts::memory_usage()
{
  return (double) atom->nmax * (2 * sizeof(int) + sizeof(double));
}

void FixMembraneContacts::grow_arrays(int nmax)
{
  memory->grow(acc, nmax, "membrane/contacts:acc");
  memory->grow(count, nmax, "membrane/contacts:count");
  memory->grow(w, nmax, "membrane/contacts:w");
}

void FixMembraneContacts::copy_arrays(int i, int j, int /*delflag*/)
{
  acc[j] = acc[i];
  count[j] = count[i];
  w[j] = w[i];
}

void FixMembraneContacts::set_arrays(int i)
{
  acc[i] = count[i] = 0;
  w[i] = 0.0;
}

int FixMembraneContacts::pack_exchange(int i, double *buf)
{
  buf[0] = count[i];
  buf[1] = acc[i];
  return 2;
}

int FixMembraneContacts::unpack_exchange(int nlocal, double *buf)
{
  count[nlocal] = static_cast<int>(buf[0]);
  acc[nlocal] = static_cast<int>(buf[1]);
  w[nlocal] = 0.0;
  return 2;
}

int FixMembraneContacts::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                           int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = w[list[k]];
  return n;
}

void FixMembraneContacts::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) w[first + k] = buf[k];
}

int FixMembraneContacts::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = acc[first + k];
  return n;
}

void FixMembraneContacts::unpack_reverse_comm(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) acc[list[k]] += static_cast<int>(buf[k]);
}
