// Bad input to the contact-law styles ends in a LAMMPS ERROR naming the
// command and the problem.
#include "membrane_testing.h"

#include "force.h"
#include "pair.h"

#include "exceptions.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using membrane_testing::Lmp;

namespace {
const char *BASE = "units si\natom_style sphere\nboundary f f f\n"
                   "region box block 0 0.01 0 0.01 0 0.01\ncreate_box 2 box\n"
                   "create_atoms 1 single 0.005 0.005 0.005\n";

// the last command of text must fail with a message matching re
void expect_error(const std::string &setup, const std::string &bad, const std::string &re)
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(setup);
  membrane_testing::expect_error(l, bad, re);
}
}    // namespace

TEST(ContactErrors, PairCoeffs)
{
  const std::string p = std::string(BASE) + "pair_style gran/fazekas/history\n";
  expect_error(p, "pair_coeff * * 1e6 1 1e4 1", "Pair coeff for gran/fazekas/history: expected");
  expect_error(p, "pair_coeff * * 1e6 1 1e4 1 0.5 7",
               "Pair coeff for gran/fazekas/history: expected");
  expect_error(p, "pair_coeff * * -1e6 1 1e4 1 0.5", "kn must be > 0");
  expect_error(p, "pair_coeff * * 1e6 -1 1e4 1 0.5", "gn must be >= 0");
  expect_error(p, "pair_coeff * * 1e6 1 0 1 0.5", "kt must be > 0");
  expect_error(p, "pair_coeff * * 1e6 1 1e4 -1 0.5", "gt must be >= 0");
  expect_error(p, "pair_coeff * * 1e6 1 1e4 1 -0.1", "mu must be >= 0");
  expect_error(p, "pair_coeff * * 1e6 1 1e4 1 abc", "Expected floating point");
  expect_error(p, "pair_coeff 1 3 1e6 1 1e4 1 0.5", "Numeric index 3 is out of bounds");
}

TEST(ContactErrors, PairStyleSettings)
{
  expect_error(BASE, "pair_style gran/fazekas/history tdamp maybe",
               "gran/fazekas/history: unknown tdamp value maybe");
  expect_error(BASE, "pair_style gran/fazekas/history foo",
               "gran/fazekas/history: unknown keyword foo");
  expect_error(BASE, "pair_style gran/fazekas/history tdamp",
               "Illegal pair_style gran/fazekas/history tdamp");
  expect_error(BASE, "pair_style gran/fazekas/history tshare 0.5",
               "gran/fazekas/history: tshare must be >= 1, not 0.5");
  expect_error(BASE, "pair_style gran/fazekas/history tshare",
               "Illegal pair_style gran/fazekas/history tshare");
  expect_error(BASE, "pair_style gran/fazekas/history tshare 3 tdamp literal",
               "gran/fazekas/history: tshare needs tdamp stable");
  expect_error(BASE, "pair_style gran/fazekas/history tdamp body tshare 3",
               "gran/fazekas/history: tshare needs tdamp stable");
  expect_error(BASE, "pair_style gran/fazekas/history tdamp bodies",
               "unknown tdamp value bodies \\(stable, literal or body\\)");
}

TEST(ContactErrors, BodyDashpot)
{
  // (rigid bodies are refused too: this build has no RIGID package to try it)
  const std::string grains = std::string(BASE) +
      "comm_modify vel yes\ncreate_atoms 1 single 0.0059 0.005 0.005\nset type 1 diameter "
      "1e-3\nset type 1 density 7500\n";
  // fix wall/gran gives the sub-model no atom index: refused at its first contact
  expect_error(grains + "pair_style gran/fazekas/history tdamp body\npair_coeff * * 1e6 1 1e4 1 "
                        "0.5\nfix w all wall/gran granular fazekas 1e6 1 damping fazekas "
                        "tangential fazekas/body 1e4 1 0.5 xplane 0.0046 NULL\n",
               "run 0", "tangential model fazekas/body: this wall does not pass its atom");
  expect_error(grains + "pair_style gran/fazekas/history tdamp stable\npair_coeff * * 1e6 1 1e4 1 "
                        "0.5\nfix w all wall/gran granular fazekas 1e6 1 damping fazekas "
                        "tangential fazekas/body 1e4 1 0.5 xplane 0.0046 NULL\n",
               "run 0", "tangential model fazekas/body: no contact counts");
  // tshare alone is tdamp stable with N; with tdamp body it is refused (above)
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(std::string(BASE) + "pair_style gran/fazekas/history tshare 3");
    int dim = 0;
    EXPECT_EQ(*static_cast<int *>(l.lmp->force->pair->extract("tdamp", dim)), 1);
    l.cmd("pair_style gran/fazekas/history");
    EXPECT_EQ(*static_cast<int *>(l.lmp->force->pair->extract("tdamp", dim)), 2);
  }
}

TEST(ContactErrors, Initialisation)
{
  const std::string ok = "pair_style gran/fazekas/history\npair_coeff * * 1e6 1 1e4 1 0.5\n";
  // ghost velocities missing
  expect_error(std::string(BASE) + ok, "run 0", "comm_modify vel yes");
  // a type pair without coefficients
  expect_error(std::string(BASE) +
                   "comm_modify vel yes\npair_style gran/fazekas/history\n"
                   "pair_coeff 1 1 1e6 1 1e4 1 0.5\npair_coeff 2 2 1e6 1 1e4 1 0.5\n",
               "run 0", "coefficients for types 1 2 are not set");
  // atom style without radius/omega
  expect_error("units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
               "create_atoms 1 single 0.5 0.5 0.5\nmass 1 1\ncomm_modify vel yes\n" +
                   ok,
               "run 0", "requires atom attributes radius, rmass and omega");
}

TEST(ContactErrors, SubModels)
{
  const std::string p = std::string(BASE) + "pair_style granular\n";
  expect_error(p, "pair_coeff * * fazekas -1 1 damping fazekas tangential fazekas 1e4 1 0.5",
               "normal model fazekas: kn must be > 0");
  expect_error(p, "pair_coeff * * fazekas 1e6 -1 damping fazekas tangential fazekas 1e4 1 0.5",
               "normal model fazekas: kn must be > 0 and gn >= 0");
  expect_error(p, "pair_coeff * * fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 -0.5",
               "tangential model fazekas: kt must be > 0, gt >= 0 and mu >= 0");
  expect_error(p,
               "pair_coeff * * fazekas 1e6 1 damping fazekas tangential fazekas/literal 1e4 -1 0.5",
               "tangential model fazekas/literal");
  expect_error(p,
               "pair_coeff * * fazekas 1e6 1 damping fazekas tangential fazekas/shared 1e4 1 0.5 0",
               "tangential model fazekas/shared: N must be >= 1");
  expect_error(p, "pair_coeff * * hertz 1e6 1 damping fazekas tangential fazekas 1e4 1 0.5",
               "damping model fazekas requires normal model fazekas, not hertz");
  // cross types not set: refused, as pair gran/fazekas/history does (it mixed them before)
  const std::string two = std::string(BASE) + "comm_modify vel yes\nset type 1 diameter 1e-3\n" +
      "pair_style granular\n" +
      "pair_coeff 1 1 fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 0.5\n" +
      "pair_coeff 2 2 fazekas 2e6 1 damping fazekas tangential fazekas 2e4 1 0.5\n";
  expect_error(two, "run 0",
               "Pair granular with the normal fazekas model: coefficients for a pair of atom "
               "types not set");
  expect_error(std::string(BASE) + "comm_modify vel yes\nset type 1 diameter 1e-3\n" +
                   "pair_style granular\n" +
                   "pair_coeff 1 1 hooke 1e3 0 damping velocity tangential fazekas 1e4 1 0.5\n" +
                   "pair_coeff 2 2 hooke 1e3 0 damping velocity tangential fazekas 2e4 1 0.5\n",
               "run 0", "Pair granular with the tangential fazekas model");
  Lmp ok(MPI_COMM_SELF);
  ok.cmd(two + "pair_coeff 1 2 fazekas 1e6 1 damping fazekas tangential fazekas 1e4 1 0.5\nrun 0");
}

// write_data writes the coefficients (it wrote none before): the per-type
// ones at full precision (pair ii, with LAMMPS's warning that the cross
// types need 'pair ij'), all of them with pair ij; both read back
static std::vector<double> coeffs_of(const std::string &file, const std::string &ij)
{
  std::ifstream in(file);
  std::string line;
  bool section = false;
  while (std::getline(in, line)) {
    if (line.rfind("PairIJ Coeffs", 0) == 0) section = true;
    if (section && line.rfind(ij + " ", 0) == 0) {
      std::istringstream words(line.substr(ij.size()));
      std::vector<double> v;
      double x;
      while (words >> x) v.push_back(x);
      return v;
    }
  }
  return {};
}

TEST(ContactErrors, WriteDataKeepsTheCoefficients)
{
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string ii = dir + "/fazekas-ii.data", ij = dir + "/fazekas-ij.data";
  const std::string log = dir + "/fazekas-wd.log";
  const std::vector<double> c11 = {1234567.891, 1.0000001, 10000.0003, 0.98765432, 0.5};
  const std::vector<double> c12 = {3e6, 3, 3e4, 3, 0.75};
  {
    Lmp l(MPI_COMM_SELF);
    l.cmd(std::string(BASE) + "comm_modify vel yes\nset type 1 diameter 1e-3 density 7500\n"
                              "pair_style gran/fazekas/history\n"
                              "pair_coeff 1 1 1234567.891 1.0000001 10000.0003 0.98765432 0.5\n"
                              "pair_coeff 2 2 2e6 2 2e4 2 0.25\npair_coeff 1 2 3e6 3 3e4 3 0.75\n"
                              "log " + log + "\nwrite_data " + ii + "\nwrite_data " + ij +
          " pair ij\nlog none");
  }
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // LAMMPS's warning for a pair style whose cross types are not mixed
  EXPECT_NE(text.find("Use write_data with 'pair ij' option"), std::string::npos) << text;
  const std::string again = dir + "/fazekas-again.data";
  for (const auto &file : {ii, ij}) {
    Lmp l(MPI_COMM_SELF);
    l.cmd("units si\natom_style sphere\nboundary f f f\ncomm_modify vel yes\n"
          "pair_style gran/fazekas/history\n"
          "read_data " + file);
    if (file == ii) l.cmd("pair_coeff 1 2 3e6 3 3e4 3 0.75");    // not in a pair ii file
    l.cmd("run 0\nwrite_data " + again + " pair ij");
    EXPECT_EQ(coeffs_of(again, "1 1"), c11) << file;    // every digit
    EXPECT_EQ(coeffs_of(again, "1 2"), c12) << file;
  }
}
