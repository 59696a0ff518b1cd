// Energy bookkeeping of pair gran/fazekas/history (issue 7): the elastic
// energy it tallies (eng_vdwl = 2/5 kn delta^5/2 + 1/2 kt |xi|^2) and the
// energy its contacts dissipate (pair_style ... dissipation yes, compute pair).
//  - no damping, no friction: kinetic + elastic energy is conserved over a
//    collision to the integrator's order (the error falls ~4x when dt halves);
//  - damping and friction, an oblique collision of spinning spheres:
//    kinetic (translation + rotation) + elastic + dissipated energy is
//    conserved to the integrator's order, and after the collision the
//    dissipated energy is the kinetic energy lost;
//  - the same on 2 and 4 ranks with the pair across the rank boundary, newton
//    on and off (the tally counts each pair once);
//  - the dissipated energy goes on through write_restart/read_restart.
#include "membrane_testing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

using membrane_testing::Lmp;

namespace {
const double PI = 3.14159265358979323846;
const double D = 0.9e-3, RHO = 7500.0;
const double MASS = RHO * PI / 6.0 * D * D * D;

std::string num(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

struct Collision {
  double gn = 0.0, gt = 0.0, mu = 0.0;
  double v = 0.8;       // approach speed along x (each sphere v/2)
  double b = 0.0;       // impact parameter (y offset, m)
  double spin = 0.0;    // spin of sphere 1 about z (rad/s)
  double dt = 1e-6;
  std::string newton = "on";
};

// oblique, with spin, normal and tangential dashpots and a sliding contact
Collision damped_oblique()
{
  Collision c;
  c.gn = 1.0;
  c.gt = 1.0;
  c.mu = 0.5;
  c.b = 0.45e-3;
  c.spin = 300.0;
  return c;
}

// two equal spheres approaching along x, touching at x = 0; the energies of
// every step of the collision
struct Energies {
  double e0 = 0.0;          // total at the start (kinetic, no contact)
  double maxerr = 0.0;      // max |E_total - e0| over the run
  double ke_end = 0.0;      // kinetic (translation + rotation) at the end
  double diss_end = 0.0;    // dissipated energy at the end
  double el_max = 0.0;      // largest elastic energy seen
};

void setup(Lmp &l, const Collision &c)
{
  l.cmd("units si\natom_style sphere\natom_modify map array\nboundary f f f\nprocessors * 1 "
        "1\nnewton " +
        c.newton +
        "\ncomm_modify vel yes\nregion box block -0.004 0.004 -0.004 0.004 -0.004 0.004\n"
        "create_box 1 box");
  // on several ranks the box splits at x = 0, between the two spheres; they
  // are 2 x 10 um apart along x from touching
  const double half = 0.5 * sqrt(D * D - c.b * c.b) + 1e-5;
  l.cmd("create_atoms 1 single " + num(-half) + " " + num(-0.5 * c.b) + " 0 units box");
  l.cmd("create_atoms 1 single " + num(half) + " " + num(0.5 * c.b) + " 0 units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("pair_style gran/fazekas/history dissipation yes");
  l.cmd("pair_coeff * * 1e6 " + num(c.gn) + " 1e4 " + num(c.gt) + " " + num(c.mu));
  l.cmd("neighbor 2e-4 bin\nneigh_modify delay 0 every 1 check yes");
  l.cmd("velocity all set 0 0 0 units box");
  l.cmd("group one id 1\ngroup two id 2");
  l.cmd("velocity one set " + num(0.5 * c.v) + " 0 0 units box");
  l.cmd("velocity two set " + num(-0.5 * c.v) + " 0 0 units box");
  if (c.spin != 0.0) l.cmd("set group one omega 0 0 " + num(c.spin));
  l.cmd("fix nve all nve/sphere\ntimestep " + num(c.dt));
  l.cmd("compute erot all erotate/sphere\ncompute diss all pair gran/fazekas/history");
  l.cmd("thermo_style custom step ke c_erot pe c_diss[1]\nthermo 100000000");
}

Energies collide(const Collision &c, int nsteps_at_1us = 150)
{
  Lmp l(MPI_COMM_WORLD);
  setup(l, c);
  l.cmd("run 0 post no");
  Energies e;
  e.e0 = l.var("ke+c_erot");
  const int nsteps = (int) lround(nsteps_at_1us * 1e-6 / c.dt);
  for (int s = 0; s < nsteps; s++) {
    l.cmd("run 1 pre no post no");
    const double el = l.var("pe");
    const double tot = l.var("ke+c_erot") + el + l.var("c_diss[1]");
    e.maxerr = std::max(e.maxerr, fabs(tot - e.e0));
    e.el_max = std::max(e.el_max, el);
  }
  e.ke_end = l.var("ke+c_erot");
  e.diss_end = l.var("c_diss[1]");
  EXPECT_EQ(l.var("pe"), 0.0) << "the spheres must have separated";
  return e;
}
// the collision at dt = 1 us (e1) and 0.5 us (e2), for the order of the error
void collide_at_two_dt(Collision c, Energies &e1, Energies &e2)
{
  c.dt = 1e-6;
  e1 = collide(c);
  c.dt = 0.5e-6;
  e2 = collide(c);
}
}    // namespace

TEST(ContactEnergy, ElasticCollisionConservesEnergySecondOrder)
{
  Energies e1, e2;
  collide_at_two_dt(Collision(), e1, e2);
  if (membrane_testing::rank() == 0)
    printf("elastic head-on: E0 %.6e J, max elastic %.3e J, max |dE|/E0 %.3e (dt 1us) %.3e "
           "(0.5us), ratio %.2f; dissipated %.1e\n",
           e1.e0, e1.el_max, e1.maxerr / e1.e0, e2.maxerr / e2.e0, e1.maxerr / e2.maxerr,
           e1.diss_end);
  // the elastic energy is tallied: at the peak it holds most of the kinetic energy
  EXPECT_GT(e1.el_max, 0.9 * e1.e0);
  EXPECT_LT(e1.maxerr / e1.e0, 1e-3);
  // velocity Verlet: the energy error of a collision is O(dt^2)
  EXPECT_GT(e1.maxerr / e2.maxerr, 3.0);
  EXPECT_LT(e1.maxerr / e2.maxerr, 5.5);
  // nothing dissipates without dashpots and friction (exactly 0 in the
  // default build; compiled with FMA, -march=native, the tally's terms
  // cancel to round-off only: 6e-25 J = 1e-18 E0 measured; a dissipating
  // law would give >= 1e-6 E0); the kinetic energy comes back, up to the
  // integrator's error, which is O(dt^2)
  EXPECT_LE(fabs(e1.diss_end), 1e-12 * e1.e0);
  const double r1 = fabs(e1.ke_end - e1.e0), r2 = fabs(e2.ke_end - e2.e0);
  if (membrane_testing::rank() == 0)
    printf("elastic head-on: kinetic energy after the collision - before: %.3e E0 (dt 1us) %.3e "
           "(0.5us)\n",
           r1 / e1.e0, r2 / e2.e0);
  EXPECT_LT(r1, 1e-4 * e1.e0);
  EXPECT_GT(r1 / r2, 3.0);
}

TEST(ContactEnergy, DampedFrictionalCollisionBalance)
{
  // oblique, with spin, normal and tangential dashpots and a sliding contact
  Energies e1, e2;
  collide_at_two_dt(damped_oblique(), e1, e2);
  if (membrane_testing::rank() == 0)
    printf("damped oblique: E0 %.6e J, dissipated %.6e J (%.1f %%), max |E-E0|/E0 %.3e (dt 1us) "
           "%.3e (0.5us), ratio %.2f\n",
           e1.e0, e1.diss_end, 100.0 * e1.diss_end / e1.e0, e1.maxerr / e1.e0, e2.maxerr / e2.e0,
           e1.maxerr / e2.maxerr);
  EXPECT_GT(e1.diss_end, 0.02 * e1.e0);
  // after the collision: dissipated = kinetic energy lost, within the balance's error
  EXPECT_NEAR(e1.e0 - e1.ke_end, e1.diss_end, e1.maxerr + 1e-12 * e1.e0);
  // the balance closes to the integrator's order, which is first order in dt
  // with velocity-dependent forces: LAMMPS's velocity Verlet evaluates them
  // with the half-step velocities (the dashpots' power is tallied with the
  // velocities the forces used).  The error is a small fraction of the
  // dissipated energy and halves with dt.
  EXPECT_LT(e1.maxerr, 0.1 * e1.diss_end);
  EXPECT_GT(e1.maxerr / e2.maxerr, 1.7);
  EXPECT_LT(e1.maxerr / e2.maxerr, 2.6);
}

TEST(ContactEnergy, SameOnAnyRanksAndNewton)
{
  Collision c = damped_oblique();
  c.newton = "on";
  const Energies on = collide(c);
  c.newton = "off";
  const Energies off = collide(c);
  // reference on one rank
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  MPI_Comm self;
  MPI_Comm_split(MPI_COMM_WORLD, me, 0, &self);
  Energies ref;
  {
    c.newton = "on";
    Lmp l(self);
    setup(l, c);
    l.cmd("run 150");
    ref.diss_end = l.var("c_diss[1]");
    ref.ke_end = l.var("ke+c_erot");
  }
  MPI_Comm_free(&self);
  if (me == 0)
    printf("%d rank(s): dissipated %.17g (newton on) %.17g (off), 1 rank %.17g\n", nprocs,
           on.diss_end, off.diss_end, ref.diss_end);
  EXPECT_NEAR(on.diss_end, ref.diss_end, 1e-12 * ref.diss_end);
  EXPECT_NEAR(off.diss_end, ref.diss_end, 1e-12 * ref.diss_end);
  EXPECT_NEAR(on.ke_end, ref.ke_end, 1e-12 * ref.ke_end);
}

TEST(ContactEnergy, DissipationGoesOnThroughRestart)
{
  Collision c = damped_oblique();
  const std::string file =
      "contact_energy_" + std::to_string(membrane_testing::rank()) + ".restart";
  double split = 0.0, mid = 0.0;
  {
    Lmp l(MPI_COMM_SELF);
    setup(l, c);
    l.cmd("run 80");    // in the middle of the contact
    mid = l.var("c_diss[1]");
    l.cmd("write_restart " + file);
    l.cmd("run 70");
    split = l.var("c_diss[1]");
  }
  double restarted = 0.0;
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd("read_restart " + file);
    l.cmd("neighbor 2e-4 bin\nneigh_modify delay 0 every 1 check yes\ncomm_modify vel yes");
    l.cmd("fix nve all nve/sphere\ntimestep 1e-6");
    l.cmd("compute erot all erotate/sphere\ncompute diss all pair gran/fazekas/history");
    l.cmd("thermo_style custom step ke c_erot pe c_diss[1]\nthermo 100000000");
    l.cmd("run 0 post no");
    EXPECT_EQ(l.var("c_diss[1]"), mid) << "the restart carries the energy dissipated so far";
    l.cmd("run 70");
    restarted = l.var("c_diss[1]");
  }
  if (!getenv("MEMBRANE_TEST_KEEP")) std::remove(file.c_str());
  EXPECT_GT(mid, 0.0);
  EXPECT_GT(split, mid);
  EXPECT_NEAR(restarted, split, 1e-12 * split);
}
