/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Plugin registration: nothing else lives here.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "error.h"
#include "lammps.h"
#include "utils.h"
#include "version.h"

#include "compute_tribo_friction.h"
#include "compute_tribo_temp.h"
#include "fix_neigh_history_tribo.h"
#include "fix_tribo_damp.h"
#ifdef TRIBO_SPH_FFTW
#include "fix_tribo_halfspace.h"
#endif
#include "fix_tribo_source.h"
#include "fix_tribo_heat.h"
#include "fix_tribo_pt.h"
#include "fix_tribo_sph.h"
#include "pair_tribo_contact.h"
#include "pair_tribo_interface.h"
#include "pair_tribo_sph.h"
#ifdef TRIBO_SPH_OPENMP
#include "pair_tribo_sph_omp.h"
#endif

#include "tribo_sph_cpu.h"

#include <cstdio>
#include <cstring>

using namespace LAMMPS_NS;

// the plugin's version and git commit (CMake writes the header: cmake/tribo_sph_version.cmake);
// a compilation without it, e.g. tools/check-lammps-headers.sh, says unknown
#if __has_include("tribo_sph_version.h")
#include "tribo_sph_version.h"
#endif
#ifndef TRIBO_SPH_VERSION_STRING
#define TRIBO_SPH_VERSION_STRING "TRIBO-SPH version unknown (commit unknown)"
#endif

// the LAMMPS version whose headers this plugin was compiled against; a test build overrides it
#ifndef TRIBO_SPH_BUILT_FOR
#define TRIBO_SPH_BUILT_FOR LAMMPS_VERSION
#endif

// the instruction sets of the plugin's build (CMake derives them from TRIBO_SPH_ARCH); a test
// build adds one that it pretends the CPU lacks.  Static: a plugin loaded before this one must
// not answer for it.
#ifndef TRIBO_SPH_REQUIRED_ISA
#define TRIBO_SPH_REQUIRED_ISA ""
#endif
#ifndef TRIBO_SPH_PRETEND_MISSING
#define TRIBO_SPH_PRETEND_MISSING ""
#endif

static bool cpu_has_unless_pretended(const std::string &isa)
{
  return std::string(TRIBO_SPH_PRETEND_MISSING).find(isa) == std::string::npos &&
      TriboSPH::cpu_has(isa);
}

static std::string missing_instruction_sets()
{
  std::string required = TRIBO_SPH_REQUIRED_ISA;
  const std::string pretend = TRIBO_SPH_PRETEND_MISSING;
  if (!pretend.empty()) required += (required.empty() ? "" : ",") + pretend;
  return TriboSPH::missing_instruction_sets(required, &cpu_has_unless_pretended);
}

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

  // which plugin this is, in the log and on the screen, also when it is refused below; rank 0
  // only (the other ranks' screen is stdout too); a literal into the non-template logmesg:
  // nothing compiled for the plugin's instruction set runs
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  if (me == 0) utils::logmesg(lmp, TRIBO_SPH_VERSION_STRING "\n");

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

  // compiled for instructions this CPU lacks, the styles would die with SIGILL: refuse them.
  // (This file is compiled for the generic target; the message is put together with C
  // functions, so that no template compiled for the plugin's instruction set runs first.)
  const std::string missing = missing_instruction_sets();
  if (!missing.empty()) {
    char text[512];
    snprintf(text, sizeof(text),
             "TRIBO-SPH plugin was compiled for instruction sets this CPU lacks (%s): no styles "
             "registered. Rebuild it on this machine, or for a target it has, e.g. with "
             "'cmake -D TRIBO_SPH_ARCH=x86-64-v3' (AVX2) or '-D TRIBO_SPH_ARCH=' (generic)",
             missing.c_str());
    lmp->error->warning(FLERR, std::string(text));
    return;
  }

  // one registration per style: kind, name, info and factory
  auto add = [&](const char *style, const char *name, const char *info, void *creator) {
    lammpsplugin_t plugin;
    plugin.version = TRIBO_SPH_BUILT_FOR;
    plugin.author = "TRIBO-SPH developers";
    plugin.handle = handle;
    plugin.style = style;
    plugin.name = name;
    plugin.info = info;
    plugin.creator.v1 = (lammpsplugin_factory1 *) creator;    // a union with v2
    (*register_plugin)(&plugin, lmp);
  };

  add("pair", "tribo/sph", "solid SPH with stress and heat conduction (Le Van Sang et al.)",
      (void *) &pair_creator<PairTriboSPH>);
#ifdef TRIBO_SPH_OPENMP
  add("pair", "tribo/sph/omp", "OPENMP variant of pair tribo/sph",
      (void *) &pair_creator<PairTriboSPHOMP>);
#endif
  add("pair", "tribo/interface", "anisotropic interface springs with friction heat",
      (void *) &pair_creator<PairTriboInterface>);
  add("pair", "tribo/contact", "stick-slip contact of solid bodies with slip heat",
      (void *) &pair_creator<PairTriboContact>);
  add("fix", "tribo/sph", "second-order integrator of x, v, density, energy and stress of SPH solids",
      (void *) &fix_creator<FixTriboSPH>);
  add("fix", "tribo/heat", "temperature of SPH solids with tabulated kappa(T) and Cp(T)",
      (void *) &fix_creator<FixTriboHeat>);
  add("fix", "tribo/pt", "Prandtl-Tomlinson springs to anchors moving at constant velocity",
      (void *) &fix_creator<FixTriboPT>);
  add("fix", "tribo/damp", "dissipation -m gamma (v - V_dis)", (void *) &fix_creator<FixTriboDamp>);
  add("fix", "tribo/source", "a heat source moving over a surface", (void *) &fix_creator<FixTriboSource>);
#ifdef TRIBO_SPH_FFTW
  add("fix", "tribo/halfspace", "an elastic half-space beneath a grid of atoms (FFT Green's function)",
      (void *) &fix_creator<FixTriboHalfspace>);
#endif
  add("fix", "NEIGH_HISTORY/TRIBO", "the contact history of pair tribo/contact (internal)",
      (void *) &fix_creator<FixNeighHistoryTribo>);
  add("compute", "tribo/friction", "friction coefficient from spring and interface forces",
      (void *) &compute_creator<ComputeTriboFriction>);
  add("compute", "tribo/temp", "mean temperature of a list of groups",
      (void *) &compute_creator<ComputeTriboTemp>);
}
