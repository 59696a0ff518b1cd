/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   membraneplugin.so: registers the MEMBRANE styles that a plugin can carry
   with a LAMMPS binary built with the PLUGIN and GRANULAR packages but
   without MEMBRANE (`plugin load membraneplugin.so`).  It is only this
   registration table over the package's own sources (plugin_sources.cmake).
   Not in the plugin: the granular sub-models "fazekas" (LAMMPS has no plugin
   type for them) and the OpenMP variants (they need the OPENMP package).
   Contributing author: MEMBRANE developers
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "bond_membrane.h"
#include "compute_membrane_guard.h"
#include "compute_membrane_outside.h"
#include "fix_membrane_contacts.h"
#include "fix_membrane_nve.h"
#include "fix_membrane_pressure.h"
#include "fix_membrane_servo.h"
#include "fix_platen.h"
#include "fix_platen_zcylinder.h"
#include "pair_gran_fazekas_history.h"

using namespace LAMMPS_NS;

namespace {
template <class T> void *create_style(void *lmp)
{
  return (void *) new T((LAMMPS *) lmp);
}
template <class T> void *create_with_args(void *lmp, int narg, char **arg)
{
  return (void *) new T((LAMMPS *) lmp, narg, arg);
}

struct Entry {
  const char *style, *name, *info;
  lammpsplugin_factory1 *v1;
  lammpsplugin_factory2 *v2;
};

const Entry entries[] = {
    {"pair", "gran/fazekas/history", "MEMBRANE contact law pair style",
     &create_style<PairGranFazekasHistory>, nullptr},
    {"bond", "membrane", "MEMBRANE zero-rest-length damped spring", &create_style<BondMembrane>,
     nullptr},
    {"fix", "MEMBRANE_CONTACTS", "MEMBRANE bodies' contact counts (internal, tdamp body)", nullptr,
     &create_with_args<FixMembraneContacts>},
    {"fix", "membrane/nve", "MEMBRANE NVE integration of a group's atoms from a list of them",
     nullptr, &create_with_args<FixMembraneNVE>},
    {"fix", "membrane/pressure", "MEMBRANE confining pressure on facets", nullptr,
     &create_with_args<FixMembranePressure>},
    {"fix", "membrane/servo", "MEMBRANE integral controller (undrained test)", nullptr,
     &create_with_args<FixMembraneServo>},
    {"fix", "platen", "MEMBRANE rigid tilting platen", nullptr, &create_with_args<FixPlaten>},
    {"fix", "platen/zcylinder", "MEMBRANE hard cylinder with the platen's contacts", nullptr,
     &create_with_args<FixPlatenZCylinder>},
    {"compute", "membrane/guard", "MEMBRANE what the run-away guard checks", nullptr,
     &create_with_args<ComputeMembraneGuard>},
    {"compute", "membrane/outside", "MEMBRANE grains outside the membrane and platens", nullptr,
     &create_with_args<ComputeMembraneOutside>},
};
}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  for (const auto &e : entries) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = e.style;
    plugin.name = e.name;
    plugin.info = e.info;
    plugin.author = "MEMBRANE developers";
    if (e.v2)
      plugin.creator.v2 = e.v2;
    else
      plugin.creator.v1 = e.v1;
    plugin.handle = handle;
    (*register_plugin)(&plugin, lmp);
  }
}
