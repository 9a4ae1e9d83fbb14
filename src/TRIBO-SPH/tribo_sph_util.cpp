/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#include "tribo_sph_util.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "modify.h"

#include <mpi.h>
#include <vector>

using namespace LAMMPS_NS;

void TriboSPHUtil::check_atoms(LAMMPS *lmp, const char *file, int line, bool bad, tagint tag,
                               const std::string &what)
{
  struct {
    double value;
    int rank;
  } mine, lowest;
  mine.value = bad ? (double) tag : 1.0e300;
  mine.rank = lmp->comm->me;
  MPI_Allreduce(&mine, &lowest, 1, MPI_DOUBLE_INT, MPI_MINLOC, lmp->world);
  if (lowest.value == 1.0e300) return;

  int len = (lmp->comm->me == lowest.rank) ? (int) what.size() : 0;
  MPI_Bcast(&len, 1, MPI_INT, lowest.rank, lmp->world);
  std::vector<char> text(len + 1, '\0');
  if (lmp->comm->me == lowest.rank) what.copy(text.data(), len);
  MPI_Bcast(text.data(), len, MPI_CHAR, lowest.rank, lmp->world);
  lmp->error->all(file, line, std::string(text.data()));
}

void TriboSPHUtil::add_property_fix(LAMMPS *lmp, const std::string &fixid, const std::string &props)
{
  if (lmp->modify->get_fix_by_id(fixid)) return;
  lmp->modify->add_fix(fixid + " all property/atom " + props);
}

int TriboSPHUtil::custom_index(LAMMPS *lmp, const char *name, int ncols)
{
  int flag, cols;
  const int index = lmp->atom->find_custom(name, flag, cols);
  if (index < 0 || flag != 1 || cols != ncols)
    lmp->error->all(FLERR, "TRIBO-SPH: per-atom property {} is missing or has the wrong shape",
                    name);
  return index;
}
