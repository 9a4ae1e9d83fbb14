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
#include "tribo_sph_util.h"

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
  void post_force_respa(int, int, int) override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 protected:
  double kspring, speed, dir[3];
  double tbase;         // time since the definition at step stepbase
  bigint stepbase;
  double dtbase;        // the time step since stepbase
  double espring_local, fsum_local[3];
  double work, power_prev;
  int on[3];             // driven components
  int com;               // one spring on the group's centre of mass
  double masstotal, xcm0[3];
  int ianchor, nmax;
  int ilevel_respa;      // r-RESPA: the outermost level, where the drive acts once per step
  double **fspr;
  std::string propid, anchorname;
  TriboSPH::PropertyFixes props;

  double elapsed() const;
  void rebase();
  void require_atoms();
};

}    // namespace LAMMPS_NS

#endif
#endif
