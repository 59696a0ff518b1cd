/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package: code-generation setting for the package's hot loops,
   included first by the source files whose loops gain from it (the pair
   style and fix membrane/pressure; not bond membrane, whose loop loses).

   GCC's SLP vectoriser packs the 3-vectors of these loops into pairs of SSE
   lanes and spends more instructions on shuffles than it saves, so it is
   switched off for them (the instruction counts are in bench/README.md).
   Other compilers are left alone.
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_COMPILE_H
#define LMP_MEMBRANE_COMPILE_H

#if defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    !defined(__INTEL_LLVM_COMPILER)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif

#endif
