/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Plugin registration: nothing else lives here.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "error.h"
#include "lammps.h"
#include "version.h"

#include "compute_tribo_friction.h"
#include "compute_tribo_temp.h"
#include "fix_tribo_damp.h"
#include "fix_tribo_heat.h"
#include "fix_tribo_pt.h"
#include "fix_tribo_sph.h"
#include "pair_tribo_interface.h"
#include "pair_tribo_sph.h"
#ifdef TRIBO_SPH_OPENMP
#include "pair_tribo_sph_omp.h"
#endif

#include <cstring>

using namespace LAMMPS_NS;

// the LAMMPS version whose headers this plugin was compiled against; a test build overrides it
#ifndef TRIBO_SPH_BUILT_FOR
#define TRIBO_SPH_BUILT_FOR LAMMPS_VERSION
#endif

template <class T> static Pair *pair_creator(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T> static Fix *fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> static Compute *compute_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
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
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator<PairTriboSPH>;
  (*register_plugin)(&plugin, lmp);

#ifdef TRIBO_SPH_OPENMP
  plugin.style = "pair";
  plugin.name = "tribo/sph/omp";
  plugin.info = "OPENMP variant of pair tribo/sph";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator<PairTriboSPHOMP>;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "fix";
  plugin.name = "tribo/sph";
  plugin.info = "second-order integrator of x, v, density, energy and stress of SPH solids";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixTriboSPH>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "tribo/heat";
  plugin.info = "temperature of SPH solids with tabulated kappa(T) and Cp(T)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixTriboHeat>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "pair";
  plugin.name = "tribo/interface";
  plugin.info = "anisotropic interface springs with friction heat";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &pair_creator<PairTriboInterface>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "tribo/pt";
  plugin.info = "Prandtl-Tomlinson springs to anchors moving at constant velocity";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixTriboPT>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "tribo/damp";
  plugin.info = "dissipation -m gamma (v - V_dis)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &fix_creator<FixTriboDamp>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "tribo/friction";
  plugin.info = "friction coefficient from spring and interface forces";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeTriboFriction>;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "tribo/temp";
  plugin.info = "mean temperature of a list of groups";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &compute_creator<ComputeTriboTemp>;
  (*register_plugin)(&plugin, lmp);
}
