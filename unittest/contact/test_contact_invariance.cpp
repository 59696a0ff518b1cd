// Invariance of the contact law's styles: 1 vs N MPI ranks (run this test
// under mpirun -n 2 and 4: rank 0 computes the serial reference on
// MPI_COMM_SELF), newton on vs off, restart vs continuous run, for the pair
// style, its /omp variant and pair granular with the fazekas sub-models,
// with fix wall/gran (sub-models, per-atom history) as the walls; the pair
// history across 'clear' + read_restart and a redefined pair style.
#include "membrane_testing.h"

#include "compute.h"
#include "force.h"
#include "membrane_contact.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using membrane_testing::Lmp;

namespace {
const int NSTEP = 400;

std::string pair_lines(const std::string &style)
{
  if (style == "granular")
    return "pair_style granular\npair_coeff * * fazekas 1e6 1 damping fazekas tangential "
           "fazekas 1e4 1 0.5";
  if (style == "granular body")
    return "pair_style granular\npair_coeff * * fazekas 1e6 1 damping fazekas tangential "
           "fazekas/body 1e4 1 0.5";
  return "pair_style " + style + "\npair_coeff * * 1e6 1 1e4 1 0.5";
}

// granular walls with the fazekas sub-models (per-atom history) on the six
// faces of the block, 10 um into its outer grains: the block stays in
// contact with itself and the walls for the whole run (walls at the box's
// faces, as until 2026-12-17, let it fly apart within 100 steps: the pair's
// history was gone before the restart's step)
const std::string WALLS =
    "fix walls all wall/gran granular fazekas 1e6 1 damping fazekas tangential fazekas "
    "1e4 1 0.5 zplane 0.00045 0.00578\n"
    "fix xwalls all wall/gran granular fazekas 1e6 1 damping fazekas tangential fazekas "
    "1e4 1 0.5 xplane 0.00045 0.00578\n"
    "fix ywalls all wall/gran granular fazekas 1e6 1 damping fazekas tangential fazekas "
    "1e4 1 0.5 yplane 0.00045 0.00578\n";

// a dense block of 6x6x6 overlapping grains that expands against granular walls
void setup(Lmp &l, const std::string &style, const std::string &newton, const std::string &procs)
{
  // the /omp style on two threads: per-thread force arrays are reduced
  if (style.find("/omp") != std::string::npos) l.cmd("package omp 2");
  l.cmd("units si\natom_style sphere\natom_modify map array\nboundary f f f\n"
        "comm_modify vel yes\nnewton " +
        newton + "\nprocessors " + procs +
        "\n"
        "region box block 0 0.0066 0 0.0066 0 0.0066\ncreate_box 1 box\n"
        "lattice sc 0.00089\nregion blk block 0.5 6.5 0.5 6.5 0.5 6.5\n"
        "create_atoms 1 region blk\nreset_atoms id sort yes\nset type 1 diameter 0.9e-3\nset type "
        "1 density 7500\n"
        "velocity all create 1e-12 4711 loop geom\nvelocity all set 0.01 -0.02 0.03 sum yes\n"
        "set type 1 omega 30 -20 10\n" +
        pair_lines(style) + "\n" + WALLS +
        "fix nve all nve/sphere\nneighbor 1e-4 bin\nneigh_modify delay 0 every 1 check yes\n"
        "timestep 1e-6\nthermo 100");
}

// what a restart does not carry: pair style and coefficients come from the
// file; fixes are re-specified with the same IDs, so fix wall/gran finds its
// per-atom history
const std::string AFTER_READ_RESTART =
    "comm_modify vel yes\nneighbor 1e-4 bin\nneigh_modify delay 0 every 1 check yes\n" + WALLS +
    "fix nve all nve/sphere\ntimestep 1e-6";

// grain-grain contacts now (each counted by both grains)
double contacts(Lmp &l)
{
  if (!l.lmp->modify->get_compute_by_id("ncontact"))
    l.cmd("compute contacts all contact/atom\ncompute ncontact all reduce sum c_contacts");
  l.cmd("run 0 post no");
  return l.lmp->modify->get_compute_by_id("ncontact")->compute_scalar();
}

std::vector<std::vector<double>> state(Lmp &l)
{
  return {l.gather("x", 3), l.gather("v", 3), l.gather("omega", 3)};
}

// the scale of each state vector's round-off: its largest value in the run;
// the grains start at 30 rad/s and up to 0.03 m/s, and the contacts damp
// them to 1e-3 of that and less (x: the block's size)
const double SCALE[3] = {0.0066, 0.03, 30.0};

// largest difference of the state vectors relative to SCALE
double state_diff(const std::vector<std::vector<double>> &a,
                  const std::vector<std::vector<double>> &b)
{
  double worst = 0.0;
  for (size_t q = 0; q < a.size(); q++) {
    const double scale = std::max(SCALE[q], membrane_testing::max_abs(a[q]));
    const double d = membrane_testing::max_abs_diff(a[q], b[q]) / scale;
    if (getenv("MEMBRANE_TEST_VERBOSE"))
      fprintf(stderr, "q %zu size %zu %zu diff %g a0 %g b0 %g\n", q, a[q].size(), b[q].size(), d,
              a[q][0], b[q][0]);
    worst = std::max(worst, d);
  }
  return worst;
}

std::vector<std::vector<double>> serial_reference(const std::string &style)
{
  std::vector<std::vector<double>> ref;
  if (membrane_testing::rank() == 0) {
    Lmp l(MPI_COMM_SELF);
    setup(l, style, "on", "1 1 1");
    l.cmd("run " + std::to_string(NSTEP) + " post no");
    ref = state(l);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return ref;
}

// round-off: the forces are summed in another order on other decompositions;
// over 400 steps the differences stay near 1e-13 relative
const double TOL = 1e-10;
}    // namespace

class Invariance : public ::testing::TestWithParam<std::string> {};

TEST_P(Invariance, RanksAndNewton)
{
  const std::string style = GetParam();
  auto ref = serial_reference(style);
  for (std::string newton : {"on", "off"}) {
    Lmp l(MPI_COMM_WORLD);
    setup(l, style, newton, "* * *");
    l.cmd("run " + std::to_string(NSTEP) + " post no");
    auto got = state(l);
    // the block is in contact with itself and the walls throughout
    double diff = 0.0;
    if (membrane_testing::rank() == 0) diff = state_diff(ref, got);
    MPI_Bcast(&diff, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
    EXPECT_LT(diff, TOL) << style << " newton " << newton << " on " << membrane_testing::nranks()
                         << " ranks";
  }
}

TEST_P(Invariance, RestartEqualsContinuousRun)
{
  const std::string style = GetParam();
  const std::string file = "contact_invariance_" + std::to_string(membrane_testing::nranks()) +
      "_" + std::to_string(std::hash<std::string>{}(style) % 100000) + ".restart";
  std::vector<std::vector<double>> cont;
  {
    Lmp l(MPI_COMM_WORLD);
    setup(l, style, "on", "* * *");
    // the restart file is written from inside the run (restart command): the
    // write_restart command would re-exchange atoms between runs, which on
    // several ranks reorders ghosts under FixNeighHistory's stored pair
    // history (LAMMPS 4Feb2025) and perturbs this reference run itself.
    // Both runs have a setup at step NSTEP/2, as LAMMPS restarts are exact
    // with respect to a run split at the same step.
    l.cmd("restart " + std::to_string(NSTEP / 2) + " " + file);
    l.cmd("run " + std::to_string(NSTEP / 2) + " post no");
    l.cmd("restart 0");
    // the restart carries contacts: 540 grain-grain pairs touch at the start
    const double at_restart = contacts(l);
    l.cmd("run " + std::to_string(NSTEP / 2) + " post no");
    cont = state(l);
    EXPECT_GT(at_restart, 2 * 400) << style;
    EXPECT_GT(contacts(l), 2 * 400) << style;
  }
  Lmp l(MPI_COMM_WORLD);
  if (style.find("/omp") != std::string::npos) l.cmd("package omp 2");
  // the restart command appends the timestep to a file name without '*'
  l.cmd("read_restart " + file + "." + std::to_string(NSTEP / 2));
  l.cmd(AFTER_READ_RESTART);
  l.cmd("run " + std::to_string(NSTEP / 2) + " post no");
  auto rest = state(l);
  double diff = 0.0;
  if (membrane_testing::rank() == 0) {
    diff = state_diff(cont, rest);
    std::remove((file + "." + std::to_string(NSTEP / 2)).c_str());
  }
  MPI_Bcast(&diff, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff, TOL) << style;
}

INSTANTIATE_TEST_SUITE_P(Styles, Invariance,
                         ::testing::Values("gran/fazekas/history", "gran/fazekas/history/omp",
                                           "granular", "gran/fazekas/history tshare 3",
                                           "gran/fazekas/history tdamp stable",
                                           "gran/fazekas/history/omp tdamp stable",
                                           "granular body"),
                         [](const ::testing::TestParamInfo<std::string> &info) {
                           std::string n = info.param;
                           for (auto &c : n)
                             if (c == '/' || c == ' ') c = '_';
                           return n;
                         });

// LAMMPS 4Feb2025's pair granular sets its global cutoff (the optional
// pair_style argument, -1 without it) only in settings(), which read_restart
// does not call: the pair that read_restart makes took it from whatever its
// memory held.  Any value but a negative one replaced the cutoff from the
// radii; on several ranks with different values, the ranks disagreed on the
// neighbor bins and hung in Verlet::setup (RestartEqualsContinuousRun/granular
// above, about one run in 100).  tools/patches/lammps-pair-granular-cutoff.patch
// sets it in the constructor.  Without the patch this test fails every time,
// on 1 and 2 ranks: under the tests' MALLOC_PERTURB_ (new memory holds
// 0x5a5a...: a cutoff of 1.7e127) with "Cannot use neighbor bins - box size
// << cutoff", without it here with a cutoff of 0 (no contacts at all).
TEST(PairGranularRestart, CutoffIsTheOneBeforeTheRestart)
{
  const std::string file =
      "contact_granular_cutoff_" + std::to_string(membrane_testing::nranks()) + ".restart";
  double cut = 0.0;
  {
    Lmp l(MPI_COMM_WORLD);
    setup(l, "granular", "on", "* * *");
    l.cmd("run 0 post no");
    cut = l.lmp->force->pair->cutforce;
    l.cmd("write_restart " + file);
  }
  ASSERT_NEAR(cut, 0.9e-3, 1e-12) << "the cutoff of pair granular is the largest diameter";
  Lmp l(MPI_COMM_WORLD);
  l.cmd("read_restart " + file);
  l.cmd(AFTER_READ_RESTART);
  l.cmd("run 0 post no");
  EXPECT_EQ(l.lmp->force->pair->cutforce, cut);
  MPI_Barrier(MPI_COMM_WORLD);
  if (membrane_testing::rank() == 0) std::remove(file.c_str());
}

// A pair style defined again (pair_style ... once more) is a new pair at,
// often, the address of the one it replaces.  LAMMPS's Neighbor tells the
// two apart by their instance numbers; a pair that shared its predecessor's
// number kept no neighbor list and crashed in FixNeighHistory::post_neighbor
// (bench/contact's sequence: gran/hertz/history, gran/fazekas/history/omp,
// gran/fazekas/history tdamp literal).
TEST(PairHistory, RedefinedPairStyleGetsANeighborList)
{
  Lmp l(MPI_COMM_WORLD);
  l.cmd("package omp 1");
  setup(l, "gran/fazekas/history", "on", "* * *");
  l.cmd("run 20 post no");
  const char *styles[] = {"gran/hertz/history 6.67e7 NULL 4.7e7 NULL 0.5 1",
                          "gran/fazekas/history/omp", "gran/fazekas/history tdamp literal",
                          "gran/fazekas/history"};
  for (int round = 0; round < 3; round++)
    for (const char *st : styles) {
      const std::string style(st);
      l.cmd("pair_style " + style);
      l.cmd(style.rfind("gran/hertz", 0) == 0 ? "pair_coeff * *"
                                              : "pair_coeff * * 1e6 1 1e4 1 0.5");
      l.cmd("run 20 post no");
      const auto *list = l.lmp->force->pair->list;
      ASSERT_NE(list, nullptr) << style << " (round " << round << ")";
      EXPECT_EQ(list->inum, l.lmp->atom->nlocal) << style;
    }
}

// the tangential springs' share of the pair energy: pe - the Hertz springs'
// energy (membrane_contact.h's elastic_energy without xi) of the contacts,
// overlaps from compute pair/local p6 (defined as "pl" and invoked by the
// thermo output through compute "ov")
double tangential_energy(Lmp &l, double kn)
{
  const double pe = l.var("pe");
  l.var("c_ov");
  auto *ov = (double *) lammps_extract_compute(l.lmp, "pl", LMP_STYLE_LOCAL, LMP_TYPE_VECTOR);
  auto *rows = (int *) lammps_extract_compute(l.lmp, "pl", LMP_STYLE_LOCAL, LMP_SIZE_ROWS);
  const double noxi[3] = {0.0, 0.0, 0.0};
  double en = 0.0, sum = 0.0;
  for (int m = 0; m < *rows; m++)
    en += LAMMPS_NS::MembraneContact::elastic_energy(kn, 0.0, ov[m], noxi);
  MPI_Allreduce(&en, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return pe - sum;
}

// write_restart, clear, read_restart: the reading pair has another instance
// number than the writing one, and its history fix must still be the one in
// the file (NEIGH_HISTORY_HH<writer's number>): the tangential springs'
// energy 1/2 kt |xi|^2 (positions and the stored xi only, no velocities,
// whose ghost copies are half a step old at the end of a run) comes back.
// tdamp stable: its contacts chatter and keep their springs loaded (tdamp
// body's damp the block's spin within a few steps and leave them nearly empty)
TEST(PairHistory, RestartAfterClearKeepsTheContactHistory)
{
  const std::string file =
      "contact_history_clear_" + std::to_string(membrane_testing::nranks()) + ".restart";
  const std::string outputs = "compute pl all pair/local p6\n"
                              "compute ov all reduce sum c_pl inputs local\n"
                              "thermo_style custom step pe c_ov";
  Lmp l(MPI_COMM_WORLD);
  setup(l, "gran/fazekas/history tdamp stable", "on", "* * *");
  // another instance (the same style name again would only re-read the settings)
  l.cmd("pair_style gran/hertz/history 6.67e7 NULL 4.7e7 NULL 0.5 1\npair_coeff * *");
  l.cmd("pair_style gran/fazekas/history tdamp stable\npair_coeff * * 1e6 1 1e4 1 0.5");
  l.cmd(outputs);
  l.cmd("run 30 post no");    // the block expands: its contacts open after about 80 steps
  const double pe = l.var("pe"), et = tangential_energy(l, 1e6);
  const int writer = LAMMPS_NS::Pair::instance_total - 1;    // the last pair made
  EXPECT_GT(et, 1e-5 * pe) << "the tangential springs store energy to lose";    // 1.7e-4
  l.cmd("write_restart " + file);
  for (int k = 0; k < 2; k++) {
    l.cmd("clear");
    l.cmd("read_restart " + file);
    l.cmd(AFTER_READ_RESTART + "\n" + outputs);
    l.cmd("run 0 post no");
    EXPECT_NEAR(l.var("pe"), pe, 1e-12 * pe) << "read " << k + 1;
    EXPECT_NEAR(tangential_energy(l, 1e6), et, 1e-6 * et) << "read " << k + 1 << ": history lost";
  }
  // a process that has counted fewer pair styles than the writer (a fresh
  // one reading a restart written after 'clear's): the pair takes the
  // writer's number, and the pair style defined next must get another one
  // (the same number at the same address: no neighbor list, see above)
  l.cmd("clear");
  ASSERT_GT(writer, 0);
  LAMMPS_NS::Pair::instance_total = writer - 1;    // the reader gets writer - 1, takes writer
  l.cmd("read_restart " + file);
  l.cmd(AFTER_READ_RESTART);
  l.cmd("run 1 post no");
  for (int k = 0; k < 4; k++) {
    if (k % 2 == 0)
      l.cmd("pair_style gran/hertz/history 6.67e7 NULL 4.7e7 NULL 0.5 1\npair_coeff * *");
    else
      l.cmd("pair_style gran/fazekas/history tdamp stable\npair_coeff * * 1e6 1 1e4 1 0.5");
    l.cmd("run 1 post no");
    ASSERT_NE(l.lmp->force->pair->list, nullptr) << "pair style defined again, " << k + 1;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (membrane_testing::rank() == 0) std::remove(file.c_str());
}
