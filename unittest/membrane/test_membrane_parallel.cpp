// MEMBRANE: the membrane on 1, 2 and 4 MPI ranks gives the serial result
// (seam and facets split across ranks, nodes migrating), and a restart in the
// middle or a write_data/read_data round trip continues the same run.
#include "membrane_geometry.h"

#include "neighbor.h"

#include <gtest/gtest.h>

#include <iostream>

using namespace membrane_testing;
using namespace membrane_geometry;

namespace {

const int NSTEP = 1000;

std::string datafile()
{
  return path("par-np" + std::to_string(nranks()) + ".data");
}

// a jittered, moving cylinder: N = 38 nodes per ring, 11 rings
void make_data()
{
  moving_cylinder(datafile());
}

// the seam (theta = 0, y = 0, x > 0) lies on a processor boundary for 2 and 4 ranks
std::string procs(MPI_Comm comm)
{
  return seam_processors(comm);
}

std::string head(MPI_Comm comm, const std::string &bond = "membrane 0.5 1e-3")
{
  return "variable p equal 500.0+0.5*step\nvariable zlo equal 0.6e-3\n"
         "variable zhi equal 3.4e-3+1e-7*step\n" +
      procs(comm) +
      scene("-5e-3 5e-3 -5e-3 5e-3 -2e-3 7e-3", datafile(), "v_p", bond, "f f f",
            " caps v_zlo v_zhi");
}

const std::string tail = "fix_modify press energy yes virial yes\n"
                         "neigh_modify every 1 delay 0 check yes\nfix nve all nve\n"
                         "thermo_style custom step pe ke press f_press[1] f_press[2] f_press[3] "
                         "f_press[4] f_press[5]\nthermo 100\n";

struct State {
  std::vector<double> x, v, f, out;
};

State state(Lmp &l)
{
  State s{l.gather("x", 3), l.gather("v", 3), l.gather("f", 3), {}};
  for (const char *q : {"pe", "ke", "press", "f_press[1]", "f_press[2]", "f_press[3]", "f_press[4]",
                        "f_press[5]", "f_press"})
    s.out.push_back(l.var(q));
  return s;
}

std::vector<double> procs_of(Lmp &l)
{
  std::vector<double> p(l.lmp->atom->natoms);
  lammps_gather(l.lmp, "c_pr", 1, 1, p.data());
  return p;
}

void compare(const State &a, const State &b, const std::string &what)
{
  SCOPED_TRACE(what);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_LT(max_abs_diff(a.x, b.x), 1e-15);    // positions ~ 3e-3 m
  EXPECT_LT(max_abs_diff(a.v, b.v), 1e-12 * max_abs(a.v));
  EXPECT_LT(max_abs_diff(a.f, b.f), 1e-11 * max_abs(a.f));
  for (size_t k = 0; k < a.out.size(); ++k)
    EXPECT_NEAR(a.out[k], b.out[k], 1e-11 * std::abs(a.out[k]) + 1e-16) << "output " << k;
}

}    // namespace

TEST(MembraneParallel, SameAsSerialRestartAndDataFile)
{
  make_data();
  const int me = rank();

  State serial;
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(head(MPI_COMM_SELF) + tail);
    // split like the runs below: the dashpot forces at a run's setup use the
    // full-step velocities v(t), inside a run the half-step v(t+dt/2) of
    // velocity Verlet, so a split run differs from a continuous one by
    // O(gs*dt) (LAMMPS behaviour for every velocity-dependent force; see the
    // test ConservativeRestartEqualsContinuous)
    l.cmd("run " + std::to_string(NSTEP / 2));
    l.cmd("run " + std::to_string(NSTEP / 2));
    serial = state(l);
  }

  // all ranks, continuous
  State par;
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(head(MPI_COMM_WORLD) + tail);
    l.cmd("compute pr all property/atom proc\nrun 0");
    auto proc0 = procs_of(l);
    l.cmd("run " + std::to_string(NSTEP / 2));
    l.cmd("write_restart " + path("par-np" + std::to_string(nranks()) + ".restart"));
    l.cmd("write_data " + path("par-np" + std::to_string(nranks()) + ".mid.data") + " nocoeff");
    l.cmd("run " + std::to_string(NSTEP / 2));
    par = state(l);
    if (nranks() > 1) {
      // the seam is split: ring neighbours k = N-1 and k = 1 of node 0 of
      // the first ring (y < 0 and y > 0) start on different ranks
      const int N = 38;
      EXPECT_NE(proc0[N - 1], proc0[1]);
      // and nodes moved between ranks, taking their facets along
      auto proc1 = procs_of(l);
      int moved = 0;
      for (size_t i = 0; i < proc0.size(); ++i) moved += (proc0[i] != proc1[i]);
      EXPECT_GT(moved, 2);
      if (rank() == 0)
        std::cerr << "[ INFO ] " << moved << " of " << proc0.size() << " nodes changed rank\n";
    }
  }

  // restart in the middle
  State rst;
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd("variable p equal 500.0+0.5*step\nvariable zlo equal 0.6e-3\n"
          "variable zhi equal 3.4e-3+1e-7*step\n");
    l.cmd("read_restart " + path("par-np" + std::to_string(nranks()) + ".restart"));
    l.cmd("comm_modify vel yes\n"
          "fix press all membrane/pressure v_p caps v_zlo v_zhi\n" +
          tail);
    l.cmd("run " + std::to_string(NSTEP / 2));
    rst = state(l);
  }

  // write_data in the middle, read back with the Facets section
  State dat;
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd("variable p equal 500.0+0.5*step\nvariable zlo equal 0.6e-3\n"
          "variable zhi equal 3.4e-3+1e-7*step\n" +
          procs(MPI_COMM_WORLD) +
          scene("-5e-3 5e-3 -5e-3 5e-3 -2e-3 7e-3",
                path("par-np" + std::to_string(nranks()) + ".mid.data"), "v_p", "membrane 0.5 1e-3",
                "f f f", " caps v_zlo v_zhi"));
    l.cmd("reset_timestep " + std::to_string(NSTEP / 2) + "\n" + tail);
    l.cmd("run " + std::to_string(NSTEP / 2));
    dat = state(l);
  }

  if (me == 0) {
    compare(serial, par, "serial vs " + std::to_string(nranks()) + " ranks");
    compare(par, rst, "continuous vs restart");
    compare(par, dat, "continuous vs write_data/read_data");
    // the run did something: the membrane shrank under the pressure
    EXPECT_GT(max_abs(par.v), 0.01);
  }
}

// without the dashpot the split is invisible: a restart in the middle gives
// the continuous run to round-off; with it, the split changes the run by
// O(gs*dt) only
TEST(MembraneParallel, ConservativeRestartEqualsContinuous)
{
  make_data();
  if (rank() != 0) return;
  for (const std::string gs : {"0.0", "1e-3"}) {
    const std::string bond = "membrane 0.5 " + gs;
    State cont, rst;
    {
      Lmp l(MPI_COMM_SELF);
      l.cmd(head(MPI_COMM_SELF, bond) + tail);
      l.cmd("run " + std::to_string(NSTEP));
      cont = state(l);
    }
    {
      Lmp l(MPI_COMM_SELF);
      l.cmd(head(MPI_COMM_SELF, bond) + tail);
      l.cmd("run " + std::to_string(NSTEP / 2));
      l.cmd("write_restart " + path("cons-np" + std::to_string(nranks()) + ".restart"));
    }
    {
      Lmp l(MPI_COMM_SELF);
      l.cmd("variable p equal 500.0+0.5*step\nvariable zlo equal 0.6e-3\n"
            "variable zhi equal 3.4e-3+1e-7*step\n");
      l.cmd("read_restart " + path("cons-np" + std::to_string(nranks()) + ".restart"));
      l.cmd("comm_modify vel yes\nfix press all membrane/pressure v_p caps v_zlo v_zhi\n" + tail);
      l.cmd("run " + std::to_string(NSTEP / 2));
      rst = state(l);
    }
    if (gs == "0.0") {
      compare(cont, rst, "gs = 0: continuous vs restart");
    } else {
      const double d = max_abs_diff(cont.x, rst.x);
      EXPECT_GT(d, 1e-15);    // the split is seen ...
      EXPECT_LT(d, 1e-8);     // ... at the O(gs*dt) level only (4e-10 m here)
    }
  }
}

// minimize re-neighbours (and sorts the atoms) between its force evaluations:
// the facets must follow (min_pre_neighbor), so the forces of the minimizer's
// last step are those computed from scratch at the same positions
TEST(MembraneParallel, MinimizeAcrossReneighboring)
{
  make_data();
  Lmp l(MPI_COMM_WORLD);
  l.cmd(head(MPI_COMM_WORLD, "membrane 0.5 0.0"));
  // damped dynamics (fire): it needs no energy that matches the forces
  l.cmd("atom_modify sort 1 1e-3\nneigh_modify every 1 delay 0 check no\n"
        "thermo_style custom step pe f_press[5]\ntimestep 1e-5\n"
        "min_style fire\nminimize 0 0 60 600");
  EXPECT_GT(l.lmp->neighbor->ncalls, 20);    // it did re-neighbour during the minimization
  const auto fmin = l.gather("f", 3);
  l.cmd("run 0");
  const auto f = l.gather("f", 3);
  double fmax = 0.0;
  for (double v : f) fmax = std::max(fmax, std::abs(v));
  EXPECT_GT(fmax, 0.0);
  EXPECT_LT(max_abs_diff(fmin, f), 1e-12 * fmax);
}
