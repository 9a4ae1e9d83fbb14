/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Time integration of the SPH solid: x, v, density rho, specific internal energy e and
   deviatoric stress S, to second order.  Positions follow velocity Verlet; v, rho, e and S
   are predicted with the rates of the last step and corrected with the trapezoidal rule,
   so rates that depend on v (viscosity, velocity gradient) are evaluated at a state that is
   itself second-order accurate.
------------------------------------------------------------------------- */

#include "fix_tribo_sph.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_tribo_heat.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "pair_tribo_sph.h"
#include "tribo_sph_util.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// the state goes into data files; the rates of the last step only into restart files
// (a data file starts a new run, whose setup computes them; and read_data's lines are short)
static constexpr char STATE_PROPS[] = "d_tribo_rho d_tribo_e d2_tribo_s 6 ghost no";
static constexpr char RATE_PROPS[] = "d_tribo_drho_prev d_tribo_de_prev d2_tribo_ds_prev 6 "
                                     "d2_tribo_f_prev 3 ghost no writedata no";

/* ---------------------------------------------------------------------- */

FixTriboSPH::FixTriboSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), courant(0.15), adapt(0), have_prev(0), pending_store(0), irho(-1), ie(-1), is(-1), idrho0(-1),
    ide0(-1), ids0(-1), if0(-1), pair(nullptr)
{
  if (!modify->get_fix_by_style("^tribo/sph$").empty())
    error->all(FLERR, "Fix tribo/sph may be defined only once (fix {} exists); one fix "
                      "integrates all SPH atoms", modify->get_fix_by_style("^tribo/sph$")[0]->id);

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "courant") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/sph courant", error);
      courant = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (courant <= 0.0 || courant > 1.0)
        error->all(FLERR, "Fix tribo/sph courant must be in (0,1], got {}", courant);
      iarg += 2;
    } else if (strcmp(arg[iarg], "adapt") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/sph adapt", error);
      adapt = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Unknown fix tribo/sph keyword '{}'", arg[iarg]);
  }

  time_integrate = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = -1;    // internal energy extensive, CFL time step intensive
  extlist = new int[2]{1, 0};
  propid = std::string(id) + "_STATE";
  rateid = std::string(id) + "_RATES";
}

/* ---------------------------------------------------------------------- */

FixTriboSPH::~FixTriboSPH()
{
  // only the property fixes this fix created; one the user declared (for read_data) stays
  for (const auto &fixid : created)
    if (modify->nfix && modify->get_fix_by_id(fixid)) modify->delete_fix(fixid);
}

/* ----------------------------------------------------------------------
   the state lives in a fix property/atom, so set, read_data, write_data, dump custom,
   compute property/atom, migration and restart files all work on it
------------------------------------------------------------------------- */

void FixTriboSPH::post_constructor()
{
  for (const auto &p : {std::make_pair(propid, STATE_PROPS), std::make_pair(rateid, RATE_PROPS)})
    if (!modify->get_fix_by_id(p.first)) {
      TriboSPHUtil::add_property_fix(lmp, p.first, p.second);
      created.push_back(p.first);
    }
  find_state();
}

/* ---------------------------------------------------------------------- */

int FixTriboSPH::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | (adapt ? END_OF_STEP : 0);
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::find_state()
{
  irho = TriboSPHUtil::custom_index(lmp, "tribo_rho", 0);
  ie = TriboSPHUtil::custom_index(lmp, "tribo_e", 0);
  is = TriboSPHUtil::custom_index(lmp, "tribo_s", 6);
  idrho0 = TriboSPHUtil::custom_index(lmp, "tribo_drho_prev", 0);
  ide0 = TriboSPHUtil::custom_index(lmp, "tribo_de_prev", 0);
  ids0 = TriboSPHUtil::custom_index(lmp, "tribo_ds_prev", 6);
  if0 = TriboSPHUtil::custom_index(lmp, "tribo_f_prev", 3);
}

double *FixTriboSPH::density() const
{
  return atom->dvector[irho];
}

double **FixTriboSPH::deviatoric_stress() const
{
  return atom->darray[is];
}

double *FixTriboSPH::internal_energy() const
{
  return atom->dvector[ie];
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::init()
{
  find_state();
  pair = dynamic_cast<PairTriboSPH *>(force->pair_match("^tribo/sph", 0, 0));
  if (!pair) error->all(FLERR, "Fix tribo/sph needs pair style tribo/sph (alone or in a hybrid)");
  dtv = update->dt;

  // atoms that were never given a density start at the reference density of their type
  double *rho = density();
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++)
    if (rho[i] == 0.0 && pair->has_material(type[i])) rho[i] = pair->reference_density(type[i]);
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::setup(int /*vflag*/)
{
  double dtcfl = cfl_estimate();
  // with adapt yes the run starts at the CFL estimate, whatever timestep said
  if (adapt && dtcfl < 1.0e300) {
    set_timestep(dtcfl);
    dtcfl = cfl_estimate();
  }
  if (comm->me == 0 && dtcfl >= 1.0e300) {
    utils::logmesg(lmp, "Fix tribo/sph: no atoms to integrate in group {}; no CFL estimate\n",
                   group->names[igroup]);
  } else if (comm->me == 0) {
    utils::logmesg(lmp, "Fix tribo/sph: CFL estimate of the stable time step {:.6g} (courant {}), "
                        "time step {:.6g}\n", dtcfl, courant, update->dt);
    if (update->dt > dtcfl)
      error->warning(FLERR, "Fix tribo/sph: time step {:.6g} exceeds the CFL estimate {:.6g}",
                     update->dt, dtcfl);
  }
  // a continued run (or one read from a restart file) keeps the rates of its last step,
  // so that it continues exactly as one uninterrupted run; a new one stores them at its first
  // step again, after every fix has added its setup force (stored now for run 0 and output)
  if (!have_prev) {
    store_rates();
    pending_store = 1;
  }
  have_prev = 1;
  check_state();
}

/* ----------------------------------------------------------------------
   predictor: x by Verlet, v, rho, e and S by an Euler step with the last rates
------------------------------------------------------------------------- */

void FixTriboSPH::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double *rho = density();
  double *e = internal_energy();
  double **s = deviatoric_stress();
  const double *drho0 = atom->dvector[idrho0];
  const double *de0 = atom->dvector[ide0];
  double **ds0 = atom->darray[ids0];
  double **f0 = atom->darray[if0];
  const bool stress = pair->stress_on();
  const double halfdt2 = 0.5 * dtv * dtv;
  if (pending_store) {
    store_rates();
    pending_store = 0;
  }

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double minv = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) {
      const double a = f0[i][k] * minv;
      x[i][k] += dtv * v[i][k] + halfdt2 * a;
      v[i][k] += dtv * a;
    }
    rho[i] += dtv * drho0[i];
    e[i] += dtv * de0[i];
    if (stress)
      for (int k = 0; k < 6; k++) s[i][k] += dtv * ds0[i][k];
  }
}

/* ----------------------------------------------------------------------
   corrector: trapezoidal rule with the rates at the predicted state
------------------------------------------------------------------------- */

void FixTriboSPH::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double *rho = density();
  double *e = internal_energy();
  double **s = deviatoric_stress();
  const double *drho0 = atom->dvector[idrho0];
  const double *de0 = atom->dvector[ide0];
  double **ds0 = atom->darray[ids0];
  double **f0 = atom->darray[if0];
  const double *drho = pair->drho_rate();
  const double *dedt = pair->energy_rate();
  double **dsdt = pair->stress_rate();
  const bool stress = pair->stress_on();
  const double dth = 0.5 * dtv;

  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double minv = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) v[i][k] += dth * (f[i][k] - f0[i][k]) * minv;
    rho[i] += dth * (drho[i] - drho0[i]);
    e[i] += dth * (dedt[i] - de0[i]);
    if (stress)
      for (int k = 0; k < 6; k++) s[i][k] += dth * (dsdt[i][k] - ds0[i][k]);
  }
  store_rates();
  check_state();
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::store_rates()
{
  double **f = atom->f;
  double *drho0 = atom->dvector[idrho0];
  double *de0 = atom->dvector[ide0];
  double **ds0 = atom->darray[ids0];
  double **f0 = atom->darray[if0];
  const double *drho = pair->drho_rate();
  const double *dedt = pair->energy_rate();
  double **dsdt = pair->stress_rate();
  const bool stress = pair->stress_on();

  for (int i = 0; i < atom->nlocal; i++) {
    for (int k = 0; k < 3; k++) f0[i][k] = f[i][k];
    drho0[i] = drho[i];
    de0[i] = dedt[i];
    for (int k = 0; k < 6; k++) ds0[i][k] = stress ? dsdt[i][k] : 0.0;
  }
}

/* ----------------------------------------------------------------------
   stop with a clear message on the first non-finite or unphysical value
------------------------------------------------------------------------- */

void FixTriboSPH::check_state()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *rho = density();
  const double *e = internal_energy();
  double **s = deviatoric_stress();

  std::string what;
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal && !bad; i++) {
    if (!(mask[i] & groupbit)) continue;
    const char *name = nullptr;
    double value = 0.0;
    for (int k = 0; k < 3 && !name; k++) {
      if (!std::isfinite(x[i][k])) name = "position", value = x[i][k];
      else if (!std::isfinite(v[i][k])) name = "velocity", value = v[i][k];
    }
    for (int k = 0; k < 6 && !name; k++)
      if (!std::isfinite(s[i][k])) name = "deviatoric stress", value = s[i][k];
    if (!name && !std::isfinite(e[i])) name = "internal energy", value = e[i];
    if (!name && !(rho[i] > 0.0 && std::isfinite(rho[i]))) name = "density", value = rho[i];
    if (name) {
      bad = atom->tag[i];
      what = fmt::format("Fix tribo/sph: {} of atom {} is {} at step {}; the CFL estimate of the "
                         "stable time step is {:.6g} (time step {:.6g})", name, bad, value,
                         update->ntimestep, cfl_estimate_local(), update->dt);
    } else if (pair->smoothing_length_of(i) > pair->hlimit(type[i]) * (1.0 + 1.0e-12)) {
      bad = atom->tag[i];
      what = fmt::format("Fix tribo/sph: density of atom {} fell to {} at step {}, so its "
                         "smoothing length exceeds the neighbour cutoff; raise pair_style "
                         "tribo/sph hmax", bad, rho[i], update->ntimestep);
    }
  }
  TriboSPHUtil::check_atoms(lmp, FLERR, bad != 0, bad, what);
}

/* ----------------------------------------------------------------------
   courant * min h / (c + |v|) over the local atoms of the group, and fix tribo/heat's
   conduction limit where conduction is on
------------------------------------------------------------------------- */

double FixTriboSPH::cfl_estimate_local()
{
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *rho = density();
  double dtmin = 1.0e300;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !pair->has_material(type[i])) continue;
    const double vmag = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double c = pair->sound_speed_of(type[i], rho[i]);
    dtmin = MIN(dtmin, courant * pair->smoothing_length_of(i) / (c + vmag));
  }
  // looked up at each call: fix tribo/heat may be deleted or defined between runs
  auto heatfixes = modify->get_fix_by_style("^tribo/heat$");
  if (!heatfixes.empty())
    dtmin = MIN(dtmin, dynamic_cast<FixTriboHeat *>(heatfixes[0])->dt_estimate_local());
  return dtmin;
}

double FixTriboSPH::cfl_estimate()
{
  const double mine = cfl_estimate_local();
  double all;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

/* ----------------------------------------------------------------------
   adapt yes: the next step uses the CFL estimate of the current state
------------------------------------------------------------------------- */

void FixTriboSPH::end_of_step()
{
  if (!adapt) return;
  const double dtcfl = cfl_estimate();
  if (dtcfl < 1.0e300) set_timestep(dtcfl);
}

/* ----------------------------------------------------------------------
   change the time step for LAMMPS and every style that depends on it, as fix dt/reset does
------------------------------------------------------------------------- */

void FixTriboSPH::set_timestep(double dtnew)
{
  if (dtnew == update->dt) return;
  update->update_time();
  update->dt = dtnew;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::reset_dt()
{
  dtv = update->dt;
}

/* ----------------------------------------------------------------------
   0: internal energy sum m e (extensive), 1: CFL estimate of the stable time step
------------------------------------------------------------------------- */

double FixTriboSPH::compute_vector(int n)
{
  if (n == 1) return cfl_estimate();
  const double *e = internal_energy();
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  double mine = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) mine += (rmass ? rmass[i] : mass[type[i]]) * e[i];
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixTriboSPH::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const int size = sizeof(double);
    const double flag = have_prev;
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&flag, sizeof(double), 1, fp);
  }
}

void FixTriboSPH::restart(char *buf)
{
  have_prev = (int) ((double *) buf)[0];
}
