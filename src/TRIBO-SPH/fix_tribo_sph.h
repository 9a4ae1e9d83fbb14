/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/sph,FixTriboSPH);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_SPH_H
#define LMP_FIX_TRIBO_SPH_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class PairTriboSPH;

class FixTriboSPH : public Fix {
 public:
  FixTriboSPH(class LAMMPS *, int, char **);
  ~FixTriboSPH() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void end_of_step() override;
  void reset_dt() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // per-atom state, owned and ghost (ghosts are filled by the pair's forward communication)
  double *density() const;
  double **deviatoric_stress() const;
  double *internal_energy() const;

  double cfl_estimate();
  double cfl_estimate_local();

 protected:
  double dtv, courant;
  int adapt;    // set the time step to the CFL estimate at setup and after every step
  int have_prev;    // the rates of the last step are stored (they travel in restart files)
  int pending_store;    // store the setup rates at the first step
  int irho, ie, is, idrho0, ide0, ids0, if0;
  PairTriboSPH *pair;
  std::string propid, rateid;
  std::vector<std::string> created;

  void find_state();
  void store_rates();
  void check_state();
  void set_timestep(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
