// Tests of fix platen (src/MEMBRANE/fix_platen.cpp) and of the hard cylinder
// (fix wall/gran zcylinder) used in the preparation.  Physics is checked
// against closed-form answers; see doc/fix_platen.rst for the model.
#include "membrane_testing.h"

#include "exceptions.h"
#include "fix.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

using membrane_testing::expect_error;
using membrane_testing::Lmp;

namespace {

constexpr double PI = 3.14159265358979323846;

std::string num(double x)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

// one sphere of radius R, density RHO in a closed box of half width L
constexpr double R = 0.5e-3;
constexpr double RHO = 7500.0;
const double MASS = RHO * 4.0 / 3.0 * PI * R * R * R;

std::string scene(double L = 0.01, const std::string &extra = "")
{
  return "units si\natom_style sphere\natom_modify map array\nboundary f f f\n" + extra +
      "region box block " + num(-L) + " " + num(L) + " " + num(-L) + " " + num(L) + " " + num(-L) +
      " " + num(L) + "\ncreate_box 1 box\ncomm_modify vel yes\n";
}

std::string one_sphere(double x, double y, double z)
{
  return "create_atoms 1 single " + num(x) + " " + num(y) + " " + num(z) +
      "\nset atom 1 diameter " + num(2 * R) + " density " + num(RHO) + "\n";
}

const std::string HOOKE_ELASTIC = "hooke 1000 0 damping velocity tangential linear_nohistory 0 0";
constexpr double KN = 1000.0;

// a sphere flying at v0 along +z (or +x for the cylinder) into a wall at
// distance gap; returns the contact time from the free-flight times before
// and after (exact for straight flight) and the coefficient of restitution
struct Collision {
  double tc, e;
};

Collision collide(const std::string &wall, double gap, double v0, double dt, int nsteps,
                  int axis = 2, double start = 0.0, MPI_Comm comm = MPI_COMM_SELF)
{
  Lmp l(comm);
  l.cmd(scene(0.02, comm == MPI_COMM_SELF ? "" : "processors * 1 1\n"));
  l.cmd(axis == 2 ? one_sphere(0, 0, start) : one_sphere(start, 0, 0));
  const char *vn = axis == 2 ? "vz[1]" : "vx[1]";
  const char *xn = axis == 2 ? "z[1]" : "x[1]";
  l.cmd(axis == 2 ? "velocity all set 0 0 " + num(v0) : "velocity all set " + num(v0) + " 0 0");
  l.cmd("fix 1 all nve/sphere\n" + wall + "\ntimestep " + num(dt));
  l.cmd("run " + std::to_string(nsteps));
  // along the flight direction s = sign(v0)
  const double sgn = v0 > 0 ? 1.0 : -1.0, speed = std::abs(v0);
  const double T = nsteps * dt;
  const double xT = sgn * (l.var(xn) - start), vT = sgn * l.var(vn);
  const double t_in = gap / speed;
  const double t_out = T - (gap - xT) / (-vT);
  return {t_out - t_in, -vT / speed};
}

// closed-form contact time of an undamped Hertz contact F = K delta^(3/2)
double hertz_tc(double K, double m, double v0)
{
  const double dmax = std::pow(5.0 * m * v0 * v0 / (4.0 * K), 0.4);
  const double p = 2.5;    // int_0^1 (1-x^p)^(-1/2) dx = B(1/p, 1/2) / p
  const double integral = std::tgamma(1 / p) * std::tgamma(0.5) / (p * std::tgamma(1 / p + 0.5));
  return 2.0 * dmax / v0 * integral;
}

}    // namespace

// ---------------------------------------------------------------------------
// two-body collision law with R_eff = R, m_eff = m

TEST(PlatenCollision, HookeElastic)
{
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3;
  auto c = collide("fix top all platen hi " + num(gap + R) + " granular " + HOOKE_ELASTIC, gap, v0,
                   dt, 8000);
  const double tc = PI * std::sqrt(MASS / KN);    // half period of m x'' = -kn x
  EXPECT_NEAR(c.tc / tc, 1.0, 2e-6);
  EXPECT_NEAR(c.e, 1.0, 1e-6);
}

TEST(PlatenCollision, HertzReffIsR)
{
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3, k = 1e6;
  auto c = collide("fix top all platen hi " + num(gap + R) +
                       " granular hertz 1e6 0 damping velocity tangential linear_nohistory 0 0",
                   gap, v0, dt, 12000);
  // LAMMPS hertz: F = k sqrt(R_eff delta) delta, R_eff = R for a wall
  const double tc = hertz_tc(k * std::sqrt(R), MASS, v0);
  EXPECT_NEAR(c.tc / tc, 1.0, 1e-5);
  EXPECT_NEAR(c.e, 1.0, 1e-6);
  // a pair-like R_eff = R/2 would be 2^(1/5) = 15% longer: the test discriminates
}

// m z'' = -kn delta - gamma m_eff z' against the wall at gap + R above the
// start, integrated as fix nve/sphere + fix platen do (velocity Verlet, the
// force from the new position and the half-step velocity) with m_eff = m
Collision collide_ode(double kn, double gamma, double gap, double v0, double dt, int nsteps,
                      double m)
{
  const double zw = gap + R, dtfm = 0.5 * dt / m;
  double z = 0.0, v = v0, f = 0.0;
  for (int n = 0; n < nsteps; n++) {
    v += dtfm * f;
    z += dt * v;
    const double delta = R - (zw - z);
    f = (delta > 0.0) ? -(kn * delta + gamma * m * v) : 0.0;
    v += dtfm * f;
  }
  const double T = nsteps * dt;
  return {T - (gap - z) / (-v) - gap / v0, -v / v0};
}

TEST(PlatenCollision, DampedMeffIsM)
{
  const double v0 = 0.1, gap = 0.02e-3, gamma = 2000.0, dt = 1e-7;
  const std::string wall = "fix top all platen hi " + num(gap + R) + " granular hooke 1000 " +
      num(gamma) + " damping mass_velocity tangential linear_nohistory 0 0";
  auto c = collide(wall, gap, v0, dt, 8000);
  auto o = collide_ode(KN, gamma, gap, v0, dt, 8000, MASS);
  // the same discrete dynamics, to round-off
  EXPECT_NEAR(c.tc / o.tc, 1.0, 1e-9);
  EXPECT_NEAR(c.e / o.e, 1.0, 1e-9);
  // m_eff = m: x = 0 again at pi/wd, e = exp(-gamma pi / (2 wd)); the
  // discrete dashpot (half-step velocity, force jump at separation) is
  // first order in gamma dt = 2e-4
  const double wd = std::sqrt(KN / MASS - 0.25 * gamma * gamma);
  EXPECT_NEAR(c.tc / (PI / wd), 1.0, 2e-4);
  EXPECT_NEAR(c.e / std::exp(-0.5 * gamma * PI / wd), 1.0, 2e-4);
  // with m_eff = m/2 (a pair of equal spheres) e would be exp(-gamma pi / (4 wd)): 10% off
  auto half = collide_ode(KN, 0.5 * gamma, gap, v0, dt, 8000, MASS);
  EXPECT_GT(std::abs(c.e / half.e - 1.0), 0.05);
}

// the package's law (F_n = kn delta^(3/2), the fazekas sub-models) through
// the same path: no R_eff in it, so the platen and the hard cylinder give the
// same collision, the Hertz time of K = kn
TEST(PlatenCollision, FazekasLawPlatenAndCylinder)
{
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3, kn = 1e6, Rc = 10.5e-3;
  const std::string law = "fazekas 1e6 0 damping fazekas tangential fazekas 1e4 0 0";
  auto c =
      collide("fix top all platen hi " + num(gap + R) + " granular " + law, gap, v0, dt, 12000);
  EXPECT_NEAR(c.tc / hertz_tc(kn, MASS, v0), 1.0, 1e-5);
  EXPECT_NEAR(c.e, 1.0, 1e-6);
  auto cyl = collide("fix cyl all wall/gran granular " + law + " zcylinder " + num(Rc), gap, v0, dt,
                     12000, 0, Rc - R - gap);
  EXPECT_NEAR(cyl.tc / c.tc, 1.0, 1e-9);
  EXPECT_NEAR(cyl.e / c.e, 1.0, 1e-9);
}

TEST(PlatenCollision, LowerPlatenSameLaw)
{
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3;
  auto c = collide("fix bot all platen lo " + num(-gap - R) + " granular " + HOOKE_ELASTIC, gap,
                   -v0, dt, 8000);
  EXPECT_NEAR(c.tc / (PI * std::sqrt(MASS / KN)), 1.0, 2e-6);
  EXPECT_NEAR(c.e, 1.0, 1e-6);
}

// on all ranks, with the sphere on one of them (the others have no atoms):
// the same collision
TEST(PlatenCollision, SameOnAllRanks)
{
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3;
  const std::string wall = "fix top all platen hi " + num(gap + R) + " granular " + HOOKE_ELASTIC;
  auto self = collide(wall, gap, v0, dt, 8000);
  auto world = collide(wall, gap, v0, dt, 8000, 2, 0.0, MPI_COMM_WORLD);
  EXPECT_EQ(world.tc, self.tc);
  EXPECT_EQ(world.e, self.e);
}

// ---------------------------------------------------------------------------
// velocity mode: the velocity is exact; a moving wall reflects a resting
// sphere at twice its speed

TEST(PlatenVelocity, HoldsVelocityAndMovingWallReflects)
{
  const double u = 0.1, dt = 1e-7, z0 = 0.02e-3 + R;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + one_sphere(0, 0, 0));
  l.cmd("fix 1 all nve/sphere\ntimestep " + num(dt));
  l.cmd("fix top all platen hi " + num(z0) + " mass 1e-3 inertia 1e-7 mode velocity " + num(-u) +
        " tilt free granular " + HOOKE_ELASTIC);
  double maxf = 0.0;
  for (int k = 0; k < 10; k++) {
    l.cmd("run 1000");
    EXPECT_EQ(l.var("f_top[2]"), -u);
    maxf = std::max(maxf, std::abs(l.var("f_top[7]")));
  }
  EXPECT_GT(maxf, 0.0);    // it did touch the sphere
  EXPECT_NEAR(l.var("f_top[1]"), z0 - u * 10000 * dt, 1e-12 * z0);
  EXPECT_NEAR(l.var("vz[1]") / (-2 * u), 1.0, 1e-6);
  EXPECT_EQ(l.var("f_top[10]"), 0.0);    // contact over
  // a ramp given by an equal-style variable: evaluated at the step's end time
  l.cmd("variable vv equal -0.5*time\nfix_modify top mode velocity v_vv\nrun 10");
  EXPECT_NEAR(l.var("f_top[2]"), -0.5 * l.var("time"), 1e-15);
}

// ---------------------------------------------------------------------------
// stress control: a column of N grains between the fixed bottom platen and a
// force-controlled top platen

TEST(PlatenForce, ColumnStaticEquilibrium)
{
  const int N = 5;
  const double F0 = 1e-3, dt = 1e-6;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(0.02));
  for (int k = 0; k < N; k++) l.cmd("create_atoms 1 single 0 0 " + num(R + 2 * R * k));
  l.cmd("set group all diameter " + num(2 * R) + " density " + num(RHO));
  const std::string law =
      "hooke 1000 5e4 damping mass_velocity tangential linear_history 300 0 0.5";
  l.cmd("pair_style granular\npair_coeff * * " + law);
  l.cmd("fix 1 all nve/sphere\ntimestep " + num(dt));
  l.cmd("fix bot all platen lo 0 granular " + law);
  l.cmd("fix top all platen hi " + num(2 * N * R) + " mass 1e-5 inertia 1e-9 radius 0.011 " +
        "mode force " + num(-F0) + " tilt free granular " + law);
  l.cmd("run 150000");
  const double fz = l.var("f_top[7]");
  EXPECT_NEAR((fz - F0) / F0, 0.0, 1e-6);
  EXPECT_NEAR((l.var("f_top[8]") - F0) / F0, 0.0, 1e-6);
  EXPECT_NEAR((-l.var("f_bot[7]") - F0) / F0, 0.0, 1e-6);
  EXPECT_NEAR(l.var("f_top[9]") / (F0 / (PI * 0.011 * 0.011)), 1.0, 1e-6);
  EXPECT_EQ(l.var("f_top[10]"), 1.0);
  const double delta = F0 / KN;
  EXPECT_NEAR((l.var("f_top[1]") - (2 * N * R - (N + 1) * delta)) / delta, 0.0, 1e-5);
  EXPECT_NEAR(std::abs(l.var("f_top[2]")), 0.0, 1e-9);
  // the column is on the axis: no torque, no tilt
  EXPECT_EQ(l.var("f_top[3]"), 0.0);
  EXPECT_EQ(l.var("f_top[4]"), 0.0);
}

// free flight of a force-controlled platen: M dvz/dt = F exactly
TEST(PlatenForce, FreeFlightVelocityVerlet)
{
  const double M = 1e-3, F = -2e-3, z0 = 5e-3, dt = 1e-6;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + one_sphere(0, 0, 0) + "timestep " + num(dt));
  l.cmd("fix top all platen hi " + num(z0) + " mass " + num(M) + " mode force " + num(F) +
        " granular " + HOOKE_ELASTIC);
  l.cmd("run 1000");
  const double t = 1000 * dt;
  EXPECT_NEAR(l.var("f_top[2]") / (F / M * t), 1.0, 1e-12);
  EXPECT_NEAR((l.var("f_top[1]") - z0) / (0.5 * F / M * t * t), 1.0, 1e-9);
  // an equal-style variable: F(t) = F t / t1 gives vz = F t^2 / (2 M t1) to O(dt)
  l.cmd("variable ramp equal " + num(F) + "*(time-" + num(t) + ")/" + num(t) +
        "\nfix_modify top mode force v_ramp");
  const double v1 = l.var("f_top[2]");
  l.cmd("run 1000");
  EXPECT_NEAR((l.var("f_top[2]") - v1) / (0.5 * F / M * t), 1.0, 1e-9);
}

// the same in real units, where force * time / mass needs force->ftm2v
TEST(PlatenForce, FreeFlightRealUnits)
{
  const double M = 100.0, F = -2.0, dt = 1.0, ftm2v = 1.0 / 48.88821291 / 48.88821291;
  Lmp l(MPI_COMM_SELF);
  l.cmd("units real\natom_style sphere\nboundary f f f\nregion box block -50 50 -50 50 -50 50\n"
        "create_box 1 box\ncreate_atoms 1 single 0 0 0\ntimestep " +
        num(dt));
  l.cmd("fix top all platen hi 20 mass " + num(M) + " mode force " + num(F) + " granular " +
        HOOKE_ELASTIC);
  l.cmd("run 100");
  EXPECT_NEAR(l.var("f_top[2]") / (F / M * 100 * dt * ftm2v), 1.0, 1e-9);
}

// ---------------------------------------------------------------------------
// tilt: an off-centre static grain under the platen at x = a

namespace {
struct TiltScene {
  explicit TiltScene(const std::string &tilt, const std::string &mode = "velocity 0",
                     bool along_y = false) :
      l(MPI_COMM_SELF)
  {
    l.cmd(scene() + (along_y ? one_sphere(0, a, 0) : one_sphere(a, 0, 0)));
    // the grain is not integrated: it is a fixed obstacle
    l.cmd("timestep " + num(dt));
    l.cmd("fix top all platen hi " + num(R - delta0) + " mass 1e-3 inertia " + num(I) + " mode " +
          mode + " tilt " + tilt + " granular " + HOOKE_ELASTIC);
  }
  Lmp l;
  static constexpr double a = 5e-3, delta0 = 1e-5, I = 1e-7, dt = 1e-6;
};
}    // namespace

TEST(PlatenTilt, AngularAccelerationIsTorqueOverInertia)
{
  // the grain at (a,0) tilts the platen about y, at (0,a) about x
  for (int along_y = 0; along_y < 2; along_y++) {
    SCOPED_TRACE(along_y ? "grain on the y axis" : "grain on the x axis");
    TiltScene s("free", "velocity 0", along_y);
    auto &l = s.l;
    // outputs: 3/4 tilt about x/y, 11/12 omega_x/y, 14/15 torque_x/y
    const std::string tilt = along_y ? "f_top[3]" : "f_top[4]";
    const std::string tilt_other = along_y ? "f_top[4]" : "f_top[3]";
    const std::string w = along_y ? "f_top[11]" : "f_top[12]";
    const std::string w_other = along_y ? "f_top[12]" : "f_top[11]";
    const std::string tau = along_y ? "f_top[14]" : "f_top[15]";
    const std::string tau_other = along_y ? "f_top[15]" : "f_top[14]";
    l.cmd("run 0");
    // torque about the pivot from the contact force kn delta0 pushing the
    // platen up at distance a: tau = r x F, (a,0,0) x (0,0,F) = (0,-aF,0),
    // (0,a,0) x (0,0,F) = (aF,0,0)
    const double tau0 = l.var(tau);
    const double sign = along_y ? 1.0 : -1.0;
    EXPECT_NEAR(tau0 / (sign * s.a * KN * s.delta0), 1.0, 1e-12);
    EXPECT_EQ(l.var(tau_other), 0.0);
    l.cmd("run 1");
    const double tau1 = l.var(tau);
    // velocity Verlet: omega(dt) = dt/2 (tau0 + tau1) / I
    EXPECT_NEAR(l.var(w) / (0.5 * s.dt * (tau0 + tau1) / s.I), 1.0, 1e-14);
    EXPECT_NEAR(l.var(w) / (s.dt * tau0 / s.I), 1.0, 1e-6);
    l.cmd("run 9");
    const double t = 10 * s.dt;
    // theta = alpha t^2 / 2 while the torque is constant to 1e-5
    EXPECT_NEAR(l.var(tilt) / (0.5 * tau0 / s.I * t * t), 1.0, 1e-4);
    // the loaded side goes up: the axis leans away from the grain
    EXPECT_LT(l.var(along_y ? "f_top[18]" : "f_top[17]"), 0.0);
    EXPECT_EQ(l.var(tilt_other), 0.0);
    EXPECT_EQ(l.var(w_other), 0.0);
    EXPECT_EQ(l.var("f_top[13]"), 0.0);
    const double ux = l.var("f_top[17]"), uy = l.var("f_top[18]"), uz = l.var("f_top[19]");
    EXPECT_NEAR(ux * ux + uy * uy + uz * uz, 1.0, 1e-15);
  }
}

// the platen's velocity at the contact point, vz z + omega x (xc - P),
// enters the dashpot: F_n = kn delta - eta (v_i - v_wall).n
TEST(PlatenTilt, WallVelocityAtContactPoint)
{
  const double a = 5e-3, delta0 = 1e-5, eta = 0.05, dt = 1e-6;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + one_sphere(a, 0, 0) + "timestep " + num(dt));
  l.cmd("fix top all platen hi " + num(R - delta0) + " mass 1e-3 inertia 1e-7 mode velocity " +
        "-0.001 tilt free granular hooke 1000 " + num(eta) +
        " damping velocity tangential linear_nohistory 0 0");
  l.cmd("run 200");
  // state after the last step; the force was computed at the same state
  // except the velocities, which were the half-step ones: redo with run 0
  l.cmd("run 0");
  const double zp = l.var("f_top[1]"), vz = l.var("f_top[2]");
  const double w[3] = {l.var("f_top[11]"), l.var("f_top[12]"), l.var("f_top[13]")};
  const double n[3] = {-l.var("f_top[17]"), -l.var("f_top[18]"), -l.var("f_top[19]")};
  const double rel[3] = {a, 0.0, -zp};    // grain centre minus pivot
  const double d = rel[0] * n[0] + rel[1] * n[1] + rel[2] * n[2];
  const double rc[3] = {rel[0] - d * n[0], rel[1] - d * n[1], rel[2] - d * n[2]};
  const double vw[3] = {w[1] * rc[2] - w[2] * rc[1], w[2] * rc[0] - w[0] * rc[2],
                        w[0] * rc[1] - w[1] * rc[0] + vz};
  const double vnnr = -(vw[0] * n[0] + vw[1] * n[1] + vw[2] * n[2]);    // grain at rest
  const double fn = KN * (R - d) - eta * vnnr;
  EXPECT_GT(std::abs(w[1] * a), 0.1 * std::abs(vz));    // the rotation matters here
  EXPECT_NEAR(l.var("f_top[8]") / fn, 1.0, 1e-9);
}

TEST(PlatenTilt, FrozenNormalNeverChanges)
{
  TiltScene s("frozen", "force -0.01");
  auto &l = s.l;
  for (int k = 0; k < 5; k++) {
    l.cmd("run 200");
    EXPECT_NE(l.var("f_top[15]"), 0.0);
    EXPECT_EQ(l.var("f_top[17]"), 0.0);
    EXPECT_EQ(l.var("f_top[18]"), 0.0);
    EXPECT_EQ(l.var("f_top[19]"), 1.0);
    EXPECT_EQ(l.var("f_top[11]"), 0.0);
    EXPECT_EQ(l.var("f_top[12]"), 0.0);
  }
}

// grains swirling under the platen with friction: a vertical torque acts,
// the platen never spins about the vertical
TEST(PlatenTilt, NoSpinAboutVertical)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene());
  const std::string law = "hooke 1000 0 damping velocity tangential linear_history 300 0 0.5";
  l.cmd("create_atoms 1 single 3e-3 0 0\ncreate_atoms 1 single -2e-3 2e-3 0\n"
        "create_atoms 1 single 0 -4e-3 1e-5");
  l.cmd("set group all diameter " + num(2 * R) + " density " + num(RHO));
  l.cmd("variable vx atom -50*y\nvariable vy atom 50*x\nvelocity all set v_vx v_vy NULL units box");
  l.cmd("fix 1 all nve/sphere\ntimestep 1e-6");
  l.cmd("fix bot all platen lo " + num(-R) + " granular " + law);
  l.cmd("fix top all platen hi " + num(R - 1e-5) + " mass 1e-3 inertia 1e-7 mode force -0.03" +
        " tilt free granular " + law);
  double maxtz = 0.0;
  for (int k = 0; k < 20; k++) {
    l.cmd("run 50");
    maxtz = std::max(maxtz, std::abs(l.var("f_top[16]")));
    EXPECT_EQ(l.var("f_top[13]"), 0.0);
  }
  EXPECT_GT(maxtz, 1e-6);    // friction did exert a vertical torque
  EXPECT_NE(l.var("f_top[11]"), 0.0);
  EXPECT_NE(l.var("f_top[12]"), 0.0);
}

// ---------------------------------------------------------------------------
// a few frictional grains squeezed by the platen, for mode switching,
// restart and rank-count comparisons

namespace {
// undamped law: forces depend on positions and history only, so a run
// boundary (which recomputes forces with full-step velocities) or a restart
// continues the trajectory exactly
const std::string PACK_LAW = "hooke 1000 0 damping velocity tangential linear_history 300 0 0.5";

// a 4-layer (1 layer without pair forces) simple-cubic pack of (2k+1) x 3 columns, nearly touching
constexpr double SPACING = 2.02 * R;

std::string pack_fixes(int layers = 4)
{
  return "fix bot all platen lo " + num(-R) + " granular " + PACK_LAW + "\n" +
      "fix top all platen hi " + num((layers - 1) * SPACING + 1.04 * R) +
      " center 1e-4 -2e-4 mass 1e-4 inertia 1e-9 mode velocity -0.05 tilt free granular " +
      PACK_LAW + "\n";
}

std::string pack_scene(int k, bool pair = true)
{
  std::string s = scene(0.01, "processors * 1 1\n");
  // one atom at a time: the IDs do not depend on the number of ranks
  const int layers = pair ? 4 : 1;
  for (int iz = 0; iz < layers; iz++)
    for (int iy = -1; iy <= 1; iy++)
      for (int ix = -k; ix <= k; ix++)
        s += "create_atoms 1 single " + num(ix * SPACING) + " " + num(iy * SPACING) + " " +
            num(iz * SPACING) + " units box\n";
  s += "set group all diameter " + num(2 * R) + " density " + num(RHO) + "\n";
  s += "velocity all create 1e14 4928459 dist gaussian loop geom\n";    // ~0.02 m/s
  if (pair) s += "pair_style granular\npair_coeff * * " + PACK_LAW + "\n";
  s += "fix 1 all nve/sphere\ntimestep 1e-6\nneighbor 2e-4 bin\n";
  return s + pack_fixes(layers);
}

std::vector<double> state(Lmp &l)
{
  std::vector<double> s = l.gather("x", 3);
  auto v = l.gather("v", 3), w = l.gather("omega", 3);
  s.insert(s.end(), v.begin(), v.end());
  s.insert(s.end(), w.begin(), w.end());
  for (int k = 1; k <= 19; k++) s.push_back(l.var("f_top[" + std::to_string(k) + "]"));
  return s;
}

double scale_of(const std::vector<double> &a)
{
  return std::max(membrane_testing::max_abs(a), 1e-300);
}
}    // namespace

TEST(PlatenModes, SwitchKeepsPositionAndHistory)
{
  // continuous reference
  Lmp ref(MPI_COMM_SELF);
  ref.cmd(pack_scene(2));
  ref.cmd("run 3000");
  const auto sref = state(ref);

  Lmp l(MPI_COMM_SELF);
  l.cmd(pack_scene(2));
  l.cmd("run 1500");
  EXPECT_GT(l.var("f_top[10]"), 0.0);
  const double z1 = l.var("f_top[1]"), fx1 = l.var("f_top[5]"), tilt1 = l.var("f_top[4]");
  EXPECT_NE(fx1, 0.0);    // friction carried by tangential history
  // the same mode again, then another run: identical to the continuous run
  l.cmd("fix_modify top mode velocity -0.05 tilt free\nrun 1500");
  const auto s = state(l);
  EXPECT_LT(membrane_testing::max_abs_diff(s, sref), 1e-12 * scale_of(sref));

  // switching to force control keeps position, tilt and the history
  Lmp m(MPI_COMM_SELF);
  m.cmd(pack_scene(2));
  m.cmd("run 1500");
  m.cmd("fix_modify top mode force -0.02 tilt frozen\nrun 0");
  EXPECT_EQ(m.var("f_top[1]"), z1);
  EXPECT_EQ(m.var("f_top[4]"), tilt1);
  EXPECT_EQ(m.var("f_top[2]"), -0.05);    // velocity kept as initial condition
  EXPECT_NEAR(m.var("f_top[5]"), fx1, 1e-12 * std::abs(fx1));    // history not lost
  m.cmd("run 200");
  EXPECT_EQ(m.var("f_top[4]"), tilt1);    // frozen now
  EXPECT_NE(m.var("f_top[2]"), -0.05);    // force controlled now
  m.cmd("fix_modify top mode fixed\nrun 100");
  EXPECT_EQ(m.var("f_top[2]"), 0.0);

  // a new contact law between runs (friction off and on, as in the
  // preparation): the same law keeps the history, friction 0 removes the
  // tangential force, another history layout starts from zero
  // tangential part of the platen's contact force (the platen is tilted)
  auto ft = [&m]() {
    const double fx = m.var("f_top[5]"), fy = m.var("f_top[6]"), fz = m.var("f_top[7]");
    const double fn = m.var("f_top[8]");
    return std::sqrt(std::max(0.0, fx * fx + fy * fy + fz * fz - fn * fn));
  };
  m.cmd("run 0");
  const double ft2 = ft(), fn2 = m.var("f_top[8]");
  EXPECT_GT(ft2, 1e-3 * fn2);
  m.cmd("fix_modify top granular " + PACK_LAW + "\nrun 0");
  EXPECT_EQ(ft(), ft2);
  m.cmd("fix_modify top granular hooke 1000 0 damping velocity tangential linear_history 300 0 0"
        "\nrun 0");
  EXPECT_LT(ft(), 1e-7 * fn2);
  EXPECT_NEAR(m.var("f_top[8]"), fn2, 1e-12 * fn2);
  m.cmd("fix_modify top granular hooke 1000 0 damping velocity tangential linear_nohistory 0 0.5"
        "\nrun 10");
  EXPECT_LT(ft(), 1e-7 * fn2);    // no velocity damping: no tangential force
  expect_error(m, "fix_modify top granular nonsense 1 2", "Illegal model type nonsense");
}

TEST(PlatenParallel, OneVsTwoRanks)
{
  std::vector<double> sref;
  if (membrane_testing::rank() == 0) {
    Lmp ref(MPI_COMM_SELF);
    ref.cmd(pack_scene(3));
    ref.cmd("run 3000");
    sref = state(ref);
  }
  Lmp l(MPI_COMM_WORLD);
  l.cmd(pack_scene(3));
  l.cmd("run 3000");
  const auto s = state(l);
  if (membrane_testing::rank() == 0) {
    EXPECT_GT(s[s.size() - 10], 0.0);    // contacts at the end
    EXPECT_LT(membrane_testing::max_abs_diff(s, sref), 1e-10 * scale_of(sref));
  }
}

// entry 25: the largest overlap r - d of a sphere with the plane, from the
// contact loop on each rank, against the same number from the platen's own
// outputs (pivot, axis) reduced over the atoms by LAMMPS (every rank count)
TEST(PlatenOutput, LargestOverlapIsTheDeepestSphere)
{
  Lmp l(MPI_COMM_WORLD);
  l.cmd(pack_scene(3));
  // the lower plane z = -R, normal +z; the upper one through its pivot
  // (1e-4, -2e-4, f_top[1]) with the axis f_top[17-19], normal -axis
  l.cmd("variable olo atom radius-(z+" + num(R) +
        ")\n"
        "variable ux equal f_top[17]\nvariable uy equal f_top[18]\nvariable uz equal f_top[19]\n"
        "variable zp equal f_top[1]\n"
        "variable ohi atom radius+v_ux*(x-1e-4)+v_uy*(y+2e-4)+v_uz*(z-v_zp)\n"
        "compute olo all reduce max v_olo\ncompute ohi all reduce max v_ohi\n"
        "thermo_style custom step f_bot[25] f_top[25] c_olo c_ohi\nthermo 100\nrun 0");
  EXPECT_LT(l.var("c_ohi"), 0.0);    // no sphere touches the upper platen yet
  EXPECT_EQ(l.var("f_top[25]"), 0.0);
  l.cmd("run 1500");
  EXPECT_GT(l.var("f_top[10]"), 0.0);
  EXPECT_GT(l.var("f_bot[10]"), 0.0);
  EXPECT_NE(l.var("f_top[4]"), 0.0);    // tilted
  EXPECT_GT(l.var("f_top[25]"), 1e-4 * R);
  EXPECT_GT(l.var("f_bot[25]"), 1e-4 * R);
  EXPECT_NEAR(l.var("f_bot[25]"), l.var("c_olo"), 1e-12 * R);
  EXPECT_NEAR(l.var("f_top[25]"), l.var("c_ohi"), 1e-12 * R);
}

// the platen looks only at the atoms near its plane (candidates made anew at
// reneighboring and whenever the plane has moved by skin/2): a platen that
// travels many skins towards grains that hardly move (so no reneighboring
// happens) and tilts must give bit for bit what checking every atom gives
std::vector<double> fast_platen(const std::string &scan, double &maxcontacts)
{
  Lmp l(MPI_COMM_WORLD);
  std::string s = pack_scene(3, false);
  s = s.substr(0, s.find("fix bot"));
  l.cmd(s);
  l.cmd("velocity all set 0 0 0\nneighbor 2e-4 bin");
  l.cmd("fix bot all platen lo " + num(-R) + " granular " + PACK_LAW + scan + "\n" +
        "fix top all platen hi " + num(1e-3 + 1.04 * R) +
        " center 2e-4 -3e-4 mass 1e-4 inertia 1e-9 mode velocity -0.2 tilt free granular " +
        PACK_LAW + scan);
  maxcontacts = 0.0;
  for (int k = 0; k < 30; k++) {
    l.cmd("run 200");
    maxcontacts = std::max(maxcontacts, l.var("f_top[10]"));
  }
  return state(l);
}

TEST(PlatenScan, NearAtomsEqualsAllAtoms)
{
  double cnear = 0.0, call = 0.0;
  const auto near = fast_platen("", cnear);
  const auto all = fast_platen(" scan all", call);
  EXPECT_GE(cnear, 3.0);    // the platen did reach the grains
  EXPECT_EQ(cnear, call);
  EXPECT_NE(near[near.size() - 19 + 3], 0.0);    // and tilted (f_top[4])
  EXPECT_EQ(membrane_testing::max_abs_diff(near, all), 0.0);
}

// a sealed end ring (keyword seal): its atoms stay on the tilting, moving
// plane with the plane's vertical velocity, while x and y fly freely
TEST(PlatenSeal, RingFollowsTheTiltingPlane)
{
  Lmp l(MPI_COMM_WORLD);
  std::string s = pack_scene(2);
  l.cmd(s.substr(0, s.find("fix bot")));
  l.cmd("group grains id <= 60");
  const double ztop = 3 * SPACING + 1.04 * R, rr = 4e-3;
  const int nring = 8;
  for (int k = 0; k < nring; k++) {
    const double a = 2 * PI * k / nring;
    l.cmd("create_atoms 1 single " + num(rr * cos(a)) + " " + num(rr * sin(a)) + " " + num(ztop) +
          " units box");
  }
  l.cmd("group ring id > 60\nset group ring diameter " + num(R) + " density " + num(RHO));
  l.cmd("velocity ring set 0.01 -0.02 0.3");    // vz is the plane's from the first step on
  l.cmd("fix bot grains platen lo " + num(-R) + " granular " + PACK_LAW + "\n" +
        "fix top grains platen hi " + num(ztop) +
        " center 1e-4 -2e-4 mass 1e-4 inertia 1e-9 mode velocity -0.05 tilt free granular " +
        PACK_LAW + " seal ring");
  const auto x0 = l.gather("x", 3);
  double maxtilt = 0.0, maxerrz = 0.0, maxerrv = 0.0, maxerrxy = 0.0, maxalong = 0.0;
  for (int chunk = 1; chunk <= 10; chunk++) {
    l.cmd("run 300");
    const auto x = l.gather("x", 3), v = l.gather("v", 3);
    const double zp = l.var("f_top[1]"), vp = l.var("f_top[2]");
    const double wx = l.var("f_top[11]"), wy = l.var("f_top[12]");
    const double ux = l.var("f_top[17]"), uy = l.var("f_top[18]"), uz = l.var("f_top[19]");
    const double dux = wy * uz, duy = -wx * uz, duz = wx * uy - wy * ux;    // omega x u
    maxtilt = std::max(maxtilt, std::abs(l.var("f_top[3]")) + std::abs(l.var("f_top[4]")));
    const double t = chunk * 300 * 1e-6;
    for (int k = 0; k < nring; k++) {
      const int i = 3 * (60 + k);
      const double rx = x[i] - 1e-4, ry = x[i + 1] + 2e-4, h = ux * rx + uy * ry;
      maxerrz = std::max(maxerrz, std::abs(x[i + 2] - (zp - h / uz)));
      // d/dt of z = zp - h / uz along the atom's path: the plane's motion and
      // rotation at fixed x, y, and the atom's own motion along the tilted plane
      const double along = (ux * v[i] + uy * v[i + 1]) / uz;
      maxalong = std::max(maxalong, std::abs(along));
      maxerrv = std::max(maxerrv,
                         std::abs(v[i + 2] -
                                  (vp - (dux * rx + duy * ry) / uz + h * duz / (uz * uz) - along)));
      maxerrxy = std::max(maxerrxy, std::abs(x[i] - (x0[i] + 0.01 * t)));
      maxerrxy = std::max(maxerrxy, std::abs(x[i + 1] - (x0[i + 1] - 0.02 * t)));
    }
  }
  EXPECT_GT(maxtilt, 1e-4);    // the plane did tilt
  EXPECT_LT(maxerrz, 1e-15);
  EXPECT_LT(maxerrv, 1e-12);
  EXPECT_LT(maxerrxy, 1e-13);    // 3000 additions of v dt to x ~ 4e-3: rounding ~1e-15
  EXPECT_GT(maxalong, 1e-6);     // the sideways term is there to be tested
  // the same from the path itself: over one step the ring's z changes by the
  // mean of its vz before and after (trapezoid, error ~ dt^2 z''' / 12)
  {
    const auto xa = l.gather("x", 3), va = l.gather("v", 3);
    l.cmd("run 1");
    const auto xb = l.gather("x", 3), vb = l.gather("v", 3);
    double maxerrfd = 0.0;
    for (int k = 0; k < nring; k++) {
      const int i = 3 * (60 + k) + 2;
      maxerrfd = std::max(maxerrfd, std::abs((xb[i] - xa[i]) / 1e-6 - 0.5 * (va[i] + vb[i])));
    }
    EXPECT_LT(maxerrfd, 1e-3 * maxalong);
  }
  // the seal's atoms may not touch the platen as well
  l.cmd("fix_modify top seal none\nfix_modify bot seal all");
  expect_error(l, "run 0", "atoms are both in the contact group grains and in the seal group all");
  expect_error(l, "fix_modify top seal nosuchgroup", "seal group nosuchgroup does not exist");
  l.cmd("variable one atom 1\ngroup moving dynamic all var one");
  expect_error(l, "fix_modify top seal moving", "seal group moving must not be a dynamic group");
}

// write_restart after N steps, read_restart, re-specify the fixes, N steps:
// the same as 2N steps in one run
void restart_vs_continuous(MPI_Comm comm, bool pair)
{
  const std::string file = "platen_restart_np" + std::to_string(membrane_testing::nranks(comm)) +
      (pair ? "_pair" : "") + ".bin";
  Lmp ref(comm);
  ref.cmd(pack_scene(2, pair));
  ref.cmd("run 3000");
  const auto sref = state(ref);
  EXPECT_GT(ref.var("f_top[10]"), 0.0);
  EXPECT_NE(ref.var("f_top[5]"), 0.0);    // friction: the history matters

  {
    Lmp a(comm);
    a.cmd(pack_scene(2, pair));
    a.cmd("run 1500\nwrite_restart " + file);
  }
  Lmp b(comm);
  b.cmd("processors * 1 1\nread_restart " + file + "\ncomm_modify vel yes");
  b.cmd("neighbor 2e-4 bin\nfix 1 all nve/sphere");
  // the fix commands as in the first input: the platen state comes from the file
  b.cmd(pack_fixes(pair ? 4 : 1));
  b.cmd("run 1500");
  const auto s = state(b);
  EXPECT_LT(membrane_testing::max_abs_diff(s, sref), 1e-10 * scale_of(sref));
  if (membrane_testing::rank(comm) == 0) remove(file.c_str());
}

// the platens' state and per-atom history on all ranks (grains interact only
// with the platens: LAMMPS 4Feb2025's pair granular itself does not restart
// bit-exactly on more than one rank, measured with fix wall/gran alone)
TEST(PlatenRestart, RestartEqualsContinuous)
{
  restart_vs_continuous(MPI_COMM_WORLD, false);
}

// with grain-grain contacts, serial
TEST(PlatenRestart, RestartEqualsContinuousWithPairSerial)
{
  if (membrane_testing::rank() == 0) restart_vs_continuous(MPI_COMM_SELF, true);
}

// ---------------------------------------------------------------------------
// errors

TEST(PlatenErrors, ClearMessages)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + one_sphere(0, 0, 0) + "timestep 1e-6");
  const std::string g = " granular " + HOOKE_ELASTIC;
  expect_error(l, "fix p all platen hi 0.001 mode sideways" + g,
               "Fix platen: unknown mode sideways");
  expect_error(l, "fix p all platen hi 0.001 mass -1" + g, "Fix platen: mass must be >= 0");
  expect_error(l, "fix p all platen hi 0.001 inertia -1e-7" + g,
               "Fix platen: inertia must be >= 0");
  expect_error(l, "fix p all platen up 0.001" + g, "Fix platen: side must be lo or hi, not up");
  expect_error(l, "fix p all platen zcylinder 0.01" + g,
               "Fix platen: the hard cylinder is fix platen/zcylinder");
  expect_error(l, "fix p all platen/zcylinder 0" + g,
               "Fix platen/zcylinder: radius must be > 0, not 0");
  expect_error(l, "fix p all platen/zcylinder 0.01" + g + " mode velocity -1",
               "Fix platen/zcylinder: unknown keyword mode");
  expect_error(l, "fix p all platen/zcylinder 0.01 seal all" + g,
               "Fix platen/zcylinder: unknown keyword seal");
  expect_error(l, "fix p all platen/zcylinder 0.01 center 0 0", "Fix platen/zcylinder: missing granular");
  l.cmd("fix c all platen/zcylinder 0.01" + g);
  expect_error(l, "fix_modify c mode velocity -1", "fix_modify");
  expect_error(l, "fix_modify c seal all", "fix_modify");
  l.cmd("unfix c");
  expect_error(l, "fix p all platen hi", "Illegal fix platen command: missing argument");
  expect_error(l, "fix p all platen hi 0.001 mass 1e-3", "Fix platen: missing granular keyword");
  expect_error(l, "fix p all platen hi 0.001 mass 1e-3 wobble 2" + g,
               "Fix platen: unknown keyword wobble");
  expect_error(l, "fix p all platen hi 0.001 mode velocity", "missing argument");
  expect_error(l, "fix p all platen hi 0.001 mode velocity -1 tilt sideways" + g,
               "Fix platen: tilt must be free or frozen");
  // checked when a run starts
  l.cmd("fix p all platen hi 0.001 mode velocity -0.1 tilt free" + g);
  expect_error(l, "run 0", "Fix platen: tilt free requires an inertia > 0");
  l.cmd("unfix p\nfix p all platen hi 0.001 mode force -0.1" + g);
  expect_error(l, "run 0", "Fix platen: mode force requires a mass > 0");
  l.cmd("unfix p\nfix p all platen hi 0.001 mode fixed tilt free" + g);
  expect_error(l, "run 0", "Fix platen: tilt free requires mode velocity or force");
  l.cmd("unfix p\nfix p all platen hi 0.001 mode force v_nothere mass 1" + g);
  expect_error(l, "run 0", "Fix platen: variable nothere does not exist");
  l.cmd("unfix p\nfix p all platen hi 0.001" + g);
  expect_error(l, "fix_modify p mode wobble", "Fix platen: unknown mode wobble");
  // a point particle (radius 0) in the group
  l.cmd("create_atoms 1 single 0.005 0 0\nset atom 2 diameter 0.0");
  expect_error(l, "run 0", "Fix platen: 1 atoms in group all are not finite-size spheres");

  // a periodic z dimension
  Lmp pz(MPI_COMM_SELF);
  pz.cmd("units si\natom_style sphere\nboundary f f p\nregion box block -1 1 -1 1 -1 1\n"
         "create_box 1 box");
  expect_error(pz, "fix p all platen hi 0.5" + g,
               "Fix platen cannot be used with a periodic z dimension");
  // tilt free with periodic x
  Lmp px(MPI_COMM_SELF);
  px.cmd("units si\natom_style sphere\nboundary p f f\nregion box block -1 1 -1 1 -1 1\n"
         "create_box 1 box\ncreate_atoms 1 single 0 0 0\nset atom 1 diameter 0.1");
  px.cmd("fix p all platen hi 0.5 inertia 1 mode velocity 0 tilt free" + g);
  expect_error(px, "run 0", "Fix platen: tilt free requires non-periodic x and y");

  // an atom style without radius and omega
  Lmp a(MPI_COMM_SELF);
  a.cmd("units si\natom_style atomic\nregion box block -1 1 -1 1 -1 1\ncreate_box 1 box");
  expect_error(a, "fix p all platen hi 0.5" + g,
               "Fix platen requires atoms with radius, rmass and omega");
}

// ---------------------------------------------------------------------------
// the hard cylinder of the preparation: fix wall/gran ... zcylinder with the
// same granular law.  The sphere inside a cylinder of radius Rc touches it
// with overlap r - (Rc - rho); LAMMPS's WALL contact uses radj = -2 Rc, so
// R_eff = 2 r Rc / (2 Rc - r) (not the flat wall's r): a law that does not
// use R_eff (hooke, the paper's kn delta^(3/2)) gives the flat-wall collision
// exactly, Hertz's contact time differs by (R_eff/r)^(-1/5).

TEST(HardCylinder, SameCollisionAsFlatWall)
{
  // the scene's cylinder: the membrane's inner side at 10.5e-3 m
  const double v0 = 0.1, dt = 1e-7, gap = 0.02e-3, Rc = 10.5e-3, start = Rc - R - gap;
  auto wall = collide("fix top all platen hi " + num(gap + R) + " granular " + HOOKE_ELASTIC, gap,
                      v0, dt, 8000);
  auto cyl = collide("fix cyl all wall/gran granular " + HOOKE_ELASTIC + " zcylinder " + num(Rc),
                     gap, v0, dt, 8000, 0, start);
  EXPECT_NEAR(cyl.tc / wall.tc, 1.0, 1e-9);
  EXPECT_NEAR(cyl.e / wall.e, 1.0, 1e-9);

  // Hertz, F = k sqrt(R_eff delta) delta: the cylinder's R_eff
  const double k = 1e6;
  const std::string hz = "hertz 1e6 0 damping velocity tangential linear_nohistory 0 0";
  auto hwall =
      collide("fix top all platen hi " + num(gap + R) + " granular " + hz, gap, v0, dt, 12000);
  auto hcyl = collide("fix cyl all wall/gran granular " + hz + " zcylinder " + num(Rc), gap, v0, dt,
                      12000, 0, start);
  const double reff = 2 * R * Rc / (2 * Rc - R);
  EXPECT_NEAR(hcyl.tc / hertz_tc(k * std::sqrt(reff), MASS, v0), 1.0, 1e-5);
  EXPECT_NEAR(hcyl.tc / hwall.tc, std::pow(reff / R, -0.2), 1e-5);    // 0.995 here
  EXPECT_NEAR(hcyl.e, 1.0, 1e-6);
}

// fix platen/zcylinder, the near-atoms scan of the platen machinery, against
// fix wall/gran zcylinder with the same law: grains thrown at the wall with
// friction (history) and spin, the same numbers to round-off
std::vector<double> thrown_at_cylinder(const std::string &cylfix, double &maxcontacts)
{
  Lmp l(MPI_COMM_WORLD);
  std::string s = pack_scene(2, false);
  l.cmd(s.substr(0, s.find("fix bot")));
  l.cmd("velocity all set 0.08 0.03 0 sum yes\nneighbor 2e-4 bin");
  l.cmd(cylfix);
  l.cmd("compute cz all reduce max vx\nthermo_style custom step c_cz");
  maxcontacts = 0.0;
  const std::string id = cylfix.substr(4, cylfix.find(' ', 4) - 4);
  for (int k = 0; k < 20; k++) {
    l.cmd("run 250");
    if (id == "pcyl") maxcontacts = std::max(maxcontacts, l.var("f_pcyl[4]"));
  }
  std::vector<double> st = l.gather("x", 3);
  for (const char *name : {"v", "omega"}) {
    auto a = l.gather(name, 3);
    st.insert(st.end(), a.begin(), a.end());
  }
  return st;
}

TEST(HardCylinder, PlatenZcylinderEqualsWallGran)
{
  const double Rc = 2.0 * SPACING + 1.05 * R;
  double cp = 0.0, cw = 0.0;
  const auto p =
      thrown_at_cylinder("fix pcyl all platen/zcylinder " + num(Rc) + " granular " + PACK_LAW, cp);
  const auto w = thrown_at_cylinder(
      "fix wcyl all wall/gran granular " + PACK_LAW + " zcylinder " + num(Rc), cw);
  EXPECT_GE(cp, 3.0);    // several grains hit the wall
  // x, then v and omega: omega != 0 only through friction with the wall
  double wmax = 0.0;
  for (size_t k = 2 * p.size() / 3; k < p.size(); k++) wmax = std::max(wmax, std::abs(p[k]));
  EXPECT_GT(wmax, 1.0);
  EXPECT_LT(membrane_testing::max_abs_diff(p, w), 1e-12 * scale_of(p));
}

TEST(HardCylinder, RemovableMidRun)
{
  const double v0 = 0.1, Rc = 10.5e-3;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(0.02) + one_sphere(Rc - R - 1e-5, 0, 0));
  l.cmd("velocity all set " + num(v0) + " 0 0\nfix 1 all nve/sphere\ntimestep 1e-6");
  l.cmd("fix cyl all wall/gran granular " + HOOKE_ELASTIC + " zcylinder " + num(Rc));
  l.cmd("run 1000");
  EXPECT_NEAR(l.var("vx[1]"), -v0, 1e-3 * v0);    // bounced
  // removed between runs: the grain now flies through where the wall was
  l.cmd("velocity all set " + num(v0) + " 0 0\nunfix cyl\nrun 2000");
  l.cmd("run 6000");
  EXPECT_GT(l.var("x[1]"), Rc);
  EXPECT_EQ(l.var("vx[1]"), v0);
}
