/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Prandtl-Tomlinson drive, eq. (5) of Le Van Sang et al.: every atom of the group is tied by a
   spring K to its own anchor, which starts at the atom's position when the fix is defined and
   moves with the constant velocity V d:  F_i = K (x0_i + V t d - x_i).
------------------------------------------------------------------------- */

#include "fix_tribo_pt.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "memory.h"
#include "tribo_sph_util.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// the restart layout: a negative marker, then the state, then the mode (com, v, dir)
static constexpr double RESTART_LAYOUT = -2.0;
static constexpr int RESTART_SIZE = 14;

/* ---------------------------------------------------------------------- */

FixTriboPT::FixTriboPT(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), kspring(-1.0), speed(0.0), dir{1.0, 0.0, 0.0}, tbase(0.0),
    stepbase(update->ntimestep), dtbase(update->dt),
    espring_local(0.0), fsum_local{0.0, 0.0, 0.0}, work(0.0), power_prev(0.0), on{1, 1, 1},
    com(0), masstotal(0.0), xcm0{0.0, 0.0, 0.0}, ianchor(-1), nmax(0), ilevel_respa(-1),
    fspr(nullptr)
{
  double kv = -1.0;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "k") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt k", error);
      kspring = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kspring <= 0.0) error->all(FLERR, "Fix tribo/pt k must be > 0, got {}", kspring);
      iarg += 2;
    } else if (strcmp(arg[iarg], "kv") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt kv", error);
      kv = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (kv <= 0.0) error->all(FLERR, "Fix tribo/pt kv must be > 0, got {}", kv);
      iarg += 2;
    } else if (strcmp(arg[iarg], "v") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt v", error);
      speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (speed < 0.0)
        error->all(FLERR, "Fix tribo/pt v must be >= 0 (use dir for the direction), got {}", speed);
      iarg += 2;
    } else if (strcmp(arg[iarg], "dir") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt dir", error);
      for (int k = 0; k < 3; k++) dir[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      // scaled by the largest component first: the squared norm of 1e-300 0 0 underflows to 0
      const double dmax = fmax(fabs(dir[0]), fmax(fabs(dir[1]), fabs(dir[2])));
      if (dmax == 0.0) error->all(FLERR, "Fix tribo/pt dir must not be the zero vector");
      for (double &d : dir) d /= dmax;
      const double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      for (double &d : dir) d /= len;
      iarg += 4;
    } else if (strcmp(arg[iarg], "components") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt components", error);
      const std::string comp = arg[iarg + 1];
      if (comp.empty() || comp.find_first_not_of("xyz") != std::string::npos)
        error->all(FLERR, "Fix tribo/pt components must be a combination of x, y and z (e.g. "
                          "xy for a drive that leaves z free), got '{}'", comp);
      for (int k = 0; k < 3; k++) on[k] = comp.find("xyz"[k]) != std::string::npos;
      iarg += 2;
    } else if (strcmp(arg[iarg], "com") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/pt com", error);
      com = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix tribo/pt keyword '{}'", arg[iarg]);
  }
  if ((kspring > 0.0) == (kv > 0.0))
    error->all(FLERR, "Fix tribo/pt needs exactly one of k (spring constant) and kv (K V held "
                      "constant)");
  if (kv > 0.0) {
    if (speed <= 0.0) error->all(FLERR, "Fix tribo/pt kv needs a sliding speed v > 0");
    kspring = kv / speed;
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  restart_global = 1;
  time_depend = 1;    // the anchors' clock counts steps: reset_timestep would move them
  propid = std::string(id) + "_ANCHOR";
  anchorname = std::string("tribo_anchor_") + id;
}

/* ---------------------------------------------------------------------- */

FixTriboPT::~FixTriboPT()
{
  memory->destroy(fspr);
  // anchors that stay defined (see PropertyFixes::release) are marked unset, so that a drive
  // defined again with this ID starts from the atoms' positions then, as a new one does
  TriboSPH::release_anchors(lmp, this, props, anchorname);
}

/* ----------------------------------------------------------------------
   anchors live in a fix property/atom: they migrate with the atoms and are in restart files
------------------------------------------------------------------------- */

void FixTriboPT::post_constructor()
{
  require_atoms();
  // one spring on the centre of mass: its anchor is the group's centre of mass now (a
  // restart file restores it after this)
  if (com) {
    group->xcm(igroup, masstotal, xcm0);
    return;
  }
  // column 4 marks an anchor as set: anchors restored from a restart file stay as they were
  ianchor = TriboSPH::ensure_anchors(lmp, this, props, "Fix tribo/pt", propid, anchorname);
}

/* ---------------------------------------------------------------------- */

int FixTriboPT::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA;
}

/* ----------------------------------------------------------------------
   a drive on no atoms (an empty group, or one emptied by delete_atoms) pulls nothing: its
   centre-of-mass spring would report the energy of an anchor that no atom follows
------------------------------------------------------------------------- */

void FixTriboPT::require_atoms()
{
  if (group->count(igroup) == 0)
    error->all(FLERR, "Fix tribo/pt {}: group {} has no atoms; a drive needs atoms to pull", id,
               group->names[igroup]);
  masstotal = group->mass(igroup);
  if (com && !(masstotal > 0.0))
    error->all(FLERR, "Fix tribo/pt {} com yes: group {} has no mass", id, group->names[igroup]);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   time since the fix was defined: whole steps times the time step, so that the anchors do
   not depend on how a slide is split into runs (LAMMPS's own clock adds each run's time
   to a running sum, which rounds differently); rebased where the time step changes
------------------------------------------------------------------------- */

double FixTriboPT::elapsed() const
{
  return tbase + (double) (update->ntimestep - stepbase) * dtbase;
}

void FixTriboPT::rebase()
{
  if (update->dt == dtbase) return;
  tbase = elapsed();
  stepbase = update->ntimestep;
  dtbase = update->dt;
}

void FixTriboPT::reset_dt()
{
  rebase();
}

/* ---------------------------------------------------------------------- */

void FixTriboPT::init()
{
  TriboSPH::require_timestep(lmp, "Fix tribo/pt");
  require_atoms();
  // a timestep command before the first run calls no reset_dt()
  rebase();
  if (!com) ianchor = TriboSPH::custom_index(lmp, anchorname.c_str(), 4);
  ilevel_respa = TriboSPH::outer_respa_level(lmp);
}

/* ---------------------------------------------------------------------- */

void FixTriboPT::setup(int vflag)
{
  TriboSPH::setup_post_force(lmp, this, vflag, ilevel_respa);
}

/* ----------------------------------------------------------------------
   r-RESPA: the drive acts at the outermost level, once per step, like a force of the pair
------------------------------------------------------------------------- */

void FixTriboPT::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixTriboPT::post_force(int vflag)
{
  v_init(vflag);
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(fspr);
    memory->create(fspr, nmax, 3, "tribo/pt:fspr");
    array_atom = fspr;
  }
  double **x = atom->x;
  double **f = atom->f;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  const double t = elapsed();
  const double shift[3] = {speed * t * dir[0], speed * t * dir[1], speed * t * dir[2]};

  espring_local = 0.0;
  fsum_local[0] = fsum_local[1] = fsum_local[2] = 0.0;
  // com: the one spring's force, shared by the atoms in proportion to their mass
  double fcom[3] = {0.0, 0.0, 0.0};
  if (com) {
    double xcm[3];
    group->xcm(igroup, masstotal, xcm);
    double e = 0.0;
    for (int k = 0; k < 3; k++) {
      const double d = on[k] ? xcm0[k] + shift[k] - xcm[k] : 0.0;
      fcom[k] = kspring * d;
      e += 0.5 * kspring * d * d;
    }
    if (comm->me == 0) espring_local = e;
  }
  double **anchor = com ? nullptr : atom->darray[ianchor];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || (!com && anchor[i][3] == 0.0)) {
      fspr[i][0] = fspr[i][1] = fspr[i][2] = 0.0;
      continue;
    }
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    if (com) {
      const double share = TriboSPH::atom_mass(atom, i) / masstotal;
      for (int k = 0; k < 3; k++) fspr[i][k] = share * fcom[k];
    } else {
      double d[3];
      for (int k = 0; k < 3; k++) {
        d[k] = on[k] ? anchor[i][k] + shift[k] - xu[k] : 0.0;
        fspr[i][k] = kspring * d[k];
      }
      espring_local += 0.5 * kspring * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }
    for (int k = 0; k < 3; k++) {
      f[i][k] += fspr[i][k];
      fsum_local[k] += fspr[i][k];
    }
    if (evflag) {
      double v[6] = {fspr[i][0] * xu[0], fspr[i][1] * xu[1], fspr[i][2] * xu[2],
                     fspr[i][0] * xu[1], fspr[i][0] * xu[2], fspr[i][1] * xu[2]};
      v_tally(i, v);
    }
  }

  // work of the moving anchors, trapezoidal in time, once per step.  The power depends on the
  // positions only, so the setup's power is the last step's, or the right one after a command
  // between runs moved atoms (unlike the velocity-dependent totals: TriboSPH::RunningTotal)
  double fsum[3];
  MPI_Allreduce(fsum_local, fsum, 3, MPI_DOUBLE, MPI_SUM, world);
  const double power = speed * (fsum[0] * dir[0] + fsum[1] * dir[1] + fsum[2] * dir[2]);
  if (!update->setupflag) work += 0.5 * update->dt * (power + power_prev);
  power_prev = power;
}

/* ---------------------------------------------------------------------- */

double FixTriboPT::compute_scalar()
{
  double all;
  MPI_Allreduce(&espring_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   1-3: total spring force, 4: spring energy, 5: work done by the moving anchors
------------------------------------------------------------------------- */

double FixTriboPT::compute_vector(int n)
{
  if (n == 4) return work;
  if (n == 3) return compute_scalar();
  double all;
  MPI_Allreduce(&fsum_local[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixTriboPT::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    // the drive's mode and path go with its state, so that a fix defined with other keywords
    // does not read them as its own (RESTART_LAYOUT first: older files start with tbase >= 0)
    const double list[RESTART_SIZE] = {RESTART_LAYOUT, tbase, (double) stepbase, dtbase, work,
                                       power_prev, xcm0[0], xcm0[1], xcm0[2], (double) com,
                                       speed, dir[0], dir[1], dir[2]};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), RESTART_SIZE, fp);
  }
}

void FixTriboPT::restart(char *buf)
{
  const auto *list = (double *) buf;
  const bool old_layout = list[0] >= 0.0;
  if (old_layout) {
    // a file of the layout before 18 Dec 2026: the state without the mode
    if (comm->me == 0)
      error->warning(FLERR, "Fix tribo/pt {}: the restart file holds no drive mode (an older "
                            "layout); make sure com, v and dir are those it was written with", id);
  } else {
    const int com_file = (int) list[9];
    const double speed_file = list[10];
    const double dir_file[3] = {list[11], list[12], list[13]};
    if (com_file != com)
      error->all(FLERR, "Fix tribo/pt {}: the restart file holds a drive with com {} but this fix "
                        "has com {}; its anchors would be read as the other kind. Define the fix "
                        "with the keywords it was written with, or define a new drive under "
                        "another ID", id, com_file ? "yes" : "no", com ? "yes" : "no");
    auto differs = [](double a, double b) { return fabs(a - b) > 1.0e-12 * MAX(fabs(a), fabs(b)); };
    if (differs(speed_file, speed) || differs(dir_file[0], dir[0]) ||
        differs(dir_file[1], dir[1]) || differs(dir_file[2], dir[2]))
      error->all(FLERR, "Fix tribo/pt {}: the restart file holds a drive whose anchors move at v "
                        "{} along ({}, {}, {}), but this fix has v {} along ({}, {}, {}); the "
                        "anchors would jump. Define the fix with the v and dir it was written "
                        "with, or define a new drive under another ID", id, speed_file,
                 dir_file[0], dir_file[1], dir_file[2], speed, dir[0], dir[1], dir[2]);
  }
  const double *state = old_layout ? list : list + 1;
  tbase = state[0];
  stepbase = (bigint) state[1];
  dtbase = state[2];
  work = state[3];
  power_prev = state[4];
  for (int k = 0; k < 3; k++) xcm0[k] = state[5 + k];
}

/* ---------------------------------------------------------------------- */

double FixTriboPT::memory_usage()
{
  return (double) nmax * 3 * sizeof(double);
}
