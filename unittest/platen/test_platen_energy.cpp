// Energy bookkeeping of fix platen (global vector 20-24, doc/fix_platen.rst):
// 20 kinetic energy of the platen body, 21 work of its drive, 22 elastic
// energy in its contacts, 23 energy dissipated in them, 24 work of the seal.
// Each balance is checked against the other side of the energy equation
// (the spheres' kinetic energy, the work of known forces), with the order
// of the integrator: velocity Verlet conserves a conservative system's
// energy to O(dt^2); the dashpots, evaluated with the half-step velocity,
// make the balance of a damped contact O(dt).  Both orders are measured by
// halving dt.
#include "membrane_testing.h"

#include "exceptions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using membrane_testing::Lmp;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double R = 0.5e-3;
constexpr double RHO = 7500.0;
const double MASS = RHO * 4.0 / 3.0 * PI * R * R * R;

std::string num(double x)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

std::string scene(double L = 0.02, const std::string &extra = "")
{
  return "units si\natom_style sphere\natom_modify map array\nboundary f f f\n" + extra +
      "region box block " + num(-L) + " " + num(L) + " " + num(-L) + " " + num(L) + " " + num(-L) +
      " " + num(L) + "\ncreate_box 1 box\ncomm_modify vel yes\n";
}

std::string sphere(double x, double y, double z, double d = 2 * R)
{
  return "create_atoms 1 single " + num(x) + " " + num(y) + " " + num(z) + " units box\nset atom " +
      "$(count(all))" + " diameter " + num(d) + " density " + num(RHO) + "\n";
}

// the law of the package; the energies are tallied for it (the dissipation
// with the keyword dissipation yes, which follows the law here)
std::string law(double gn, double gt, double mu)
{
  return "fazekas 1e6 " + num(gn) + " damping fazekas tangential fazekas 1e4 " + num(gt) + " " +
      num(mu) + " dissipation yes";
}

// run nsteps, the expressions sampled every `every` steps by fix print into
// a file (a run boundary would recompute the damped forces with full-step
// velocities); rows of values, on the calling rank
std::vector<std::vector<double>> series(Lmp &l, const std::vector<std::string> &expr, int every,
                                        long nsteps, const std::string &tag)
{
  // one file per rank: the serial tests run on every rank at once
  const std::string file =
      "platen_energy_" + tag + "_r" + std::to_string(membrane_testing::rank()) + ".txt";
  std::string line;
  for (size_t k = 0; k < expr.size(); k++) {
    l.cmd("variable pe_s" + std::to_string(k) + " equal " + expr[k]);
    line += " $(v_pe_s" + std::to_string(k) + ":%.17g)";
  }
  l.cmd("fix pe_print all print " + std::to_string(every) + " \"" + line + "\" file " + file +
        " screen no");
  l.cmd("run " + std::to_string(nsteps));
  l.cmd("unfix pe_print");
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  std::string s;
  while (std::getline(in, s)) {
    if (s.empty() || s[0] == '#') continue;
    std::istringstream is(s);
    std::vector<double> row;
    double x;
    while (is >> x) row.push_back(x);
    if (row.size() == expr.size()) rows.push_back(row);
  }
  in.close();
  if (!getenv("MEMBRANE_TEST_KEEP")) std::remove(file.c_str());
  if (rows.empty()) throw std::runtime_error("no samples in " + file);
  return rows;
}

// largest |e - e[0]| of column k
double max_dev(const std::vector<std::vector<double>> &rows, size_t k)
{
  double d = 0.0;
  for (const auto &r : rows) d = std::max(d, std::abs(r[k] - rows[0][k]));
  return d;
}

// ---------------------------------------------------------------------------
// 1, 2: a sphere bouncing on a fixed platen

struct Bounce {
  double e0, maxdev, maxel, diss, keloss;
};

Bounce bounce(double gn, double dt)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + sphere(0, 0, 0));
  l.cmd("velocity all set 0.01 0 0.1\nfix 1 all nve/sphere\ntimestep " + num(dt));
  l.cmd("fix top all platen hi " + num(R + 0.02e-3) + " granular " + law(gn, 0, 0));
  l.cmd("compute k all ke\ncompute er all erotate/sphere");
  const long n = std::lround(1.2e-3 / dt);
  auto rows = series(l, {"c_k+c_er", "f_top[22]", "f_top[23]", "c_k+c_er+f_top[22]+f_top[23]"},
                     std::max(1L, n / 1200), n, "bounce");
  Bounce b{};
  b.e0 = rows[0][3];
  b.maxdev = max_dev(rows, 3);
  for (const auto &r : rows) b.maxel = std::max(b.maxel, r[1]);
  b.diss = rows.back()[2];
  b.keloss = rows[0][0] - rows.back()[0];
  EXPECT_EQ(rows.back()[1], 0.0);    // out of contact again
  return b;
}

}    // namespace

TEST(PlatenEnergy, ElasticBounceConservesToSecondOrder)
{
  const auto a = bounce(0.0, 1e-7), b = bounce(0.0, 5e-8);
  EXPECT_GT(a.maxel, 0.9 * a.e0);    // the contact stored almost all of it
  // no damping, no friction: nothing dissipated, exactly
  EXPECT_EQ(a.diss, 0.0);
  EXPECT_EQ(b.diss, 0.0);
  // velocity Verlet: error ~ dt^2 (measured 7.3e-7 of E at dt = 1e-7, 1/50
  // of the contact time's smallest scale; 4.0x less at dt/2)
  EXPECT_LT(a.maxdev / a.e0, 2e-6);
  EXPECT_NEAR(a.maxdev / b.maxdev, 4.0, 0.5);
}

TEST(PlatenEnergy, DampedBounceDissipatesTheLostEnergy)
{
  const auto a = bounce(20.0, 1e-7), b = bounce(20.0, 5e-8);
  EXPECT_GT(a.diss, 0.3 * a.e0);    // a strongly damped bounce
  // KE + elastic + dissipated conserved; the dashpot force comes from the
  // half-step velocity, which makes the balance first order in dt: 2x less
  // at dt/2 (measured 9.6e-4 of the dissipated energy at dt = 1e-7)
  EXPECT_LT(a.maxdev / a.diss, 1.5e-3);
  EXPECT_NEAR(a.maxdev / b.maxdev, 2.0, 0.2);
  // after the bounce: the dissipated energy is the kinetic energy lost
  EXPECT_NEAR(a.diss / a.keloss, 1.0, 1e-3);
  EXPECT_NEAR(b.diss / b.keloss, 1.0, 5e-4);
}

// ---------------------------------------------------------------------------
// 3: sliding with Coulomb friction on a platen: dissipated mu Fn x distance

TEST(PlatenEnergy, SlidingDissipatesMuFnDistance)
{
  const double mu = 0.5, g = 9.81, dt = 1e-7;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + sphere(0, 0, 0));
  // fix nve: the sphere does not turn, it slides all the way
  l.cmd("fix 1 all nve\nfix g all gravity " + num(g) + " vector 0 0 -1\ntimestep " + num(dt));
  // at rest on the platen: kn delta^(3/2) = m g
  const double delta = std::pow(MASS * g / 1e6, 2.0 / 3.0);
  l.cmd("fix bot all platen lo " + num(-R + delta) + " granular " + law(20.0, 0, mu));
  l.cmd("run 2000");
  l.cmd("velocity all set 0.01 0 0\nrun 0");
  const double d0 = l.var("f_bot[23]"), x0 = l.var("x[1]"), fn = l.var("f_bot[8]");
  EXPECT_NEAR(fn / (MASS * g), 1.0, 1e-6);
  // the balance with gravity's potential m g z: the sphere's kinetic
  // energy goes into dissipation (the normal contact hardly moves)
  auto etot = [&l, g]() {
    return 0.5 * MASS * l.var("vx[1]^2+vy[1]^2+vz[1]^2") + l.var("f_bot[22]") + l.var("f_bot[23]") +
        MASS * g * l.var("z[1]");
  };
  const double e0 = etot();
  l.cmd("run 10000");
  const double dx = l.var("x[1]") - x0, dd = l.var("f_bot[23]") - d0;
  EXPECT_GT(l.var("vx[1]"), 1e-3);    // still sliding
  EXPECT_GT(dx, 5e-6);
  // steady sliding: mu Fn |vt| dt per step, exactly; the spring loads once
  // to (mu Fn)^2 / (2 kt) = 1.9e-14 J (1e-4 of it) and the normal force
  // stays m g to < 1e-6
  EXPECT_NEAR(dd / (mu * MASS * g * dx), 1.0, 2e-4);
  EXPECT_NEAR((etot() - e0) / dd, 0.0, 1e-3);
}

// ---------------------------------------------------------------------------
// 4, 5, 6: a moving platen squeezes a sphere against a fixed one

namespace {

// W21 - (KE of the sphere and of the platen body now - at the start) - 22 -
// 23 of both platens, relative to the drive's work, for a run of T with dt
struct Balance {
  double err, scale, diss, platen_ke, rot_ke;
};

Balance squeeze(const std::string &top, const std::string &lawtext, double dt, double T,
                const std::string &setup = "")
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + sphere(2e-3, 0, 0));
  l.cmd("velocity all set 0.01 0 0\nfix 1 all nve/sphere\ntimestep " + num(dt) + "\n" + setup);
  l.cmd("fix bot all platen lo " + num(-R) + " granular " + lawtext);
  l.cmd(top + " granular " + lawtext);
  l.cmd("compute k all ke\ncompute er all erotate/sphere");
  const std::string ebody = "c_k+c_er+f_top[20]";
  const std::string econt = "f_top[22]+f_bot[22]+f_top[23]+f_bot[23]";
  const long n = std::lround(T / dt);
  auto rows = series(l, {"f_top[21]", ebody, econt, "f_top[23]+f_bot[23]", "f_top[20]"},
                     std::max(1L, n / 500), n, "squeeze");
  // relative to the energy that moves: the initial kinetic energy and the
  // drive's work
  Balance b{};
  double work = 0.0;
  for (const auto &r : rows) {
    const double bal = r[0] - (r[1] - rows[0][1]) - r[2];
    b.err = std::max(b.err, std::abs(bal));
    work = std::max(work, std::abs(r[0]));
  }
  b.scale = rows[0][1] + work;
  b.err /= b.scale;
  b.diss = rows.back()[3];
  b.platen_ke = rows.back()[4];
  b.rot_ke = 0.5 * l.var("f_top[11]^2+f_top[12]^2") * 1e-9;
  return b;
}

}    // namespace

// 4: mode force, mass M: the applied force's work goes into both bodies'
// kinetic energy, the contacts' springs and their dissipation
TEST(PlatenEnergy, ForcePlatenWorkBalances)
{
  const std::string top = "fix top all platen hi " + num(R) + " mass 1e-5 mode force -2e-5";
  const auto a = squeeze(top, law(20.0, 5.0, 0.5), 1e-7, 2e-3);
  const auto b = squeeze(top, law(20.0, 5.0, 0.5), 5e-8, 2e-3);
  EXPECT_GT(a.diss, 0.1 * a.scale);
  EXPECT_GT(a.platen_ke, 0.0);
  // damped and frictional: first order (the dashpots and the Coulomb force
  // act on the half-step velocity): measured 1.05e-4 at dt = 1e-7, 2.0x
  // less at dt/2
  EXPECT_LT(a.err, 2e-4);
  EXPECT_NEAR(a.err / b.err, 2.0, 0.3);
}

// 5: mode velocity with a ramp of vz and a mass: the drive's force is
// minus the contacts' z force, plus what changes 1/2 M vz^2
TEST(PlatenEnergy, VelocityPlatenWorkBalances)
{
  const std::string top = "fix top all platen hi " + num(R) + " mass 1e-5 mode velocity v_ramp";
  const std::string ramp = "variable ramp equal -0.005*((time<2e-4)*time/2e-4+(time>=2e-4))";
  const auto a = squeeze(top, law(20.0, 5.0, 0.5), 1e-7, 1e-3, ramp);
  const auto b = squeeze(top, law(20.0, 5.0, 0.5), 5e-8, 1e-3, ramp);
  EXPECT_NEAR(a.platen_ke / (0.5 * 1e-5 * 0.005 * 0.005), 1.0, 1e-12);
  EXPECT_GT(a.diss, 0.01 * a.scale);
  // first order (measured 2.6e-5 at dt = 1e-7, 2.0x less at dt/2)
  EXPECT_LT(a.err, 5e-5);
  EXPECT_NEAR(a.err / b.err, 2.0, 0.3);
}

// 6: the tilting platen (force mode, tilt free) on a sphere off its axis:
// the rotational kinetic energy of the platen and the contact torques' work
// (the sphere's lever arm r, the platen's about its pivot) close the
// balance; elastic: to second order; with friction (the Coulomb force on
// the half-step velocity, the lever arms' term delta omega x n): first order
TEST(PlatenEnergy, TiltingPlatenWorkBalances)
{
  const std::string top =
      "fix top all platen hi " + num(R) + " mass 1e-5 inertia 1e-9 mode force -2e-5 tilt free";
  const auto a = squeeze(top, law(0.0, 0.0, 0.0), 1e-7, 2e-3);
  const auto b = squeeze(top, law(0.0, 0.0, 0.0), 5e-8, 2e-3);
  EXPECT_GT(a.rot_ke, 1e-3 * a.platen_ke);    // it did turn
  EXPECT_EQ(a.diss, 0.0);
  // measured 4.8e-10 at dt = 1e-7, 4.0x less at dt/2
  EXPECT_LT(a.err, 1e-9);
  EXPECT_NEAR(a.err / b.err, 4.0, 0.6);
  const auto c = squeeze(top, law(0.0, 0.0, 0.5), 1e-7, 2e-3);
  const auto d = squeeze(top, law(0.0, 0.0, 0.5), 5e-8, 2e-3);
  EXPECT_GT(c.rot_ke, 1e-3 * c.platen_ke);
  EXPECT_GT(c.diss, 0.1 * c.scale);
  // measured 1.06e-4 at dt = 1e-7, 2.0x less at dt/2
  EXPECT_LT(c.err, 2e-4);
  EXPECT_NEAR(c.err / d.err, 2.0, 0.3);
}

// ---------------------------------------------------------------------------
// 7: the seal's work on the sealed atoms

namespace {

// a ring of 4 sealed atoms on the upper platen (mode velocity, a ramp),
// under gravity and a vertical tether (fix spring/self K z); returns
// |W24 - (dKE + dU_spring + dU_gravity)| / |W24|
double seal_balance(double K, double dt, double &w24)
{
  const double g = 9.81, ztop = 2e-3;
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene());
  l.cmd(sphere(0, 0, -5e-3));    // the contact group: one grain far away
  l.cmd("group grain id 1");
  for (int k = 0; k < 4; k++) {
    const double a = 0.5 * PI * k;
    l.cmd(sphere(4e-3 * cos(a), 4e-3 * sin(a), ztop - 1e-5, R));
  }
  l.cmd("group ring id > 1\nvelocity ring set 0.01 -0.02 0.03");
  l.cmd("fix 1 all nve/sphere\ntimestep " + num(dt));
  l.cmd("fix g ring gravity " + num(g) + " vector 0 0 -1");
  if (K > 0.0) l.cmd("fix spr ring spring/self " + num(K) + " z");
  l.cmd("variable ramp equal -0.02*sin(time/2e-4)");
  l.cmd("fix top grain platen hi " + num(ztop) + " mode velocity v_ramp granular " + law(0, 0, 0) +
        " seal ring");
  l.cmd("compute k ring ke\nvariable zs equal z[2]+z[3]+z[4]+z[5]");
  const double m = RHO * 4.0 / 3.0 * PI * std::pow(0.5 * R, 3);
  const std::string uspr = K > 0.0 ? "f_spr" : "0";
  const std::string etot = "c_k+" + uspr + "+" + num(m * g) + "*v_zs";
  const long n = std::lround(1e-3 / dt);
  auto rows = series(l, {"f_top[24]", etot}, std::max(1L, n / 500), n, "seal");
  double err = 0.0, w = 0.0;
  for (const auto &r : rows) {
    err = std::max(err, std::abs(r[0] - (r[1] - rows[0][1])));
    w = std::max(w, std::abs(r[0]));
  }
  w24 = w;
  return err / w;
}

}    // namespace

TEST(PlatenEnergy, SealWorkIsKineticPlusPotentialChange)
{
  double w = 0.0;
  // the trapezoid rule over the step's dz is exact for forces linear in z
  // (gravity, the tether): the balance holds to round-off, including the
  // first step, which snaps the ring onto the plane
  EXPECT_LT(seal_balance(0.0, 1e-7, w), 1e-10);
  EXPECT_GT(w, 1e-12);
  EXPECT_LT(seal_balance(3.0, 1e-7, w), 1e-10);
  EXPECT_GT(w, 1e-12);
  EXPECT_LT(seal_balance(3.0, 5e-8, w), 1e-10);
}

// ---------------------------------------------------------------------------
// 8: restart and rank count; scalar and energy yes; other laws; old restarts refused

namespace {

// three spheres between a fixed lower platen and a tilting, force-controlled
// upper one with a sealed ring, damped law with friction
std::string energy_scene()
{
  std::string s = scene(0.01, "processors * 1 1\n");
  s += sphere(-3e-3, 0, 0) + sphere(0, 0, 0) + sphere(3e-3, 0.5e-3, 0);
  s += "group grains id <= 3\n";
  // one ring atom 2e-5 left of the ranks' boundary x = 0, flying across it:
  // it changes rank at a reneighboring, between the seal's two halves of a
  // step (its state travels with it)
  for (int k = 0; k < 4; k++) {
    const double a = 0.5 * PI * k + 0.0044;
    s += sphere(4.5e-3 * cos(a), 4.5e-3 * sin(a), R, R);
  }
  s += "group ring id > 3\n";
  s += "velocity grains set 0.01 -0.005 0\nvelocity ring set 0.5 0.001 0\n";
  s += "fix 1 all nve/sphere\ntimestep 1e-7\nneighbor 2e-4 bin\n";
  return s;
}

std::string energy_fixes()
{
  return "fix bot grains platen lo " + num(-R) + " granular " + law(20.0, 5.0, 0.5) + "\n" +
      "fix top grains platen hi " + num(R) +
      " center 1e-4 -2e-4 mass 1e-5 inertia 1e-9 mode force -2e-5 tilt free granular " +
      law(20.0, 5.0, 0.5) + " seal ring\n";
}

std::vector<double> energies(Lmp &l)
{
  std::vector<double> e;
  for (const char *f : {"top", "bot"})
    for (int k = 20; k <= 24; k++)
      e.push_back(l.var("f_" + std::string(f) + "[" + std::to_string(k) + "]"));
  return e;
}

void expect_close(const std::vector<double> &a, const std::vector<double> &b, double rel)
{
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); k++)
    EXPECT_NEAR(a[k], b[k], rel * std::max(std::abs(b[k]), 1e-30)) << "entry " << k;
}

}    // namespace

TEST(PlatenEnergyRestart, CumulativeEntriesContinue)
{
  const std::string file =
      "platen_energy_np" + std::to_string(membrane_testing::nranks()) + ".restart";
  // the reference: the same two runs without a restart (a run boundary
  // recomputes the damped forces with full-step velocities)
  Lmp ref(MPI_COMM_WORLD);
  ref.cmd(energy_scene() + energy_fixes());
  ref.cmd("run 3000\nrun 3000");
  const auto eref = energies(ref);
  EXPECT_GT(eref[1], 0.0);    // the drive worked
  EXPECT_GT(eref[3], 0.0);    // and the contacts dissipated
  EXPECT_NE(eref[4], 0.0);    // the seal worked
  EXPECT_GT(eref[8], 0.0);    // the lower platen's contacts too
  {
    Lmp a(MPI_COMM_WORLD);
    a.cmd(energy_scene() + energy_fixes());
    a.cmd("run 3000\nwrite_restart " + file);
  }
  Lmp b(MPI_COMM_WORLD);
  b.cmd("processors * 1 1\nread_restart " + file + "\ncomm_modify vel yes");
  b.cmd("neighbor 2e-4 bin\nfix 1 all nve/sphere");
  b.cmd(energy_fixes());
  b.cmd("run 3000");
  expect_close(energies(b), eref, 1e-10);
  if (membrane_testing::rank() == 0) std::remove(file.c_str());

  // the same on one rank
  if (membrane_testing::nranks() > 1) {
    std::vector<double> one;
    if (membrane_testing::rank() == 0) {
      Lmp s(MPI_COMM_SELF);
      s.cmd(energy_scene() + energy_fixes());
      s.cmd("run 3000\nrun 3000");
      one = energies(s);
      expect_close(eref, one, 1e-10);
    }
  }
}

TEST(PlatenEnergyRestart, RefusesTheFormerRestartFormat)
{
  // written by fix platen before the energies existed (format version 1:
  // 12 values): one sphere below a force-controlled platen after 1000 steps.
  // This build reads only version 2: the fix command that takes the restart
  // data stops with an error that names the fix and both versions
  Lmp l(MPI_COMM_SELF);
  l.cmd("read_restart " + std::string(MEMBRANE_SOURCE_DIR) +
        "/unittest/platen/data/platen_v1.restart\ncomm_modify vel yes\nfix 1 all nve/sphere");
  try {
    l.lmp->input->one("fix top all platen hi 0.00052 mass 1e-4 mode force -1e-3 granular " +
                      law(10, 0, 0.5));
  } catch (LAMMPS_NS::LAMMPSException &e) {
    EXPECT_NE(std::string(e.what()).find("Fix platen top: restart data of format version 1; "
                                         "this build reads only version 2"),
              std::string::npos)
        << "message: " << e.what();
    return;
  }
  ADD_FAILURE() << "no error from fix platen on a restart of format version 1";
}

TEST(PlatenEnergy, ScalarIsElasticEnergyAndEnergyYes)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + sphere(0, 0, 0) + "fix 1 all nve/sphere\ntimestep 1e-7");
  // the sphere overlaps the platen by 1e-6
  l.cmd("fix top all platen hi " + num(R - 1e-6) + " granular " + law(0, 0, 0));
  l.cmd("thermo_style custom step pe f_top\nrun 0");
  const double el = 0.4 * 1e6 * std::pow(1e-6, 2.5);
  EXPECT_NEAR(l.var("f_top") / el, 1.0, 1e-12);
  EXPECT_EQ(l.var("f_top[22]"), l.var("f_top"));
  EXPECT_EQ(l.var("pe"), 0.0);
  l.cmd("fix_modify top energy yes\nrun 0");
  EXPECT_NEAR(l.var("pe") / el, 1.0, 1e-12);
  // another law: no contact energies (a warning at init), the body's still
  l.cmd("fix_modify top granular hooke 1000 0 damping velocity tangential linear_history 300 0 "
        "0.5\nrun 10");
  EXPECT_EQ(l.var("f_top[22]"), 0.0);
  EXPECT_EQ(l.var("f_top[23]"), 0.0);
  EXPECT_EQ(l.var("f_top"), 0.0);
}

TEST(PlatenEnergy, DissipationTallyIsOptional)
{
  // the damped bounce without 'dissipation yes': entry 23 stays 0 (the tally
  // costs the fix about a quarter of its instructions), the others are kept;
  // fix_modify turns it on
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene() + sphere(0, 0, 0));
  l.cmd("fix 1 all nve/sphere\ntimestep 1e-7");
  // overlapping by 1e-6 at rest: pushed out, damped, in contact for ~80 us
  l.cmd("fix top all platen hi " + num(R - 1e-6) +
        " granular fazekas 1e6 20 damping fazekas tangential fazekas 1e4 0 0");
  l.cmd("thermo_style custom step f_top[22] f_top[23]\nrun 100");
  EXPECT_GT(l.var("f_top[22]"), 0.0);    // in contact
  EXPECT_EQ(l.var("f_top[23]"), 0.0);
  l.cmd("fix_modify top dissipation yes\nrun 100");
  EXPECT_GT(l.var("f_top[22]"), 0.0);
  EXPECT_GT(l.var("f_top[23]"), 0.0);
}
