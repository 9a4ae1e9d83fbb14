/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/pt,FixTriboPT);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_PT_H
#define LMP_FIX_TRIBO_PT_H

#include "fix.h"

namespace LAMMPS_NS {

class FixTriboPT : public Fix {
 public:
  FixTriboPT(class LAMMPS *, int, char **);
  ~FixTriboPT() override;
  int setmask() override;
  void post_constructor() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  double **spring_force() const { return fspr; }

 protected:
  double kspring, speed, dir[3];
  double tdef;          // simulation time when the fix was defined
  double espring_local, fsum_local[3];
  double work, power_prev;
  int ianchor, nmax;
  double **fspr;
  std::string propid, anchorname;

  double now() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
