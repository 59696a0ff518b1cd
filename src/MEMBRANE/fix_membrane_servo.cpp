/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing author: MEMBRANE developers

   The controller's output after step n is
     u_n = clamp(u_{n-1} + K dt (X_n - X0) / |X0|),
   X_n the measured variable at the end of step n.  A command that reads u
   in step n+1 (fix membrane/pressure through v_name at its post_force)
   sees u_n: the loop has one step of delay.
------------------------------------------------------------------------- */

#include "fix_membrane_servo.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// doubles in the global restart record after its length: the format
// version, u, X0 (with its flag), u at the start
static constexpr int NRESTART = 5;
static constexpr int RESTART_VERSION = 1;

/* ---------------------------------------------------------------------- */

FixMembraneServo::FixMembraneServo(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), xstr(nullptr)
{
  if (narg < 7) utils::missing_cmd_args(FLERR, "fix membrane/servo", error);
  if (!utils::strmatch(arg[3], "^v_"))
    error->all(FLERR, "Fix membrane/servo: the measured quantity must be a variable v_name, not {}",
               arg[3]);
  xstr = utils::strdup(arg[3] + 2);
  xvar = -1;

  x0 = 0.0;
  x0_initial = x0_set = 0;
  if (strcmp(arg[4], "initial") == 0)
    x0_initial = 1;
  else {
    x0 = utils::numeric(FLERR, arg[4], false, lmp);
    if (x0 == 0.0) error->all(FLERR, "Fix membrane/servo: the target must not be 0");
    x0_set = 1;
  }
  gain = utils::numeric(FLERR, arg[5], false, lmp);
  out0 = out = utils::numeric(FLERR, arg[6], false, lmp);
  lo = -HUGE_VAL;
  hi = HUGE_VAL;

  int iarg = 7;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "min") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/servo min", error);
      lo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "max") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix membrane/servo max", error);
      hi = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Fix membrane/servo: unknown keyword {}", arg[iarg]);
  }
  if (lo >= hi) error->all(FLERR, "Fix membrane/servo: min {} must be below max {}", lo, hi);
  if (out < lo || out > hi)
    error->all(FLERR, "Fix membrane/servo: the start value {} is outside [min, max] = [{}, {}]",
               out, lo, hi);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  nevery = 1;
  err = 0.0;
}

/* ---------------------------------------------------------------------- */

FixMembraneServo::~FixMembraneServo()
{
  delete[] xstr;
}

/* ---------------------------------------------------------------------- */

int FixMembraneServo::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixMembraneServo::init()
{
  xvar = input->variable->find(xstr);
  if (xvar < 0) error->all(FLERR, "Fix membrane/servo: variable {} does not exist", xstr);
  if (!input->variable->equalstyle(xvar))
    error->all(FLERR, "Fix membrane/servo: variable {} must be an equal-style variable", xstr);
}

/* ----------------------------------------------------------------------
   the target "initial": the measured value at the setup of the first run
   (after the setup of the fixes defined before this one)
------------------------------------------------------------------------- */

void FixMembraneServo::setup(int /*vflag*/)
{
  if (x0_set) return;
  x0 = measure();
  if (x0 == 0.0 || !std::isfinite(x0))
    error->all(FLERR,
               "Fix membrane/servo: the initial value of variable {} is {}; the target "
               "must be finite and not 0",
               xstr, x0);
  x0_set = 1;
}

/* ---------------------------------------------------------------------- */

double FixMembraneServo::measure()
{
  modify->clearstep_compute();
  const double x = input->variable->compute_equal(xvar);
  modify->addstep_compute(update->ntimestep + 1);
  return x;
}

/* ---------------------------------------------------------------------- */

void FixMembraneServo::end_of_step()
{
  const double x = measure();
  if (!std::isfinite(x))
    error->all(FLERR, "Fix membrane/servo {}: variable {} is {} at step {}", id, xstr, x,
               update->ntimestep);
  err = (x - x0) / fabs(x0);
  out += gain * update->dt * err;
  if (out < lo) out = lo;
  if (out > hi) out = hi;
}

/* ----------------------------------------------------------------------
   scalar: the output u; vector: 1 u, 2 the target X0, 3 the relative error
   of the last step, 4 u minus its start value
------------------------------------------------------------------------- */

double FixMembraneServo::compute_scalar()
{
  return out;
}

double FixMembraneServo::compute_vector(int n)
{
  switch (n) {
    case 0:
      return out;
    case 1:
      return x0;
    case 2:
      return err;
    case 3:
      return out - out0;
    default:
      return 0.0;
  }
}

/* ----------------------------------------------------------------------
   global state: the format version, u, X0 and its flag, u at the start
------------------------------------------------------------------------- */

void FixMembraneServo::write_restart(FILE *fp)
{
  double list[NRESTART + 1] = {
      (double) NRESTART, (double) RESTART_VERSION, out, x0, (double) x0_set, out0};
  if (comm->me == 0) {
    int size = (NRESTART + 1) * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NRESTART + 1, fp);
  }
}

void FixMembraneServo::restart(char *buf)
{
  auto *list = (double *) buf;
  if ((int) list[0] != NRESTART || list[1] != RESTART_VERSION)
    error->all(FLERR,
               "Fix membrane/servo {}: restart data of an unknown format ({} values); this build "
               "reads only version {}",
               id, (int) list[0], RESTART_VERSION);
  out = list[2];
  if ((int) list[4]) {
    x0 = list[3];
    x0_set = 1;
  }
  out0 = list[5];
}
