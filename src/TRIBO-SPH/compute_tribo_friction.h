/* -*- c++ -*- ----------------------------------------------------------
   TRIBO-SPH: smoothed particle hydrodynamics for sliding friction and friction heat.
   Distributed under the GNU General Public License version 2, like LAMMPS.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(tribo/friction,ComputeTriboFriction);
// clang-format on
#else

#ifndef LMP_COMPUTE_TRIBO_FRICTION_H
#define LMP_COMPUTE_TRIBO_FRICTION_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {


class ComputeTriboFriction : public Compute {
 public:
  ComputeTriboFriction(class LAMMPS *, int, char **);
  ~ComputeTriboFriction() override;
  void init() override;
  void compute_vector() override;

 protected:
  int slide, normal;    // axes 0, 1, 2
  std::vector<std::string> springids;
  std::vector<class Fix *> springs;
  class Pair *iface;
  int checked;

  void find_springs();
};

}    // namespace LAMMPS_NS

#endif
#endif
