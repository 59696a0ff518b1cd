// MEMBRANE: fix membrane/servo, the integral controller of the undrained
// test: its discrete law against the closed form, clamping, restart against
// a continuous run, and its ERRORs
#include "membrane_testing.h"

#include "exceptions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace membrane_testing;

namespace {

const double DT = 1e-3;

// one atom in a box, nothing moves; X = X0 (1 + a t) is a function of time
std::string scene()
{
  return "units si\natom_style sphere\nboundary f f f\nregion b block -1 1 -1 1 -1 1\n"
         "create_box 1 b\ncreate_atoms 1 single 0 0 0\ntimestep " +
      std::to_string(DT) + "\nvariable x equal 2.0*(1.0+0.5*time)\nthermo 0\n";
}

}    // namespace

// u_N = u0 + K dt sum_{n=1..N} (X_n - X0)/X0 = u0 + K a dt^2 N (N+1) / 2
TEST(MembraneServo, DiscreteIntegralLaw)
{
  Lmp l(MPI_COMM_WORLD);
  const double K = 40.0, u0 = 500.0, a = 0.5;
  const int N = 300;
  l.cmd(scene() + "fix srv all membrane/servo v_x initial 40.0 500.0\nrun " + std::to_string(N));
  const double expect = u0 + K * a * DT * DT * N * (N + 1) / 2.0;
  EXPECT_NEAR(l.var("f_srv"), expect, 1e-12 * expect);
  EXPECT_DOUBLE_EQ(l.var("f_srv[1]"), l.var("f_srv"));
  EXPECT_DOUBLE_EQ(l.var("f_srv[2]"), 2.0);                  // X0 at the first setup
  EXPECT_NEAR(l.var("f_srv[3]"), a * N * DT, 1e-14);         // last relative error
  EXPECT_NEAR(l.var("f_srv[4]"), expect - u0, 1e-12 * expect);
  // the target stays that of the first run
  l.cmd("run 10");
  EXPECT_DOUBLE_EQ(l.var("f_srv[2]"), 2.0);
}

// a negative gain drives u down to its min and holds it there
TEST(MembraneServo, ClampedAtMin)
{
  Lmp l(MPI_COMM_WORLD);
  l.cmd(scene() + "fix srv all membrane/servo v_x 2.0 -1e5 500.0 min 100.0\nrun 200");
  EXPECT_DOUBLE_EQ(l.var("f_srv"), 100.0);
  EXPECT_DOUBLE_EQ(l.var("f_srv[4]"), -400.0);
}

// run 150 + restart + 150 equals a continuous run of 300
TEST(MembraneServo, RestartEqualsContinuous)
{
  const std::string fix = "fix srv all membrane/servo v_x initial 40.0 500.0 max 1e6\n";
  double cont = 0.0;
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(scene() + fix + "run 300");
    cont = l.var("f_srv");
  }
  const std::string file = "servo-" + std::to_string(nranks()) + ".restart";
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(scene() + fix + "run 150\nwrite_restart " + file);
  }
  Lmp l(MPI_COMM_WORLD);
  l.cmd("units si\natom_style sphere\nread_restart " + file + "\ntimestep " + std::to_string(DT) +
        "\nvariable x equal 2.0*(1.0+0.5*time)\nthermo 0\n" + fix + "run 150");
  EXPECT_DOUBLE_EQ(l.var("f_srv"), cont);
  EXPECT_DOUBLE_EQ(l.var("f_srv[2]"), 2.0);    // the target from the file, not the new start
  EXPECT_NEAR(l.var("f_srv[4]"), cont - 500.0, 1e-9);
}

TEST(MembraneServo, Errors)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + "variable s atom x\n");
  expect_error(l, "fix s all membrane/servo v_x initial 1.0", "Illegal fix membrane/servo");
  expect_error(l, "fix s all membrane/servo x initial 1.0 0.0",
               "Fix membrane/servo: the measured quantity must be a variable v_name, not x");
  expect_error(l, "fix s all membrane/servo v_x 0.0 1.0 0.0",
               "Fix membrane/servo: the target must not be 0");
  expect_error(l, "fix s all membrane/servo v_x 1.0 1.0 0.0 min 1 max 0",
               "Fix membrane/servo: min 1 must be below max 0");
  expect_error(l, "fix s all membrane/servo v_x 1.0 1.0 -5.0 min 0",
               "Fix membrane/servo: the start value -5 is outside");
  expect_error(l, "fix s all membrane/servo v_x 1.0 1.0 0.0 often 2",
               "Fix membrane/servo: unknown keyword often");
  l.cmd("fix s all membrane/servo v_nothing 1.0 1.0 0.0");
  expect_error(l, "run 1", "Fix membrane/servo: variable nothing does not exist");
  l.cmd("unfix s\nfix s all membrane/servo v_s 1.0 1.0 0.0");
  expect_error(l, "run 1", "Fix membrane/servo: variable s must be an equal-style variable");
  l.cmd("unfix s\nvariable zero equal 0.0*time\nfix s all membrane/servo v_zero initial 1.0 0.0");
  expect_error(l, "run 1", "the initial value of variable zero is 0");
}
