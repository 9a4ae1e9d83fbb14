/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   A heat source moving over a surface: the atoms of the group (the surface layer) under a
   band or a disc whose centre moves at a constant velocity receive the flux q (power per
   area) on the area A each atom stands for.  For a band each atom is a square of side
   sqrt(A) and receives q times the part of it inside the band, so that the power is exact
   and moves smoothly; for a disc an atom receives q A where its centre lies inside.  For the moving-source
   solutions of Jaeger (1942) and Blok (1937), and for laser or friction heating prescribed
   from outside the model.  The heat goes into fix tribo/sph's internal energy (and fix
   tribo/heat's temperature).
------------------------------------------------------------------------- */

#include "fix_tribo_source.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_tribo_sph.h"
#include "group.h"
#include "memory.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static int axis_index(const char *s)
{
  if (strcmp(s, "x") == 0) return 0;
  if (strcmp(s, "y") == 0) return 1;
  if (strcmp(s, "z") == 0) return 2;
  return -1;
}

/* ----------------------------------------------------------------------
   fix ID group tribo/source q A band l axis|disc R normal [origin x y z] [vel vx vy vz]
------------------------------------------------------------------------- */

FixTriboSource::FixTriboSource(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), flux(0.0), area(0.0), shape(BAND), size(0.0), axis(0),
    origin{0.0, 0.0, 0.0}, vel{0.0, 0.0, 0.0}, tstart(0.0), ilevel_respa(-1), power_now(0.0),
    qatom(nullptr), nmax(0), fix_sph(nullptr)
{
  if (narg < 8) utils::missing_cmd_args(FLERR, "fix tribo/source", error);
  flux = utils::numeric(FLERR, arg[3], false, lmp);
  area = utils::numeric(FLERR, arg[4], false, lmp);
  if (!(area > 0.0))
    error->all(FLERR, "Fix tribo/source area A per atom must be > 0 (area), got {}", area);
  if (strcmp(arg[5], "band") == 0)
    shape = BAND;
  else if (strcmp(arg[5], "disc") == 0)
    shape = DISC;
  else
    error->all(FLERR, "Fix tribo/source shape must be 'band' or 'disc', got '{}'", arg[5]);
  size = utils::numeric(FLERR, arg[6], false, lmp);
  if (!(size > 0.0))
    error->all(FLERR, "Fix tribo/source {} {} must be > 0 (distance), got {}", arg[5],
               shape == BAND ? "half-width" : "radius", size);
  axis = axis_index(arg[7]);
  if (axis < 0)
    error->all(FLERR, "Fix tribo/source {} axis must be x, y or z, got '{}'", arg[5], arg[7]);
  if (shape == DISC && domain->dimension == 2 && axis != 2)
    error->all(FLERR, "Fix tribo/source disc in 2d must have its normal along z");

  int iarg = 8;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "origin") == 0 || strcmp(arg[iarg], "vel") == 0) {
      if (iarg + 4 > narg)
        utils::missing_cmd_args(FLERR, std::string("fix tribo/source ") + arg[iarg], error);
      double *dst = (arg[iarg][0] == 'o') ? origin : vel;
      for (int k = 0; k < 3; k++) dst[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      iarg += 4;
    } else
      error->all(FLERR, "Unknown fix tribo/source keyword '{}'", arg[iarg]);
  }
  tstart = elapsed();

  scalar_flag = 1;
  extscalar = 1;
  vector_flag = 1;
  size_vector = 2;
  extvector = 1;
  global_freq = 1;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  restart_global = 1;
  FixTriboSource::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixTriboSource::~FixTriboSource()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(qatom);
}

int FixTriboSource::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA;
}

/* ----------------------------------------------------------------------
   simulated time since the start of the simulation (LAMMPS keeps it across time-step changes)
------------------------------------------------------------------------- */

double FixTriboSource::elapsed() const
{
  return update->atime + (double) (update->ntimestep - update->atimestep) * update->dt;
}

void FixTriboSource::init()
{
  TriboSPH::require_timestep(lmp, "Fix tribo/source");
  ilevel_respa = TriboSPH::outer_respa_level(lmp);
  fix_sph = FixTriboSPH::find(lmp);
  if (!fix_sph)
    error->all(FLERR, "Fix tribo/source needs fix tribo/sph, whose internal energy (and fix "
                      "tribo/heat's temperature) receive the heat");
  if (group->count(igroup) == 0)
    error->all(FLERR, "Fix tribo/source: group {} has no atoms", group->names[igroup]);
}

void FixTriboSource::setup(int vflag)
{
  TriboSPH::setup_post_force(lmp, this, vflag, ilevel_respa);
  // a source off the box (along a non-periodic dimension) or off the group heats nothing
  if (power_now == 0.0 && flux != 0.0 && comm->me == 0) {
    const double t = elapsed() - tstart;
    error->warning(FLERR, "Fix tribo/source {}: the source, centred at ({:.6g}, {:.6g}, {:.6g}), "
                          "heats no atom of group {} at the start of the run; check its origin "
                          "against the box and the group",
                   id, origin[0] + vel[0] * t, origin[1] + vel[1] * t, origin[2] + vel[2] * t,
                   group->names[igroup]);
  }
}

void FixTriboSource::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ----------------------------------------------------------------------
   the centre at the time of the force computation (the end of the step), the atoms inside
------------------------------------------------------------------------- */

void FixTriboSource::post_force(int /*vflag*/)
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double t = elapsed() - tstart;
  double centre[3] = {origin[0] + vel[0] * t, origin[1] + vel[1] * t, origin[2] + vel[2] * t};
  // into the periodic box, so that the distances below are one image away however far the
  // source has travelled (in O(1): a loop over box lengths never ends for a far centre)
  TriboSPH::wrap_into_box(domain, centre);
  const double p = flux * area;
  // the extent of an atom across the band: in 2d A is a length
  const double side = (domain->dimension == 2) ? area : sqrt(area);
  double *q = fix_sph->heat_power();
  double mine = 0.0;
  for (int i = 0; i < nlocal; i++) {
    qatom[i] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    double d[3] = {x[i][0] - centre[0], x[i][1] - centre[1], x[i][2] - centre[2]};
    TriboSPH::minimum_image(domain, d);
    double share;
    if (shape == BAND) {
      const double lo = std::max(d[axis] - 0.5 * side, -size);
      const double hi = std::min(d[axis] + 0.5 * side, size);
      share = std::max(0.0, hi - lo) / side;
    } else {
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - d[axis] * d[axis];
      share = (rsq <= size * size) ? 1.0 : 0.0;
    }
    if (share == 0.0) continue;
    qatom[i] = share * p;
    q[i] += share * p;
    mine += share * p;
  }
  MPI_Allreduce(&mine, &power_now, 1, MPI_DOUBLE, MPI_SUM, world);
  energy.add(power_now, update->dt, update->setupflag);
}

/* ----------------------------------------------------------------------
   the power of the last step; 1: the same, 2: the energy put in so far
------------------------------------------------------------------------- */

double FixTriboSource::compute_scalar()
{
  return power_now;
}

double FixTriboSource::compute_vector(int n)
{
  return n == 0 ? power_now : energy.total;
}

void FixTriboSource::grow_arrays(int nmax_new)
{
  memory->grow(qatom, nmax_new, "tribo/source:qatom");
  vector_atom = qatom;
  for (int i = nmax; i < nmax_new; i++) qatom[i] = 0.0;
  nmax = nmax_new;
}

double FixTriboSource::memory_usage()
{
  return (double) nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   restart: the start time of the source and the energy so far, so that it goes on from
   where it was
------------------------------------------------------------------------- */

void FixTriboSource::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  double list[4];
  list[0] = tstart;
  energy.pack(list + 1);
  const int size_bytes = sizeof(list);
  fwrite(&size_bytes, sizeof(int), 1, fp);
  fwrite(list, sizeof(double), 4, fp);
}

void FixTriboSource::restart(char *buf)
{
  const auto *list = (double *) buf;
  tstart = list[0];
  energy.unpack(list + 1);
}
