// MEMBRANE: compute membrane/guard (what the run-away guard checks) against
// LAMMPS's own measures of the same numbers: the largest overlap against
// compute pair/local (its own neighbour list and the pair style's single())
// reduced by max, the largest speed against an atom-style variable reduced by
// max, on 1, 2 and 4 ranks with pairs across the ranks and the periodic
// boundaries, newton on and off, a group, pair gran/fazekas/history and pair
// granular; the non-finite count; its ERRORs.
#include "membrane_testing.h"

#include "neighbor.h"

#include <gtest/gtest.h>

#include <string>

using membrane_testing::expect_error;
using membrane_testing::Lmp;

namespace {

// membrane_testing::sphere_lattice() with newton on or off and one of the two
// pair styles; the guard's numbers and LAMMPS's own beside them
std::string scene(const std::string &newton, const std::string &pair)
{
  std::string s = membrane_testing::sphere_lattice("newton " + newton + "\n");
  if (pair == "fazekas")
    s += "pair_style gran/fazekas/history\npair_coeff * * 1e6 1.0 1e4 1.0 0.5\n";
  else
    s += "pair_style granular\npair_coeff * * fazekas 1e6 1.0 damping fazekas tangential fazekas "
         "1e4 1.0 0.5\n";
  // the overlap's column of compute pair/local: p6 of gran/fazekas/history's
  // single(), p13 of pair granular's
  const std::string pov = pair == "fazekas" ? "p6" : "p13";
  s += "neighbor 0.2e-3 bin\nneigh_modify every 1 delay 0 check yes\n"
       "fix 1 all nve/sphere\ntimestep 1e-6\n"
       "compute g all membrane/guard\ncompute godd odd membrane/guard\n"
       "compute pl all pair/local " +
      pov + "\ncompute plodd odd pair/local " + pov +
      "\n"
      "compute omax all reduce max c_pl inputs local\n"
      "compute omaxodd odd reduce max c_plodd inputs local\n"
      "variable speed atom sqrt(vx*vx+vy*vy+vz*vz)\n"
      "compute vmax all reduce max v_speed\ncompute vmaxodd odd reduce max v_speed\n"
      "thermo_style custom step c_g[1] c_g[2] c_g[3] c_omax c_vmax c_godd[2] c_godd[3] "
      "c_omaxodd c_vmaxodd\nthermo 50\n";
  return s;
}

// the overlaps to the rounding of a periodic image's coordinates (with newton
// off a pair across a boundary is in the lists of both atoms, each with the
// other's image: compute pair/local takes one of them, the guard both; 1e-15 m
// is a thousand times the rounding of a coordinate of 6 mm, the overlaps are
// >= 1e-6 m), the speeds exactly
void expect_same_as_lammps(Lmp &l)
{
  EXPECT_EQ(l.var("c_g[1]"), 0.0);
  EXPECT_GT(l.var("c_g[3]"), 1e-6);    // some spheres do overlap
  EXPECT_NEAR(l.var("c_g[3]"), l.var("c_omax"), 1e-15);
  EXPECT_EQ(l.var("c_g[2]"), l.var("c_vmax"));
  EXPECT_GT(l.var("c_godd[3]"), 1e-6);
  EXPECT_NEAR(l.var("c_godd[3]"), l.var("c_omaxodd"), 1e-15);
  EXPECT_EQ(l.var("c_godd[2]"), l.var("c_vmaxodd"));
}

}    // namespace

TEST(MembraneGuard, SameAsPairLocalAndAtomVariables)
{
  for (const std::string pair : {"fazekas", "granular"})
    for (const std::string newton : {"on", "off"}) {
      SCOPED_TRACE("pair " + pair + ", newton " + newton);
      Lmp l;
      l.cmd(scene(newton, pair));
      l.cmd("run 0");
      expect_same_as_lammps(l);
      // the spheres move, pairs cross the ranks and the periodic
      // boundaries, the list is rebuilt
      l.cmd("run 400");
      EXPECT_GT(l.lmp->neighbor->ncalls, 1);
      expect_same_as_lammps(l);
    }
}

TEST(MembraneGuard, CountsNonFiniteAtoms)
{
  Lmp l;
  l.cmd(scene("on", "fazekas"));
  // atom 8 (even, so not in group odd) given an infinite velocity
  l.cmd("variable big atom 1e300*1e300\ngroup eight id 8\nset group eight vx v_big\n"
        "group rest subtract all eight\ncompute vmaxrest rest reduce max v_speed\n"
        "thermo_style custom step c_g[1] c_g[2] c_godd[1] c_vmaxrest\nrun 0");
  EXPECT_EQ(l.var("c_g[1]"), 1.0);
  EXPECT_EQ(l.var("c_godd[1]"), 0.0);
  // the speed is that of the other atoms
  EXPECT_EQ(l.var("c_g[2]"), l.var("c_vmaxrest"));
}

TEST(MembraneGuard, Errors)
{
  {
    Lmp l;
    l.cmd(scene("on", "fazekas"));
    expect_error(l, "compute bad all membrane/guard extra",
                 "Compute membrane/guard: expected 'compute ID group membrane/guard', got 4");
    l.cmd("pair_style lj/cut 1e-3\npair_coeff * * 1e-20 1e-3");
    expect_error(l, "run 0",
                 "Compute membrane/guard requires a granular pair style .* not pair "
                 "style lj/cut");
    l.cmd("pair_style hybrid/overlay gran/fazekas/history lj/cut 1e-3\n"
          "pair_coeff * * gran/fazekas/history 1e6 1.0 1e4 1.0 0.5\n"
          "pair_coeff * * lj/cut 1e-20 1e-3");
    expect_error(l, "run 0", "Compute membrane/guard does not work with pair style hybrid/overlay");
    l.cmd("pair_style none");
    expect_error(l, "run 0", "Compute membrane/guard requires a pair style");
  }
  {
    Lmp l;
    l.cmd("units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box");
    expect_error(l, "compute bad all membrane/guard",
                 "Compute membrane/guard requires atom attribute radius");
  }
}
