/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#include "fix_neigh_history_tribo.h"

#include "comm.h"
#include "error.h"
#include "update.h"
#include "utils.h"

using namespace LAMMPS_NS;

FixNeighHistoryTribo::FixNeighHistoryTribo(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg)
{
  // (Modify matches a restart file's per-atom data by ID and style, after this constructor)
  delete[] style;
  style = utils::strdup("NEIGH_HISTORY");
}

/* ----------------------------------------------------------------------
   a fix of this style defined by hand has no pair to keep the history of (the base class
   would then read its neighbour list through a null pointer)
------------------------------------------------------------------------- */

void FixNeighHistoryTribo::init()
{
  if (!pair)
    error->all(FLERR, "Fix {} NEIGH_HISTORY/TRIBO is the history of pair style tribo/contact, "
                      "which creates it; do not define it (unfix {})", id, id);
  FixNeighHistory::init();
}

/* ----------------------------------------------------------------------
   during a run (restart every N, which writes at the end of a step) the history is in the
   neighbour list, which matches the atoms: copy it to them first, as fix neigh/history
   does; between runs it is on the atoms already (post_run), and the list is stale
------------------------------------------------------------------------- */

void FixNeighHistoryTribo::write_restart(FILE *fp)
{
  if (update->whichflag != 0) pre_exchange();
  if (comm->me == 0) {
    const int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
