/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Temperature of the SPH solid, eq. (10) of Le Van Sang et al.:
     dT_i/dt = (du_i/dt + du_fri,i/dt) / C_p(T_i)
   with du/dt from pair tribo/sph (work of the stress and viscosity plus conduction with
   kappa(T)) and C_p(T), kappa(T) from a thermal table.  Same predictor-corrector as
   fix tribo/sph.  Groups may be held at a fixed temperature.
------------------------------------------------------------------------- */

#include "fix_tribo_heat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_tribo_sph.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair_tribo_interface.h"
#include "pair_tribo_sph.h"
#include "tribo_sph_util.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixTriboHeat::FixTriboHeat(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), courant(0.1), dtv(0.0), have_prev(0), pending_store(0), idtemp0(-1),
    own_state(0), held_heat(0.0), held_rate_prev(0.0), pair(nullptr), iface(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix tribo/heat", error);
  if (!modify->get_fix_by_style("^tribo/heat$").empty())
    error->all(FLERR, "Fix tribo/heat may be defined only once (fix {} exists)",
               modify->get_fix_by_style("^tribo/heat$")[0]->id);

  const std::string file = arg[3];
  TriboThermalTable::Lookup mode = TriboThermalTable::LINEAR;
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "lookup") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/heat lookup", error);
      if (strcmp(arg[iarg + 1], "linear") == 0)
        mode = TriboThermalTable::LINEAR;
      else if (strcmp(arg[iarg + 1], "nearest") == 0)
        mode = TriboThermalTable::NEAREST;
      else
        error->all(FLERR, "Fix tribo/heat lookup must be 'linear' or 'nearest', got '{}'",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "courant") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix tribo/heat courant", error);
      courant = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (courant <= 0.0 || courant > 1.0)
        error->all(FLERR, "Fix tribo/heat courant must be in (0,1], got {}", courant);
      iarg += 2;
    } else if (strcmp(arg[iarg], "hold") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix tribo/heat hold", error);
      const int igroup_hold = group->find(arg[iarg + 1]);
      if (igroup_hold < 0)
        error->all(FLERR, "Fix tribo/heat hold: group {} does not exist", arg[iarg + 1]);
      const double temp = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (temp <= 0.0)
        error->all(FLERR, "Fix tribo/heat hold: temperature must be > 0, got {}", temp);
      holds.push_back({arg[iarg + 1], group->bitmask[igroup_hold], temp});
      iarg += 3;
    } else
      error->all(FLERR, "Unknown fix tribo/heat keyword '{}'", arg[iarg]);
  }

  table.read(lmp, file, mode);

  // integrates the temperature only, so time_integrate stays 0 (positions belong to tribo/sph)
  restart_global = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 1;
  propid = std::string(id) + "_STATE";
}

/* ---------------------------------------------------------------------- */

FixTriboHeat::~FixTriboHeat()
{
  if (own_state && modify->nfix && modify->get_fix_by_id(propid)) modify->delete_fix(propid);
}

/* ----------------------------------------------------------------------
   temperature is LAMMPS's own per-atom property (set, dump custom, compute property/atom)
------------------------------------------------------------------------- */

void FixTriboHeat::post_constructor()
{
  if (!modify->get_fix_by_id(propid)) {
    own_state = 1;
    const bool own_temperature = !atom->temperature_flag;
    TriboSPHUtil::add_property_fix(lmp, propid,
                                   own_temperature ? "temperature d_tribo_dtemp_prev ghost yes"
                                                   : "d_tribo_dtemp_prev ghost yes");
  }
  idtemp0 = TriboSPHUtil::custom_index(lmp, "tribo_dtemp_prev", 0);
}

/* ---------------------------------------------------------------------- */

int FixTriboHeat::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::init()
{
  idtemp0 = TriboSPHUtil::custom_index(lmp, "tribo_dtemp_prev", 0);
  pair = dynamic_cast<PairTriboSPH *>(force->pair_match("^tribo/sph", 0, 0));
  if (!pair) error->all(FLERR, "Fix tribo/heat needs pair style tribo/sph (alone or in a hybrid)");
  // friction heat and contact conduction, if the scene has interface springs
  iface = dynamic_cast<PairTriboInterface *>(force->pair_match("^tribo/interface$", 0, 0));
  if (modify->get_fix_by_style("^tribo/sph$").empty())
    error->all(FLERR, "Fix tribo/heat needs fix tribo/sph");
  for (auto &h : holds) {
    const int ig = group->find(h.group);
    if (ig < 0) error->all(FLERR, "Fix tribo/heat hold: group {} no longer exists", h.group);
    h.bit = group->bitmask[ig];
  }
  dtv = update->dt;
}

/* ----------------------------------------------------------------------
   held temperature of local atom i, or 0 if it is free
------------------------------------------------------------------------- */

double FixTriboHeat::held_temperature(int i) const
{
  const int m = atom->mask[i];
  for (const auto &h : holds)
    if (m & h.bit) return h.temp;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::setup(int /*vflag*/)
{
  double *temp = atom->temperature;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double th = held_temperature(i);
    if (th > 0.0) temp[i] = th;
  }
  check_state();
  const double dtheat = dt_estimate();
  if (comm->me == 0 && dtheat < 1.0e300) {
    utils::logmesg(lmp, "Fix tribo/heat: conduction limit of the time step {:.6g} (courant {}), "
                        "time step {:.6g}\n", dtheat, courant, update->dt);
    if (update->dt > dtheat)
      error->warning(FLERR, "Fix tribo/heat: time step {:.6g} exceeds the conduction limit {:.6g}",
                     update->dt, dtheat);
  }
  // as in fix tribo/sph: a new run stores its setup rates now and again at its first step
  if (!have_prev) {
    store_rates();
    held_rate_prev = held_power();
    pending_store = 1;
  }
  have_prev = 1;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::initial_integrate(int /*vflag*/)
{
  double *temp = atom->temperature;
  if (pending_store) {
    store_rates();
    held_rate_prev = held_power();
    pending_store = 0;
  }
  const double *dtemp0 = atom->dvector[idtemp0];
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double th = held_temperature(i);
    temp[i] = (th > 0.0) ? th : temp[i] + dtv * dtemp0[i];
  }
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::final_integrate()
{
  double *temp = atom->temperature;
  const double *dtemp0 = atom->dvector[idtemp0];
  const int *mask = atom->mask;
  const double dth = 0.5 * dtv;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || held_temperature(i) > 0.0) continue;
    const double rate = heating(i) / table.heat_capacity(temp[i]);
    temp[i] += dth * (rate - dtemp0[i]);
  }
  // LAMMPS's heatflow property, where one exists: the heating power of each atom
  if (atom->heatflow_flag) {
    double *heatflow = atom->heatflow;
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit)
        heatflow[i] = heating(i) * (atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
  }
  const double power = held_power();
  held_heat += dth * (power + held_rate_prev);
  held_rate_prev = power;
  store_rates();
  check_state();
}

/* ----------------------------------------------------------------------
   dT/dt at the current state, kept for the next predictor
------------------------------------------------------------------------- */

void FixTriboHeat::store_rates()
{
  const double *temp = atom->temperature;
  double *dtemp0 = atom->dvector[idtemp0];
  for (int i = 0; i < atom->nlocal; i++) {
    const bool free = (atom->mask[i] & groupbit) && held_temperature(i) == 0.0;
    dtemp0[i] = free ? heating(i) / table.heat_capacity(temp[i]) : 0.0;
  }
}

/* ----------------------------------------------------------------------
   specific heating power of local atom i: du/dt of the SPH solid plus the friction heat and
   contact conduction of the interface springs
------------------------------------------------------------------------- */

double FixTriboHeat::heating(int i) const
{
  double q = pair->energy_rate()[i];
  if (iface) q += iface->heat_power()[i] / (atom->rmass ? atom->rmass[i] : atom->mass[atom->type[i]]);
  return q;
}

/* ----------------------------------------------------------------------
   power that keeps the held atoms at their temperature (positive: heat put in)
------------------------------------------------------------------------- */

double FixTriboHeat::held_power()
{
  if (holds.empty()) return 0.0;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  double mine = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && held_temperature(i) > 0.0)
      mine -= (rmass ? rmass[i] : mass[type[i]]) * heating(i);
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::check_state()
{
  const double *temp = atom->temperature;
  std::string what;
  tagint bad = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    if (!table.contains(temp[i])) {
      bad = atom->tag[i];
      what = fmt::format("Fix tribo/heat: temperature {} of atom {} at step {} is outside the "
                         "thermal table ({} to {}); set it with 'set ... temperature' or use a "
                         "table that covers it", temp[i], bad, update->ntimestep, table.tmin(),
                         table.tmax());
      break;
    }
  }
  TriboSPHUtil::check_atoms(lmp, FLERR, bad != 0, bad, what);
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::reset_dt()
{
  dtv = update->dt;
}

/* ----------------------------------------------------------------------
   explicit conduction: dt < about 0.13 h^2 rho C_p / kappa on the reference lattice
   (measured, bench/performance-notes.md); courant (0.1) times h^2 rho C_p / kappa
------------------------------------------------------------------------- */

double FixTriboHeat::dt_estimate_local() const
{
  // the pair style and fix tribo/sph looked up at each call: this may run between runs (fix
  // tribo/sph's CFL estimate as a fix output), after either was replaced
  double dtmin = 1.0e300;
  auto *sph_pair = dynamic_cast<PairTriboSPH *>(force->pair_match("^tribo/sph", 0, 0));
  auto sphfixes = modify->get_fix_by_style("^tribo/sph$");
  if (!sph_pair || sphfixes.empty() || !sph_pair->conduction_on()) return dtmin;
  const double *temp = atom->temperature;
  const double *rho = dynamic_cast<FixTriboSPH *>(sphfixes[0])->density();
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !sph_pair->has_material(type[i])) continue;
    const double kappa = table.conductivity(temp[i]);
    if (kappa <= 0.0) continue;
    const double h = sph_pair->smoothing_length_of(i);
    dtmin = MIN(dtmin, courant * h * h * rho[i] * table.heat_capacity(temp[i]) / kappa);
  }
  return dtmin;
}

double FixTriboHeat::dt_estimate() const
{
  const double mine = dt_estimate_local();
  double all;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

/* ----------------------------------------------------------------------
   0: thermal energy sum m H(T) of the group (H = integral of C_p from the table's lowest T)
   1: heat put in by held groups so far
   2: friction heat so far (pair tribo/interface; 0 without it)
------------------------------------------------------------------------- */

double FixTriboHeat::compute_vector(int n)
{
  if (n == 1) return held_heat;
  if (n == 2) return iface ? iface->friction_heat() : 0.0;
  const double *temp = atom->temperature;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  double mine = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      mine += (rmass ? rmass[i] : mass[type[i]]) * table.enthalpy(temp[i]);
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void *FixTriboHeat::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "held_heat") == 0) return (void *) &held_heat;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[3] = {(double) have_prev, held_heat, held_rate_prev};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixTriboHeat::restart(char *buf)
{
  const auto *list = (double *) buf;
  have_prev = (int) list[0];
  held_heat = list[1];
  held_rate_prev = list[2];
}
