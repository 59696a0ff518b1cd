/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package: code-generation setting for the package's hot loops,
   included first by the source files whose loops gain from it (the pair
   style and fix membrane/pressure; bond membrane's loop does not: +5 %).

   GCC's SLP vectoriser packs the 3-vectors of these loops into pairs of SSE
   lanes and spends more instructions on shuffles than it saves: measured
   with valgrind --tool=callgrind (bench/README.md), switching it off takes
   8 % of the instructions out of the pair loop and 25 % out of the facet
   loop of fix membrane/pressure.  Other compilers are left alone.
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_COMPILE_H
#define LMP_MEMBRANE_COMPILE_H

#if defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    !defined(__INTEL_LLVM_COMPILER)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif

#endif
