/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Langevin-like dissipation, eq. (4) of Le Van Sang et al.:
     F_i = -m_i gamma (v_i - V_dis)
   with V_dis the velocity the group relaxes to (the slider's V, or 0 for the substrate).
   With heat yes the power it dissipates, m gamma |v - V_dis|^2, becomes heat of the atom.
   With noise, Langevin's equation at the atom's own temperature T_i (fluctuation-
   dissipation) replaces the force: after each step the velocity relative to V_dis takes the
   exact Ornstein-Uhlenbeck step u' = c u + sqrt((1 - c^2) k_B T_i / m_i) w, c = exp(-gamma dt),
   w three unit normals per atom and step.  The heat is the kinetic energy it took out,
   m/2 (|u|^2 - |u'|^2), exactly (negative where the noise put energy in); it reaches the atom
   with the next step's heating power.
------------------------------------------------------------------------- */

#include "fix_tribo_damp.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_tribo_sph.h"
#include "force.h"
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
    noise_seed(0), ipending(-1), dt_step(0.0), fix_sph(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix tribo/damp", error);
  propid = std::string(id) + "_HEAT";
  propname = std::string("tribo_damp_heat_") + id;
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

FixTriboDamp::~FixTriboDamp()
{
  props.release(lmp, this);
}

/* ----------------------------------------------------------------------
   with noise: the heat of each atom's last Ornstein-Uhlenbeck step, until it is booked; it
   moves with the atom and goes into restart files
------------------------------------------------------------------------- */

void FixTriboDamp::post_constructor()
{
  if (!noise_seed) return;
  props.ensure(lmp, "Fix tribo/damp", propid, {"d_" + propname + " ghost no writedata no"});
  ipending = TriboSPH::custom_index(lmp, propname.c_str(), 0);
}

/* ---------------------------------------------------------------------- */

int FixTriboDamp::setmask()
{
  int mask = POST_FORCE | POST_FORCE_RESPA;
  if (noise_seed) mask |= END_OF_STEP;
  return mask;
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
  if (noise_seed) ipending = TriboSPH::custom_index(lmp, propname.c_str(), 0);
  // the hub: where the heat goes, and (with noise) which atoms it moves
  fix_sph = FixTriboSPH::find(lmp);
  if (heat_flag && !fix_sph)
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
  // the step's time step, for the update after it (fix tribo/sph adapt yes may change
  // update->dt in its end_of_step first)
  dt_step = update->dt;
  if (noise_seed)
    book_pending();
  else
    apply_force();
}

/* ----------------------------------------------------------------------
   without noise: the damping force of eq. (4), its dissipated power booked as heat
------------------------------------------------------------------------- */

void FixTriboDamp::apply_force()
{
  double **v = atom->v;
  double **f = atom->f;
  const int *mask = atom->mask;
  double *qext = heat_flag ? fix_sph->heat_power() : nullptr;
  // m gamma v in force units (ftm2v: 1 in si, micro, nano, cgs, lj; not in metal or real)
  const double ftm2v = force->ftm2v;
  double mine[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double mg = gamma * TriboSPH::atom_mass(atom, i) / ftm2v;
    double q = 0.0;
    for (int k = 0; k < 3; k++) {
      const double dv = v[i][k] - vdis[k];
      const double fk = -mg * dv;
      f[i][k] += fk;
      mine[0] -= fk * v[i][k];
      q -= fk * dv;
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
   with noise: the heat of the last step's Ornstein-Uhlenbeck update, as this step's heating
   power (the setup of a run books nothing: its rates are those of a step already booked)
------------------------------------------------------------------------- */

void FixTriboDamp::book_pending()
{
  if (update->setupflag || !heat_flag) return;
  double *pending = atom->dvector[ipending];
  double *qext = fix_sph->heat_power();
  const double rdt = 1.0 / update->dt;
  for (int i = 0; i < atom->nlocal; i++) {
    qext[i] += pending[i] * rdt;
    pending[i] = 0.0;
  }
}

/* ----------------------------------------------------------------------
   with noise: u' = c u + sqrt((1 - c^2) kT / m) w for u = v - V_dis, after the step
------------------------------------------------------------------------- */

void FixTriboDamp::end_of_step()
{
  double **v = atom->v;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *temp = atom->temperature;
  double *pending = atom->dvector[ipending];
  const double c = exp(-gamma * dt_step);
  const double kB = force->boltz;
  // kinetic energy m v^2 in energy units (mvv2e: 1 in si, micro, nano, cgs, lj; not in metal
  // or real)
  const double mvv2e = force->mvv2e;
  const auto step = (uint64_t) update->ntimestep;
  double mine[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // the update acts on velocities: atoms fix tribo/sph does not move keep theirs
    if (fix_sph && !fix_sph->moves(i)) continue;
    const double m = TriboSPH::atom_mass(atom, i) * mvv2e;
    double w[3];
    TriboSPH::random_normal3(
        TriboSPH::random_key(noise_seed, TriboSPH::STREAM_DAMP, tag[i], tag[i], step), w);
    const double sigma = sqrt((1.0 - c * c) * kB * std::max(temp[i], 0.0) / m);
    double du2 = 0.0, dv2 = 0.0;
    for (int k = 0; k < 3; k++) {
      const double u = v[i][k] - vdis[k];
      const double unew = c * u + sigma * w[k];
      const double vnew = vdis[k] + unew;
      du2 += u * u - unew * unew;
      dv2 += v[i][k] * v[i][k] - vnew * vnew;
      v[i][k] = vnew;
    }
    const double heat = 0.5 * m * du2;
    if (heat_flag) pending[i] += heat;
    mine[0] += 0.5 * m * dv2;
    mine[1] += heat;
  }
  double all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  removed.total += all[0];
  if (heat_flag) booked.total += all[1];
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
