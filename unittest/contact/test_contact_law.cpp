// Unit tests of the MEMBRANE contact law itself (membrane_contact.h), without
// LAMMPS: the formula, the clamp, the two caps, the frame rotation and the
// stable dashpot, against hand-computed values.
#include "membrane_contact.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace LAMMPS_NS::MembraneContact;

TEST(ContactLaw, NormalForceIsHertzPlusBrilliantovDamping)
{
  const double kn = 1e6, gn = 1.0, d = 5.5e-7;
  EXPECT_DOUBLE_EQ(normal_force(kn, 0.0, d, 0.0), kn * std::pow(d, 1.5));
  // approaching (vn < 0) damping is repulsive, separating it reduces F_n
  EXPECT_DOUBLE_EQ(normal_force(kn, gn, d, -0.01),
                   kn * std::pow(d, 1.5) + gn * std::sqrt(d) * 0.01);
  EXPECT_DOUBLE_EQ(normal_force(kn, gn, d, 0.01), kn * std::pow(d, 1.5) - gn * std::sqrt(d) * 0.01);
}

TEST(ContactLaw, NormalForceNeverAttracts)
{
  // fast separation: kn d^1.5 - gn d^0.5 vn < 0 is clamped to zero
  const double d = 1e-7;
  ASSERT_LT(1e6 * d - 1.0 * 1.0, 0.0);
  EXPECT_EQ(normal_force(1e6, 1.0, d, 1.0), 0.0);
}

TEST(ContactLaw, TangentialSpringDashpotBelowCoulomb)
{
  const double n[3] = {0, 0, 1}, vt[3] = {1e-3, 0, 0};
  double xi[3] = {0, 0, 0}, fs[3];
  const double kt = 1e4, gt = 0.5, mu = 0.5, fn = 1.0, dt = 1e-6;
  tangential_force(kt, gt, mu, fn, n, vt, dt, 1, xi, fs);
  EXPECT_DOUBLE_EQ(xi[0], 1e-9);
  EXPECT_DOUBLE_EQ(fs[0], -kt * 1e-9 - gt * 1e-3);
  EXPECT_EQ(fs[1], 0.0);
  EXPECT_EQ(fs[2], 0.0);
}

TEST(ContactLaw, DisplacementAndForceCaps)
{
  const double n[3] = {0, 0, 1}, vt[3] = {0, 2.0, 0};
  const double kt = 1e4, mu = 0.5, fn = 1e-3, dt = 1e-6;
  double xi[3] = {0, 0, 0}, fs[3];
  for (int k = 0; k < 100; k++) tangential_force(kt, 0.0, mu, fn, n, vt, dt, 1, xi, fs);
  // 100 steps of 2e-6 = 2e-4 >> mu fn / kt = 5e-8: xi shortened to the cap
  EXPECT_NEAR(xi[1], mu * fn / kt, 1e-22);
  EXPECT_NEAR(std::hypot(fs[0], fs[1], fs[2]), mu * fn, 1e-18);
  // with a dashpot the force cap acts on top of the xi cap
  tangential_force(kt, 1.0, mu, fn, n, vt, dt, 1, xi, fs);
  EXPECT_NEAR(std::hypot(fs[0], fs[1], fs[2]), mu * fn, 1e-18);
  EXPECT_NEAR(xi[1], mu * fn / kt, 1e-22);
}

TEST(ContactLaw, FrameRotationKeepsLength)
{
  // xi along y, the normal turns by 0.1 rad about z: xi turns with it
  double xi[3] = {0, 3e-7, 0}, fs[3];
  const double a = 0.1, n[3] = {std::cos(a), std::sin(a), 0}, vt[3] = {0, 0, 0};
  tangential_force(1e4, 0.0, 0.5, 1.0, n, vt, 1e-6, 1, xi, fs);
  EXPECT_NEAR(std::hypot(xi[0], xi[1], xi[2]), 3e-7, 1e-22);
  EXPECT_NEAR(xi[0], -3e-7 * std::sin(a), 1e-21);
  EXPECT_NEAR(xi[1], 3e-7 * std::cos(a), 1e-21);
  EXPECT_NEAR(xi[0] * n[0] + xi[1] * n[1] + xi[2] * n[2], 0.0, 1e-22);
}

TEST(ContactLaw, NoUpdateLeavesHistory)
{
  double xi[3] = {1e-8, 2e-8, 0}, fs[3];
  const double n[3] = {0, 0, 1}, vt[3] = {5, 5, 0};
  tangential_force(1e4, 0.0, 0.5, 1.0, n, vt, 1e-6, 0, xi, fs);
  EXPECT_EQ(xi[0], 1e-8);
  EXPECT_EQ(xi[1], 2e-8);
}

TEST(ContactLaw, StableDashpotIsExactOverOneStep)
{
  const double gt = 1.0, dt = 1e-6;
  // grain-grain of the scene: m_eff = 1.43e-6 kg; grain-membrane: 5.1e-8 kg
  for (double meff : {1.43e-6, 5.14e-8}) {
    const double mt = 2.0 / 7.0 * meff;
    const double g = tangential_damping(gt, meff, dt, STABLE);
    // one explicit step with g gives exactly the exponential decay of the dashpot
    EXPECT_NEAR(1.0 - g * dt / mt, std::exp(-gt * dt / mt), 1e-14);
    EXPECT_LE(g * dt / mt, 1.0);    // never reverses the relative velocity
    EXPECT_EQ(tangential_damping(gt, meff, dt, LITERAL), gt);
  }
  // small gt dt/m: the stable dashpot tends to the literal one
  EXPECT_NEAR(tangential_damping(1e-6, 1.0, 1e-6, STABLE), 1e-6, 1e-15);
}

TEST(ContactLaw, StableDashpotWithSharedInertia)
{
  const double gt = 1.0, meff = 1.43e-6, mt = 2.0 / 7.0 * meff;
  // share 1 is the two-body dashpot, bit for bit
  EXPECT_EQ(tangential_damping(gt, meff, 2e-6, STABLE, 1.0),
            tangential_damping(gt, meff, 2e-6, STABLE));
  for (double share : {2.0, 3.0, 6.0}) {
    for (double dt : {0.25e-6, 1e-6, 2e-6, 4e-6}) {
      const double g = tangential_damping(gt, meff, dt, STABLE, share);
      // exact over a step for the mass m_t/N
      EXPECT_NEAR(1.0 - g * dt * share / mt, std::exp(-gt * dt * share / mt), 1e-14);
      // weaker than the two-body one, never above m_t/(N dt)
      EXPECT_LT(g, tangential_damping(gt, meff, dt, STABLE));
      EXPECT_LE(g * dt * share / mt, 1.0);
    }
    // far past the pair's relaxation time: m_t/(N dt)
    EXPECT_NEAR(tangential_damping(gt, meff, 1e-4, STABLE, share) * 1e-4 * share / mt, 1.0, 1e-12);
    // dt -> 0: the paper's gt for every share
    EXPECT_NEAR(tangential_damping(gt, meff, 1e-12, STABLE, share), gt, 1e-4 * gt);
    EXPECT_EQ(tangential_damping(gt, meff, 2e-6, LITERAL, share), gt);
  }
}

TEST(ContactLaw, BodyDashpotBoundsEachBodysContacts)
{
  const double gt = 1.0, mi = 2.86e-6, mj = 1.0e-7;
  const double wi1 = SPHERE_MOBILITY / mi, wj1 = SPHERE_MOBILITY / mj;
  // one contact on each body: the two-body stable dashpot (to round-off)
  for (double dt : {1e-7, 1e-6, 5e-6}) {
    const double meff = mi * mj / (mi + mj);
    EXPECT_NEAR(body_damping(gt, wi1 + wj1, dt), tangential_damping(gt, meff, dt, STABLE),
                1e-14 * gt);
  }
  // a grain with n contacts to walls (w = 0): the n dashpots together take
  // out less than the grain's contact-point velocity in a step
  for (int n : {1, 2, 6, 12})
    for (double dt : {0.25e-6, 1e-6, 3e-6, 6e-6}) {
      const double g = body_damping(gt, n * wi1, dt);
      EXPECT_LE(n * wi1 * g * dt, 1.0) << n << " " << dt;
      // exact over a step for m_t = 1/(n w)
      EXPECT_NEAR(1.0 - g * dt * n * wi1, std::exp(-gt * dt * n * wi1), 1e-14);
    }
  // dt -> 0: the paper's gt, whatever the counts
  EXPECT_NEAR(body_damping(gt, 12 * wi1 + 6 * wj1, 1e-13), gt, 1e-4 * gt);
  // no mobility on either side (two frozen atoms): gt, never a division by 0
  EXPECT_EQ(body_damping(gt, 0.0, 1e-6), gt);
}
