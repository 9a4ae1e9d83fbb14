/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Plugin registration: nothing else lives here.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "error.h"
#include "lammps.h"
#include "version.h"

#include "fix_tribo_heat.h"
#include "fix_tribo_sph.h"
#include "pair_tribo_sph.h"

#include <cstring>

using namespace LAMMPS_NS;

// the LAMMPS version whose headers this plugin was compiled against; a test build overrides it
#ifndef TRIBO_SPH_BUILT_FOR
#define TRIBO_SPH_BUILT_FOR LAMMPS_VERSION
#endif

static Pair *pair_tribo_sph_creator(LAMMPS *lmp)
{
  return new PairTriboSPH(lmp);
}

static Fix *fix_tribo_sph_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixTriboSPH(lmp, argc, argv);
}

static Fix *fix_tribo_heat_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixTriboHeat(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmpptr, void *handle, void *regfunc)
{
  auto *lmp = (LAMMPS *) lmpptr;
  auto register_plugin = (lammpsplugin_regfunc) regfunc;

  // plugin load itself only logs a version mismatch; a plugin built for other headers can
  // corrupt memory, so it registers nothing and says why
  if (strcmp(TRIBO_SPH_BUILT_FOR, lmp->version) != 0) {
    lmp->error->warning(FLERR, "TRIBO-SPH plugin was compiled for LAMMPS version '{}' but was "
                               "loaded into LAMMPS version '{}': no styles registered. Rebuild "
                               "the plugin against this LAMMPS with "
                               "'cmake -D LAMMPS_SOURCE_DIR=<its src directory>'",
                        TRIBO_SPH_BUILT_FOR, lmp->version);
    return;
  }

  lammpsplugin_t plugin;
  plugin.version = TRIBO_SPH_BUILT_FOR;
  plugin.author = "TRIBO-SPH developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "tribo/sph";
  plugin.info = "solid SPH with stress and heat conduction (Le Van Sang et al.)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_tribo_sph_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "tribo/sph";
  plugin.info = "second-order integrator of x, v, density, energy and stress of SPH solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_tribo_sph_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "tribo/heat";
  plugin.info = "temperature of SPH solids with tabulated kappa(T) and Cp(T)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_tribo_heat_creator;
  (*register_plugin)(&plugin, lmp);
}
