/* ----------------------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.

   Temperature of the SPH solid, eq. (10) of Le Van Sang et al.:
     dT_i/dt = (du_i/dt + du_fri,i/dt) / C_p(T_i)
   with du/dt from pair tribo/sph (work of the stress and viscosity plus conduction with
   kappa(T)), the heat from the interface, and C_p(T), kappa(T) from a thermal table.  Both
   rates are fix tribo/sph's, which also integrates u from them: u is the energy, T the
   thermal state derived from the same power.  The predictor-corrector of fix tribo/sph's
   energy (Euler, trapezoidal).  Groups may be held at a fixed temperature.
------------------------------------------------------------------------- */

#include "fix_tribo_heat.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using TriboSPH::atom_mass;

/* ---------------------------------------------------------------------- */

FixTriboHeat::FixTriboHeat(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), courant(0.1), dtv(0.0), idtemp0(-1), held_heat(0.0),
    held_rate_prev(0.0), fix_sph(nullptr)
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
      if (!(courant > 0.0 && courant <= 1.0))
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
  if (fix_sph) fix_sph->detach(this);
  props.release(lmp, this);
}

/* ----------------------------------------------------------------------
   temperature is LAMMPS's own per-atom property (set, dump custom, compute property/atom)
------------------------------------------------------------------------- */

void FixTriboHeat::post_constructor()
{
  // a temperature property defined by another fix property/atom is used as it is
  const std::string with_temp = "temperature d_tribo_dtemp_prev ghost yes";
  const std::string without = "d_tribo_dtemp_prev ghost yes";
  if (atom->temperature_flag && !modify->get_fix_by_id(propid))
    props.ensure(lmp, "Fix tribo/heat", propid, {without});
  else
    props.ensure(lmp, "Fix tribo/heat", propid, {with_temp, without});
  idtemp0 = TriboSPH::custom_index(lmp, "tribo_dtemp_prev", 0);
}

/* ---------------------------------------------------------------------- */

int FixTriboHeat::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::init()
{
  TriboSPH::require_timestep(lmp, "Fix tribo/heat");
  idtemp0 = TriboSPH::custom_index(lmp, "tribo_dtemp_prev", 0);
  fix_sph = FixTriboSPH::find(lmp);
  if (!fix_sph) error->all(FLERR, "Fix tribo/heat needs fix tribo/sph");
  fix_sph->set_heat_model(this, this);
  for (auto &h : holds) {
    const int ig = group->find(h.group);
    if (ig < 0) error->all(FLERR, "Fix tribo/heat hold: group {} no longer exists", h.group);
    h.bit = group->bitmask[ig];
  }
  dtv = update->dt;
  // the held groups take their temperatures before the setup's force computation, so that
  // the setup rates (the first step's predictor) see them
  apply_holds();
}

void FixTriboHeat::apply_holds()
{
  double *temp = atom->temperature;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double th = held_temperature(i);
    if (th > 0.0) temp[i] = th;
  }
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
  check_state();
  const double dtheat = dt_estimate();
  if (comm->me == 0 && dtheat < 1.0e300) {
    utils::logmesg(lmp, "Fix tribo/heat: conduction limit of the time step {:.6g} (courant {}), "
                        "time step {:.6g}\n", dtheat, courant, update->dt);
    if (update->dt > dtheat)
      error->warning(FLERR, "Fix tribo/heat: time step {:.6g} exceeds the conduction limit {:.6g}",
                     update->dt, dtheat);
  }
  rates.setup([this] {
    store_rates();
    held_rate_prev = held_power();
  });
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::initial_integrate(int /*vflag*/)
{
  double *temp = atom->temperature;
  rates.first_step([this] {
    store_rates();
    held_rate_prev = held_power();
  });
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
        heatflow[i] = heating(i) * atom_mass(atom, i);
  }
  const double power = held_power();
  held_heat += dth * (power + held_rate_prev);
  held_rate_prev = power;
  store_rates();
  check_state();
}

/* ----------------------------------------------------------------------
   dT/dt at the current state and the held power, kept for the next predictor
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
   specific heating power of local atom i: du/dt of the SPH solid (or its dissipated part,
   pair tribo/sph heat dissipated) plus the friction heat and contact conduction of the
   interface springs, all from fix tribo/sph
------------------------------------------------------------------------- */

double FixTriboHeat::heating(int i) const
{
  return fix_sph->heating_temperature(i);
}

/* ----------------------------------------------------------------------
   heat q per unit mass into local atom i at once: T moves to where the enthalpy has risen
   by q (exact for the table's C_p); a held atom's hold takes it out again
------------------------------------------------------------------------- */

void FixTriboHeat::deposit(int i, double q)
{
  if (!(atom->mask[i] & groupbit)) return;
  if (held_temperature(i) > 0.0) {
    held_heat -= atom_mass(atom, i) * q;
    return;
  }
  double *temp = atom->temperature;
  temp[i] = table.temperature_at(table.enthalpy(temp[i]) + q);
}

/* ----------------------------------------------------------------------
   conductivity of the owned atoms at their current temperature, for fix tribo/sph to
   communicate before the force computation
------------------------------------------------------------------------- */

void FixTriboHeat::fill_conductivity(double *kappa) const
{
  const double *temp = atom->temperature;
  for (int i = 0; i < atom->nlocal; i++) kappa[i] = table.conductivity(temp[i]);
}

/* ----------------------------------------------------------------------
   power that keeps the held atoms at their temperature (positive: heat put in)
------------------------------------------------------------------------- */

double FixTriboHeat::held_power()
{
  if (holds.empty()) return 0.0;
  double mine = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && held_temperature(i) > 0.0)
      mine -= atom_mass(atom, i) * heating(i);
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
  TriboSPH::check_atoms(lmp, FLERR, bad != 0, bad, what);
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::reset_dt()
{
  dtv = update->dt;
}

/* ----------------------------------------------------------------------
   explicit conduction: dt < about 0.13 h^2 rho C_p / kappa on the reference lattice
   (measured, doc/performance.md); courant (0.1) times h^2 rho C_p / kappa
------------------------------------------------------------------------- */

double FixTriboHeat::dt_estimate_local() const
{
  double dtmin = 1.0e300;
  if (!fix_sph || !fix_sph->conduction_on()) return dtmin;
  const double *temp = atom->temperature;
  const double *rho = fix_sph->density();
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || !fix_sph->has_material(type[i])) continue;
    const double kappa = table.conductivity(temp[i]);
    if (kappa <= 0.0) continue;
    const double h = fix_sph->smoothing_length_of(i);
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
  if (n == 2) {
    // the running totals of pair tribo/interface and pair tribo/contact, where there are any
    double total = 0.0;
    int dim;
    for (const auto &[style, name] : {std::pair<const char *, const char *>{"tribo/interface",
                                                                           "friction_heat"},
                                      {"tribo/contact", "slip_heat"}}) {
      Pair *pair = force->pair_match(style, 1, 0);
      const auto *q = pair ? (const double *) pair->extract(name, dim) : nullptr;
      if (q) total += *q;
    }
    return total;
  }
  const double *temp = atom->temperature;
  double mine = 0.0, all;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine += atom_mass(atom, i) * table.enthalpy(temp[i]);
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void *FixTriboHeat::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "held_heat") == 0) return (void *) &held_heat;
  // the thermal table (a TriboThermalTable), for compute tribo/temp's heat weights
  if (strcmp(name, "thermal_table") == 0) return (void *) &table;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void FixTriboHeat::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[3] = {rates.flag(), held_heat, held_rate_prev};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

void FixTriboHeat::restart(char *buf)
{
  const auto *list = (double *) buf;
  rates.restore(list[0]);
  held_heat = list[1];
  held_rate_prev = list[2];
}
