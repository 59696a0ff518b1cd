// MEMBRANE: fix membrane/nve is fix nve to the last bit, on 1, 2 and 4 ranks
// with nodes migrating and re-sorted, across runs whose atoms were re-sorted
// in between, and with per-type masses; its ERRORs.
#include "membrane_geometry.h"

#include "input.h"
#include "neighbor.h"

#include <gtest/gtest.h>

using namespace membrane_testing;
using namespace membrane_geometry;

namespace {

std::string datafile()
{
  return path("nve-np" + std::to_string(nranks()) + ".data");
}

void make_data()
{
  moving_cylinder(datafile());
}

std::string head(MPI_Comm comm)
{
  const std::string procs = seam_processors(comm);
  // every other node in group odd, interleaved in memory with the rest;
  // atoms re-sorted every 20 steps and lists rebuilt when needed
  return "variable p equal 500.0+0.5*step\nvariable zlo equal 0.6e-3\n"
         "variable zhi equal 3.4e-3+1e-7*step\n" +
      procs +
      scene("-5e-3 5e-3 -5e-3 5e-3 -2e-3 7e-3", datafile(), "v_p", "membrane 0.5 1e-3", "f f f",
            " caps v_zlo v_zhi") +
      "atom_modify sort 20 0.0\nneigh_modify every 1 delay 0 check yes\n"
      "group odd id 1:100000:2\ngroup even subtract all odd\n"
      "compute pr all property/atom proc\n";
}

struct State {
  std::vector<double> x, v, f;
};

State state(Lmp &l)
{
  return {l.gather("x", 3), l.gather("v", 3), l.gather("f", 3)};
}

// odd: fix nve or fix membrane/nve; even always fix nve
std::string integrators(const std::string &odd)
{
  return "fix i1 odd " + odd + "\nfix i2 even nve\n";
}

void expect_same(const State &a, const State &b, const std::string &what)
{
  SCOPED_TRACE(what);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(max_abs_diff(a.x, b.x), 0.0);
  EXPECT_EQ(max_abs_diff(a.v, b.v), 0.0);
  EXPECT_EQ(max_abs_diff(a.f, b.f), 0.0);
}

std::vector<double> procs_of(Lmp &l)
{
  std::vector<double> p(l.lmp->atom->natoms);
  lammps_gather(l.lmp, "c_pr", 1, 1, p.data());
  return p;
}

}    // namespace

TEST(MembraneNVE, SameAsFixNVEWithAtomsMigratingAndResorted)
{
  make_data();
  State ref, mine;
  int moved = 0;
  for (const std::string odd : {"nve", "membrane/nve"}) {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD) + integrators(odd));
    l.cmd("run 0");
    auto p0 = procs_of(l);
    l.cmd("run 1000");
    auto p1 = procs_of(l);
    moved = 0;
    for (size_t i = 0; i < p0.size(); ++i) moved += (p0[i] != p1[i]);
    // the lists were rebuilt during the run
    EXPECT_GT(l.lmp->neighbor->ncalls, 2);
    (odd == "nve" ? ref : mine) = state(l);
  }
  if (nranks() > 1) EXPECT_GT(moved, 2);
  if (rank() == 0) {
    expect_same(ref, mine, std::to_string(nranks()) + " ranks");
    EXPECT_GT(max_abs(mine.v), 0.01);    // the run did something
  }
}

// a run with no neighbour build after its setup's (LAMMPS counts the builds
// from 0 after each setup), atoms displaced and so re-sorted at the next
// run's setup, whose count is again 0 at the first step: the list must be
// made again there (the fix's init), not kept
TEST(MembraneNVE, NewListAfterAtomsResortedBetweenRuns)
{
  make_data();
  State ref, mine;
  for (const std::string odd : {"nve", "membrane/nve"}) {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD) + "atom_modify sort 1000 0.0\n" + integrators(odd));
    l.cmd("run 2");
    EXPECT_EQ(l.lmp->neighbor->ncalls, 0);
    const auto *tag = l.lmp->atom->tag;
    std::vector<LAMMPS_NS::tagint> before(tag, tag + l.lmp->atom->nlocal);
    l.cmd("displace_atoms odd random 4e-4 4e-4 4e-4 31 units box");
    l.cmd("run 2");
    EXPECT_EQ(l.lmp->neighbor->ncalls, 0);
    tag = l.lmp->atom->tag;
    std::vector<LAMMPS_NS::tagint> after(tag, tag + l.lmp->atom->nlocal);
    int moved = (before != after), anymoved = 0;
    MPI_Allreduce(&moved, &anymoved, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    EXPECT_EQ(anymoved, 1);    // the atoms are in another order than the list made in run 1
    l.cmd("run 200");
    (odd == "nve" ? ref : mine) = state(l);
  }
  if (rank() == 0) expect_same(ref, mine, "runs split, atoms displaced between them");
}

// per-type masses (no rmass): a Lennard-Jones liquid, atoms crossing the
// periodic box and the ranks
TEST(MembraneNVE, PerTypeMass)
{
  State ref, mine;
  for (const std::string odd : {"nve", "membrane/nve"}) {
    Lmp l(MPI_COMM_WORLD);
    l.cmd("units lj\natom_style atomic\natom_modify map array sort 20 0.0\nlattice fcc 0.8\n"
          "region box block 0 6 0 6 0 6\ncreate_box 1 box\ncreate_atoms 1 box\nmass 1 1.0\n"
          "velocity all create 2.0 87 loop geom\npair_style lj/cut 2.5\npair_coeff 1 1 1.0 1.0\n"
          "neigh_modify every 1 delay 0 check yes\ngroup odd id 1:100000:2\n"
          "group even subtract all odd\n" +
          integrators(odd));
    ASSERT_EQ(l.lmp->atom->rmass, nullptr);
    l.cmd("run 300");
    EXPECT_GT(l.lmp->neighbor->ncalls, 5);
    (odd == "nve" ? ref : mine) = state(l);
  }
  if (rank() == 0) expect_same(ref, mine, "per-type mass");
}

// keyword sphere against fix nve/sphere: rotating spheres of the package's
// law (friction, so torques), overlapping from the start, periodic in x and
// y, re-sorted every 20 steps, crossing the ranks; x, v, f and omega to the
// last bit
TEST(MembraneNVE, SphereSameAsFixNVESphere)
{
  State ref, mine;
  std::vector<double> wref, wmine;
  for (const std::string odd : {"nve/sphere", "membrane/nve sphere"}) {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(membrane_testing::sphere_lattice() +
          "atom_modify sort 20 0.0\n"
          "variable w atom 300*cos(0.9*id)\nset group all omega v_w v_w 0\n"
          "pair_style gran/fazekas/history\npair_coeff * * 1e6 1.0 1e4 1.0 0.5\n"
          "neighbor 0.2e-3 bin\nneigh_modify every 1 delay 0 check yes\ntimestep 1e-6\n"
          "group even subtract all odd\nfix i1 odd " +
          odd + "\nfix i2 even nve/sphere");
    l.cmd("run 600");
    EXPECT_GT(l.lmp->neighbor->ncalls, 2);
    (odd == "nve/sphere" ? ref : mine) = state(l);
    (odd == "nve/sphere" ? wref : wmine) = l.gather("omega", 3);
  }
  if (rank() == 0) {
    expect_same(ref, mine, "sphere, " + std::to_string(nranks()) + " ranks");
    EXPECT_EQ(max_abs_diff(wref, wmine), 0.0);
    EXPECT_GT(max_abs(wmine), 1.0);    // the spheres do rotate
  }
}

TEST(MembraneNVE, Errors)
{
  make_data();
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD));
    expect_error(
        l, "fix i1 odd membrane/nve 1.0",
        "Illegal fix membrane/nve command: unknown keyword 1.0 \\(the only one is sphere\\)");
    expect_error(l, "fix i1 odd membrane/nve sphere sphere",
                 "Illegal fix membrane/nve command: at most one keyword \\(sphere\\), got 2");
    l.cmd("set group odd diameter 0.0");
    l.cmd("fix i1 odd membrane/nve sphere");
    expect_error(l, "run 0",
                 "Fix membrane/nve sphere requires extended particles: [0-9]+ atoms of group odd "
                 "have radius 0");
  }
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd("units lj\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box");
    expect_error(
        l, "fix i1 all membrane/nve sphere",
        "Fix membrane/nve sphere requires atom attributes radius, rmass, omega and torque");
  }
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD) + "group dyn dynamic all region box\nfix i1 dyn membrane/nve");
    expect_error(l, "run 1", "Fix membrane/nve does not allow use with a dynamic group");
  }
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD) + "fix i1 all membrane/nve\nrun_style respa 2 2");
    expect_error(l, "run 1", "Fix membrane/nve does not support run_style respa");
  }
}
