/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/heat,FixTriboHeat);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_HEAT_H
#define LMP_FIX_TRIBO_HEAT_H

#include "fix.h"
#include "fix_tribo_sph.h"
#include "tribo_sph_util.h"
#include "tribo_thermal_table.h"

#include <vector>

namespace LAMMPS_NS {

// the heat model of fix tribo/sph: kappa(T) for its communication, and a time-step limit
class FixTriboHeat : public Fix, public TriboSPH::HubClient, public TriboSPH::HeatModel {
 public:
  FixTriboHeat(class LAMMPS *, int, char **);
  ~FixTriboHeat() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void *extract(const char *, int &) override;

  void fill_conductivity(double *kappa) const override;
  void deposit(int i, double q) override;
  double heat_capacity(int i) const override { return table.heat_capacity(atom->temperature[i]); }
  void release_hub() override { fix_sph = nullptr; }
  const char *client_name() const override { return "Fix tribo/heat"; }
  // explicit conduction limit courant * h^2 rho C_p / kappa (min over the group; 1e300 when
  // conduction is off), part of fix tribo/sph's CFL estimate
  double dt_estimate_local() const override;
  double dt_estimate() const;

 protected:
  TriboThermalTable table;
  double courant;    // safety factor of the conduction limit
  double dtv;
  int idtemp0;
  std::string propid;
  TriboSPH::PropertyFixes props;
  TriboSPH::RateMemory rates;

  struct Hold {
    std::string group;
    int bit;
    double temp;
  };
  std::vector<Hold> holds;
  double held_heat;          // heat put in (or taken out) to hold groups at their temperature
  double held_rate_prev;     // held power of the last step, for the trapezoidal sum

  FixTriboSPH *fix_sph;

  double held_temperature(int i) const;
  void apply_holds();
  double heating(int i) const;
  double held_power();
  void store_rates();
  void check_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
