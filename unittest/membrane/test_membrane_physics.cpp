// MEMBRANE: physics of bond style membrane and fix membrane/pressure against
// hand-computed and analytic numbers (serial).
#include "membrane_geometry.h"

#include "fix_membrane_pressure.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace membrane_testing;
using namespace membrane_geometry;

namespace {

const double KS = 0.5, GS = 1e-3, P = 500.0;

// the cylinder of tools/membrane_lattice.py with R, spacing s: N per ring, L rings
struct Cyl {
  double R, s, h;
  int N, L;
};

Cyl make_cyl(const std::string &file, double R, double H, double s = 0.5e-3,
             const std::string &extra = "")
{
  run_lattice_tool(fmt_args(R, H, s) + extra, file);
  Cyl c{R, s, s * sqrt(3.0) / 2.0, (int) lround(2 * M_PI * R / s), 0};
  c.L = (int) ceil(H / c.h - 1e-9) + 1;
  return c;
}

}    // namespace

// ------------------------------------------------------------------------
// bond style membrane: F1 = -ks*del - gs*(del.dv)/|del|^2 del, E = ks l^2/2
// ------------------------------------------------------------------------

static void check_pair(const Vec &x2, const Vec &v1, const Vec &v2, const std::string &newton)
{
  Mesh m;
  m.x = {{0.0, 0.0, 0.0}, x2};
  m.v = {v1, v2};
  m.bonds = {{1, 2}};
  const std::string data = path("bondpair.data");
  write_data(data, m, {-1e-3, 1e-3, -1e-3, 1e-3, -1e-3, 1e-3});
  Lmp l(MPI_COMM_SELF);
  l.cmd("newton " + newton);
  l.cmd(scene("-2e-3 2e-3 -2e-3 2e-3 -2e-3 2e-3", data, "", "membrane 0.5 1e-3"));
  l.cmd("compute bl all bond/local engpot force dist b1\n"
        "compute red all reduce sum c_bl[1] c_bl[2] c_bl[3] c_bl[4] inputs local\n"
        "thermo_style custom step pe ebond c_red[1] c_red[2]\nrun 0");
  auto f = l.gather("f", 3);

  Vec del = sub(m.x[0], x2), dv = sub(v1, v2);
  const double r2 = dot(del, del);
  const double fb = (r2 > 0.0) ? -KS - GS * dot(del, dv) / r2 : 0.0;
  const double fscale = std::max(KS * sqrt(r2) + GS * sqrt(dot(dv, dv)), 1e-30);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f[k], fb * del[k], 1e-14 * fscale) << "component " << k;
    EXPECT_NEAR(f[3 + k], -fb * del[k], 1e-14 * fscale) << "component " << k;
    EXPECT_TRUE(std::isfinite(f[k]));
  }
  EXPECT_NEAR(l.var("ebond"), 0.5 * KS * r2, 1e-15 * (0.5 * KS * r2) + 1e-300);
  // single() through compute bond/local: energy and r*fbond
  EXPECT_NEAR(l.var("c_red[1]"), 0.5 * KS * r2, 1e-15 * (0.5 * KS * r2) + 1e-300);
  EXPECT_NEAR(l.var("c_red[2]"), sqrt(r2) * fb, 1e-14 * fscale);
  // b1: the power the dashpot dissipates, gs (rhat.dv)^2 = -(dashpot force).dv
  const double pdiss = (r2 > 0.0) ? GS * dot(del, dv) * dot(del, dv) / r2 : 0.0;
  const double pscale = std::max(GS * dot(dv, dv), 1e-300);
  EXPECT_NEAR(l.var("c_red[4]"), pdiss, 1e-14 * pscale);
  EXPECT_GE(l.var("c_red[4]"), 0.0);
}

TEST(BondMembrane, ForceAndDampingByHand)
{
  // stretched and closing: damping adds to the pull; the hand values:
  // del = (-3,-4,-12)e-4, |del| = 13e-4, dv = (0.06,-0.06,0.01)
  const Vec x2 = {3e-4, 4e-4, 12e-4};
  const Vec v1 = {0.01, -0.02, 0.03}, v2 = {-0.05, 0.04, 0.02};
  check_pair(x2, v1, v2, "on on");
  check_pair(x2, v1, v2, "on off");
  // one value written out: fbond = -0.5 - 1e-3*(-3*0.06+4*0.06-12*0.01)*1e-4/1.69e-6
  //                              = -0.5 + 1e-3*0.06e-4/1.69e-6 = -0.49644970...
  const double fb = -0.5 - 1e-3 * ((-3e-4 * 0.06) + (-4e-4 * -0.06) + (-12e-4 * 0.01)) / 1.69e-6;
  EXPECT_NEAR(fb, -0.496449704142012, 1e-14);
}

TEST(BondMembrane, ZeroLengthIsFinite)
{
  check_pair({0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.0, -0.2, 0.3}, "on on");
  // almost zero: the dashpot stays bounded by gs*|dv|
  check_pair({1e-30, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.0, -0.2, 0.3}, "on on");
}

TEST(BondMembrane, PureDampingAlongBond)
{
  // separating along the bond at 0.1 m/s: extra pull gs*0.1 exactly
  check_pair({5e-4, 0.0, 0.0}, {-0.05, 0.0, 0.0}, {0.05, 0.0, 0.0}, "on on");
}

// ------------------------------------------------------------------------
// zero-rest-length triangular lattice: isotropic tension sqrt(3)*ks
// whatever the stretch (flat periodic sheet, from the bond virial)
// ------------------------------------------------------------------------

static void check_flat_tension(double s)
{
  const int nx = 6, ny = 4;
  const double h = s * sqrt(3.0) / 2.0, Lx = nx * s, Ly = ny * h, Lz = 4e-3;
  Mesh m;
  auto id = [&](int i, int j) {
    return ((j + ny) % ny) * nx + ((i + nx) % nx) + 1;
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      m.x.push_back({(i + 0.5 * (j % 2) + 0.25) * s, (j + 0.5) * h, 0.0});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.bonds.push_back({id(i, j), id(i + 1, j)});
      const int lo = (j % 2) ? i : i - 1;
      m.bonds.push_back({id(i, j), id(lo, j + 1)});
      m.bonds.push_back({id(i, j), id(lo + 1, j + 1)});
    }
  const std::string data = path("flat.data");
  write_data(data, m, {0, Lx, 0, Ly, -Lz / 2, Lz / 2});
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene(fmt3(0, Lx, 0, Ly, -Lz / 2, Lz / 2), data, "", "membrane 0.5 1e-3", "p p f"));
  l.cmd("compute pv all pressure NULL virial\nthermo_style custom step pe c_pv[1] c_pv[2] c_pv[4]\n"
        "run 0");
  const double vol = Lx * Ly * Lz;
  const double txx = -l.var("c_pv[1]") * vol / (Lx * Ly);
  const double tyy = -l.var("c_pv[2]") * vol / (Lx * Ly);
  const double txy = -l.var("c_pv[4]") * vol / (Lx * Ly);
  EXPECT_NEAR(txx, sqrt(3.0) * KS, 1e-12 * KS) << "spacing " << s;
  EXPECT_NEAR(tyy, sqrt(3.0) * KS, 1e-12 * KS) << "spacing " << s;
  EXPECT_NEAR(txy, 0.0, 1e-12 * KS) << "spacing " << s;
  // energy: 3 bonds per node of length s
  EXPECT_NEAR(l.var("pe"), nx * ny * 3 * 0.5 * KS * s * s, 1e-14 * nx * ny * KS * s * s);
}

TEST(BondMembrane, IsotropicTensionSqrt3Ks)
{
  check_flat_tension(0.5e-3);
  check_flat_tension(1.0e-3);    // twice the stretch, same tension
}

TEST(BondMembrane, CylinderEndRingPull)
{
  // axial pull on the end rings: 2N springs of axial length h = s sqrt(3)/2
  // each: sum f_z = -/+ sqrt(3) ks N s = T times the lattice circumference
  const std::string data = path("cyl-pull.data");
  Cyl c = make_cyl(data, 2e-3, 3e-3);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-4e-3 4e-3 -4e-3 4e-3 -2e-3 6e-3", data, "0.0", "membrane 0.5 0.0"));
  l.cmd("run 0");
  auto f = l.gather("f", 3);
  double top = 0.0, bottom = 0.0;
  for (int k = 0; k < c.N; ++k) {
    bottom += f[3 * k + 2];
    top += f[3 * ((c.L - 1) * c.N + k) + 2];
  }
  const double expect = sqrt(3.0) * KS * c.N * c.s;
  EXPECT_NEAR(top, -expect, 1e-12 * expect);
  EXPECT_NEAR(bottom, expect, 1e-12 * expect);
}

// ------------------------------------------------------------------------
// fix membrane/pressure
// ------------------------------------------------------------------------

// octahedron |x|+|y|+|z| = a, facets oriented outward, optionally perturbed
static Mesh octahedron(double a, double perturb)
{
  Mesh m;
  const double d[6][3] = {{0.11, -0.07, 0.05}, {-0.03, 0.13, -0.09}, {0.08, 0.02, -0.12},
                          {-0.1, -0.05, 0.04}, {0.06, -0.11, 0.1},   {-0.04, 0.09, 0.07}};
  const Vec base[6] = {{a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {0, 0, a}, {0, 0, -a}};
  for (int i = 0; i < 6; ++i)
    m.x.push_back({base[i][0] + perturb * a * d[i][0], base[i][1] + perturb * a * d[i][1],
                   base[i][2] + perturb * a * d[i][2]});
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        const int X = 1 + sx, Y = 3 + sy, Z = 5 + sz;    // IDs: +x=1 -x=2 +y=3 -y=4 +z=5 -z=6
        if ((sx + sy + sz) % 2 == 0)
          m.facets.push_back({X, Y, Z});
        else
          m.facets.push_back({X, Z, Y});
      }
  return m;
}

TEST(FixMembranePressure, ClosedSurfaceResultantZero)
{
  const double a = 1e-3;
  Mesh m = octahedron(a, 1.0);
  const std::string data = path("octa.data");
  write_data(data, m, {-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3});
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-3e-3 3e-3 -3e-3 3e-3 -3e-3 3e-3", data, "500.0", "zero 0"));
  l.cmd("thermo_style custom step f_press[1] f_press[2] f_press[3] f_press[4] f_press[5]\nrun 0");
  auto f = l.gather("f", 3);
  double sum[3] = {0, 0, 0}, fmax = 0.0;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) {
      sum[k] += f[3 * i + k];
      fmax = std::max(fmax, std::abs(f[3 * i + k]));
    }
  const double scale = P * a * a;
  EXPECT_GT(fmax, 0.1 * scale);    // the nodes are loaded
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k], 0.0, 1e-14 * scale);
    EXPECT_NEAR(l.var("f_press[" + std::to_string(k + 1) + "]"), 0.0, 1e-14 * scale);
  }
  // every node is pushed inwards
  for (int i = 0; i < 6; ++i) EXPECT_LT(dot({f[3 * i], f[3 * i + 1], f[3 * i + 2]}, m.x[i]), 0.0);
  // area and volume against an independent evaluation (tetrahedra to the origin)
  double area = 0.0, vol = 0.0;
  for (auto &t : m.facets) {
    const Vec &A = m.x[t[0] - 1], &B = m.x[t[1] - 1], &C = m.x[t[2] - 1];
    Vec n = cross(sub(B, A), sub(C, A));
    area += 0.5 * sqrt(dot(n, n));
    vol += dot(A, cross(B, C)) / 6.0;
  }
  EXPECT_NEAR(l.var("f_press[4]"), area, 1e-14 * area);
  EXPECT_NEAR(l.var("f_press[5]"), vol, 1e-13 * vol);
}

TEST(FixMembranePressure, OctahedronVolumeAndCaps)
{
  const double a = 1e-3;
  Mesh m = octahedron(a, 0.0);
  const std::string data = path("octa0.data");
  write_data(data, m, {-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3});
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene("-3e-3 3e-3 -3e-3 3e-3 -3e-3 3e-3", data, "500.0", "zero 0"));
    l.cmd("fix_modify press energy yes\nthermo_style custom step pe f_press f_press[5]\nrun 0");
    EXPECT_NEAR(l.var("f_press[5]"), 4.0 / 3.0 * a * a * a, 1e-14 * a * a * a);
    EXPECT_NEAR(l.var("f_press"), P * 4.0 / 3.0 * a * a * a, 1e-14 * P * a * a * a);
    EXPECT_NEAR(l.var("pe"), P * 4.0 / 3.0 * a * a * a, 1e-14 * P * a * a * a);
    EXPECT_NEAR(l.var("f_press[4]"), 8 * sqrt(3.0) / 2 * a * a, 1e-14 * a * a);
  }
  {
    // clipped to |z| <= a/2: 7/6 a^3; caps given as equal-style variables
    Lmp l(MPI_COMM_SELF);
    l.cmd("variable zlo equal -0.5e-3\nvariable zhi equal 0.5e-3");
    l.cmd(scene("-3e-3 3e-3 -3e-3 3e-3 -3e-3 3e-3", data, "500.0", "zero 0", "f f f",
                " caps v_zlo v_zhi"));
    l.cmd("thermo_style custom step f_press[5]\nrun 0");
    EXPECT_NEAR(l.var("f_press[5]"), 7.0 / 6.0 * a * a * a, 1e-14 * a * a * a);
    l.cmd("variable zhi equal 2e-3\nrun 0");    // re-evaluated every step
    EXPECT_NEAR(l.var("f_press[5]"), (4.0 / 3.0 - 1.0 / 12.0) * a * a * a, 1e-14 * a * a * a);
  }
}

TEST(FixMembranePressure, HalfCylinderProjectedArea)
{
  // half cylinder theta in [0,pi], aligned rings: projected area 2 R Hc on y = 0
  const int M = 16, L = 6;
  const double R = 5e-3, hz = 1e-3, Hc = (L - 1) * hz;
  Mesh m;
  auto id = [&](int j, int k) {
    return j * (M + 1) + k + 1;
  };
  for (int j = 0; j < L; ++j)
    for (int k = 0; k <= M; ++k)
      m.x.push_back({R * cos(M_PI * k / M), R * sin(M_PI * k / M), j * hz});
  for (int j = 0; j + 1 < L; ++j)
    for (int k = 0; k < M; ++k) {
      m.facets.push_back({id(j, k), id(j, k + 1), id(j + 1, k)});
      m.facets.push_back({id(j + 1, k), id(j, k + 1), id(j + 1, k + 1)});
    }
  const std::string data = path("halfcyl.data");
  write_data(data, m, {-6e-3, 6e-3, -6e-3, 6e-3, -1e-3, 6e-3});
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-7e-3 7e-3 -7e-3 7e-3 -2e-3 7e-3", data, "500.0", "zero 0"));
  l.cmd("thermo_style custom step f_press[1] f_press[2] f_press[3]\nrun 0");
  const double F = P * 2 * R * Hc;
  EXPECT_NEAR(l.var("f_press[1]"), 0.0, 1e-14 * F);
  EXPECT_NEAR(l.var("f_press[2]"), -F, 1e-13 * F);
  EXPECT_NEAR(l.var("f_press[3]"), 0.0, 1e-14 * F);
  auto f = l.gather("f", 3);
  double sum[3] = {0, 0, 0};
  for (size_t i = 0; i < m.x.size(); ++i)
    for (int k = 0; k < 3; ++k) sum[k] += f[3 * i + k];
  EXPECT_NEAR(sum[0], 0.0, 1e-14 * F);
  EXPECT_NEAR(sum[1], -F, 1e-13 * F);
  EXPECT_NEAR(sum[2], 0.0, 1e-14 * F);
}

// ------------------------------------------------------------------------
// the paper's cylinder: 138 x 108 nodes, enclosed volume and area exact
// ------------------------------------------------------------------------

// cross-section area at fraction t of a band between two rings (see doc)
static double band_area(double t, int N, double R)
{
  const double AN = 0.5 * N * R * R * sin(2 * M_PI / N);
  return ((1 - t) * (1 - t) + t * t) * AN + 2 * N * t * (1 - t) * R * R * sin(M_PI / N);
}
static double band_integral(double t0, double t1, int N, double R)    // int_t0^t1 A dt
{
  const double AN = 0.5 * N * R * R * sin(2 * M_PI / N), B = 2 * N * R * R * sin(M_PI / N);
  auto F = [&](double t) {
    return AN * (t - t * t + 2 * t * t * t / 3) + B * (t * t / 2 - t * t * t / 3);
  };
  return F(t1) - F(t0);
}

TEST(FixMembranePressure, PaperCylinderVolumeAreaOrientation)
{
  const std::string data = path("paper.data");
  Cyl c = make_cyl(data, 11e-3, 46e-3);
  ASSERT_EQ(c.N, 138);
  ASSERT_EQ(c.L, 108);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-13e-3 13e-3 -13e-3 13e-3 -2e-3 50e-3", data, "500.0", "zero 0"));
  l.cmd("thermo_style custom step f_press[1] f_press[2] f_press[3] f_press[4] f_press[5]\nrun 0");
  ASSERT_EQ(l.lmp->atom->natoms, 14904);
  ASSERT_EQ(l.lmp->atom->nbonds, 138 * 108 + 2 * 138 * 107);

  const int N = c.N;
  const double R = c.R, h = c.h, H = (c.L - 1) * h;
  const double vexact = H * N * R * R / 3.0 * (sin(2 * M_PI / N) + sin(M_PI / N));
  EXPECT_NEAR(band_integral(0, 1, N, R), vexact / H, 1e-15 * vexact / H);
  const double vol = l.var("f_press[5]");
  EXPECT_NEAR(vol, vexact, 1e-12 * vexact);
  // the inscribed N-gon prism is NOT the volume of this lattice: 8.6e-5 too small
  const double vngon = 0.5 * N * R * R * sin(2 * M_PI / N) * H;
  EXPECT_GT((vol - vngon) / vol, 8e-5);
  EXPECT_LT((vol - vngon) / vol, 9e-5);
  EXPECT_NEAR(vol / (M_PI * R * R * H), 1.0, 3e-4);    // -2.59e-4 for N = 138

  // all facets congruent: base chord c, height sqrt(h^2 + (R(1-cos(pi/N)))^2)
  const double chord = 2 * R * sin(M_PI / N);
  const double ht = sqrt(h * h + std::pow(R * (1 - cos(M_PI / N)), 2));
  const double area = 2.0 * N * (c.L - 1) * 0.5 * chord * ht;
  EXPECT_NEAR(l.var("f_press[4]"), area, 1e-12 * area);

  // resultant: zero by symmetry; each interior node pushed inwards,
  // each with radial force -p * (area per node) * cos(tilt) roughly
  const double scale = P * area;
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR(l.var("f_press[" + std::to_string(k) + "]"), 0.0, 1e-13 * scale);
  auto x = l.gather("x", 3);
  auto f = l.gather("f", 3);
  const double fnode = P * area / (N * (c.L - 1));
  int inward = 0;
  for (int i = N; i < N * (c.L - 1); ++i) {
    const double fr = (x[3 * i] * f[3 * i] + x[3 * i + 1] * f[3 * i + 1]) / R;
    if (fr < -0.99 * fnode && fr > -1.01 * fnode && std::abs(f[3 * i + 2]) < 1e-12 * fnode)
      inward++;
  }
  EXPECT_EQ(inward, N * (c.L - 2));
}

TEST(FixMembranePressure, CapsClipTheCylinder)
{
  const std::string data = path("capcyl.data");
  Cyl c = make_cyl(data, 3e-3, 6e-3);
  const int N = c.N;
  // platen planes inside bands 2 and 9, at fractions 0.3 and 0.7
  const double zlo = (2 + 0.3) * c.h, zhi = (9 + 0.7) * c.h;
  Lmp l(MPI_COMM_SELF);
  l.cmd("variable zlo equal " + num(zlo) + "\nvariable zhi equal " + num(zhi));
  l.cmd(scene("-5e-3 5e-3 -5e-3 5e-3 -2e-3 8e-3", data, "500.0", "zero 0", "f f f",
              " caps v_zlo v_zhi"));
  l.cmd("thermo_style custom step f_press[5]\nrun 0");
  const double zl = l.var("v_zlo"), zh = l.var("v_zhi");
  const double tl = zl / c.h - 2, th = zh / c.h - 9;
  const double expect = c.h *
      (band_integral(tl, 1, N, c.R) + 6 * band_integral(0, 1, N, c.R) +
       band_integral(0, th, N, c.R));
  EXPECT_NEAR(l.var("f_press[5]"), expect, 1e-12 * expect);
  // and it is the cross-section integral: sanity of band_area
  EXPECT_NEAR(band_area(0.0, N, c.R), 0.5 * N * c.R * c.R * sin(2 * M_PI / N), 1e-20);
}

// ------------------------------------------------------------------------
// work of the pressure over a prescribed deformation equals -p dV (the end
// rings stay fixed).  F is quadratic along x0 + t d, so Simpson's rule
// integrates F.d exactly.
// ------------------------------------------------------------------------

// a smooth deformation of the cylinder's free nodes (the end rings, the
// first and last c.N nodes, stay): radial, tangential and axial parts
static std::vector<double> work_deformation(const std::vector<double> &x0, const Cyl &c, int n)
{
  const double H = (c.L - 1) * c.h, eps = 0.08 * c.R;
  std::vector<double> d(3 * n, 0.0);
  for (int i = c.N; i < n - c.N; ++i) {
    const double X = x0[3 * i], Y = x0[3 * i + 1], Z = x0[3 * i + 2], th = atan2(Y, X);
    const double rad = eps * (1 + 0.3 * cos(3 * th)) * sin(M_PI * Z / H);
    const double tan = 0.2 * eps * cos(th) * sin(M_PI * Z / H);
    d[3 * i] = rad * cos(th) - tan * sin(th);
    d[3 * i + 1] = rad * sin(th) + tan * cos(th);
    d[3 * i + 2] = 0.3 * eps * sin(2 * th) * sin(M_PI * Z / H);
  }
  return d;
}

TEST(FixMembranePressure, WorkEqualsPressureTimesVolumeChange)
{
  const std::string data = path("work.data");
  Cyl c = make_cyl(data, 2e-3, 3e-3);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-4e-3 4e-3 -4e-3 4e-3 -2e-3 6e-3", data, "500.0", "zero 0"));
  l.cmd("fix_modify press energy yes\nthermo_style custom step pe f_press[5]\nrun 0");
  const int n = (int) l.lmp->atom->natoms;
  auto x0 = l.gather("x", 3);
  const std::vector<double> d = work_deformation(x0, c, n);
  double pw[3], vol[3], pe[3];
  for (int s = 0; s < 3; ++s) {
    std::vector<double> x(x0);
    for (int i = 0; i < 3 * n; ++i) x[i] += 0.5 * s * d[i];
    lammps_scatter_atoms(l.lmp, "x", 1, 3, x.data());
    l.cmd("run 0");
    auto f = l.gather("f", 3);
    pw[s] = 0.0;
    for (int i = 0; i < 3 * n; ++i) pw[s] += f[i] * d[i];
    vol[s] = l.var("f_press[5]");
    pe[s] = l.var("pe");
  }
  const double work = (pw[0] + 4 * pw[1] + pw[2]) / 6.0;
  const double dV = vol[2] - vol[0];
  EXPECT_GT(std::abs(dV), 0.05 * vol[0]);    // a real deformation
  EXPECT_NEAR(work, -P * dV, 1e-12 * P * vol[0]);
  EXPECT_NEAR(pe[2] - pe[0], P * dV, 1e-12 * P * vol[0]);
}

// ------------------------------------------------------------------------
// 'work yes': the tallied work of the pressure forces (6th vector value)
// along the same deformation done in N steps at constant node velocities
// (fix nve/noforce) equals -p dV; the tally takes the force at the end of
// each step (right-point rule), so its error is first order in 1/N
// ------------------------------------------------------------------------

static double tallied_work_error(int nsteps, double &work, double &expect)
{
  const std::string data = path("work2.data");
  Cyl c = make_cyl(data, 2e-3, 3e-3);
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-4e-3 4e-3 -4e-3 4e-3 -2e-3 6e-3", data, "500.0 work yes", "zero 0"));
  l.cmd("thermo_style custom step f_press[5] f_press[6]\nrun 0");
  const int n = (int) l.lmp->atom->natoms;
  auto x0 = l.gather("x", 3);
  const double T = nsteps * 1e-6;
  std::vector<double> v = work_deformation(x0, c, n);
  for (auto &vk : v) vk /= T;
  lammps_scatter_atoms(l.lmp, "v", 1, 3, v.data());
  const double v0 = l.var("f_press[5]");
  EXPECT_EQ(l.var("f_press[6]"), 0.0) << "no work at the setup of a run";
  l.cmd("fix drive all nve/noforce\ntimestep 1e-6\nrun " + std::to_string(nsteps));
  work = l.var("f_press[6]");
  expect = -P * (l.var("f_press[5]") - v0);
  return fabs(work - expect) / fabs(expect);
}

TEST(FixMembranePressure, TalliedWorkEqualsPressureTimesVolumeChange)
{
  double w1, e1, w2, e2;
  const double err1 = tallied_work_error(100, w1, e1);
  const double err2 = tallied_work_error(200, w2, e2);
  printf("pressure work tally: %.6e J vs -p dV %.6e J (100 steps, rel. error %.2e), "
         "200 steps %.2e\n",
         w1, e1, err1, err2);
  EXPECT_GT(fabs(e1), 0.0);
  EXPECT_LT(err1, 1e-3);
  EXPECT_NEAR(err1 / err2, 2.0, 0.3);    // first order
}

// ------------------------------------------------------------------------
// caps in tilted planes: a prism of M aligned rings (a regular M-gon of
// circumradius R, its centroid on the axis) cut by planes through the axis
// at heights h_lo, h_hi has the volume A_M (h_hi - h_lo) whatever the
// tilts, A_M = M R^2 sin(2 pi/M) / 2 (the first moments of the M-gon vanish)
// ------------------------------------------------------------------------

static Mesh prism(int M, int L, double R, double hz)
{
  Mesh m;
  auto id = [&](int j, int k) {
    return j * M + (k % M) + 1;
  };
  for (int j = 0; j < L; ++j)
    for (int k = 0; k < M; ++k)
      m.x.push_back({R * cos(2 * M_PI * k / M), R * sin(2 * M_PI * k / M), j * hz});
  // counter-clockwise seen from outside: N = (b - a) x (c - a) points out
  for (int j = 0; j + 1 < L; ++j)
    for (int k = 0; k < M; ++k) {
      m.facets.push_back({id(j, k), id(j, k + 1), id(j + 1, k)});
      m.facets.push_back({id(j + 1, k), id(j, k + 1), id(j + 1, k + 1)});
    }
  return m;
}

TEST(FixMembranePressure, CappedFluxOfAPrismCutByTiltedPlanes)
{
  const int M = 24, L = 13;
  const double R = 3e-3, hz = 0.5e-3;
  const Mesh m = prism(M, L, R, hz);
  const double AM = 0.5 * M * R * R * sin(2 * M_PI / M);
  struct Case {
    double hlo, ax_lo, ay_lo, hhi, ax_hi, ay_hi;    // plane z = h + ax x + ay y
  };
  const Case cases[] = {{1.2e-3, 0.0, 0.0, 4.7e-3, 0.0, 0.0},
                        {1.2e-3, 0.0, 0.0, 4.7e-3, 0.15, -0.05},
                        {0.8e-3, -0.1, 0.2, 5.1e-3, 0.2, 0.1},
                        {0.0, 0.0, 0.0, 6e-3, 0.0, 0.0}};    // the end rings on the planes
  for (const auto &cs : cases) {
    double pt[2][3] = {{0, 0, cs.hlo}, {0, 0, cs.hhi}}, nrm[2][3];
    const double nlo = sqrt(1 + cs.ax_lo * cs.ax_lo + cs.ay_lo * cs.ay_lo);
    const double nhi = sqrt(1 + cs.ax_hi * cs.ax_hi + cs.ay_hi * cs.ay_hi);
    // into the sample: up from the lower plane, down from the upper one
    nrm[0][0] = -cs.ax_lo / nlo, nrm[0][1] = -cs.ay_lo / nlo, nrm[0][2] = 1 / nlo;
    nrm[1][0] = cs.ax_hi / nhi, nrm[1][1] = cs.ay_hi / nhi, nrm[1][2] = -1 / nhi;
    double vol = 0.0;
    for (const auto &t : m.facets)
      vol += LAMMPS_NS::FixMembranePressure::capped_flux(m.x[t[0] - 1].data(), m.x[t[1] - 1].data(),
                                                         m.x[t[2] - 1].data(), pt, nrm, true);
    const double expect = AM * (cs.hhi - cs.hlo);
    EXPECT_NEAR(vol, expect, 1e-13 * expect) << "tilts " << cs.ax_hi << " " << cs.ay_hi;
  }
}

// the same through fix platen: the upper platen tilted by an off-axis
// grain, the caps taken from the two platens' planes; first with the plane
// cutting the prism, then with the top ring sealed to the tilted plane
// (the last band's quads stay planar, vertical); the horizontal cap
// through the pivot (caps 0 v_zp) misses the wedges, by about tan(theta) R^3
TEST(FixMembranePressure, CapsFollowTheTiltedPlaten)
{
  const int M = 24;
  const double R = 3e-3, hz = 0.5e-3;
  const double AM = 0.5 * M * R * R * sin(2 * M_PI / M);
  const std::string law = "hooke 1000 0 damping velocity tangential linear_nohistory 0 0";
  for (int sealed = 0; sealed <= 1; ++sealed) {
    const int L = sealed ? 10 : 13;    // sealed: the top ring at z = 4.5e-3, the pivot's height
    const double ztop = 4.5e-3;
    Mesh m = prism(M, L, R, hz);
    const std::string data = path(sealed ? "prism_sealed.data" : "prism_cut.data");
    write_data(data, m, {-4e-3, 4e-3, -4e-3, 4e-3, -1e-3, 7e-3});
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene("-5e-3 5e-3 -5e-3 5e-3 -2e-3 8e-3", data, "0.0", "zero 0", "f f f",
                " caps platen bot top"));
    const int n = M * L;
    l.cmd("create_atoms 1 single 1.8e-3 0.6e-3 4.1e-3 units box\n"
          "group grain id " +
          std::to_string(n + 1) +
          "\n"
          "set group grain diameter 1e-3 density 7500\n"
          "variable ztop equal " +
          num(ztop) +
          "\n"
          "fix bot grain platen lo 0.0 granular " +
          law +
          "\n"
          "fix top grain platen hi ${ztop} center 0 0 mass 1e-4 inertia 1e-9 mode velocity 0.0 "
          "tilt free granular " +
          law);
    if (sealed) {
      l.cmd("variable istop atom id>" + std::to_string(n - M) + "&&id<=" + std::to_string(n) +
            "\ngroup ring variable istop\nfix_modify top seal ring");
    }
    l.cmd("thermo_style custom step f_top[1] f_top[3] f_top[4] f_press[5]\nrun 2000");
    const double tilt = sqrt(std::pow(l.var("f_top[3]"), 2) + std::pow(l.var("f_top[4]"), 2));
    EXPECT_GT(tilt, 0.03) << "the platen did not tilt";
    EXPECT_LT(tilt, 0.4);
    const double zp = l.var("f_top[1]");
    EXPECT_NEAR(zp, ztop, 1e-15);    // velocity 0: the pivot stays
    const double expect = AM * zp;
    EXPECT_NEAR(l.var("f_press[5]"), expect, 1e-12 * expect) << "sealed " << sealed;
    if (sealed) {
      // the ring is on the plane: its nodes' heights differ by about 2 R tan(theta)
      auto x = l.gather("x", 3);
      double zmin = 1e30, zmax = -1e30;
      for (int i = n - M; i < n; ++i) {
        zmin = std::min(zmin, x[3 * i + 2]);
        zmax = std::max(zmax, x[3 * i + 2]);
      }
      EXPECT_GT(zmax - zmin, R * tilt);
    }
    // horizontal caps at the pivot's height (what the triaxial inputs used
    // before): off by a first-order amount, so this test tells them apart
    auto x = l.gather("x", 3);
    const double hpt[2][3] = {{0, 0, 0}, {0, 0, zp}}, hnrm[2][3] = {{0, 0, 1}, {0, 0, -1}};
    double vh = 0.0;
    for (const auto &t : m.facets)
      vh += LAMMPS_NS::FixMembranePressure::capped_flux(&x[3 * (t[0] - 1)], &x[3 * (t[1] - 1)],
                                                        &x[3 * (t[2] - 1)], hpt, hnrm, false);
    if (sealed)
      EXPECT_GT(std::abs(vh - expect), 0.1 * tilt * R * R * R);
    else
      EXPECT_NEAR(vh, expect, 1e-12 * expect);    // the cut prism: the same volume
  }
}

// delete_atoms of a whole membrane and read_data add of another: the facets
// are counted anew and a slot vacated by a deleted atom is cleared, so the
// volume is that of the membranes present; a reused atom slot carried the
// deleted atom's facet count before (set_arrays was never called)
TEST(FixMembranePressure, DeleteAndReadMembranes)
{
  const double a = 1e-3, b = 0.8e-3, c = 0.9e-3;
  write_data(path("octa-a.data"), octahedron(a, 0.0), {-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3});
  write_data(path("octa-b.data"), octahedron(b, 0.0), {-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3});
  write_data(path("octa-c.data"), octahedron(c, 0.0), {-2e-3, 2e-3, -2e-3, 2e-3, -2e-3, 2e-3});
  auto vol = [](double s) {
    return 4.0 / 3.0 * s * s * s;
  };
  auto area = [](double s) {
    return 4.0 * sqrt(3.0) * s * s;
  };
  Lmp l(MPI_COMM_SELF);
  l.cmd(scene("-6e-3 6e-3 -3e-3 3e-3 -3e-3 3e-3", path("octa-a.data"), "500.0", "zero 0"));
  l.cmd("read_data " + path("octa-b.data") + " add append shift 3e-3 0 0 fix press facets Facets");
  l.cmd("thermo_style custom step f_press[4] f_press[5]\nrun 0 post no");
  EXPECT_NEAR(l.var("f_press[5]"), vol(a) + vol(b), 1e-13 * vol(a));
  l.cmd("group octa_a id 1:6\ndelete_atoms group octa_a bond yes\nrun 0 post no");
  EXPECT_NEAR(l.var("f_press[5]"), vol(b), 1e-13 * vol(a));
  EXPECT_NEAR(l.var("f_press[4]"), area(b), 1e-13 * area(a));
  l.cmd("read_data " + path("octa-c.data") + " add append shift -3e-3 0 0 fix press facets Facets");
  l.cmd("run 0 post no");
  EXPECT_NEAR(l.var("f_press[5]"), vol(b) + vol(c), 1e-13 * vol(a));
  EXPECT_NEAR(l.var("f_press[4]"), area(b) + area(c), 1e-13 * area(a));
  // forces: each closed surface's resultant vanishes, and every node is pushed inwards
  l.cmd("group octa_b id 7:12\ngroup octa_c id 13:18\n"
        "variable cx atom ternary(id<=12,3e-3,-3e-3)\n"
        "variable fr atom fx*(x-v_cx)+fy*y+fz*z\n"
        "compute fb octa_b reduce sum fx fy fz\ncompute fc octa_c reduce sum fx fy fz\n"
        "compute frmax all reduce max v_fr\ncompute frmin all reduce min v_fr\n"
        "thermo_style custom step c_fb[*] c_fc[*] c_frmax c_frmin\nrun 0 post no");
  const double scale = 500.0 * a * a;
  for (int k = 1; k <= 3; ++k) {
    EXPECT_NEAR(l.var("c_fb[" + std::to_string(k) + "]"), 0.0, 1e-14 * scale);
    EXPECT_NEAR(l.var("c_fc[" + std::to_string(k) + "]"), 0.0, 1e-14 * scale);
  }
  EXPECT_LT(l.var("c_frmax"), 0.0);
  EXPECT_LT(l.var("c_frmin"), -0.1 * scale * b);
}
