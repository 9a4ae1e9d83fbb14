/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(tribo/source,FixTriboSource);
// clang-format on
#else

#ifndef LMP_FIX_TRIBO_SOURCE_H
#define LMP_FIX_TRIBO_SOURCE_H

#include "fix.h"
#include "tribo_sph_util.h"

namespace LAMMPS_NS {

class FixTriboSource : public Fix {
 public:
  FixTriboSource(class LAMMPS *, int, char **);
  ~FixTriboSource() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  double memory_usage() override;

  enum { BAND, DISC };

 protected:
  double flux, area;       // power per area into the surface; area per surface atom
  int shape;               // band (half-width size across axis) or disc (radius size)
  double size;
  int axis;                // band: the axis across which it has its width; disc: its normal
  double origin[3], vel[3];
  double tstart;           // the time at which the centre was at the origin
  int ilevel_respa;
  double power_now;        // power of the last step (all ranks)
  TriboSPH::RunningTotal energy;
  double *qatom;           // power into each atom (dump custom f_ID)
  int nmax;
  class FixTriboSPH *fix_sph;

  double elapsed() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
