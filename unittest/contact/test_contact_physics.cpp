// Physics of the MEMBRANE contact law through LAMMPS: Hertz collision time
// and peak overlap, restitution against an independent ODE integration,
// sliding friction and the caps, rigid rotation of a contact, pair style
// against the sub-models in pair granular, the wall (R_eff = R, m_eff = m),
// and the stable vs literal tangential dashpot at the membrane.
#include "membrane_testing.h"

#include "atom.h"
#include "compute.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "input.h"
#include "membrane_contact.h"
#include "neigh_list.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using membrane_testing::Lmp;

namespace {
const double PI = 3.14159265358979323846;
const double D = 0.9e-3, R = 0.45e-3, RHO = 7500.0;
const double MASS = RHO * PI / 6.0 * D * D * D;
const double KN = 1e6, KT = 1e4;

std::string num(double x)
{
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// box with atom types 1 (grain) and 2 (membrane node)
std::string scene(const std::string &pair)
{
  return "units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
         "comm_modify vel yes\nregion box block -0.005 0.005 -0.005 0.005 -0.005 0.005\n"
         "create_box 2 box\n" +
      pair + "\nneighbor 2e-4 bin\nneigh_modify delay 0 every 1 check yes\n";
}

// pair_coeff line of the law for type pair "types" (style pair*, granular*)
std::string coeff_line(const std::string &types, const std::string &coeffs,
                       const std::string &style)
{
  if (style.rfind("pair", 0) == 0) return "pair_coeff " + types + " " + coeffs;
  // the same law through the granular sub-models of pair granular
  std::istringstream in(coeffs);
  std::string kn, gn, kt, gt, mu;
  in >> kn >> gn >> kt >> gt >> mu;
  std::string tang = style == "granular_literal" ? "fazekas/literal"
      : style == "granular_shared"               ? "fazekas/shared"
      : style == "granular_body"                 ? "fazekas/body"
                                                 : "fazekas";
  return "pair_coeff " + types + " fazekas " + kn + " " + gn + " damping fazekas tangential " +
      tang + " " + kt + " " + gt + " " + mu + (style == "granular_shared" ? " 3" : "");
}

std::string law_pair(const std::string &coeffs, const std::string &style)
{
  // pair_body: the pair style's default (no keywords)
  std::string ps = style == "pair" ? "gran/fazekas/history tdamp stable"
      : style == "pair_literal"    ? "gran/fazekas/history tdamp literal"
      : style == "pair_shared"     ? "gran/fazekas/history tshare 3"
      : style == "pair_body"       ? "gran/fazekas/history"
                                   : "granular";
  return "pair_style " + ps + "\n" + coeff_line("* *", coeffs, style);
}

double *xof(Lmp &l, int tag)
{
  return l.lmp->atom->x[l.lmp->atom->map(tag)];
}
double *vof(Lmp &l, int tag)
{
  return l.lmp->atom->v[l.lmp->atom->map(tag)];
}
double *fof(Lmp &l, int tag)
{
  return l.lmp->atom->f[l.lmp->atom->map(tag)];
}
double *wof(Lmp &l, int tag)
{
  return l.lmp->atom->omega[l.lmp->atom->map(tag)];
}
double *tqof(Lmp &l, int tag)
{
  return l.lmp->atom->torque[l.lmp->atom->map(tag)];
}

// integral_0^1 du / sqrt(1 - u^(5/2)) = sqrt(pi) Gamma(7/5) / Gamma(9/10)
const double HERTZ_I = std::sqrt(PI) * std::tgamma(1.4) / std::tgamma(0.9);

struct Collision {
  double duration, peak, vout;
};

// head-on collision from touching at relative speed v0; returns the
// contact duration (zero crossings interpolated), peak overlap, exit speed
Collision head_on(const std::string &coeffs, double v0, double dt, bool wall)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(law_pair(coeffs, "pair")));
  if (wall) {
    std::istringstream in(coeffs);
    std::string kn, gn, kt, gt, mu;
    in >> kn >> gn >> kt >> gt >> mu;
    l.cmd("create_atoms 1 single 0 0 " + num(R) + " units box");
    l.cmd("fix w all wall/gran granular fazekas " + kn + " " + gn +
          " damping fazekas "
          "tangential fazekas " +
          kt + " " + gt + " " + mu + " zplane 0 NULL");
  } else {
    l.cmd("create_atoms 1 single 0 0 " + num(-R) + " units box");
    l.cmd("create_atoms 1 single 0 0 " + num(R) + " units box");
  }
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("fix nve all nve/sphere\ntimestep " + num(dt));
  if (wall)
    l.cmd("velocity all set 0 0 " + num(-v0));
  else {
    l.cmd("set atom 1 vz " + num(0.5 * v0));
    l.cmd("set atom 2 vz " + num(-0.5 * v0));
  }
  l.cmd("run 0 post no");
  auto overlap = [&]() {
    return wall ? R - xof(l, 1)[2] : 2.0 * R - (xof(l, 2)[2] - xof(l, 1)[2]);
  };
  Collision c{0.0, 0.0, 0.0};
  double prev = overlap(), t = 0.0;
  for (int step = 1; step < 10000000; step++) {
    l.cmd("run 1 pre no post no");
    t += dt;
    const double d = overlap();
    c.peak = std::max(c.peak, d);
    if (d < 0.0 && prev >= 0.0) {
      c.duration = t - dt * d / (d - prev);    // linear interpolation of the crossing
      break;
    }
    prev = d;
  }
  c.vout = wall ? vof(l, 1)[2] : vof(l, 2)[2] - vof(l, 1)[2];
  return c;
}

// independent reference: RK4 of m_eff x'' = -max(0, kn x^1.5 + gn x^0.5 x')
double restitution_reference(double kn, double gn, double meff, double v0)
{
  auto acc = [&](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double f = kn * std::pow(x, 1.5) + gn * std::sqrt(x) * v;
    return -(f > 0.0 ? f : 0.0) / meff;
  };
  double x = 0.0, v = v0;
  const double h = 1e-11;
  for (int k = 0; k < 100000000; k++) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0.0) break;
  }
  return -v / v0;
}
}    // namespace

TEST(ContactPhysics, HertzCollisionTimeAndPeakOverlap)
{
  const double meff = 0.5 * MASS, v0 = 0.8;
  const double peak = std::pow(5.0 * meff * v0 * v0 / (4.0 * KN), 0.4);
  const double tc = 2.0 * HERTZ_I * peak / v0;
  // the model sheet's numbers: ~61 steps of 1e-6 s, peak ~1.9 % of d
  EXPECT_NEAR(tc / 1e-6, 61.5, 1.0);
  EXPECT_NEAR(peak / D, 0.0186, 0.0005);
  auto c = head_on("1e6 0 1e4 0 0.5", v0, 1e-8, false);
  EXPECT_NEAR(c.duration / tc, 1.0, 1e-3);
  EXPECT_NEAR(c.peak / peak, 1.0, 1e-4);
  EXPECT_NEAR(c.vout / v0, 1.0, 1e-6);    // elastic
}

TEST(ContactPhysics, RestitutionAgainstOdeReference)
{
  const double meff = 0.5 * MASS;
  for (double gn : {1.0, 10.0}) {
    for (double v0 : {0.8, 0.05}) {
      const double eref = restitution_reference(KN, gn, meff, v0);
      auto c = head_on("1e6 " + num(gn) + " 1e4 0 0.5", v0, 1e-8, false);
      const double e = c.vout / v0;
      EXPECT_LT(eref, 0.999) << "damping too weak to test at gn " << gn;
      EXPECT_NEAR(e, eref, 2e-4) << "gn " << gn << " v0 " << v0;
    }
  }
}

TEST(ContactPhysics, WallCollisionUsesMassAndRadiusOfTheSphere)
{
  // fix wall/gran with the fazekas sub-models: m_eff = m, the law has no R_eff
  const double v0 = 0.4;
  const double peak = std::pow(5.0 * MASS * v0 * v0 / (4.0 * KN), 0.4);
  const double tc = 2.0 * HERTZ_I * peak / v0;
  auto c = head_on("1e6 0 1e4 0 0.5", v0, 1e-8, true);
  EXPECT_NEAR(c.duration / tc, 1.0, 1e-3);
  EXPECT_NEAR(c.peak / peak, 1.0, 1e-4);
  EXPECT_NEAR(c.vout / v0, 1.0, 1e-6);
  const double eref = restitution_reference(KN, 10.0, MASS, v0);
  auto cd = head_on("1e6 10 1e4 0 0.5", v0, 1e-8, true);
  EXPECT_NEAR(cd.vout / v0, eref, 2e-4);
}

namespace {
// a sphere held at a fixed overlap delta0 against a fixed partner (wall or
// sphere) and dragged tangentially (x) at speed v: positions are not
// integrated, so the displacement grows by v*dt per step.  Returns F_x per step.
std::vector<double> drag(const std::string &kind, double delta0, double gt,
                         const std::vector<double> &speeds, double &fn)
{
  Lmp l(MPI_COMM_SELF);
  const std::string coeffs = "1e6 0 1e4 " + num(gt) + " 0.5";
  l.cmd(scene(kind == "wall" ? "pair_style none" : law_pair(coeffs, kind)));
  l.cmd("create_atoms 1 single 0 0 " + num(R - delta0) + " units box");
  if (kind == "wall")
    l.cmd("fix w all wall/gran granular fazekas 1e6 0 damping fazekas tangential fazekas 1e4 " +
          num(gt) + " 0.5 zplane 0 NULL");
  else
    l.cmd("create_atoms 1 single 0 0 " + num(-R) + " units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("timestep 1e-6\nrun 0 post no");
  std::vector<double> fx;
  for (double v : speeds) {
    vof(l, 1)[0] = v;
    l.cmd("run 1 pre no post no");
    fx.push_back(fof(l, 1)[0]);
    fn = fof(l, 1)[2];
  }
  return fx;
}
}    // namespace

TEST(ContactPhysics, SlidingFrictionAndCaps)
{
  const double delta0 = 2e-6, v = 1e-3, dt = 1e-6, mu = 0.5;
  const double fn = KN * std::pow(delta0, 1.5);
  const double ximax = mu * fn / KT;
  const int nsat = (int) std::ceil(ximax / (v * dt));    // steps to reach the cap
  ASSERT_GT(nsat, 20);
  std::vector<double> speeds(2 * nsat, v);
  speeds.insert(speeds.end(), 3 * nsat, -v);
  for (std::string kind : {"wall", "pair", "granular"}) {
    double fnz = 0.0;
    auto fx = drag(kind, delta0, 0.0, speeds, fnz);
    EXPECT_NEAR(fnz / fn, 1.0, 1e-12) << kind;
    // stick: F_t = -kt xi, xi = k v dt
    for (int k = 1; k < nsat; k++) EXPECT_NEAR(fx[k - 1], -KT * k * v * dt, 1e-12 * fn) << kind;
    // slide: |F_t| = mu F_n
    for (int k = nsat + 1; k < 2 * nsat; k++) EXPECT_NEAR(fx[k - 1], -mu * fn, 1e-12 * fn) << kind;
    // reversal: xi was capped at mu fn / kt, so F_t crosses zero after
    // ximax/(v dt) steps (an uncapped xi would need 2*nsat - 1 steps more)
    for (int k = 1; k < 2 * nsat; k++) {
      const double xi = std::max(ximax - k * v * dt, -ximax);
      EXPECT_NEAR(fx[2 * nsat + k - 1], -KT * xi, 1e-9 * fn) << kind << " k " << k;
    }
  }
}

TEST(ContactPhysics, SlidingWithDashpot)
{
  // F_t = -kt xi - gt v_t below the Coulomb limit (stable dashpot at m_eff)
  const double delta0 = 2e-6, v = 1e-4, dt = 1e-6, gt = 0.01;
  const double fn = KN * std::pow(delta0, 1.5);
  std::vector<double> speeds(10, v);
  double fnz = 0.0;
  auto fx = drag("wall", delta0, gt, speeds, fnz);
  const double mt = 2.0 / 7.0 * MASS;
  const double gteff = -mt * std::expm1(-gt * dt / mt) / dt;
  for (int k = 1; k <= 10; k++) EXPECT_NEAR(fx[k - 1], -KT * k * v * dt - gteff * v, 1e-12 * fn);
  ASSERT_LT(std::abs(fx[9]), 0.5 * fn);
}

TEST(ContactPhysics, RigidRotationTurnsTangentialForce)
{
  for (std::string kind : {"pair", "granular"}) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(law_pair("1e6 0 1e4 0 0.5", kind)));
    const double delta0 = 2e-6, r = 2 * R - delta0;
    l.cmd("create_atoms 1 single " + num(0.5 * r) + " 0 0 units box");
    l.cmd("create_atoms 1 single " + num(-0.5 * r) + " 0 0 units box");
    l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
    l.cmd("timestep 1e-6\nrun 0 post no");
    // build up xi along +y by dragging atom 1
    for (int k = 0; k < 10; k++) {
      vof(l, 1)[1] = 1e-3;
      l.cmd("run 1 pre no post no");
    }
    const double f0[3] = {fof(l, 1)[0], fof(l, 1)[1], fof(l, 1)[2]};
    ASSERT_NEAR(f0[1], -KT * 10 * 1e-3 * 1e-6, 1e-15);
    // rotate the pair rigidly by 90 degrees about z in 1000 steps, with the
    // spins that make the contact points move together (v_t = 0)
    const int nrot = 1000;
    const double dth = 0.5 * PI / nrot, Omega = dth / 1e-6;
    for (int s = 1; s <= nrot; s++) {
      const double th = s * dth, c = std::cos(th), sn = std::sin(th);
      for (int tag : {1, 2}) {
        const double sgn = tag == 1 ? 0.5 * r : -0.5 * r;
        double *x = xof(l, tag), *v = vof(l, tag), *w = wof(l, tag);
        x[0] = sgn * c;
        x[1] = sgn * sn;
        x[2] = 0.0;
        v[0] = -Omega * x[1];
        v[1] = Omega * x[0];
        v[2] = 0.0;
        w[0] = w[1] = 0.0;
        w[2] = Omega * r / (2.0 * R);
      }
      l.cmd("run 1 pre no post no");
    }
    // force on 1 rotated by 90 degrees: (fx, fy) -> (-fy, fx), same magnitude
    const double *f = fof(l, 1);
    const double mag0 = std::hypot(f0[0], f0[1], f0[2]), mag = std::hypot(f[0], f[1], f[2]);
    EXPECT_NEAR(mag / mag0, 1.0, 1e-9) << kind;
    EXPECT_NEAR(f[0], -f0[1], 1e-9 * mag0) << kind;
    EXPECT_NEAR(f[1], f0[0], 1e-9 * mag0) << kind;
    // torques on both spheres: -(n x fs)(R - delta/2), equal for equal radii
    const double *t1 = tqof(l, 1), *t2 = tqof(l, 2);
    EXPECT_NEAR(t1[2], t2[2], 1e-12 * std::abs(t1[2])) << kind;
    EXPECT_NEAR(std::abs(t1[2]), KT * 10 * 1e-3 * 1e-6 * (R - 0.5 * delta0),
                1e-9 * std::abs(t1[2]));
  }
}

namespace {
// run a dense 32-atom configuration for nsteps and return x, v, f, omega, torque
std::vector<std::vector<double>> dense_run(const std::string &style, const std::string &newton,
                                           int nsteps)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd("variable newton_pair index " + newton);
  l.cmd(std::string("variable input_dir index ") + MEMBRANE_SOURCE_DIR + "/unittest/force-styles");
  l.lmp->input->file(
      (std::string(MEMBRANE_SOURCE_DIR) + "/unittest/force-styles/in.membrane-granular").c_str());
  l.cmd(law_pair("1e6 1 1e4 1 0.5", style));
  l.cmd(coeff_line("1 2", "1e6 2 1e4 1 0.3", style));
  l.cmd("fix nve all nve/sphere\nrun " + std::to_string(nsteps) + " post no");
  return {l.gather("x", 3), l.gather("v", 3), l.gather("f", 3), l.gather("omega", 3),
          l.gather("torque", 3)};
}
}    // namespace

TEST(ContactPhysics, PairStyleEqualsGranularSubModels)
{
  for (std::string variant : {"", "_literal", "_shared", "_body"}) {
    // 40 steps: the light type-2 atoms start with 6 % overlaps and leave the
    // box soon after
    auto a = dense_run("pair" + variant, "on", 40);
    auto b = dense_run("granular" + variant, "on", 40);
    const char *names[] = {"x", "v", "f", "omega", "torque"};
    for (int q = 0; q < 5; q++) {
      const double scale = membrane_testing::max_abs(a[q]);
      ASSERT_GT(scale, 0.0) << names[q];
      EXPECT_LE(membrane_testing::max_abs_diff(a[q], b[q]), 1e-12 * scale) << names[q] << variant;
    }
  }
}

TEST(ContactPhysics, StableDashpotAtTheMembraneDoesNotReverse)
{
  // a membrane node (d 1 mm, 100 kg/m^3, no rotation: fix nve) pressed on a
  // frozen grain with F = 1e-4 N and sliding at 1 cm/s: gt dt / m_eff = 19
  for (std::string mode : {"stable", "literal"}) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene("pair_style gran/fazekas/history tdamp " + mode +
                "\npair_coeff * * 1e6 1 1e4 1 0.5"));
    const double F = 1e-4, delta0 = std::pow(F / KN, 2.0 / 3.0);
    l.cmd("create_atoms 2 single " + num(R + 0.5e-3 - delta0) + " 0 0 units box");
    l.cmd("create_atoms 1 single 0 0 0 units box");
    l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
    l.cmd("set type 2 diameter 1e-3\nset type 2 density 100");
    l.cmd("group node type 2\ngroup grain type 1\nfix freeze grain freeze");
    l.cmd("fix nve node nve\nfix push node addforce " + num(-F) + " 0 0");
    l.cmd("velocity node set 0 0.01 0\ntimestep 1e-6\nrun 0 post no");
    // tangential force (y) on the node over 100 steps; look at the last 20
    int flips = 0;
    double prev = 0.0, flate = 0.0;
    const double fcap = 0.5 * F;
    for (int k = 0; k < 100; k++) {
      l.cmd("run 1 pre no post no");
      const double fy = fof(l, 1)[1];
      if (k >= 80) {
        if (fy * prev < 0.0) flips++;
        flate = std::max(flate, std::abs(fy));
      }
      prev = fy;
    }
    if (mode == "stable") {
      // the dashpot removes at most 2/7 of v_t per step; the spring-dashpot
      // motion dies out smoothly
      EXPECT_LT(flate, 1e-5 * fcap);
    } else {
      // the paper's explicit dashpot overshoots every step: the force flips
      // sign every step at the Coulomb limit, only the cap bounds it
      EXPECT_GE(flips, 19);
      EXPECT_GT(flate, 0.99 * fcap);
    }
  }
}

TEST(ContactPhysics, StableDashpotTakesMassesSetBetweenRuns)
{
  // the stable dashpot is kept per contact; a mass set between runs must
  // reach it at the next run.  Two grains touching along z, 1 sliding along x
  // at 0.1 mm/s, no integrator (the state stays); after 'set mass' on 2
  // (m_eff from m/2 to 10/11 m: gt dt/m_t from 2.45 to 1.35, gt_eff from
  // 0.37 to 0.55 gt), compute()'s tangential force in the next run must be
  // single()'s, which computes the dashpot afresh; a kept stale coefficient
  // is 30 % off.
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(law_pair("1e6 0 1e4 1 0.5", "pair")));
  const double delta0 = 2e-6, v = 1e-4;
  l.cmd("create_atoms 1 single 0 0 " + num(R - delta0) + " units box");
  l.cmd("create_atoms 1 single 0 0 " + num(-R) + " units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("compute pl all pair/local p4\ncompute fs all reduce sum c_pl inputs local");
  l.cmd("thermo_style custom step c_fs\ntimestep 1e-6");
  l.cmd("set atom 1 vx " + num(v) + "\nrun 3 post no");
  auto *fs = l.lmp->modify->get_compute_by_id("fs");
  ASSERT_NE(fs, nullptr);
  const double before = std::abs(fof(l, 1)[0]);
  EXPECT_NEAR(before, fs->compute_scalar(), 1e-12 * before);
  const double mt0 = 2.0 / 7.0 * 0.5 * MASS, xi = 3 * v * 1e-6;
  EXPECT_NEAR(before, KT * xi - mt0 * std::expm1(-1e-6 / mt0) / 1e-6 * v, 1e-9 * before);

  l.cmd("set atom 2 mass " + num(10.0 * MASS) + "\nrun 0 post no");
  const double after = std::abs(fof(l, 1)[0]);
  const double mt1 = 2.0 / 7.0 * (10.0 / 11.0) * MASS;
  EXPECT_NEAR(after, KT * xi - mt1 * std::expm1(-1e-6 / mt1) / 1e-6 * v, 1e-9 * after);
  EXPECT_NEAR(after, fs->compute_scalar(), 1e-12 * after);
  EXPECT_GT(after, 1.2 * before);
}

namespace {
// a grain spinning about z at 0.2 rad/s inside a hexagonal ring of six
// frozen grains (overlaps 1 um, gn = 0) with the scene's gt = 1 N s/m at
// dt = 2e-6 s; the torque on it (z) after each of nsteps steps
std::vector<double> spin_in_ring(const std::string &pair_style, int nsteps)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("pair_style " + pair_style + "\npair_coeff * * 1e6 0 1e4 1 0.5"));
  const double dist = 2.0 * R - 1e-6;
  l.cmd("create_atoms 1 single 0 0 0 units box");
  for (int k = 0; k < 6; k++)
    l.cmd("create_atoms 1 single " + num(dist * std::cos(k * PI / 3.0)) + " " +
          num(dist * std::sin(k * PI / 3.0)) + " 0 units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("group spin id 1\ngroup ring subtract all spin\nfix freeze ring freeze");
  l.cmd("fix nve spin nve/sphere\nset atom 1 omega 0 0 0.2\ntimestep 2e-6\nrun 0 post no");
  std::vector<double> tq;
  for (int k = 0; k < nsteps; k++) {
    l.cmd("run 1 pre no post no");
    tq.push_back(tqof(l, 1)[2]);
  }
  return tq;
}
}    // namespace

TEST(ContactPhysics, SharedInertiaStopsTheDashpotsOvershooting)
{
  // gt dt / m_t = 4.9 for two grains of the scene at 2 us: the stable dashpot
  // saturates at m_t/dt, each contact stopping its pair's relative motion in
  // one step; six of them on one grain change its spin by -6 m_t/(0.4 m) =
  // -2.1 times itself per step: the torque flips sign and grows every step
  // until the six contacts slide, then flips at the Coulomb cap for ever
  const int nsteps = 16;
  auto t1 = spin_in_ring("gran/fazekas/history tdamp stable", nsteps);
  const double delta = 1e-6, cap = 6.0 * (R - 0.5 * delta) * 0.5 * KN * std::pow(delta, 1.5);
  for (int k = nsteps - 8; k < nsteps; k++) {
    EXPECT_NEAR(std::abs(t1[k]), cap, 1e-6 * cap) << k;
    EXPECT_LT(t1[k] * t1[k - 1], 0.0) << k;
  }
  // inertia shared among 3 contacts: the dashpots' motion dies out, by more
  // than two orders of magnitude in 8 steps (what is left, 4e-3 of the
  // first torque at most, is the tangential springs' slow creep)
  auto t3 = spin_in_ring("gran/fazekas/history tshare 3", nsteps);
  EXPECT_GT(std::abs(t3[0]), 1e-3 * cap);
  for (int k = nsteps - 8; k < nsteps; k++) EXPECT_LT(std::abs(t3[k]), 1e-2 * std::abs(t3[0])) << k;
}

TEST(ContactPhysics, BodyDashpotDoesNotOvershootWithSixContacts)
{
  // the ring above with tdamp body: the spinning grain's six contacts give it
  // n = 6 (counted at the setup), its frozen ring partners have no mobility:
  // 1/m_t = 6 (7/2)/m, and the six dashpots together remove
  // 15/21 (1 - exp(-gt dt/m_t)) < 1 of its spin per step: no overshoot.  The
  // torque (dashpot and tangential springs) changes sign at most once, as
  // the springs relax, and dies out; the default flips sign every step
  const int nsteps = 16;
  auto tb = spin_in_ring("gran/fazekas/history", nsteps);    // the default
  int flips = 0;
  for (int k = 1; k < nsteps; k++)
    if (tb[k] * tb[k - 1] < 0.0) flips++;
  EXPECT_LE(flips, 1);
  const double delta = 1e-6, cap = 6.0 * (R - 0.5 * delta) * 0.5 * KN * std::pow(delta, 1.5);
  EXPECT_GT(std::abs(tb[0]), 1e-3 * cap);
  EXPECT_LT(std::abs(tb[nsteps - 1]), 1e-2 * std::abs(tb[0]));
  auto t1 = spin_in_ring("gran/fazekas/history tdamp stable", nsteps);
  for (int k = nsteps - 8; k < nsteps; k++) EXPECT_LT(t1[k] * t1[k - 1], 0.0) << k;
}

TEST(ContactPhysics, SingleFindsEachPairsHistoryInAnyOrder)
{
  // single() looks for the pair's history from the entry after the last one
  // it found: asked for every touching pair of the dense configuration in
  // reverse list order, it must give each pair the tangential force of that
  // pair's own stored history (the law evaluated with it here)
  Lmp l(MPI_COMM_SELF);
  l.cmd("variable newton_pair index on");
  l.cmd(std::string("variable input_dir index ") + MEMBRANE_SOURCE_DIR + "/unittest/force-styles");
  l.lmp->input->file(
      (std::string(MEMBRANE_SOURCE_DIR) + "/unittest/force-styles/in.membrane-granular").c_str());
  l.cmd(law_pair("1e6 1 1e4 1 0.5", "pair"));
  l.cmd(coeff_line("1 2", "1e6 2 1e4 1 0.3", "pair"));
  l.cmd("fix nve all nve/sphere\nrun 10 post no");
  auto *pair = l.lmp->force->pair;
  auto *list = pair->list;
  auto *atom = l.lmp->atom;
  auto *hist = dynamic_cast<LAMMPS_NS::FixNeighHistory *>(
      l.lmp->modify->get_fix_by_style("^NEIGH_HISTORY").front());
  ASSERT_NE(hist, nullptr);
  const double dt = l.lmp->update->dt;
  int checked = 0;
  for (int ii = list->inum - 1; ii >= 0; ii--) {
    const int i = list->ilist[ii];
    for (int jj = list->numneigh[i] - 1; jj >= 0; jj--) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      double **x = atom->x;
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = atom->radius[i] + atom->radius[j];
      if (rsq >= radsum * radsum) continue;
      double fforce;
      pair->single(i, j, atom->type[i], atom->type[j], rsq, 0.0, 1.0, fforce);
      double h[LAMMPS_NS::MembraneContact::NHISTORY];
      for (int k = 0; k < LAMMPS_NS::MembraneContact::NHISTORY; k++)
        h[k] = hist->firstvalue[i][LAMMPS_NS::MembraneContact::NHISTORY * jj + k];
      // the coefficients set above: * * and 1 2
      const LAMMPS_NS::MembraneContact::Coeffs c = atom->type[i] != atom->type[j]
          ? LAMMPS_NS::MembraneContact::Coeffs{1e6, 2, 1e4, 1, 0.3}
          : LAMMPS_NS::MembraneContact::Coeffs{1e6, 1, 1e4, 1, 0.5};
      double fij[3], ti[3], tj[3], fn, fs[3];
      LAMMPS_NS::MembraneContact::pair_contact(c, std::fabs(h[3]), dt, 0, del, rsq, atom->radius[i],
                                               atom->radius[j], atom->v[i], atom->v[j],
                                               atom->omega[i], atom->omega[j], h, fij, ti, tj, fn,
                                               fs);
      const double ft = std::sqrt(fs[0] * fs[0] + fs[1] * fs[1] + fs[2] * fs[2]);
      EXPECT_NEAR(pair->svector[3], ft, 1e-12 * (ft + fn)) << i << " " << j;
      checked++;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(ContactPhysics, SingleForComputePairLocal)
{
  // compute pair/local calls single(): the stored contact's normal force,
  // tangential force and overlap, without updating the history
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(law_pair("1e6 0 1e4 0 0.5", "pair")));
  const double delta0 = 2e-6;
  l.cmd("create_atoms 1 single 0 0 " + num(R - delta0) + " units box");
  l.cmd("create_atoms 1 single 0 0 " + num(-R) + " units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("compute pl all pair/local force p1 p2 p3 p4 p5 p6");
  l.cmd("compute fsum all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] c_pl[7] "
        "inputs local");
  l.cmd("thermo_style custom step c_fsum[1] c_fsum[2] c_fsum[7]\ntimestep 1e-6\nrun 0 post no");
  for (int k = 0; k < 7; k++) {
    vof(l, 1)[0] = 1e-3;
    l.cmd("run 1 pre no post no");
  }
  const double fn = KN * std::pow(delta0, 1.5);
  const double ft = -KT * 7 * 1e-3 * 1e-6;
  ASSERT_NEAR(fof(l, 1)[0], ft, 1e-12 * fn);
  // evaluate twice: single() must not change the history
  for (int rep = 0; rep < 2; rep++) {
    EXPECT_NEAR(l.var("c_fsum[1]"), fn, 1e-12 * fn);    // force = F_n
    // F_t,x on atom i of the pair (the neighbor list decides which is i)
    EXPECT_NEAR(std::abs(l.var("c_fsum[2]")), std::abs(ft), 1e-12 * fn);
    EXPECT_NEAR(std::abs(l.var("c_fsum[3]")), 0.0, 1e-15 * fn);    // F_t,y
    EXPECT_NEAR(l.var("c_fsum[5]"), std::abs(ft), 1e-12 * fn);     // |F_t|
    EXPECT_NEAR(l.var("c_fsum[6]"), fn, 1e-12 * fn);               // F_n
    EXPECT_NEAR(l.var("c_fsum[7]"), delta0, 1e-12 * delta0);       // overlap
  }
  EXPECT_NEAR(fof(l, 1)[0], ft, 1e-12 * fn);
}

namespace {
// two grains touching along z at the overlap delta0 (positions not
// integrated), rolling on each other without sliding (omega_x = +w on the
// upper, -w on the lower: equal velocities at the contact point), through
// pair granular with the fazekas sub-models and LAMMPS's rolling sds
// (kroll, groll 0, muroll); the x torque on the upper grain after each step
std::vector<double> roll(double kroll, double muroll, int nsteps, double &fn, double &ov)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("pair_style granular\npair_coeff * * fazekas 1e6 0 damping fazekas tangential "
              "fazekas 1e4 0 0.5 rolling sds " +
              num(kroll) + " 0 " + num(muroll)));
  const double delta0 = 2e-6, w = 2.0;
  l.cmd("create_atoms 1 single 0 0 " + num(R - delta0) + " units box");
  l.cmd("create_atoms 1 single 0 0 " + num(-R) + " units box");
  l.cmd("set type 1 diameter " + num(D) + "\nset type 1 density " + num(RHO));
  l.cmd("set atom 1 omega " + num(w) + " 0 0\nset atom 2 omega " + num(-w) + " 0 0");
  l.cmd("compute pl all pair/local p13\ncompute ov all reduce max c_pl inputs local");
  l.cmd("thermo_style custom step c_ov\ntimestep 1e-6\nrun 0 post no");
  std::vector<double> tq;
  for (int k = 0; k < nsteps; k++) {
    l.cmd("run 1 pre no post no");
    tq.push_back(tqof(l, 1)[0]);
  }
  fn = fof(l, 1)[2];
  ov = l.var("c_ov");
  return tq;
}
}    // namespace

TEST(ContactPhysics, RollingResistanceWithTheFazekasLaw)
{
  // the spins stay (no integrator): the rolling displacement grows by
  // Reff * 2w * dt per step, its spring torque -Reff kroll xi, until the
  // torque reaches its cap Reff muroll F_n (F_n = kn delta0^(3/2)); no
  // tangential force (pure rolling), so the torque is the rolling one alone
  const double delta0 = 2e-6, w = 2.0, dt = 1e-6, reff = 0.5 * R, kroll = 1e4, mur = 0.1;
  double fn = 0.0, ov = 0.0;
  const auto tq = roll(kroll, mur, 400, fn, ov);
  EXPECT_NEAR(ov, delta0, 1e-15) << "p13 of pair granular: the fazekas normal model's overlap";
  EXPECT_NEAR(std::abs(fn), KN * std::pow(delta0, 1.5), 1e-9 * std::abs(fn));
  const double cap = reff * mur * std::abs(fn);
  for (int k = 0; k < 10; k++) {    // the spring: |tau| = Reff kroll Reff 2w dt (k + 1)
    const double xi = reff * 2.0 * w * dt * (k + 1);
    ASSERT_LT(reff * kroll * xi, cap);
    EXPECT_NEAR(tq[k], -reff * kroll * xi, 1e-9 * reff * kroll * xi) << "step " << k + 1;
  }
  EXPECT_NEAR(tq.back(), -cap, 1e-9 * cap) << "the torque at its cap Reff muroll F_n";
}
