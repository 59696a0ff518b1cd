// MEMBRANE: clear ERRORs of bond style membrane and fix membrane/pressure
#include "membrane_geometry.h"

#include "exceptions.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

using namespace membrane_testing;
using namespace membrane_geometry;

namespace {

// one triangle plus a spare atom
Mesh triangle()
{
  Mesh m;
  m.x = {{0, 0, 0}, {5e-4, 0, 0}, {0, 5e-4, 0}, {5e-4, 5e-4, 0}};
  m.bonds = {{1, 2}, {2, 3}, {3, 1}};
  m.facets = {{1, 2, 3}};
  return m;
}

const std::string BOX = "-2e-3 2e-3 -2e-3 2e-3 -2e-3 2e-3";
const std::array<double, 6> DBOX = {-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3};

// run the commands; the last one must throw with a message matching re
void expect_error_lines(Lmp &l, const std::vector<std::string> &lines, const std::string &re)
{
  for (size_t i = 0; i + 1 < lines.size(); ++i) l.cmd(lines[i]);
  membrane_testing::expect_error(l, lines.back(), re);
}

std::vector<std::string> lines_of(const std::string &text)
{
  std::vector<std::string> v;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

}    // namespace

TEST(MembraneErrors, FacetNamesMissingAtom)
{
  Mesh m = triangle();
  m.facets.push_back({2, 4, 99});
  write_data(path("err-missing.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  auto v = lines_of(scene(BOX, path("err-missing.data"), "500.0"));
  // stop at read_data
  while (v.back().rfind("read_data", 0) != 0) v.pop_back();
  expect_error_lines(
      l, v,
      "Fix membrane/pressure: facet 2 4 99 in Facets section names an atom that does not exist");
}

TEST(MembraneErrors, FacetWithRepeatedAtom)
{
  Mesh m = triangle();
  m.facets.push_back({2, 4, 2});
  write_data(path("err-repeat.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  auto v = lines_of(scene(BOX, path("err-repeat.data"), "500.0"));
  while (v.back().rfind("read_data", 0) != 0) v.pop_back();
  expect_error_lines(l, v, "degenerate facet 2 4 2 in Facets section \\(repeated atom\\)");
}

TEST(MembraneErrors, ZeroAreaFacet)
{
  Mesh m = triangle();
  m.x[3] = {1e-3 - 1e-12, 0, 0};    // collinear with atoms 1 and 2
  m.facets.push_back({1, 2, 4});
  write_data(path("err-flat.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(BOX, path("err-flat.data"), "500.0"));
  expect_error(l, "run 0", "Fix membrane/pressure press: 1 degenerate facets \\(zero area");
}

TEST(MembraneErrors, WrongAtomStyle)
{
  Lmp l(MPI_COMM_SELF);
  expect_error_lines(l,
                     {"units si", "atom_style sphere", "region box block " + BOX,
                      "create_box 1 box", "fix press all membrane/pressure 500.0"},
                     "Fix membrane/pressure requires atom IDs and an atom map");
  Lmp l2(MPI_COMM_SELF);
  expect_error_lines(l2,
                     {"units si", "atom_style sphere", "region box block " + BOX,
                      "create_box 1 box", "bond_style membrane"},
                     "[Bb]ond_style command when no bonds allowed");
}

TEST(MembraneErrors, PressureFixWithoutTopology)
{
  Mesh m = triangle();
  m.facets.clear();
  write_data(path("err-nofacets.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  std::string s = scene(BOX, path("err-nofacets.data"), "");
  l.cmd(s);
  expect_error_lines(
      l, {"fix press all membrane/pressure 500.0", "run 0"},
      "Fix membrane/pressure press has no facets \\(pressure fix without its topology\\)");
}

// a command that moves atoms between processors (here balance, whose init
// discards the restart's per-atom data of fixes not yet defined) between
// read_restart and the fix's definition leaves the fix without facets: the
// error says so
TEST(MembraneErrors, FacetsDiscardedBeforeTheFixIsDefined)
{
  Mesh m = triangle();
  write_data(path("err-balance.data"), m, DBOX);
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("err-balance.data"), "500.0"));
    l.cmd("run 0 post no");
    l.cmd("write_restart " + path("err-balance.restart"));
  }
  Lmp l(MPI_COMM_SELF);
  l.cmd("read_restart " + path("err-balance.restart"));
  l.cmd("balance 1.0 x uniform");
  expect_error_lines(
      l, {"fix press all membrane/pressure 500.0", "run 0"},
      "Fix membrane/pressure press has no facets .*after read_restart, define the fix "
      "before balance, displace_atoms or any other command that moves atoms");
  // defined before the balance command, the fix keeps its facets
  Lmp l2(MPI_COMM_SELF);
  l2.cmd("read_restart " + path("err-balance.restart"));
  l2.cmd("fix press all membrane/pressure 500.0");
  l2.cmd("balance 1.0 x uniform");
  l2.cmd("run 0 post no");
}

TEST(MembraneErrors, BondStyleNeedsGhostVelocities)
{
  Mesh m = triangle();
  write_data(path("err-vel.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(BOX, path("err-vel.data"), "500.0"));
  expect_error_lines(l, {"comm_modify vel no", "run 0"},
                     "Bond style membrane requires ghost atoms that store velocities: use "
                     "'comm_modify vel yes'");
}

TEST(MembraneErrors, NegativeCoefficients)
{
  Mesh m = triangle();
  write_data(path("err-coeff.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(BOX, path("err-coeff.data"), "500.0"));
  expect_error_lines(l, {"bond_coeff 1 -0.5 1e-3"},
                     "Bond style membrane: spring constant ks must be >= 0");
  expect_error_lines(l, {"bond_coeff 1 0.5 -1e-3"},
                     "Bond style membrane: damping constant gs must be >= 0");
  expect_error(l, "bond_coeff 1 0.5", "bond style membrane expects 'type ks gs'");
}

TEST(MembraneErrors, PressureVariableMustBeEqualStyle)
{
  Mesh m = triangle();
  write_data(path("err-var.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd("variable pa atom x*1e5");
  l.cmd(scene(BOX, path("err-var.data"), "v_pa"));
  expect_error_lines(
      l, {"run 0"},
      "Variable pa for fix membrane/pressure pressure must be an equal-style variable");
  Lmp l2(MPI_COMM_SELF);
  l2.cmd(scene(BOX, path("err-var.data"), "v_nope"));
  expect_error_lines(l2, {"run 0"},
                     "Variable nope for fix membrane/pressure pressure does not exist");
}

TEST(MembraneErrors, BadKeywordAndCaps)
{
  Mesh m = triangle();
  write_data(path("err-kw.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd("units si\natom_style hybrid sphere bond\nregion box block " + BOX +
        "\ncreate_box 1 box bond/types 1");
  expect_error_lines(l, {"fix press all membrane/pressure 500.0 bogus"},
                     "Unknown fix membrane/pressure keyword: bogus");
  expect_error_lines(l, {"fix press all membrane/pressure 500.0 caps 1.0 0.0"},
                     "caps: zlo 1 must be below zhi 0");
}

// a closed tetrahedron: counter-clockwise facets seen from outside run; the
// same facets listed inward (the last two atoms swapped) are an ERROR
TEST(MembraneErrors, InwardFacets)
{
  const double a = 1e-3;
  Mesh m;
  m.x = {{0, 0, 0}, {a, 0, 0}, {0, a, 0}, {0, 0, a}};
  m.bonds = {{1, 2}, {1, 3}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
  m.facets = {{1, 3, 2}, {1, 2, 4}, {1, 4, 3}, {2, 3, 4}};
  write_data(path("tet-out.data"), m, DBOX);
  for (auto &t : m.facets) std::swap(t[1], t[2]);
  write_data(path("tet-in.data"), m, DBOX);
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("tet-out.data"), "500.0"));
    l.cmd("thermo_style custom step f_press[5]\nrun 0");
    EXPECT_NEAR(l.var("f_press[5]"), a * a * a / 6, 1e-14 * a * a * a);
  }
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(BOX, path("tet-in.data"), "500.0"));
  expect_error_lines(
      l, {"run 0"},
      "Fix membrane/pressure press: the facets are oriented inward \\(enclosed volume "
      "-1.66667e-10 < 0\\)");
}

// delete_atoms of some, not all, nodes of a facet leaves facets that name
// missing atoms: an ERROR at the next run that says so
TEST(MembraneErrors, DeletedNodeOfAFacet)
{
  Mesh m = triangle();
  write_data(path("err-delete.data"), m, DBOX);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(BOX, path("err-delete.data"), "500.0"));
  l.cmd("run 0 post no");
  expect_error_lines(
      l, {"group one id 2", "delete_atoms group one bond yes", "run 0 post no"},
      "Fix membrane/pressure press: 1 facets but 2 stored copies instead of 3 per facet: "
      "some nodes of a facet were deleted");
}

// a pair style that computes node-node contacts needs their exclusion; with
// it, or with pair_style zero, the run goes on
TEST(MembraneErrors, NodeNodeContactsNotExcluded)
{
  Mesh m = triangle();
  write_data(path("err-exclude.data"), m, DBOX);
  const std::string pair = "pair_style gran/fazekas/history\npair_coeff * * 1e6 1.0 1e4 1.0 0.5";
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("err-exclude.data"), "500.0"));
    l.cmd(pair);
    expect_error_lines(
        l, {"run 0 post no"},
        "Fix membrane/pressure press: pair style gran/fazekas/history would compute "
        "contacts between membrane nodes of types 1 and 1, which overlap their lattice "
        "neighbours; exclude them: 'neigh_modify exclude type 1 1'");
  }
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("err-exclude.data"), "500.0"));
    l.cmd(pair + "\nneigh_modify exclude type 1 1\nrun 0 post no");
  }
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("err-exclude.data"), "500.0"));
    l.cmd(pair + "\ngroup nodes type 1\nneigh_modify exclude group nodes nodes\nrun 0 post no");
  }
  {
    // a group exclusion that leaves one node out does not cover the nodes
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(BOX, path("err-exclude.data"), "500.0"));
    l.cmd(pair + "\ngroup some id 1 2\nneigh_modify exclude group some some");
    expect_error_lines(l, {"run 0 post no"},
                       "Fix membrane/pressure press: pair style gran/fazekas/history would compute "
                       "contacts between membrane nodes of types 1 and 1");
  }
}
