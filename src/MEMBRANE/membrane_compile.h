/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   MEMBRANE package: included first by the pair style (and /omp) and fix
   membrane/pressure, whose 3-vector loops GCC's SLP vectoriser makes longer
   (more shuffles than it saves; measured in bench/instructions, doc/benchmarks.rst).
------------------------------------------------------------------------- */

#ifndef LMP_MEMBRANE_COMPILE_H
#define LMP_MEMBRANE_COMPILE_H

#if defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    !defined(__INTEL_LLVM_COMPILER)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif

#endif
