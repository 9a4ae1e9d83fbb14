/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Friction coefficient, eqs. (7)-(9) of Le Van Sang et al., over the atoms of the group
   (the slider's bottom layer):
     F_fri = sum (F_spr + F_int) . e_slide,  F_nor = sum (F_spr + F_int) . e_normal,
     mu = F_fri / F_nor
------------------------------------------------------------------------- */

#include "compute_tribo_friction.h"

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static int axis(LAMMPS *lmp, const char *what, const char *arg)
{
  if (strcmp(arg, "x") == 0) return 0;
  if (strcmp(arg, "y") == 0) return 1;
  if (strcmp(arg, "z") == 0) return 2;
  lmp->error->all(FLERR, "Compute tribo/friction {} must be x, y or z, got '{}'", what, arg);
  return -1;
}

/* ---------------------------------------------------------------------- */

ComputeTriboFriction::ComputeTriboFriction(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), slide(0), normal(2), iface(nullptr), checked(0)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "sliding") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute tribo/friction sliding", error);
      slide = axis(lmp, "sliding", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "normal") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute tribo/friction normal", error);
      normal = axis(lmp, "normal", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "spring") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "compute tribo/friction spring", error);
      springids.emplace_back(arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown compute tribo/friction keyword '{}'", arg[iarg]);
  }
  if (slide == normal)
    error->all(FLERR, "Compute tribo/friction sliding and normal directions must differ");

  vector_flag = 1;
  size_vector = 7;
  extvector = -1;    // mu intensive, the forces extensive
  extlist = new int[7]{0, 1, 1, 1, 1, 1, 1};
  vector = new double[7];
}

/* ---------------------------------------------------------------------- */

ComputeTriboFriction::~ComputeTriboFriction()
{
  delete[] extlist;    // the base class does not free it
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeTriboFriction::init()
{
  // the interface forces by Pair::extract_peratom(); the drives' spring forces are their
  // per-atom arrays
  iface = force->pair_match("tribo/interface", 1, 0);
  if (!iface)
    error->all(FLERR, "Compute tribo/friction needs pair style tribo/interface (alone or in a "
                      "hybrid)");
  find_springs();
}

/* ----------------------------------------------------------------------
   the drives summed: every fix tribo/pt, or those named by spring, in that order
------------------------------------------------------------------------- */

void ComputeTriboFriction::find_springs()
{
  springs.clear();
  if (springids.empty()) springs = modify->get_fix_by_style("^tribo/pt$");
  for (const auto &sid : springids) {
    Fix *f = modify->get_fix_by_id(sid);
    if (!f || strcmp(f->style, "tribo/pt") != 0)
      error->all(FLERR, "Compute tribo/friction spring: {} is not a fix tribo/pt", sid);
    springs.push_back(f);
  }
}

/* ----------------------------------------------------------------------
   0: mu, 1: F_fri, 2: F_nor, 3: F_fri springs, 4: F_fri interface, 5: F_nor springs,
   6: F_nor interface
------------------------------------------------------------------------- */

void ComputeTriboFriction::compute_vector()
{
  invoked_vector = update->ntimestep;
  int ncol;
  auto **fint = (double **) iface->extract_peratom("interface_force", ncol);
  const auto *ncontact = (const double *) iface->extract_peratom("contacts", ncol);
  const int *mask = atom->mask;
  double mine[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, all[5];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (auto *s : springs) {
      double **fs = s->array_atom;
      if (!fs) continue;
      mine[0] += fs[i][slide];
      mine[2] += fs[i][normal];
    }
    mine[1] += fint[i][slide];
    mine[3] += fint[i][normal];
    mine[4] += ncontact[i];
  }
  MPI_Allreduce(mine, all, 5, MPI_DOUBLE, MPI_SUM, world);
  if (!checked) {
    if (all[4] == 0.0)
      error->all(FLERR, "Compute tribo/friction: group {} has no interface spring contacts; use "
                        "the slider's bottom layer and check r0 of pair tribo/interface",
                 group->names[igroup]);
    checked = 1;
  }
  vector[1] = all[0] + all[1];
  vector[2] = all[2] + all[3];
  vector[3] = all[0];
  vector[4] = all[1];
  vector[5] = all[2];
  vector[6] = all[3];
  vector[0] = (vector[2] != 0.0) ? vector[1] / vector[2] : 0.0;
}
