/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package test helpers: a LAMMPS instance driven from a test, with
   per-atom data gathered by atom ID on every rank.  Used by all unittest/
   physics tests (gtest).  See unittest/README.md.
------------------------------------------------------------------------- */
#ifndef MEMBRANE_TESTING_H
#define MEMBRANE_TESTING_H

#include "atom.h"
#include "exceptions.h"
#include "input.h"
#include "lammps.h"
#include "library.h"
#include "modify.h"
#include "output.h"
#include "thermo.h"
#include "update.h"

#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <mpi.h>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace membrane_testing {

// One LAMMPS instance on a communicator; quiet unless MEMBRANE_TEST_VERBOSE is set.
class Lmp {
 public:
  explicit Lmp(MPI_Comm comm = MPI_COMM_WORLD, const std::vector<std::string> &extra = {})
  {
    std::vector<std::string> args = {"membrane_test", "-log", "none", "-nocite"};
    if (!getenv("MEMBRANE_TEST_VERBOSE")) {
      args.push_back("-screen");
      args.push_back("none");
    }
    for (const auto &a : extra) args.push_back(a);
    std::vector<char *> argv;
    for (auto &a : args) argv.push_back(const_cast<char *>(a.c_str()));
    lmp = new LAMMPS_NS::LAMMPS((int) argv.size(), argv.data(), comm);
  }
  ~Lmp() { delete lmp; }
  Lmp(const Lmp &) = delete;
  Lmp &operator=(const Lmp &) = delete;

  // one command, or several separated by newlines
  void cmd(const std::string &text)
  {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) lmp->input->one(line);
  }

  // per-atom quantity (name as for lammps_gather_atoms: "x", "v", "f",
  // "omega", "torque", "radius", ...) ordered by atom ID, on every rank
  std::vector<double> gather(const char *name, int count)
  {
    auto natoms = (int) lmp->atom->natoms;
    std::vector<double> data((size_t) natoms * count);
    lammps_gather_atoms(lmp, name, 1, count, data.data());
    return data;
  }

  // value of an equal-style expression, e.g. "f_plat[3]" or "c_ke/2", on every rank
  double var(const std::string &expr)
  {
    cmd("variable membrane_test_tmp equal " + expr);
    auto *p = (double *) lammps_extract_variable(lmp, "membrane_test_tmp", nullptr);
    double v = p ? *p : 0.0;
    lammps_free(p);
    return v;
  }

  LAMMPS_NS::LAMMPS *lmp;
};

// the command (one, or several separated by newlines) must stop with a
// LAMMPS error whose message matches the regular expression re
inline void expect_error(Lmp &l, const std::string &command, const std::string &re)
{
  try {
    l.cmd(command);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    EXPECT_TRUE(std::regex_search(std::string(e.what()), std::regex(re)))
        << "message: " << e.what() << "\nexpected: " << re;
    return;
  }
  ADD_FAILURE() << "no error from: " << command;
}

inline int rank(MPI_Comm comm = MPI_COMM_WORLD)
{
  int me;
  MPI_Comm_rank(comm, &me);
  return me;
}
inline int nranks(MPI_Comm comm = MPI_COMM_WORLD)
{
  int n;
  MPI_Comm_size(comm, &n);
  return n;
}

// largest absolute difference of two equally long vectors
inline double max_abs_diff(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size()) return 1e300;
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
inline double max_abs(const std::vector<double> &a)
{
  double d = 0.0;
  for (double x : a) d = std::max(d, std::abs(x));
  return d;
}

// 216 spheres of the package's scale on a simple cubic lattice of 1 mm in a
// box periodic in x and y, diameters 0.95-1.05 mm (some pairs overlap from
// the start) and velocities that differ from atom to atom, all by atom ID so
// that every rank count makes the same scene; group odd: the odd IDs.
// settings: commands before the box (e.g. "newton off\n")
inline std::string sphere_lattice(const std::string &settings = "")
{
  return "units si\natom_style sphere\natom_modify map array\nboundary p p f\n" + settings +
      "comm_modify vel yes\nregion box block 0 6e-3 0 6e-3 -1e-3 7e-3\ncreate_box 1 box\n"
      "lattice sc 1e-3 origin 0.5 0.5 0.5\nregion fill block 0 6e-3 0 6e-3 0 6e-3 units box\n"
      "create_atoms 1 region fill\nvariable d atom 1e-3*(1.0+0.05*sin(1.7*id))\n"
      "set group all diameter v_d\nset group all density 2500\n"
      "variable vx atom 0.2*sin(2.3*id)\nvariable vy atom 0.2*cos(1.1*id)\n"
      "variable vz atom 0.1*sin(0.7*id)\nvelocity all set v_vx v_vy v_vz\n"
      "group odd id 1:1000:2\n";
}

}    // namespace membrane_testing
#endif
