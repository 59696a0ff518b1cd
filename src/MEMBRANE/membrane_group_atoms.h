/* ----------------------------------------------------------------------
   MEMBRANE package for LAMMPS: DEM triaxial tests inside a flexible membrane.

   MembraneGroupAtoms: the local indices of a group's owned atoms, for loops
   over a small group (the membrane's nodes, a sealed ring) among many other
   atoms.  A loop over all atoms that tests each one's mask costs in
   proportion to all atoms, and more where the group's atoms are interleaved
   with the others in memory (LAMMPS's spatial sort): the test's branch is
   then unpredictable.  A loop over this list visits the group's atoms only,
   in the same (index) order.

   In a run LAMMPS moves atoms between ranks and re-sorts them only when it
   builds the neighbour lists (Verlet: exchange, sort, then Neighbor::build,
   which counts its calls in neighbor->ncalls); the list is rebuilt when
   that count or nlocal has changed since it was made, and after
   invalidate(), which a style calls from init() (a run's setup moves and
   sorts the atoms, then sets the count back to 0) and whenever the group
   changes.  Not for dynamic groups (their membership changes without a
   neighbour build).
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_GROUP_ATOMS_H
#define LMP_MEMBRANE_GROUP_ATOMS_H

#include "atom.h"
#include "lmptype.h"
#include "neighbor.h"

#include <vector>

namespace LAMMPS_NS {

class MembraneGroupAtoms {
 public:
  void invalidate() { valid = false; }

  // the owned atoms with (mask & bit), ascending
  const std::vector<int> &get(const Atom *atom, const Neighbor *neighbor, int bit)
  {
    if (!valid || ncalls != neighbor->ncalls || nlocal != atom->nlocal || bit != groupbit) {
      list.clear();
      const int *mask = atom->mask;
      for (int i = 0; i < atom->nlocal; i++)
        if (mask[i] & bit) list.push_back(i);
      ncalls = neighbor->ncalls;
      nlocal = atom->nlocal;
      groupbit = bit;
      valid = true;
    }
    return list;
  }

  double memory_usage() const { return (double) list.capacity() * sizeof(int); }

 private:
  std::vector<int> list;
  bigint ncalls = -1;
  int nlocal = -1, groupbit = 0;
  bool valid = false;
};

}    // namespace LAMMPS_NS

#endif
