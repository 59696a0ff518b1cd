/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers

   The facets of a membrane, owned by the fix in the pattern of fix cmap:
   every atom stores the facets it is a node of, and each proc computes the
   facets that touch one of its own atoms (listed once, by the lowest-index
   local atom among the facet's nodes), adding forces to its own atoms only
   (as with newton_bond off), so no reverse communication is needed.
------------------------------------------------------------------------- */

#include "fix_membrane_facets.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neighbor.h"
#include "pair.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int FACETMAX = 12;    // max # of facets one atom is a node of
static constexpr int LISTDELTA = 10000;
static constexpr double LB_FACTOR = 1.5;

/* ---------------------------------------------------------------------- */

FixMembraneFacets::FixMembraneFacets(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), num_facet(nullptr), facet_atom1(nullptr), facet_atom2(nullptr),
    facet_atom3(nullptr), facetlist(nullptr), callbacks(0)
{
  if (!atom->tag_enable || (atom->map_style == Atom::MAP_NONE))
    error->all(FLERR,
               "Fix {} requires atom IDs and an atom map: use a molecular atom "
               "style such as 'atom_style hybrid sphere bond' (or 'atom_modify map yes')",
               style);
  if (domain->dimension != 3) error->all(FLERR, "Fix {} requires a 3d system", style);

  restart_peratom = 1;
  wd_header = 1;
  wd_section = 1;

  nfacets = nfacets_file = 0;
  nmax_previous = 0;
  nfacetlist = maxfacetlist = 0;
}

/* ----------------------------------------------------------------------
   the per-atom facet lists and the atom callbacks, at the end of the
   derived style's constructor (after its last error: a callback must not
   outlive a fix that was never made)
------------------------------------------------------------------------- */

void FixMembraneFacets::start_facets()
{
  FixMembraneFacets::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  callbacks = 1;
}

/* ---------------------------------------------------------------------- */

FixMembraneFacets::~FixMembraneFacets()
{
  if (copymode) return;

  if (callbacks) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }

  memory->destroy(facetlist);
  memory->destroy(num_facet);
  memory->destroy(facet_atom1);
  memory->destroy(facet_atom2);
  memory->destroy(facet_atom3);
}

/* ----------------------------------------------------------------------
   at every init: the facets exist, whole, and the pair style computes no
   contacts between their nodes
------------------------------------------------------------------------- */

void FixMembraneFacets::init_facets()
{
  count_facets();
  if (nfacets == 0)
    error->all(FLERR,
               "Fix membrane/pressure {} has no facets (pressure fix without its topology): read "
               "them with 'read_data FILE add append fix {} facets Facets'; after read_restart, "
               "define the fix before balance, displace_atoms or any other command that moves "
               "atoms between processors (they discard a restart's per-atom data of fixes not "
               "yet defined)",
               id, id);
  check_node_exclusion();
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::setup_pre_neighbor()
{
  pre_neighbor();
}

void FixMembraneFacets::min_pre_neighbor()
{
  pre_neighbor();
}

/* ----------------------------------------------------------------------
   the facets are counted anew at every init: delete_atoms and read_data add
   change them.  Each facet is stored with each of its three nodes, so the
   copies are three times the facets counted at their first node; anything
   else means that some, not all, nodes of a facet were deleted, or that the
   per-atom facets were discarded for some atoms
------------------------------------------------------------------------- */

void FixMembraneFacets::count_facets()
{
  const tagint *tag = atom->tag;
  bigint mine[2] = {0, 0}, all[2] = {0, 0};
  for (int i = 0; i < atom->nlocal; i++) {
    mine[0] += num_facet[i];
    for (int m = 0; m < num_facet[i]; m++)
      if (facet_atom1[i][m] == tag[i]) mine[1]++;
  }
  MPI_Allreduce(mine, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] != 3 * all[1])
    error->all(FLERR,
               "Fix membrane/pressure {}: {} facets but {} stored copies instead of 3 per "
               "facet: some nodes of a facet were deleted (delete_atoms must remove whole "
               "membranes), or the facets of some atoms were lost before the fix was defined",
               id, all[1], all[0]);
  nfacets = all[1];
}

/* ----------------------------------------------------------------------
   membrane nodes overlap their lattice neighbours (second neighbours at
   sqrt(3) a < d_node): a pair style whose contacts follow the atoms' radii
   (the granular styles, finitecutflag) would compute node-node contacts
   that blow the membrane apart.  Every pair of node types (the types of
   atoms that carry facets) must then be excluded from the neighbour lists
   by type, or by a group exclusion whose two groups hold every node
------------------------------------------------------------------------- */

void FixMembraneFacets::check_node_exclusion()
{
  Pair *pair = force->pair;
  if (!pair || !pair->finitecutflag) return;

  const int ntypes = atom->ntypes;
  const int *type = atom->type;
  const int *mask = atom->mask;
  std::vector<int> mine(ntypes + 1, 0), all(ntypes + 1, 0);
  for (int i = 0; i < atom->nlocal; i++)
    if (num_facet[i] > 0) mine[type[i]] = 1;
  MPI_Allreduce(mine.data(), all.data(), ntypes + 1, MPI_INT, MPI_MAX, world);

  // a group exclusion covers the nodes when both its groups hold all of them
  // (its group bits: Neighbor::init() fills ex1_bit only after the fixes' init)
  int gx = 0;
  for (int k = 0; k < neighbor->nex_group && !gx; k++) {
    const int bit1 = group->bitmask[neighbor->ex1_group[k]];
    const int bit2 = group->bitmask[neighbor->ex2_group[k]];
    int miss = 0, anymiss = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if (num_facet[i] > 0 && !((mask[i] & bit1) && (mask[i] & bit2))) miss = 1;
    MPI_Allreduce(&miss, &anymiss, 1, MPI_INT, MPI_MAX, world);
    if (!anymiss) gx = 1;
  }
  if (gx) return;

  for (int t1 = 1; t1 <= ntypes; t1++)
    for (int t2 = t1; t2 <= ntypes; t2++) {
      if (!all[t1] || !all[t2]) continue;
      bool excluded = false;
      for (int k = 0; k < neighbor->nex_type; k++)
        if ((neighbor->ex1_type[k] == t1 && neighbor->ex2_type[k] == t2) ||
            (neighbor->ex1_type[k] == t2 && neighbor->ex2_type[k] == t1))
          excluded = true;
      if (!excluded)
        error->all(FLERR,
                   "Fix membrane/pressure {}: pair style {} would compute contacts between "
                   "membrane nodes of types {} and {}, which overlap their lattice neighbours; "
                   "exclude them: 'neigh_modify exclude type {} {}'",
                   id, force->pair_style, t1, t2, t1, t2);
    }
}

/* ----------------------------------------------------------------------
   degenerate facets (a repeated node or zero area) are an error
------------------------------------------------------------------------- */

void FixMembraneFacets::check_degenerate()
{
  double **x = atom->x;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int bad = 0;
  for (int n = 0; n < nfacetlist; n++) {
    const int i1 = facetlist[n][0], i2 = facetlist[n][1], i3 = facetlist[n][2];
    if (i1 >= nlocal) continue;
    double e1[3], e2[3], e3[3], nn[3];
    for (int k = 0; k < 3; k++) {
      e1[k] = x[i2][k] - x[i1][k];
      e2[k] = x[i3][k] - x[i1][k];
      e3[k] = x[i3][k] - x[i2][k];
    }
    nn[0] = e1[1] * e2[2] - e1[2] * e2[1];
    nn[1] = e1[2] * e2[0] - e1[0] * e2[2];
    nn[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const double n2 = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
    const double l2 = std::max(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2],
                               std::max(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2],
                                        e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]));
    if (!(n2 > 1.0e-20 * l2 * l2)) {
      if (!bad)
        error->warning(FLERR, "Fix membrane/pressure {}: degenerate facet {} {} {}", id, tag[i1],
                       tag[i2], tag[i3]);
      bad++;
    }
  }
  int allbad = 0;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR,
               "Fix membrane/pressure {}: {} degenerate facets (zero area or a repeated node)", id,
               allbad);
}

/* ----------------------------------------------------------------------
   list of facets this proc computes, with local indices: a facet is
   listed once, by the lowest-index local atom among its nodes
------------------------------------------------------------------------- */

void FixMembraneFacets::pre_neighbor()
{
  if (maxfacetlist == 0) {
    if (comm->nprocs == 1)
      maxfacetlist = nfacets;
    else
      maxfacetlist = static_cast<int>(LB_FACTOR * 3 * nfacets / comm->nprocs);
    maxfacetlist = MAX(maxfacetlist, 1);
    memory->create(facetlist, maxfacetlist, 3, "membrane/pressure:facetlist");
  }

  const int nlocal = atom->nlocal;
  // the slots past the local atoms (ghosts, free slots, the scratch slot of
  // atom sorting) hold no facets: an atom created there later starts with none
  for (int i = nlocal; i < nmax_previous; i++) num_facet[i] = 0;
  nfacetlist = 0;
  auto safe_map = [&](tagint t) {
    return ((t > 0) && (t <= atom->map_tag_max)) ? atom->map(t) : -1;
  };

  for (int i = 0; i < nlocal; i++) {
    for (int m = 0; m < num_facet[i]; m++) {
      int a1 = safe_map(facet_atom1[i][m]);
      int a2 = safe_map(facet_atom2[i][m]);
      int a3 = safe_map(facet_atom3[i][m]);
      if (a1 < 0 || a2 < 0 || a3 < 0)
        error->one(FLERR,
                   "Fix membrane/pressure {}: facet atoms {} {} {} missing on proc {} at step {} "
                   "(is the ghost cutoff large enough? see comm_modify cutoff)",
                   id, facet_atom1[i][m], facet_atom2[i][m], facet_atom3[i][m], comm->me,
                   update->ntimestep);
      a1 = domain->closest_image(i, a1);
      a2 = domain->closest_image(i, a2);
      a3 = domain->closest_image(i, a3);
      if (i <= a1 && i <= a2 && i <= a3) {
        if (nfacetlist == maxfacetlist) {
          maxfacetlist += LISTDELTA;
          memory->grow(facetlist, maxfacetlist, 3, "membrane/pressure:facetlist");
        }
        facetlist[nfacetlist][0] = a1;
        facetlist[nfacetlist][1] = a2;
        facetlist[nfacetlist][2] = a3;
        nfacetlist++;
      }
    }
  }
}

// ----------------------------------------------------------------------
// data file: header line "N facets", section "Facets" with lines
//   facet-ID atom-ID1 atom-ID2 atom-ID3
// read_data may scan the header twice: nfacets counts the facets stored
// by read_data_section (once per data file) instead
// ----------------------------------------------------------------------

void FixMembraneFacets::read_data_header(char *line)
{
  ValueTokenizer values(line);
  try {
    nfacets_file = values.next_bigint();
    if ((values.count() != 2) || (values.next_string() != "facets"))
      throw TokenizerException("expected 'N facets'", utils::trim(line));
  } catch (std::exception &e) {
    error->all(FLERR, "Invalid read_data header line for fix membrane/pressure: {}", e.what());
  }
  if (nfacets_file < 0)
    error->all(FLERR, "Invalid read_data header line for fix membrane/pressure: {}",
               utils::trim(line));
}

/* ----------------------------------------------------------------------
   store each facet with every local atom that is one of its nodes
------------------------------------------------------------------------- */

void FixMembraneFacets::read_data_section(char * /*keyword*/, int /*n*/, char *buf,
                                          tagint id_offset)
{
  auto lines = utils::split_lines(buf);
  if (lines.empty()) return;

  const int nlocal = atom->nlocal;
  std::vector<int> found;
  std::vector<tagint> ids;

  for (const auto &line : lines) {
    if (utils::trim_comment(line).find_first_not_of(" \t\r\n") == std::string::npos) continue;
    tagint t[3];
    try {
      ValueTokenizer values(utils::trim_comment(line));
      values.skip();
      for (auto &tk : t) tk = values.next_tagint();
      if (values.has_next()) throw TokenizerException("too many items", line);
    } catch (std::exception &e) {
      error->all(FLERR, "Incorrect format of Facets section for fix membrane/pressure: {}",
                 e.what());
    }
    for (auto &tk : t) tk += id_offset;
    if (t[0] == t[1] || t[0] == t[2] || t[1] == t[2])
      error->all(
          FLERR,
          "Fix membrane/pressure: degenerate facet {} {} {} in Facets section (repeated atom)",
          t[0], t[1], t[2]);
    int nfound = 0;
    for (const auto &tk : t) {
      if ((tk <= 0) || (tk > atom->map_tag_max)) continue;    // map() does not check this
      const int m = atom->map(tk);
      if ((m < 0) || (m >= nlocal)) continue;
      nfound++;
      if (num_facet[m] == FACETMAX)
        error->one(FLERR, "Fix membrane/pressure: atom {} is a node of more than {} facets", tk,
                   FACETMAX);
      facet_atom1[m][num_facet[m]] = t[0];
      facet_atom2[m][num_facet[m]] = t[1];
      facet_atom3[m][num_facet[m]] = t[2];
      num_facet[m]++;
    }
    found.push_back(nfound);
    ids.insert(ids.end(), t, t + 3);
  }

  // every node of every facet must exist on some proc

  std::vector<int> allfound(found.size());
  MPI_Allreduce(found.data(), allfound.data(), (int) found.size(), MPI_INT, MPI_SUM, world);
  for (size_t k = 0; k < allfound.size(); k++)
    if (allfound[k] != 3)
      error->all(FLERR,
                 "Fix membrane/pressure: facet {} {} {} in Facets section names an atom that "
                 "does not exist",
                 ids[3 * k], ids[3 * k + 1], ids[3 * k + 2]);
  nfacets += (bigint) found.size();
}

/* ---------------------------------------------------------------------- */

bigint FixMembraneFacets::read_data_skip_lines(char * /*keyword*/)
{
  return nfacets_file;
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::write_data_header(FILE *fp, int /*mth*/)
{
  utils::print(fp, "{} facets\n", nfacets);
}

/* ----------------------------------------------------------------------
   a facet is written by the owner of its first node
------------------------------------------------------------------------- */

void FixMembraneFacets::write_data_section_size(int /*mth*/, int &nx, int &ny)
{
  tagint *tag = atom->tag;
  nx = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_facet[i]; m++)
      if (facet_atom1[i][m] == tag[i]) nx++;
  ny = 3;
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::write_data_section_pack(int /*mth*/, double **buf)
{
  tagint *tag = atom->tag;
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < num_facet[i]; m++) {
      if (facet_atom1[i][m] != tag[i]) continue;
      buf[n][0] = ubuf(facet_atom1[i][m]).d;
      buf[n][1] = ubuf(facet_atom2[i][m]).d;
      buf[n][2] = ubuf(facet_atom3[i][m]).d;
      n++;
    }
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::write_data_section_keyword(int /*mth*/, FILE *fp)
{
  fprintf(fp, "\nFacets\n\n");
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::write_data_section(int /*mth*/, FILE *fp, int n, double **buf, int index)
{
  for (int i = 0; i < n; i++)
    utils::print(fp, "{} {} {} {}\n", index + i, ubuf(buf[i][0]).i, ubuf(buf[i][1]).i,
                 ubuf(buf[i][2]).i);
}

// ----------------------------------------------------------------------
// restart and migration of the per-atom facet lists
// ----------------------------------------------------------------------

/* ---------------------------------------------------------------------- */

int FixMembraneFacets::pack_restart(int i, double *buf)
{
  int n = 1;
  for (int m = 0; m < num_facet[i]; m++) {
    buf[n++] = ubuf(facet_atom1[i][m]).d;
    buf[n++] = ubuf(facet_atom2[i][m]).d;
    buf[n++] = ubuf(facet_atom3[i][m]).d;
  }
  buf[0] = n;    // other fixes unpack it this way
  return n;
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int n = 0;
  for (int i = 0; i < nth; i++) n += static_cast<int>(extra[nlocal][n]);

  const int count = static_cast<int>(extra[nlocal][n++]);
  num_facet[nlocal] = (count - 1) / 3;
  for (int m = 0; m < num_facet[nlocal]; m++) {
    facet_atom1[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
    facet_atom2[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
    facet_atom3[nlocal][m] = (tagint) ubuf(extra[nlocal][n++]).i;
  }
}

/* ---------------------------------------------------------------------- */

int FixMembraneFacets::maxsize_restart()
{
  return 1 + FACETMAX * 3;
}

/* ---------------------------------------------------------------------- */

int FixMembraneFacets::size_restart(int nlocal)
{
  return 1 + num_facet[nlocal] * 3;
}

/* ---------------------------------------------------------------------- */

void FixMembraneFacets::grow_arrays(int nmax)
{
  memory->grow(num_facet, nmax, "membrane/pressure:num_facet");
  memory->grow(facet_atom1, nmax, FACETMAX, "membrane/pressure:facet_atom1");
  memory->grow(facet_atom2, nmax, FACETMAX, "membrane/pressure:facet_atom2");
  memory->grow(facet_atom3, nmax, FACETMAX, "membrane/pressure:facet_atom3");
  for (int i = nmax_previous; i < nmax; i++) num_facet[i] = 0;
  nmax_previous = nmax;
}

/* ---------------------------------------------------------------------- */

// delflag: slot i is vacated (delete_atoms, an atom leaving the proc): it
// must hold no facets for the atom that read_data or create_atoms may put
// there later (read_data calls set_arrays() only after the fix's own
// section, so create_attribute cannot reset the new atoms' facets)

void FixMembraneFacets::copy_arrays(int i, int j, int delflag)
{
  num_facet[j] = num_facet[i];
  for (int m = 0; m < num_facet[j]; m++) {
    facet_atom1[j][m] = facet_atom1[i][m];
    facet_atom2[j][m] = facet_atom2[i][m];
    facet_atom3[j][m] = facet_atom3[i][m];
  }
  if (delflag && i != j) num_facet[i] = 0;
}

/* ---------------------------------------------------------------------- */

int FixMembraneFacets::pack_exchange(int i, double *buf)
{
  int n = 0;
  buf[n++] = ubuf(num_facet[i]).d;
  for (int m = 0; m < num_facet[i]; m++) {
    buf[n++] = ubuf(facet_atom1[i][m]).d;
    buf[n++] = ubuf(facet_atom2[i][m]).d;
    buf[n++] = ubuf(facet_atom3[i][m]).d;
  }
  return n;
}

/* ---------------------------------------------------------------------- */

int FixMembraneFacets::unpack_exchange(int nlocal, double *buf)
{
  int n = 0;
  num_facet[nlocal] = (int) ubuf(buf[n++]).i;
  for (int m = 0; m < num_facet[nlocal]; m++) {
    facet_atom1[nlocal][m] = (tagint) ubuf(buf[n++]).i;
    facet_atom2[nlocal][m] = (tagint) ubuf(buf[n++]).i;
    facet_atom3[nlocal][m] = (tagint) ubuf(buf[n++]).i;
  }
  return n;
}

/* ---------------------------------------------------------------------- */

double FixMembraneFacets::memory_usage()
{
  const double nmax = atom->nmax;
  double bytes = nmax * sizeof(int);
  bytes += 3.0 * nmax * FACETMAX * sizeof(tagint);
  bytes += 3.0 * maxfacetlist * sizeof(int);
  return bytes;
}
