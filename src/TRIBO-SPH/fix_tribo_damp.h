/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/damp,FixTriboDamp);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_DAMP_H
#define LMP_FIX_TRIBO_DAMP_H

#include "fix.h"
#include "tribo_sph_util.h"

#include <string>

namespace LAMMPS_NS {

class FixTriboDamp : public Fix {
 public:
  FixTriboDamp(class LAMMPS *, int, char **);
  ~FixTriboDamp() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  double gamma, vdis[3];
  TriboSPH::RunningTotal removed;    // energy the damping force removed
  int ilevel_respa;    // r-RESPA: the outermost level, where the damping acts once per step
  int heat_flag;       // book the dissipated power as heat (into fix tribo/sph's u and T)
  int noise_seed;      // > 0: Langevin's equation at each atom's temperature
  // with noise: the heat of each atom's last step, booked with the next (a property fix)
  std::string propid, propname;
  TriboSPH::PropertyFixes props;
  int ipending;
  double dt_step;    // the time step of the step the update follows
  TriboSPH::RunningTotal booked;     // heat booked
  class FixTriboSPH *fix_sph;

  void apply_force();
  void book_pending();
};

}    // namespace LAMMPS_NS

#endif
#endif
