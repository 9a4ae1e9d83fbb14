/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY/TRIBO,FixNeighHistoryTribo);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_TRIBO_H
#define LMP_FIX_NEIGH_HISTORY_TRIBO_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

// The contact history of pair tribo/contact: fix neigh/history, but a restart file written
// between runs takes the history that the last run's post_run() copied to the atoms.  (Fix
// neigh/history copies it again from the neighbour list in write_restart(), which the
// write_restart command calls after it has moved and renumbered the atoms (pbc, exchange,
// borders): with a list older than that, pairs took other pairs' history.)  Its style reads
// NEIGH_HISTORY, so that restart files and this fix recognise each other in both directions.
class FixNeighHistoryTribo : public FixNeighHistory {
 public:
  FixNeighHistoryTribo(class LAMMPS *, int, char **);
  void init() override;
  void write_restart(FILE *) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
