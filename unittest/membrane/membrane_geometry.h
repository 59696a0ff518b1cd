/* -*- c++ -*- ----------------------------------------------------------
   MEMBRANE package tests: small geometries (written as LAMMPS data files
   for atom_style hybrid sphere bond with a Facets section for fix
   membrane/pressure), the cylinder of tools/membrane_lattice.py, and the
   common input lines of the membrane tests.
------------------------------------------------------------------------- */
#ifndef MEMBRANE_GEOMETRY_H
#define MEMBRANE_GEOMETRY_H

#include "membrane_testing.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

namespace membrane_geometry {

using Vec = std::array<double, 3>;
using Tri = std::array<int, 3>;    // 1-based atom IDs
using Pair = std::array<int, 2>;

struct Mesh {
  std::vector<Vec> x, v;
  std::vector<Pair> bonds;
  std::vector<Tri> facets;
};

inline std::string num(double v)
{
  char b[64];
  snprintf(b, sizeof(b), "%.17g", v);
  return b;
}
inline std::string fmt_args(double R, double H, double s)
{
  return "--radius " + num(R) + " --height " + num(H) + " --spacing " + num(s) + " ";
}
inline std::string fmt3(double a, double b, double c, double d, double e, double f)
{
  return num(a) + " " + num(b) + " " + num(c) + " " + num(d) + " " + num(e) + " " + num(f);
}

inline std::string tmpdir()
{
  const char *d = getenv("MEMBRANE_BUILD_DIR");
  std::string dir = d ? d : MEMBRANE_BUILD_DIR;
  return dir + "/unittest";
}

inline std::string path(const std::string &name)
{
  return tmpdir() + "/membrane-test-" + name;
}

inline void write_data(const std::string &file, const Mesh &m, const std::array<double, 6> &box,
                       bool with_header_facets = true, double diameter = 1e-3,
                       double density = 100.0)
{
  std::ofstream out(file);
  out << std::setprecision(17);
  out << "membrane test geometry\n\n"
      << m.x.size() << " atoms\n1 atom types\n"
      << m.bonds.size() << " bonds\n1 bond types\n";
  if (with_header_facets && !m.facets.empty()) out << m.facets.size() << " facets\n";
  out << "\n"
      << box[0] << " " << box[1] << " xlo xhi\n"
      << box[2] << " " << box[3] << " ylo yhi\n"
      << box[4] << " " << box[5] << " zlo zhi\n\nAtoms # hybrid\n\n";
  for (size_t i = 0; i < m.x.size(); ++i)
    out << i + 1 << " 1 " << m.x[i][0] << " " << m.x[i][1] << " " << m.x[i][2] << " " << diameter
        << " " << density << " 1\n";
  if (!m.v.empty()) {
    out << "\nVelocities\n\n";
    for (size_t i = 0; i < m.v.size(); ++i)
      out << i + 1 << " " << m.v[i][0] << " " << m.v[i][1] << " " << m.v[i][2] << " 0 0 0\n";
  }
  if (!m.bonds.empty()) {
    out << "\nBonds\n\n";
    for (size_t i = 0; i < m.bonds.size(); ++i)
      out << i + 1 << " 1 " << m.bonds[i][0] << " " << m.bonds[i][1] << "\n";
  }
  if (!m.facets.empty()) {
    out << "\nFacets\n\n";
    for (size_t i = 0; i < m.facets.size(); ++i)
      out << i + 1 << " " << m.facets[i][0] << " " << m.facets[i][1] << " " << m.facets[i][2]
          << "\n";
  }
}

// run tools/membrane_lattice.py (on the calling rank only)
inline void run_lattice_tool(const std::string &args, const std::string &file)
{
  std::string cmd = "/usr/bin/python3 " + std::string(MEMBRANE_SOURCE_DIR) +
      "/tools/membrane_lattice.py " + args + " -o " + file;
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
}

// a jittered, moving cylinder (N = 38 nodes per ring, 11 rings, radius 3 mm)
// written by rank 0 to file; its seam (theta = 0, y = 0, x > 0) lies on a
// processor boundary with seam_processors() for 2 and 4 ranks
inline void moving_cylinder(const std::string &file)
{
  if (membrane_testing::rank() == 0)
    run_lattice_tool("--radius 3e-3 --height 4e-3 --jitter 0.05 --velocity-jitter 0.2 --seed 7",
                     file);
  MPI_Barrier(MPI_COMM_WORLD);
}

inline std::string seam_processors(MPI_Comm comm)
{
  const int n = membrane_testing::nranks(comm);
  if (n == 2) return "processors 1 2 1\n";
  if (n == 4) return "processors 2 2 1\n";
  return "";
}

// the common head of a membrane input: box, pressure fix, data file
inline std::string scene(const std::string &box, const std::string &data,
                         const std::string &pressure, const std::string &bond = "membrane 0.5 1e-3",
                         const std::string &boundary = "f f f", const std::string &extra_fix = "")
{
  std::string bstyle = bond.substr(0, bond.find(' '));
  std::string bcoeff = bond.substr(bond.find(' ') + 1);
  std::string s = "units si\natom_style hybrid sphere bond\natom_modify map array\n"
                  "boundary " +
      boundary +
      "\ncomm_modify vel yes\n"
      "region box block " +
      box + "\ncreate_box 1 box bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12\n";
  if (!pressure.empty()) s += "fix press all membrane/pressure " + pressure + extra_fix + "\n";
  s += "read_data " + data + " add append";
  if (!pressure.empty()) s += " fix press facets Facets";
  s += "\nbond_style " + bstyle + "\n";
  s += (bstyle == "zero") ? "bond_coeff *\n" : "bond_coeff 1 " + bcoeff + "\n";
  // hybrid sphere bond also has per-type masses: give one so write_data's
  // Masses section reads back (the per-atom rmass from the density is used)
  s += "mass * 1.0\npair_style zero 1e-3\npair_coeff * *\nspecial_bonds lj 1 1 1\n"
       "timestep 1e-6\n";
  return s;
}

// cylinder nodes as tools/membrane_lattice.py lays them out
inline Vec cyl_node(int j, int k, int nring, double radius, double h, double z0 = 0.0)
{
  const double th = 2.0 * M_PI * (k + 0.5 * (j % 2)) / nring;
  return {radius * cos(th), radius * sin(th), z0 + j * h};
}

inline Vec cross(const Vec &a, const Vec &b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec sub(const Vec &a, const Vec &b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline double dot(const Vec &a, const Vec &b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}    // namespace membrane_geometry
#endif
