/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Mean temperature of each of a list of groups (the paper's layers L1-L5 and regions
   G1-G8), as one global vector; plain, mass- or heat-capacity-weighted.
------------------------------------------------------------------------- */

#include "compute_tribo_temp.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "modify.h"
#include "tribo_sph_util.h"
#include "tribo_thermal_table.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeTriboTemp::ComputeTriboTemp(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), weight(NONE), table(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "weight") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute tribo/temp weight", error);
      if (strcmp(arg[iarg + 1], "none") == 0)
        weight = NONE;
      else if (strcmp(arg[iarg + 1], "mass") == 0)
        weight = MASS;
      else if (strcmp(arg[iarg + 1], "heat") == 0)
        weight = HEAT;
      else
        error->all(FLERR, "Compute tribo/temp weight must be none, mass or heat, got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else {
      if (group->find(arg[iarg]) < 0)
        error->all(FLERR, "Compute tribo/temp: group {} does not exist", arg[iarg]);
      names.emplace_back(arg[iarg]);
      iarg++;
    }
  }
  if (names.empty()) error->all(FLERR, "Compute tribo/temp needs at least one group");

  vector_flag = 1;
  size_vector = (int) names.size();
  extvector = 0;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeTriboTemp::~ComputeTriboTemp()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeTriboTemp::init()
{
  if (!atom->temperature_flag)
    error->all(FLERR, "Compute tribo/temp needs per-atom temperatures (fix tribo/heat or fix "
                      "property/atom temperature)");
  bits.clear();
  for (const auto &n : names) {
    const int ig = group->find(n);
    if (ig < 0) error->all(FLERR, "Compute tribo/temp: group {} no longer exists", n);
    if (group->count(ig) == 0)
      error->all(FLERR, "Compute tribo/temp: group {} is empty, its mean temperature is undefined", n);
    bits.push_back(group->bitmask[ig]);
  }
  // C_p(T) from fix tribo/heat's thermal table, by Fix::extract()
  table = nullptr;
  if (weight == HEAT) {
    const auto fixes = modify->get_fix_by_style("^tribo/heat$");
    int dim = -1;
    if (!fixes.empty())
      table = (const TriboThermalTable *) fixes[0]->extract("thermal_table", dim);
    if (!table)
      error->all(FLERR, "Compute tribo/temp weight heat needs fix tribo/heat (for Cp(T))");
  }
}

/* ---------------------------------------------------------------------- */

void ComputeTriboTemp::compute_vector()
{
  invoked_vector = update->ntimestep;
  const int n = size_vector;
  std::vector<double> mine(2 * n, 0.0), all(2 * n);
  const double *temp = atom->temperature;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    double w = 1.0;
    if (weight != NONE) w = TriboSPH::atom_mass(atom, i);
    if (weight == HEAT) w *= table->heat_capacity(temp[i]);
    for (int g = 0; g < n; g++)
      if (mask[i] & bits[g]) {
        mine[2 * g] += w * temp[i];
        mine[2 * g + 1] += w;
      }
  }
  MPI_Allreduce(mine.data(), all.data(), 2 * n, MPI_DOUBLE, MPI_SUM, world);
  for (int g = 0; g < n; g++) vector[g] = (all[2 * g + 1] > 0.0) ? all[2 * g] / all[2 * g + 1] : 0.0;
}
