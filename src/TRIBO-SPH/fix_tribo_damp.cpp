/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Langevin-like dissipation, eq. (4) of Le Van Sang et al.:
     F_i = -m_i gamma (v_i - V_dis)
   with V_dis the velocity the group relaxes to (the slider's V, or 0 for the substrate).
   With heat yes the power it dissipates, m gamma |v - V_dis|^2, becomes heat of the atom.
   With noise (Langevin's random force at the atom's own temperature T_i, fluctuation-
   dissipation): F_i += sqrt(2 m_i gamma k_B T_i / dt) w, w three unit normals per atom and
   step; the energy it puts into the motion is taken out of the heat.
------------------------------------------------------------------------- */

#include "fix_tribo_damp.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_tribo_sph.h"
#include "force.h"
#include "tribo_sph_contact.h"
#include "tribo_sph_random.h"
#include "tribo_sph_util.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixTriboDamp::FixTriboDamp(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gamma(0.0), vdis{0.0, 0.0, 0.0}, ilevel_respa(-1), heat_flag(0),
    noise_seed(0), fix_sph(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix tribo/damp", error);
  gamma = utils::numeric(FLERR, arg[3], false, lmp);
  if (gamma < 0.0) error->all(FLERR, "Fix tribo/damp gamma must be >= 0 (1/time), got {}", gamma);
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "vel") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix tribo/damp vel", error);
      for (int k = 0; k < 3; k++) vdis[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      iarg += 4;
    } else if (strcmp(arg[iarg], "heat") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/damp heat", error);
      heat_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "noise") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/damp noise", error);
      noise_seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (noise_seed <= 0)
        error->all(FLERR, "Fix tribo/damp noise seed must be a positive integer, got {}",
                   noise_seed);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix tribo/damp keyword '{}'", arg[iarg]);
  }
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 3;
  extvector = 1;
  global_freq = 1;
  extscalar = 1;
  restart_global = 1;
}

/* ---------------------------------------------------------------------- */

int FixTriboDamp::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA;
}

/* ---------------------------------------------------------------------- */

void FixTriboDamp::init()
{
  TriboSPH::require_timestep(lmp, "Fix tribo/damp");
  ilevel_respa = TriboSPH::outer_respa_level(lmp);
  if (noise_seed && !atom->temperature_flag)
    error->all(FLERR, "Fix tribo/damp noise draws its random force at each atom's temperature: "
                      "define fix tribo/heat (or a per-atom temperature) first");
  if (noise_seed && !atom->tag_enable)
    error->all(FLERR, "Fix tribo/damp noise needs atom IDs (its random numbers are keyed by them)");
  fix_sph = nullptr;
  if (!heat_flag) return;
  fix_sph = FixTriboSPH::find(lmp);
  if (!fix_sph)
    error->all(FLERR, "Fix tribo/damp heat yes needs fix tribo/sph, whose internal energy (and "
                      "fix tribo/heat's temperature) receive the heat");
}

/* ---------------------------------------------------------------------- */

void FixTriboDamp::setup(int vflag)
{
  TriboSPH::setup_post_force(lmp, this, vflag, ilevel_respa);
}

/* ----------------------------------------------------------------------
   r-RESPA: the damping acts at the outermost level, once per step
------------------------------------------------------------------------- */

void FixTriboDamp::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixTriboDamp::post_force(int /*vflag*/)
{
  if (noise_seed)
    apply<1>();
  else
    apply<0>();
}

template <int NOISE> void FixTriboDamp::apply()
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *temp = atom->temperature;
  const double dt = update->dt;
  const double kB = force->boltz;
  const auto step = (uint64_t) update->ntimestep;
  double *qext = heat_flag ? fix_sph->heat_power() : nullptr;
  double mine[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = TriboSPH::atom_mass(atom, i);
    const double mg = gamma * m;
    double q = 0.0;
    double dv[3];
    for (int k = 0; k < 3; k++) {
      dv[k] = v[i][k] - vdis[k];
      const double fk = -mg * dv[k];
      f[i][k] += fk;
      mine[0] -= fk * v[i][k];
      q -= fk * dv[k];
    }
    if (NOISE) {
      double w[3];
      TriboSPH::random_normal3(
          TriboSPH::random_key(noise_seed, TriboSPH::STREAM_DAMP, tag[i], tag[i], step), w);
      const double amp = sqrt(2.0 * mg * kB * std::max(temp[i], 0.0) / dt);
      const double fr[3] = {amp * w[0], amp * w[1], amp * w[2]};
      for (int k = 0; k < 3; k++) f[i][k] += fr[k];
      mine[0] -= TriboSPH::noise_power(fr, v[i], dt, 1.0 / m);
      q -= TriboSPH::noise_power(fr, dv, dt, 1.0 / m);
    }
    if (heat_flag) {
      qext[i] += q;
      mine[1] += q;
    }
  }
  // energy removed from the system and heat booked so far
  double all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  removed.add(all[0], update->dt, update->setupflag);
  booked.add(all[1], update->dt, update->setupflag);
}

/* ----------------------------------------------------------------------
   energy removed so far (work of the damping force, negated)
------------------------------------------------------------------------- */

double FixTriboDamp::compute_scalar()
{
  return removed.total;
}

/* ----------------------------------------------------------------------
   1: energy removed, 2: heat booked, 3: work of the damping force's moving reference
   (booked - removed: what the medium moving at V_dis puts in)
------------------------------------------------------------------------- */

double FixTriboDamp::compute_vector(int n)
{
  if (n == 0) return removed.total;
  if (n == 1) return booked.total;
  return heat_flag ? booked.total - removed.total : 0.0;
}

/* ---------------------------------------------------------------------- */

void FixTriboDamp::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[6];
    removed.pack(list);
    booked.pack(list + 3);
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 6, fp);
  }
}

void FixTriboDamp::restart(char *buf)
{
  const auto *list = (double *) buf;
  removed.unpack(list);
  booked.unpack(list + 3);
}
