/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

// Bookkeeping shared by the TRIBO-SPH styles.

#ifndef LMP_TRIBO_SPH_UTIL_H
#define LMP_TRIBO_SPH_UTIL_H

#include "lmptype.h"

#include <string>

namespace LAMMPS_NS {
class LAMMPS;

namespace TriboSPHUtil {

  // Collective error for a bad per-atom value: every rank passes whether it found one and,
  // if so, the atom ID and a description; the lowest atom ID found anywhere is reported
  // by error->all() on all ranks.  Returns if no rank found anything.
  void check_atoms(LAMMPS *lmp, const char *file, int line, bool bad, tagint tag,
                   const std::string &what);

  // Create the internal fix property/atom that holds a style's per-atom state, unless it
  // exists (a second init, or the fix re-created after read_restart restores it).
  void add_property_fix(LAMMPS *lmp, const std::string &fixid, const std::string &props);

  // index of a double-valued custom per-atom vector (ncols 0) or array (ncols > 0)
  int custom_index(LAMMPS *lmp, const char *name, int ncols);

}    // namespace TriboSPHUtil
}    // namespace LAMMPS_NS

#endif
