/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   FixMembraneFacets: the triangular facets of a membrane, owned by a fix in
   the pattern of fix cmap; the base of fix membrane/pressure.  Every atom
   stores the facets it is a node of (the lists migrate with the atoms and
   go into restart files), read from and written to data files (header
   "N facets", section "Facets"); the list of the facets this proc computes
   is made anew with local, closest-image indices at every reneighboring.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_MEMBRANE_FACETS_H
#define LMP_FIX_MEMBRANE_FACETS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixMembraneFacets : public Fix {
 public:
  FixMembraneFacets(class LAMMPS *, int, char **);
  ~FixMembraneFacets() override;
  void setup_pre_neighbor() override;
  void min_pre_neighbor() override;
  void pre_neighbor() override;

  void read_data_header(char *) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;
  void write_data_header(FILE *, int) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;

  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;

  double memory_usage() override;

 protected:
  bigint nfacets;         // total number of facets in the system
  bigint nfacets_file;    // number in the data file being read
  int nmax_previous;
  int *num_facet;    // per atom: facets this atom is part of
  tagint **facet_atom1, **facet_atom2, **facet_atom3;

  int nfacetlist, maxfacetlist;    // facets this proc computes
  int **facetlist;                 // local indices (closest images) of the 3 nodes

  void start_facets();
  void init_facets();
  void check_degenerate();

 private:
  int callbacks;    // 1 once the atom callbacks are registered
  void count_facets();
  void check_node_exclusion();
};

}    // namespace LAMMPS_NS

#endif
